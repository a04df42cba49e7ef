"""Phrase tables: feedback, commands, degree words, negation and stop words.

Data only, plus the tiny parser that turns the pattern strings into :class:`PhraseRule`.
Patterns are written over UniDic **lemmas** (かな/漢字 spellings of one word share a lemma:
ちょっと → 一寸, まったく → 全く, これ → 此れ); an element also matches a token's surface or
its hiragana surface. ``|`` separates alternatives, a space separates consecutive
*significant* tokens (particles, auxiliaries, symbols and suffixes are skipped when
matching, see :mod:`actorsh.nlu.phrase_match`).

A rule marked ``whole`` must cover all significant tokens of the input except fillers
(はい, もう, じゃあ, ください …); the others may appear anywhere. A rule marked ``weak``
(もう少し, あとちょっと) counts only when the input names no emotion — otherwise it is a
degree: 「もう少し元気に」 is joy ×1.2, not fine feedback.
"""

from __future__ import annotations

from dataclasses import dataclass

# (intent, value, pattern, flags) — flags: "whole", "weak"; value is the feedback level or
# the command name. Longer patterns win over shorter ones at the same position.
_RULES: tuple[tuple[str, str, str, str], ...] = (
    # --- feedback: coarse (search at the 18-cluster level) ---
    ("feedback", "coarse", "全然|全く|まるで|ちっとも|完全|根本 違う", ""),
    ("feedback", "coarse", "違う 違う", ""),
    ("feedback", "coarse", "違う 過ぎる", ""),
    ("feedback", "coarse", "全然|全く|まるで 駄目|別|別物|違い", ""),
    ("feedback", "coarse", "程遠い", ""),
    ("feedback", "coarse", "全然|全く|逆|真逆|正反対|別物|まるっきり", "whole"),
    # --- feedback: medium (72-cluster level) ---
    ("feedback", "medium", "一寸|少し|何|やや|若干|微妙|ちょい|どこ|いまいち|今一 違う", ""),
    ("feedback", "medium", "違う", ""),
    ("feedback", "medium", "違い", "whole"),
    ("feedback", "medium", "微妙|今一|いまいち|変|駄目", "whole"),
    # --- feedback: fine (a neighbouring motion) ---
    ("feedback", "fine", "惜しい|おしい", ""),
    ("feedback", "fine", "近い|近付く|近づく", ""),
    ("feedback", "fine", "後|あと 一 歩", ""),
    ("feedback", "fine", "もう 一息", ""),
    ("feedback", "fine", "良い 線", ""),
    ("feedback", "fine", "もう|後|あと 少し|一寸|ちょい", "weak"),
    ("feedback", "fine", "ほぼ|大体|だいたい", "whole"),
    # --- accept ---
    ("accept", "accept", "此れ|其れ|こっち|此方 良い|決定|決まり|OK|オーケー|オッケー|最高|完璧", ""),
    ("accept", "accept", "良い|決定|決まり|完璧|ばっちり|最高|満足|正解|採用|完成|上出来|オーケー|OK|オッケー|グッド", "whole"),
    ("accept", "accept", "良い 感じ", "whole"),
    ("accept", "accept", "此れ|其れ|此れだ", "whole"),
    ("accept", "accept", "其れ 其れ", "whole"),
    ("accept", "accept", "そう 其れ", "whole"),
    ("accept", "accept", "合う", "whole"),
    ("accept", "accept", "イメージ 通り", "whole"),
    ("accept", "accept", "其の 儘|まま", "whole"),
    # --- undo ---
    ("undo", "undo", "戻す|戻る|取り消す|取り消し|取消し|アンドゥ", ""),
    ("undo", "undo", "さっき|先程", ""),
    ("undo", "undo", "前|一つ前|元", "whole"),
    ("undo", "undo", "一 前", "whole"),
    ("undo", "undo", "前 方 良い", "whole"),
    # --- replay ---
    ("replay", "replay", "もう 一|1 回|度", ""),
    ("replay", "replay", "一|1 回|度", "whole"),
    ("replay", "replay", "もう 一度|一遍|いっぺん", ""),
    ("replay", "replay", "再生|リプレイ|繰り返す|繰り返し|見せる|見る", "whole"),
    ("replay", "replay", "見せる 直す", "whole"),
    # --- commands ---
    ("command", "help", "ヘルプ|使う|説明|助ける|コマンド|ガイド", "whole"),
    ("command", "help", "何 出来る", "whole"),
    ("command", "help", "どう 為る 良い", "whole"),
    ("command", "help", "使い 方", "whole"),
    ("command", "quit", "終わり|終わる|終了|止める|やめる|さようなら|さよなら|バイ|終える", "whole"),
    ("command", "quit", "御 仕舞い", "whole"),
    ("command", "quit", "終わり|終了 為る", "whole"),
)

FILLER_LEMMAS: frozenset[str] = frozenset(
    "はい うん ええ じゃあ じゃ では よし さあ ああ あー うーん もう 下さる 頂く 願う 御 願い "
    "為る 欲しい 頼む 今 ちょっと やっぱり 矢っ張り やはり 一寸 此れ 其れ".split()
)
"""Lemmas ignored when a ``whole`` rule is checked (they never carry the intent)."""

WHOLE_TEXT: dict[str, tuple[str, str]] = {
    # Exact inputs after normalisation (lower case, without trailing punctuation/spaces).
    "ok": ("accept", "accept"), "okay": ("accept", "accept"), "okです": ("accept", "accept"),
    "おっけ": ("accept", "accept"), "おっけい": ("accept", "accept"), "おけ": ("accept", "accept"),
    "good": ("accept", "accept"), "yes": ("accept", "accept"), "👍": ("accept", "accept"),
    "いいね": ("accept", "accept"), "いいよ": ("accept", "accept"),
    "undo": ("undo", "undo"), "back": ("undo", "undo"),
    "replay": ("replay", "replay"), "again": ("replay", "replay"), "もっかい": ("replay", "replay"),
    "help": ("command", "help"), "h": ("command", "help"), "?": ("command", "help"),
    "わからない": ("command", "help"), "分からない": ("command", "help"), "わかんない": ("command", "help"),
    "quit": ("command", "quit"), "exit": ("command", "quit"), "q": ("command", "quit"),
    "bye": ("command", "quit"), "バイバイ": ("command", "quit"), "ばいばい": ("command", "quit"),
    "おしまい": ("command", "quit"),
}
"""Fixed inputs recognised before tokenizing (English words, symbols, slang)."""

DEGREE: dict[str, float] = {
    # stronger
    "もっと": 1.3, "更に": 1.3, "もう少し": 1.2, "もうちょっと": 1.2, "あとちょっと": 1.2,
    "凄い": 1.4, "迚も": 1.4, "大変": 1.4, "非常": 1.4, "本当": 1.3, "本気": 1.4,
    "目茶": 1.5, "めちゃくちゃ": 1.5, "目茶苦茶": 1.5, "超": 1.5, "物凄い": 1.5, "思い切り": 1.5,
    "かなり": 1.3, "可成": 1.3, "結構": 1.2, "随分": 1.3, "一杯": 1.3, "最高": 1.5,
    "思いっ切り": 1.5, "全力": 1.5, "大いに": 1.3, "うんと": 1.4, "一層": 1.3, "より": 1.2,
    # weaker
    "少し": 0.7, "一寸": 0.7, "ちょい": 0.7, "やや": 0.8, "若干": 0.8, "ほんのり": 0.6,
    "ちょっぴり": 0.6, "僅か": 0.6, "微か": 0.6, "仄か": 0.6, "控えめ": 0.7, "多少": 0.8,
    "心持ち": 0.8, "少々": 0.7, "軽め": 0.7, "程々": 0.8,
}
"""Degree words (by lemma) and the factor they apply to the emotion's intensity.

The factors multiply (もっともっと → 1.69) and the product is clamped to
:data:`INTENSITY_RANGE`. もう/あと + 少し/ちょっと/ちょい ("a little more") is one degree
of 1.2, not 0.7.
"""

MORE_PREFIX_LEMMAS: frozenset[str] = frozenset({"もう", "後", "あと"})
"""もう/あと before a weakening degree word turn it into "a little more" (1.2)."""

A_LITTLE_MORE = 1.2
INTENSITY_RANGE: tuple[float, float] = (0.5, 1.5)

NEGATION_LEMMAS: frozenset[str] = frozenset({"無い", "ない", "ぬ", "ず", "ん", "止める", "やめる"})
"""Tokens that negate the emotion word before them (嬉しくない, 怖がらずに, 怒るのやめて)."""

STOP_LEMMAS: frozenset[str] = frozenset(
    "歩く 歩き 歩み 歩き方 感じ 感 為る 成る 有る 居る 来る 行く 気分 様子 雰囲気 風 様 方 "
    "見せる 動き 動く 走る 進む 顔 表情 キャラ キャラクター 人 彼 彼女 私 僕 此れ 其れ 彼れ "
    "良い 無い 元 事 物 所 時 気 の ちゃん 君 さん 一 二 お願い 願う 下さる 頂く 欲しい 今度 次 "
    "もう 又 まだ 一緒 ゆっくり 速い 早い 遅い 普通 ちょっと 少し".split()
)
"""Content lemmas that are never emotion candidates (walking, "feeling", light verbs …)."""

BASIC_NAMES: dict[str, str] = {
    "喜び": "joy", "喜ぶ": "joy", "よろこび": "joy", "joy": "joy", "happy": "joy", "happiness": "joy",
    "悲しみ": "sad", "かなしみ": "sad", "sad": "sad", "sadness": "sad",
    "怒り": "angry", "いかり": "angry", "angry": "angry", "anger": "angry",
    "恐怖": "fear", "きょうふ": "fear", "恐れ": "fear", "fear": "fear", "scared": "fear",
    "afraid": "fear",
}
"""Names of the four basic emotions themselves (resolved with ``word = None``)."""


@dataclass(frozen=True)
class PhraseRule:
    """One feedback/command pattern.

    Attributes
    ----------
    intent
        ``feedback``, ``accept``, ``undo``, ``replay`` or ``command``.
    value
        Feedback level (``coarse`` …) or command name (``help`` …).
    pattern
        One set of accepted lemmas/surfaces per significant token.
    whole
        The pattern must cover the whole input (fillers aside).
    weak
        Only counts when no emotion was found.
    """

    intent: str
    value: str
    pattern: tuple[frozenset[str], ...]
    whole: bool
    weak: bool


def _parse_rule(intent: str, value: str, pattern: str, flags: str) -> PhraseRule:
    elements = tuple(frozenset(alt.lower() for alt in element.split("|")) for element in pattern.split())
    return PhraseRule(intent, value, elements, whole="whole" in flags, weak="weak" in flags)


RULES: tuple[PhraseRule, ...] = tuple(
    sorted((_parse_rule(*row) for row in _RULES), key=lambda rule: -len(rule.pattern))
)
"""All rules, longest pattern first."""

FEEDBACK_RANK: dict[str, int] = {"coarse": 3, "medium": 2, "fine": 1}
"""When several feedback phrases appear, the strongest wins."""
