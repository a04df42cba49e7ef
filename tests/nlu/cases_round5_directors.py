"""Round 5a (issue 15, a director's notes): each mechanism on lines of our own (pinned to unidic-lite).

Rows are ``(text, expected)`` like :mod:`tests.nlu.cases_unseen`; only the keys given are checked.
None of them is a line of ``directions_dev5.tsv``: they use other words for the same mechanism.
"""

from __future__ import annotations

E, F, A, U, Q, J = "emotion", "feedback", "accept", "undo", "unknown", "adjust"

ROUND5: list[tuple[str, dict[str, object]]] = [
    # --- negation words: 却下, 抜く, 「感じはなし」 (UniDic's 放し), a verb of taking out after a comma, 一切 ---
    ("悲しげなのは却下で", {"intent": E, "negated": True, "excluded": ["sad"]}),
    ("怖がる要素は抜いてほしい", {"intent": E, "negated": True, "excluded": ["fear"]}),
    ("怒ってる感じはなしでお願い", {"intent": E, "negated": True, "excluded": ["angry"]}),
    ("はしゃぐ感じ、抜いてくれる?", {"intent": E, "negated": True, "excluded": ["joy"]}),
    ("しょんぼり感は一切いらない", {"intent": E, "negated": True, "excluded": ["sad"]}),
    # --- a verb of change on a gait phrase named by a light noun (〜する感じを減らして) ---
    ("キョロキョロする感じを減らして", {"intent": J, "adjust": {"glance": -1.0}}),
    ("腕を振る動きを抑えめに", {"intent": J, "adjust": {"arm_swing": -1.0}}),
    ("弾む感じを強めて", {"intent": J, "adjust": {"vertical_bounce": 1.0}}),
    # --- a conceded right-direction judgement with a go-on part: refine (alone it stays fine) ---
    ("いいんだけど、もう少し", {"intent": F, "feedback": "refine"}),
    ("雰囲気は合ってるけど", {"intent": F, "feedback": "fine"}),
    ("いいんだけど、もう少しゆっくり", {"intent": J, "feedback": "fine", "adjust": {"speed": -0.7}}),
    # --- the direction judged right in other words ---
    ("方針は合ってる、あと一押し", {"intent": F, "feedback": "refine"}),
    ("正解の路線、もう少し", {"intent": F, "feedback": "refine"}),
    # --- degree words of going further than the walk shown ---
    ("そのまま突き進んで", {"intent": E, "basic": None, "intensity": 1.4}),
    ("リミッター解除で", {"intent": E, "basic": None, "intensity": 1.5}),
    ("ほんの少しだけ膨らませて", {"intent": E, "basic": None, "intensity": 1.09}),
    # --- accepting in a director's words; a conceded verdict, then the walk taken; praise of a noun ---
    ("今日はこれで締めよう", {"intent": A}),
    ("そのバージョンで決定", {"intent": A}),
    ("少し違うけど、まあこれでOK", {"intent": A}),
    ("文句なしの出来、決定", {"intent": A}),
    ("ボールを手で打つ", {"intent": Q}),
    # --- the earlier walk named or judged best: an undo (一番 before the judgement; の＋に read as 格助詞) ---
    ("最初のバージョンでお願い", {"intent": U, "undo_steps": "first"}),
    ("さっきのやつにして", {"intent": U, "undo_steps": 1}),
    ("前のやつが一番好き", {"intent": U, "undo_steps": 1}),
    ("はじめのしょんぼりのに戻して", {"intent": U, "undo_steps": "first"}),
    # --- not a bit (微塵も, かすりも + a negated verdict): completely off ---
    ("微塵も伝わってこない", {"intent": F, "feedback": "coarse"}),
    ("かすりもしない", {"intent": F, "feedback": "coarse"}),
    # --- a degree word on the verdict says how far off, not "less"; a pause before 〜くらいでいい ---
    ("なんかちょっと物足りないね", {"intent": F, "feedback": "fine", "intensity": 1.0}),
    ("うっすら、程度でいいよ", {"intent": E, "basic": None, "intensity": 0.6}),
    # --- 〜ていい / 〜てもええ is permission, not a judgement of the walk (no refine, no accept) ---
    ("もっとはしゃいでいいよ", {"intent": E, "basic": "joy", "intensity": 1.3}),
    ("泣いてもええよ", {"intent": E, "basic": "sad"}),
    ("もう妥協してこれでいこう", {"intent": A}),  # て before これ: no permission
    # --- outcomes in scene notes (events.tsv, round 5a block) ---
    ("プロジェクトが成功した夜", {"intent": E, "basic": "joy"}),
    ("接客でしくじった帰り", {"intent": E, "basic": "sad"}),
    ("部長に呼び出された", {"intent": E, "basic": "fear"}),
    ("企画がボツになった", {"intent": E, "basic": "sad"}),
    ("友達に借金を踏み倒された", {"intent": E, "basic": "angry"}),
    ("ずっと探してた鍵がやっと見つかった", {"intent": E, "basic": "joy"}),
]
