"""Questions the person asks (intent ``explain``): about a word, about the walk shown, about the shell.

Read before any instruction, so 「前に戻すことってできる？」 is a question, not an undo, and
「どうやって終わるの？」 never quits. Three kinds:

* **word** — a word quoted (「しょげる」『憤慨』) or put before って/とは, with a question about
  its meaning: 意味, どんな, どういう, 何が違う, ってこと, …に入る;
* **walk** — 今の/これ + 何の感情/気持ち;
* **shell** — a question of ability or method (できる, 変えられる, どうやって, どうすれば, 方法),
  with its topic read from the words (戻す → undo, 腕/速さ/歩幅 → adjust, 終わる → quit,
  以外/ほか → scope). A polite request is not a question: お願いできますか, 戻していただけますか.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from actorsh.nlu.tokenize import Token

_QUOTE_RE = re.compile(r"[「『\"“'‘]([^」』\"”'’]{1,30})[」』\"”'’]")
_MEANING = frozenset({"意味", "どんな", "どういう", "どう", "何", "なに", "違い", "違う", "入る", "近い",
                      "含む", "属する", "感じ", "気持ち", "感情", "指す", "例えば"})
_ABILITY = frozenset({"出来る", "できる", "可能", "方法", "やり方"})
_HOW = ("どうやって", "どうしたら", "どうやったら", "どうやる", "どうすれば", "どうする")
_WALK_REF = frozenset({"今", "此れ", "これ", "此の", "この"})
_WALK_ASK = frozenset({"感情", "気持ち", "言葉", "気分", "何", "どんな"})
_TEACH = frozenset({"教える", "教示", "説明", "解説", "教わる"})
_REQUEST = frozenset({"願う", "頂く", "頂ける", "貰う", "もらえる", "下さる", "くれる"})
_WH = frozenset({"何処", "どこ", "何", "なに", "幾つ", "いくつ", "どれ", "どの", "どんな", "いつ", "何時", "どれ位",
                 "どれくらい", "どのくらい", "どの位"})
"""Question words: with a potential verb (どこまで戻れるの？) the line asks about the shell."""
_HUMBLE = frozenset({"拝見", "拝聴", "拝借"})
"""Humble verb nouns: 〜できますか after one asks for the act (もう一度拝見できますか), not about ability."""
_UNDERSTOOD = frozenset({"通ずる", "通じる", "分かる", "解る", "判る", "伝わる", "理解", "認識", "読める",
                         "対応", "反応", "効く", "受け付ける"})
"""Verbs of being understood or accepted (顔文字でも通じる？, 方言でもわかる？): a question about input."""
_TOPICS: tuple[tuple[str, frozenset[str]], ...] = (
    ("undo", frozenset({"戻す", "戻る", "前", "取り消す", "やり直す"})),
    ("quit", frozenset({"終わる", "終わり", "終了", "止める", "やめる", "終える"})),
    ("adjust", frozenset({"腕", "振り", "速さ", "早い", "速い", "歩幅", "姿勢", "変える", "背筋", "速度", "スピード",
                          "足", "調整", "パラメータ"})),
    ("replay", frozenset({"もう一度", "再生", "見直す"})),
    ("save", frozenset({"保存", "セーブ", "書き出す", "ファイル", "BVH", "bvh", "エクスポート"})),
    ("scope", frozenset({"以外", "他", "ほか", "走る", "踊る", "喋る"})),
)


@dataclass(frozen=True)
class Query:
    """A question the person asked.

    Attributes
    ----------
    topic
        ``word`` ``walk`` or ``shell``.
    words
        For ``word``: the words asked about, as typed (quotes removed), in order.
    about
        For ``shell``: ``undo`` ``quit`` ``adjust`` ``replay`` ``save`` ``scope`` or ``help``.
    """

    topic: str
    words: tuple[str, ...] = ()
    about: str | None = None


def is_question(text: str, tokens: Sequence[Token]) -> bool:
    """A question mark, or a final か/の after a verb or adjective (終わるの, できますか)."""
    stripped = text.rstrip(" 。.")
    if stripped.endswith(("?", "？")):
        return True
    if tokens and tokens[-1].surface in ("か", "の") and tokens[-1].pos == "助詞":
        return not any((t.lemma or "") in _REQUEST for t in tokens)
    return False


def _potential(token: Token) -> bool:
    """A potential verb (歩ける of 歩く, 戻せる of 戻す): 「戻せる？」 asks for the act itself."""
    base, lemma = token.orth_base or "", token.lemma or ""
    return (token.pos == "動詞" and len(base) >= 2 and len(lemma) >= 2 and base != lemma
            and base.endswith("る") and base[:-2] == lemma[:-1] and lemma[-1] in "うくすつぬぶむるぐ")


_MANNER_NOUNS = frozenset({"感じ", "様", "風", "雰囲気", "具合", "調子"})
"""「堂々と歩く感じにできる？」: できる after a manner noun + に asks for that walk."""


_WALK_NOUNS = _MANNER_NOUNS | {"歩き方", "歩き", "動き", "表情"}
_TOPIC_LINKS = frozenset({"って", "も", "は", "とか", "なんか", "なんて", "と", "か"})
_SHOWING = frozenset({"表現", "再現", "演技"})


def _walk_topic(tokens: Sequence[Token], i: int) -> bool:
    """``tokens[:i]`` ends with a walk described as the topic (怒ってる感じって, 怖がってる歩き方も,
    もっと嬉しそうにって, 怯えながら歩くのって): what 〜できる？/〜可能？/〜どう？ asks for."""
    k = i - 1
    while k >= 0 and (tokens[k].lemma or "") in _SHOWING | {"為る"}:
        k -= 1  # 「…って表現できる？」
    if k < 1 or tokens[k].surface not in _TOPIC_LINKS - {"と", "か"}:
        return False
    while k >= 2 and tokens[k - 1].surface in _TOPIC_LINKS:
        k -= 1  # 「…歩き方とかって」
    head = tokens[k - 1]
    if (head.lemma or head.surface) in _WALK_NOUNS and head.pos == "名詞":
        return True
    if head.surface == "方" and head.pos == "接尾辞" and k >= 2 and (tokens[k - 2].lemma or "") == "歩く":
        return True  # 歩き|方
    if head.surface == "に" and head.pos == "助動詞" and k >= 2 and tokens[k - 2].pos2 == "助動詞語幹":
        return True  # 嬉しそうにって
    return head.surface == "の" and k >= 2 and (tokens[k - 2].lemma or "") == "歩く"


def _walking_before(tokens: Sequence[Token], i: int) -> bool:
    """A walk described with a verb before the topic (…ながら歩くの, 泣いてる歩き方), not この歩き方."""
    for k in range(i - 1, 0, -1):
        if (tokens[k].lemma or "") == "歩く":
            return tokens[k - 1].pos in ("動詞", "助詞", "助動詞", "形容詞", "副詞") and \
                (tokens[k - 1].lemma or tokens[k - 1].surface) not in _WALK_REF
    return False


def _walk_asked_for(tokens: Sequence[Token]) -> bool:
    """「怒ってる感じってできる？」「泣いてるみたいな歩き方って可能？」「怯えながら歩くのってどう？」:
    a walk asked for, put as a question of ability or a proposal (not with a question word: どんな歩き方ができる？)."""
    if any((t.lemma or t.surface) in _WH or (t.lemma or t.surface) in ("以外", "他", "外") for t in tokens):
        return False  # どんな歩き方ができる？, 歩き方以外の動きもできる？: about the shell
    for i, token in enumerate(tokens):
        if (token.lemma or "") in ("出来る", "可能") and _walk_topic(tokens, i):
            return True
        if token.surface in ("どう", "いかが") and _walk_topic(tokens, i) and _walking_before(tokens, i):
            return True  # 「怯えながら歩くのってどう？」 proposes a walk (not 「今日の調子はどう？」)
    return False


def _adverbial_ability(tokens: Sequence[Token]) -> bool:
    """できる right after how the walk should be (強めにできる, 速くできる, ゆっくりできる):
    a request put as a question, unlike 「戻すことってできる？」「歩き方以外もできるの？」."""
    if _walk_asked_for(tokens):
        return True
    for i, token in enumerate(tokens[1:], start=1):
        if (token.lemma or "") == "出来る":
            before = tokens[i - 1]
            manner = i >= 2 and before.surface == "に" and (tokens[i - 2].lemma or "") in _MANNER_NOUNS
            if (before.surface == "に" and before.pos == "助動詞") or manner or before.pos == "副詞" or (
                    before.pos == "形容詞" and before.surface.endswith("く")):
                return True
            if (before.lemma or "") in _HUMBLE:  # 拝見できますか: may I see it — a polite request
                return True
    return False


def _how_should(tokens: Sequence[Token]) -> bool:
    """〜ばいい / 〜たらいい with a question word: 「どういう指示を出せばいいの？」 asks how to use the shell."""
    wh = any((t.lemma or t.surface) in _WH or t.surface in ("どう", "何て", "なんて") for t in tokens)
    for i, token in enumerate(tokens[:-1]):
        if token.surface in ("ば", "たら", "だら") and token.pos == "助詞" and (tokens[i + 1].lemma or "") == "良い":
            return wh and i > 0 and (tokens[i - 1].lemma or "") != "為る"  # どうすればいい？ is the help command
    return False


def is_request(tokens: Sequence[Token]) -> bool:
    """A question that asks for something to be done: 〜てくれる？, 〜てもらえますか, 〜ない？
    (もう少し速くならない？), a potential verb (２個前に戻せる？, 速く歩ける？), 強めにできる？."""
    if any((t.lemma or "") in _REQUEST or (t.lemma or "") == "呉れる" or t.c_form == "意志推量形" for t in tokens):
        return True  # 〜てくれる？, 〜いこか (a proposal)
    content = [t for t in tokens if t.pos not in ("補助記号", "空白")]
    if content and content[-1].surface in ("ない", "ん") and len(content) >= 2 and content[-2].pos == "動詞":
        return True
    return _adverbial_ability(tokens) or any(_potential(t) for t in tokens)


def _rhetorical(tokens: Sequence[Token]) -> bool:
    """〜じゃない？ / 〜じゃん？ / 〜でしょ？: an assertion put as a question (いいんじゃない？)."""
    content = [t for t in tokens if t.pos not in ("補助記号", "空白")]
    tail = "".join(t.surface for t in content[-2:])
    return tail.endswith(("じゃない", "じゃん", "でしょ", "でしょう", "だろ", "だろう", "ではない"))


def is_marked_question(text: str, tokens: Sequence[Token]) -> bool:
    """A question by its mark (?, ？) or a final か — not a bare final の, which also explains
    (「キレてるの」), nor an assertion put as a question (いいんじゃない？)."""
    if _rhetorical(tokens):
        return False
    if text.rstrip(" 。.").endswith(("?", "？")):
        return True
    return bool(tokens) and tokens[-1].surface == "か" and tokens[-1].pos == "助詞"


def _lemmas(tokens: Sequence[Token]) -> set[str]:
    return {t.lemma or t.surface for t in tokens} | {t.surface for t in tokens}


def _topic_end(tokens: Sequence[Token]) -> int | None:
    """Position of the topic marker って / とは / というのは, or ``None``."""
    for i, token in enumerate(tokens):
        if token.surface == "って":
            return i
        if token.surface == "と" and i + 1 < len(tokens) and tokens[i + 1].surface in ("は", "いう"):
            return i
    return None


def _topic_words(text: str, tokens: Sequence[Token]) -> tuple[str, ...]:
    """The words asked about: quoted ones, else those before って/とは (「AとBって」 gives two)."""
    quoted = tuple(m.group(1).strip() for m in _QUOTE_RE.finditer(text) if m.group(1).strip())
    if quoted:
        return quoted
    end = _topic_end(tokens)
    return () if end is None else _words_before(tokens, end, ("と",))


def _words_before(tokens: Sequence[Token], end: int, separators: tuple[str, ...]) -> tuple[str, ...]:
    """The words typed before ``end``, split at the particles ``separators`` (と, の)."""
    words, current = [], ""
    for token in tokens[:end]:
        if token.surface in separators and token.pos == "助詞":
            words.append(current)
            current = ""
        elif token.pos != "補助記号":
            current += token.surface
    words.append(current)
    return tuple(w for w in words if w)


def _compared_words(tokens: Sequence[Token]) -> tuple[str, ...]:
    """「AとBの違い」: A and B."""
    end = next((i for i, t in enumerate(tokens) if t.lemma == "違い"), len(tokens))
    return _words_before(tokens, end, ("と", "の"))


def find_query(text: str, tokens: Sequence[Token]) -> Query | None:
    """The question ``text`` asks (module docstring), or ``None`` when it asks none."""
    if not tokens:
        return None
    lemmas = _lemmas(tokens)
    question = is_question(text, tokens)
    marked = bool(_QUOTE_RE.search(text)) or any(t.surface in ("って", "とは") for t in tokens)
    how = question and ((bool(lemmas & _ABILITY) and not _adverbial_ability(tokens))
                        or any(h in text for h in _HOW)) and not lemmas & _REQUEST
    if how:  # 「戻るのってどうやるの？」: how to use the shell, before any word question
        for about, cue in _TOPICS:
            if lemmas & cue:
                return Query("shell", about=about)
    if question and "違い" in lemmas and not marked:  # 「イライラとむかむかの違いは？」
        words = _compared_words(tokens)
        if len(words) >= 2:
            return Query("word", words=words)
    if _walk_asked_for(tokens):
        return None  # 「怒ってる感じってできる？」 asks for that walk
    meaning = bool(lemmas & _MEANING) or "ってこと" in text or "とは" in text
    teach = bool(lemmas & _TEACH)  # 「『恐怖』の表現とは…ご教示いただけますか」: a request to explain
    if marked and (question or "意味" in lemmas or teach) and (meaning or teach):
        if lemmas & _WALK_REF and lemmas & _WALK_ASK and not _QUOTE_RE.search(text):
            return Query("walk")
        words = _topic_words(text, tokens)
        if words and not (set(words) & _WALK_REF):
            return Query("word", words=words)
    if question and lemmas & _WALK_REF and lemmas & _WALK_ASK and ("感情" in lemmas or "気持ち" in lemmas):
        return Query("walk")
    ability = (lemmas & _ABILITY and not _adverbial_ability(tokens)) or any(t.lemma in ("られる", "れる") and t.pos == "助動詞" for t in tokens)
    ability = ability or (bool(lemmas & _WH) and any(_potential(t) for t in tokens)) \
        or _how_should(tokens) or bool(lemmas & _UNDERSTOOD)  # どこまで戻れるの？, 何て言えばいいの？
    if question and ability and not lemmas & _REQUEST:
        for about, cue in _TOPICS:
            if lemmas & cue:
                return Query("shell", about=about)
        return Query("shell", about="help")
    return None
