"""Round 6a (issue 15): the mechanisms behind confident wrong answers, each on lines of our own.

Rows are ``(text, expected)`` like :mod:`tests.nlu.cases_unseen`; only the keys given are checked
(pinned to unidic-lite). None of them is a line of ``directions_dev*.tsv`` (checked by
``tests/nlu/test_unseen.py``): they use other words for the same mechanism.
"""

from __future__ import annotations

E, F, A, U, Q = "emotion", "feedback", "accept", "undo", "unknown"

ROUND6A: list[tuple[str, dict[str, object]]] = [
    # --- degree words right before a verdict are the verdict's (how far off), not the feeling's ---
    ("いいとは思うけど、少し違う。もっと悲しげに", {"intent": F, "feedback": "medium", "basic": "sad", "intensity": 1.3}),
    ("惜しいね、ちょっとずれてる", {"intent": F, "feedback": "fine"}),
    ("ちょいズレかな", {"intent": F, "feedback": "medium"}),  # alone it is ちょっと違う: medium
    ("かなりずれてる", {"intent": F, "feedback": "coarse"}),
    ("方向性は悪くないけど、だいぶずれてる", {"intent": F, "feedback": "medium"}),  # half right: not coarse
    ("ちょっぴり物足りない", {"intent": F, "feedback": "fine", "intensity": 1.0}),
    # --- a conceded judgement followed by a verdict is that verdict, not "right direction" ---
    ("雰囲気はいいけど、ちょっと違う", {"intent": F, "feedback": "medium"}),
    ("合ってるけど足りない", {"intent": F, "feedback": "refine"}),  # 足りない is no verdict of direction
    # --- not enough (足りない, 薄い) with a more-word or まだ: more of the feeling shown ---
    ("まだまだ足りない、もっともっと", {"intent": E, "basic": None, "intensity": 1.5}),
    ("まだ足りないよ", {"intent": E, "basic": None, "intensity": 1.3}),
    ("全然足りないからもっと", {"intent": E, "basic": None, "intensity": 1.3}),
    ("ほんの少し足してみて", {"intent": E, "basic": None}),
    ("物足りないなあ", {"intent": F, "feedback": "fine"}),  # no more-word: near, as before
    # --- a feeling in a conceded clause before the line's accept/undo is not the request ---
    ("不安だけど、うん、これで決定", {"intent": A}),
    ("悩むけど…まあこれにしよう", {"intent": A}),
    ("寂しいけど、やっぱり前のに戻して", {"intent": U, "undo_steps": 1}),
    ("嬉しいけど怖い", {"intent": Q, "choices": ["joy", "fear"]}),  # no act after it: still mixed
    # --- 〜ってことで after a pass: settled, an accept (not a life event) ---
    ("一応合格ってことで", {"intent": A}),
    ("正解ってことで", {"intent": A}),
    ("受験に合格したってことで喜んで", {"intent": E, "basic": "joy"}),
    # --- the earlier walk named by what was done with it: an undo to it ---
    ("最初に見せたやつが一番好き", {"intent": U, "undo_steps": "first"}),
    ("さっき歩いたやつのほうが近い", {"intent": U, "undo_steps": 1}),
    # --- a one-kanji verdict inside a compound UniDic does not know is no verdict ---
    ("逆情してる感じ", {"intent": Q}),
    ("真逆", {"intent": F, "feedback": "coarse"}),
    ("ちょっと違和感がある", {"intent": F, "feedback": "medium"}),
    # --- the prospect of a bad outcome (かも, 〜そう) is fear (OCC), the outcome itself sad ---
    ("明日フラれるかもしれない", {"intent": E, "basic": "fear"}),
    ("先生に叱られそう", {"intent": E, "basic": "fear"}),
    ("試験に落ちるかも", {"intent": E, "basic": "fear"}),
    ("試験に落ちた帰り", {"intent": E, "basic": "sad"}),
    # --- the end of a good time (events.tsv: 最終日, 帰りたくない) ---
    ("合宿の最終日で、まだ帰りたくない", {"intent": E, "basic": "sad"}),
    # --- わざとらしい: one adjective, a note of style (less), not a feeling ---
    ("わざとらしいな", {"intent": E, "basic": None, "intensity": 0.75}),
    ("ちょっとわざとらしいので抑えて", {"intent": E, "basic": None}),
    # --- idioms made only of stop words, matched whole ---
    ("気が気でない様子で", {"intent": E, "basic": "fear"}),
    ("気がする", {"intent": Q}),
    # --- feelings outside the four: asked between the closest two; characters from a sourced table ---
    ("照れてる感じで", {"intent": Q, "choices": ["joy", "fear"]}),
    ("眠たそうに", {"intent": Q}),
    ("眠そうな感じ", {"intent": Q, "choices": ["joy", "sad"]}),
    ("悔しそうな感じ", {"intent": Q, "choices": ["sad", "angry"]}),
    ("びっくりしたように", {"intent": Q, "choices": ["joy", "fear"]}),
    ("緊張しながら", {"intent": E, "basic": "fear"}),
    ("鬼軍曹っぽく歩いて", {"intent": E, "basic": "angry"}),
    ("雷親父のように", {"intent": E, "basic": "angry"}),
    ("爆発寸前って感じで", {"intent": E, "basic": "angry"}),
    ("捨て猫みたいな感じ", {"intent": E, "basic": "sad"}),
]
