"""Round 7 (issue 15): each mechanism fixed on the first-time users' table dev8, checked on
phrasings of our own, in no direction set (a table pinned to unidic-lite, like cases_unseen.py).

Only the keys given are checked.
"""

from __future__ import annotations

E, F, Q = "emotion", "feedback", "unknown"

ROUND7: list[tuple[str, dict[str, object]]] = [
    # --- the person's own life told as small talk: never a walk ---
    ("先輩に怒られてさ、へこむわ", {"intent": Q, "reply": "chitchat"}),  # 〜れてさ: done to the person
    ("家でいやなことあってさ", {"intent": Q, "reply": "chitchat"}),  # 〜あってさ: something happened
    ("娘が大はしゃぎしてる", {"intent": Q, "reply": "chitchat"}),  # a third person's feeling
    ("息子は怖がってます", {"intent": Q, "reply": "chitchat"}),
    ("寂しくなっちゃった、一人で遊んでる自分が", {"intent": Q, "reply": "chitchat"}),  # the subject said after
    ("ひえー怖っ、よくできてるなあ笑", {"intent": Q, "reply": "chitchat"}),  # a reaction with a laugh mark
    ("この子おもしろいね", {"intent": Q, "reply": "chitchat"}),  # a remark about the character
    # ... but a direction about them stays a direction
    ("娘が喜んでるみたいに歩いて", {"intent": E, "basic": "joy"}),
    ("先輩に怒られた帰りみたいに", {"intent": E, "basic": "sad"}),
    ("怒ってて笑", {"intent": E, "basic": "angry"}),  # a request before the laugh mark
    ("悲しいわ", {"intent": E, "basic": "sad"}),  # a feeling alone, nothing told
    # --- calming the walk and a step up/down: degrees ---
    ("ちょっと落ち着こうか", {"intent": E, "basic": None}),
    ("もう少し落ち着いた感じで", {"intent": E, "basic": None, "intensity": 0.825}),
    ("落ち着いた悲しさで", {"intent": E, "basic": "sad", "intensity": 0.75}),
    ("なんだか落ち着かない感じで", {"intent": E, "basic": "fear"}),  # restless: a feeling
    ("二段階上げてみて", {"intent": E, "basic": None, "intensity": 1.3}),
    ("一段下げて", {"intent": E, "basic": None, "intensity": 0.7}),
    ("いいじゃん、あと一段階上げて", {"intent": F, "feedback": "refine", "intensity": 1.3}),
    # --- one kana is a piece, not a word of feeling ---
    ("ぺろぴ", {"intent": Q}),
]
ROUND7 += [
    # --- praise of the shell with a comma before the thing praised: small talk ---
    ("へえ、すごいな、これ", {"intent": Q, "reply": "chitchat"}),
    ("めっちゃいいね、これ", {"intent": "accept"}),  # いい is a verdict: accepted
    # --- a gesture that is not walking, the gait phrase before it says how: out of scope ---
    ("手を振ってお辞儀して", {"intent": Q, "reply": "scope"}),
    ("手を大きく振ってバイバイしてみて", {"intent": Q, "reply": "scope"}),
    ("手を振って歩いて", {"intent": "adjust", "adjust": {"arm_swing": 1.0}}),
]
