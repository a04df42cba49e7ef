"""Round 9 (issue 15): each mechanism fixed on the table dev9, checked on phrasings of our own,
in no direction set (a table pinned to unidic-lite, like cases_unseen.py).

Only the keys given are checked.
"""

from __future__ import annotations

E, F, Q, U = "emotion", "feedback", "unknown", "undo"

ROUND9: list[tuple[str, dict[str, object]]] = [
    # --- 「Xのは違う」「Xとちゃう」: the topic rejected is ruled out; a feeling named after it is wanted ---
    ("楽しそうなのは違う、悲しく", {"intent": F, "feedback": "medium", "basic": "sad", "excluded": ["joy"]}),
    ("怒ってるのはちゃう、悲しいんや", {"intent": F, "basic": "sad", "excluded": ["angry"]}),
    ("悲しいのとちゃう、怒りや", {"intent": F, "basic": "angry", "excluded": ["sad"]}),  # と + ちゃう (Kansai)
    ("怖いのとは違う、嬉しい感じ", {"intent": F, "basic": "joy", "excluded": ["fear"]}),
    ("楽しそうなのとは違う", {"intent": F, "basic": None, "excluded": ["joy"], "negated": True}),  # alone: as before
    ("前のと違う", {"intent": F, "feedback": "medium", "basic": None, "excluded": []}),  # no feeling: a verdict
    ("まるで違う、もっと悲しんで", {"intent": F, "feedback": "coarse", "basic": "sad"}),  # unchanged
    # --- 「Xが足りない」: too little of the feeling named — more of it (not its negation) ---
    ("悲しさが足りない", {"intent": E, "basic": "sad", "intensity": 1.3, "excluded": []}),
    ("楽しさがまだ足りない", {"intent": E, "basic": "joy", "intensity": 1.3}),
    ("怒りがちょっと足りない", {"intent": E, "basic": "angry", "intensity": 1.3}),
    ("違う、怖さが足りない", {"intent": F, "feedback": "medium", "basic": "fear", "intensity": 1.3}),
    ("方向は合ってる、でも悲しさが足りない", {"intent": F, "feedback": "refine", "basic": "sad", "intensity": 1.3}),
    ("まだ足りない", {"intent": E, "basic": None, "intensity": 1.3}),  # nothing named: as before
    ("何か物足りない", {"intent": F, "feedback": "fine"}),  # as before
    # --- English negators: "not X" / "no X" / "don't be X" are Xじゃない; romaji clauses beside English ---
    ("not sad", {"intent": E, "basic": None, "negated": True, "excluded": ["sad"]}),
    ("no angry please", {"intent": E, "basic": None, "excluded": ["angry"]}),
    ("don't be sad", {"intent": E, "basic": None, "excluded": ["sad"]}),
    ("not happy, sad please", {"intent": E, "basic": "sad", "excluded": ["joy"]}),
    ("not scared, ikatte", {"intent": E, "basic": "angry", "excluded": ["fear"]}),  # a romaji clause
    ("not angry, tanoshii de", {"intent": E, "basic": "joy", "excluded": ["angry"]}),
    ("not too happy", {"intent": E, "basic": "joy"}),  # a degree after the negator: no negation
    ("ukiuki de", {"intent": E, "basic": "joy"}),  # a romaji line as before
    # --- an undo to a walk described before a pronoun (あれ, それ) or as 〜ほう ---
    ("怖がってたやつ、それに戻して", {"intent": U, "basic": "fear"}),
    ("うきうきのがよかった。それに戻して", {"intent": U, "basic": "joy"}),
    ("さっきの悲しいほうがよかった、あれに戻して", {"intent": U, "basic": "sad"}),
    ("悲しい方に戻して", {"intent": U, "basic": "sad"}),
    ("寂しいけど、あれに戻して", {"intent": U, "basic": None, "undo_steps": 1}),  # conceded: the undo alone
    ("あれに戻して", {"intent": U, "undo_steps": 1}),
    ("嬉しいほうがいい", {"intent": E, "basic": "joy"}),  # no undo: a preference
]
ROUND9 += [
    # --- a feeling that is the topic of a right-direction judgement names the walk judged right: refine ---
    ("楽しい方向は合ってる、もっと明るく", {"intent": F, "feedback": "refine", "basic": "joy", "intensity": 1.3}),
    ("悲しい感じはいい、もう少し", {"intent": F, "feedback": "refine", "basic": "sad", "intensity": 1.2}),
    ("怒ってる感じは合ってる、もうちょい強く", {"intent": F, "feedback": "refine", "basic": "angry"}),
    ("いいね、もっと悲しく", {"intent": E, "basic": "sad", "intensity": 1.3}),  # the feeling asked after: a degree
    ("方向は合ってる、もう少し", {"intent": F, "feedback": "refine", "basic": None}),  # nothing named: as before
]
ROUND9 += [
    # --- 地に足が着く (gait.tsv, an idiom with its source): grounded, less bounce; its negated idiom stays a feeling ---
    ("地に足のついた歩き方で", {"intent": "adjust", "adjust": {"vertical_bounce": -1.0}}),
    ("もっと地に足ついた感じで", {"intent": "adjust", "adjust": {"vertical_bounce": -1.3}}),
    ("地に足が着かない", {"intent": Q, "choices": ["joy", "fear"]}),  # idioms.tsv: restless — asked
    ("胸を張らないで", {"intent": "adjust", "adjust": {"trunk_lean": 1.0}}),  # a negated posture: as before
    # --- dialect spellings (dialect.tsv text rows) ---
    ("はよ歩いてや", {"intent": "adjust", "adjust": {"speed": 1.0}}),  # はよ = 早う
    ("違ぇよ", {"intent": F, "feedback": "medium"}),
    ("ちげぇな", {"intent": F, "feedback": "medium"}),
    ("それでよか", {"intent": "accept"}),  # Kyushu よか = いい, at the end
    ("かっこよか", {"intent": Q}),  # not after a particle: no rewrite
    ("おはよう", {"intent": Q}),  # はよ inside a word: no rewrite
]
ROUND9 += [
    # --- numbers that say which way a gait part goes (a designer's shorthand) ---
    ("歩幅-10%", {"intent": "adjust", "adjust": {"walk_ratio": -1.0}}),
    ("腕の振り+30%", {"intent": "adjust", "adjust": {"arm_swing": 1.0}}),
    ("スピード1.5倍で", {"intent": "adjust", "adjust": {"speed": 1.0}, "intensity": 1.0}),  # 倍 is no degree here
    ("テンポ0.7倍", {"intent": "adjust", "adjust": {"speed": -1.0}, "intensity": 1.0}),  # across the decimal point
    ("歩幅80%で", {"intent": "adjust", "adjust": {"walk_ratio": -1.0}}),
    ("速度を3割減", {"intent": "adjust", "adjust": {"speed": -1.0}}),
    ("歩幅20%", {"intent": Q}),  # "20 % of" or "20 % more"? not a marker
    ("気持ち130%で", {"intent": E, "basic": None, "intensity": 1.3}),  # no part: a share of the feeling, as before
    ("2倍嬉しそうに", {"intent": E, "basic": "joy", "intensity": 1.4}),  # 倍 of a feeling: a degree, as before
]
ROUND9 += [
    # --- western 〜んでええ / 〜んで after an extent word: the same feeling, less (like 〜なくていい) ---
    ("そんなに怒らんでええ", {"intent": E, "basic": "angry", "intensity": 0.7}),
    ("そこまで落ち込まんでいい", {"intent": E, "basic": "sad", "intensity": 0.7}),
    ("そんなに怖がらんで", {"intent": E, "basic": "fear", "intensity": 0.7}),
    ("そこまで落ち込まなくてええ", {"intent": E, "basic": "sad", "intensity": 0.7}),
    ("怒らんでええ", {"intent": E, "basic": None, "excluded": ["angry"]}),  # no extent word: not angry
]
