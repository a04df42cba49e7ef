"""Round 6b (issue 15): each mechanism fixed on the session-log table (dev7), checked on phrasings
of our own, in no direction set (a table pinned to unidic-lite, like cases_unseen.py).

Only the keys given are checked.
"""

from __future__ import annotations

E, F, U, Q, J, A = "emotion", "feedback", "undo", "unknown", "adjust", "accept"

ROUND6B: list[tuple[str, dict[str, object]]] = [
    # --- もう少し / もうちょっと alone: a little more of the walk shown; あと少し is near ---
    ("もうちょっとかな", {"intent": E, "basic": None, "intensity": 1.2}),
    ("うーん、もう少し！", {"intent": E, "basic": None, "intensity": 1.2}),
    ("あと少しだね", {"intent": F, "feedback": "fine"}),
    # --- a right-direction verdict + a direction of degree: refine by that much ---
    ("いいね、もうちょっと派手に", {"intent": F, "feedback": "refine", "basic": None, "intensity": 1.245}),
    ("悪くない、三倍くらいで", {"intent": F, "feedback": "refine", "basic": None}),
    ("その路線で少し抑えめに", {"intent": F, "feedback": "refine", "basic": None, "intensity": 0.82}),
    ("いい感じ、もっと悲しく", {"intent": E, "basic": "sad", "intensity": 1.3}),  # a feeling named: its degree
    ("控えめくらいでいいよ", {"intent": E, "basic": None, "intensity": 0.7}),  # how much is wanted
    # --- ほぼ/大体 + いい is near ---
    ("大体いいけど、ちょっと抑えて", {"intent": F, "feedback": "fine", "intensity": 0.82}),
    # --- a direction said as the predicate judges the walk shown: the opposite ---
    ("ちょっと弱いかも", {"intent": E, "basic": None, "intensity": 1.18}),
    ("派手だなあ", {"intent": E, "basic": None, "intensity": 0.65}),
    ("近いけど、ちょっと大げさかな", {"intent": F, "feedback": "fine", "intensity": 0.79}),
    ("強めにお願い", {"intent": E, "basic": None, "intensity": 1.35}),  # a request, not a judgement
    ("地味に", {"intent": E, "basic": None, "intensity": 0.7}),
    # --- a direction complained of as excess (Xすぎ): less of it ---
    ("激しすぎ", {"intent": E, "basic": None, "intensity": 0.65}),
    ("ちょっと地味すぎるね", {"intent": E, "basic": None, "intensity": 1.18}),
    # --- undo to a walk named by its feeling (no count: the latest of that feeling) ---
    ("前の怖がってたやつに戻して", {"intent": U, "basic": "fear", "undo_steps": None}),
    ("さっきのしょんぼりしたのに戻してくれる？", {"intent": U, "basic": "sad", "undo_steps": None}),
    ("最初の楽しそうなやつに戻して", {"intent": U, "basic": "joy", "undo_steps": "first"}),
    # --- an earlier walk judged better, with 結局/まだ, a numbered take ---
    ("最初のテイクが結局ベストだった", {"intent": U, "undo_steps": "first"}),
    ("二つ前のがまだよかった", {"intent": U, "undo_steps": 2}),
    ("２個前のテイクでお願いします", {"intent": U, "undo_steps": 2}),
    ("これはボツ、前のに戻して", {"intent": U, "undo_steps": 1}),
    # --- a gait change complained of as excess (Xすぎ): the other way ---
    ("腕振りすぎかな", {"intent": J, "adjust": {"arm_swing": -1.0}}),
    ("足を上げすぎ", {"intent": J, "adjust": {"foot_lift": -1.0}}),
    ("速すぎる", {"intent": J, "adjust": {"speed": -1.0}}),
    ("上下動を減らして", {"intent": J, "adjust": {"vertical_bounce": -1.0}}),
    ("上下の動きが大きすぎ", {"intent": J, "adjust": {"vertical_bounce": -1.0}}),
    ("膝を曲げて", {"intent": J, "adjust": {"knee_crouch": 1.0}}),  # no excess: as asked
    # --- praise of the shell said as an exclamation, the thing praised after it: small talk ---
    ("すごいなこれ", {"intent": Q, "reply": "chitchat", "choices": []}),
    # --- もう少し said as the predicate, or before what is nearly reached: near ---
    ("もう少しなんだよね", {"intent": F, "feedback": "fine"}),
    ("もうちょっとで正解", {"intent": F, "feedback": "fine"}),
    # --- the walk's feel as the object of a degree (その感じを): a degree, not a verdict ---
    ("この雰囲気をもう少し控えめに", {"intent": E, "basic": None}),
    # --- a part's size said as the predicate judges the walk shown: the other way ---
    ("歩幅がちょっと狭いね", {"intent": J, "adjust": {"walk_ratio": 0.6}}),
    ("腕の振りが大きいな。", {"intent": J, "adjust": {"arm_swing": -1.0}}),
]
