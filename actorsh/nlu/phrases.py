"""Closed word classes of the grammar: fillers, negation, stop words, basic names, ranks.

The open vocabularies — feedback and command phrases, degree words, dialect forms, idioms,
situations, gait requests — are data in ``lexicon/`` (:mod:`actorsh.nlu.tables`). What stays
here are the small sets the grammar itself is written in terms of.
"""

from __future__ import annotations

FILLER_LEMMAS: frozenset[str] = frozenset(
    "はい うん ん んー ええ じゃあ じゃ では よし さあ ああ あー うーん もう 下さる 頂く 願う 御 願い "
    "為る 欲しい 頼む 今 ちょっと やっぱり 矢っ張り 矢張り やはり 一寸 此れ 其れ 何 其の 此の 本当 "
    "え えっ あ おお 取り敢えず とりあえず 一旦 イメージ 今の 寧ろ 凄い 然う 然し 所で".split()
)
"""Lemmas ignored when a ``whole`` phrase is checked (they never carry the intent)."""

INTENSITY_RANGE: tuple[float, float] = (0.5, 1.5)
"""Degree factors are clamped to this range (1.0 neutral)."""

NEGATION_LEMMAS: frozenset[str] = frozenset({"無い", "ない", "ぬ", "ず", "ん", "止める", "やめる"})
"""Tokens that negate the word before them (嬉しくない, 怖がらずに, 怒るのやめて)."""

SCOPE_NEGATORS: frozenset[str] = frozenset({"無し", "なし", "ナシ", "ng", "NG", "駄目", "だめ", "ダメ", "禁止",
                                            "要らない", "いらない", "無用", "抜き", "勘弁", "却下", "無しで", "お預け"})
"""Nouns that negate the feeling before them in its clause (イライラはなしで, 不機嫌なのはNG,
喜びは抜きで, 泣きそうなのは勘弁して)."""

PASSIVE_LEMMAS: frozenset[str] = frozenset({"れる", "られる"})
"""Auxiliaries of the passive: a word followed by one gets the key suffix :data:`PASSIVE`."""
PASSIVE = "[受身]"
"""Key suffix of a passive verb (壊される → ``壊す[受身]``): being wronged is not wronging."""

STOP_LEMMAS: frozenset[str] = frozenset(
    "カット 歩く 歩き 歩み 歩き方 感じ 感 為る 成る 有る 居る 来る 行く 気分 様子 雰囲気 風 様 方 "
    "見せる 動き 動く 走る 進む 顔 表情 キャラ キャラクター 人 彼 彼女 私 僕 此れ 其れ 彼れ "
    "良い 無い 元 事 物 所 時 気 の ちゃん 君 さん 一 二 お願い 願う 下さる 頂く 欲しい 今度 次 "
    "もう 又 まだ 一緒 ゆっくり 速い 早い 遅い 普通 ちょっと 少し 気持ち 心情 感情 訳 言う 思う "
    "見る 見える 演技 演じる 表現 出す 具合 調子 程 位 くらい ぐらい 奴 やつ 今 此の 其の 彼の さっき 先程 前回 "
    "出来る 今回 最初 最後 バージョン パターン 要る 駄目 だめ ダメ ずっと いつも 時々 段々 だんだん どんどん 少しずつ "
    "未だ 言い切る 断言 そんな こんな あんな 其んな 要素 部分 成分 色 気配 匂い 要因 面 成分 "
    "一切 全部 全て".split()
)
"""Content lemmas that are never feeling candidates (walking, "feeling", light verbs …).

気持ち, 感情 and 心情 are here: 「〜気持ちで」 names no feeling of its own (a bug once made it
an alias of a joy word)."""

COMPARE_MARKERS: frozenset[str] = frozenset({"より", "よりも", "よりは"})
"""「AよりB」: A is what the walk should be *less* like (the compared feeling)."""

PREFER_SUFFIXES: frozenset[str] = frozenset({"寄り", "寄る", "系", "気味", "ぽい", "っぽい", "風"})
"""「悲しみ寄り」「怒り系」: the feeling meant (not a feeling of their own: 気味 never outvotes)."""

BASIC_NAMES: dict[str, str] = {
    "喜び": "joy", "喜ぶ": "joy", "よろこび": "joy", "joy": "joy", "happy": "joy", "happiness": "joy",
    "悲しみ": "sad", "かなしみ": "sad", "sad": "sad", "sadness": "sad",
    "怒り": "angry", "いかり": "angry", "angry": "angry", "anger": "angry",
    "恐怖": "fear", "きょうふ": "fear", "恐れ": "fear", "fear": "fear", "scared": "fear",
    "afraid": "fear",
}
"""Names of the four basic emotions themselves (resolved with ``word = None``)."""

FEEDBACK_RANK: dict[str, int] = {"coarse": 4, "medium": 3, "fine": 2, "refine": 1}
"""When several feedback phrases appear, the strongest wins."""
