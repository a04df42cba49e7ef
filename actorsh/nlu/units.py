"""Turn tokens into content units (emotion candidates), degree factors and negation marks.

The same function reads user input *and* dictionary entries (our 220 words, aliases, the
ML-Ask lexicon, learned words), so both sides reduce to identical keys: 嬉しそうに,
嬉しげ, うれしさ and 嬉しくて all become the unit key ``嬉しい``; 上機嫌/不機嫌 keep their
prefix (``上機嫌``/``不機嫌``); light verbs, 歩く, 感じ … are stop units.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Callable, Sequence, TypeVar

from actorsh.nlu.normalize import to_hiragana
from actorsh.nlu.phrase_match import is_boundary, is_function, is_negation
from actorsh.nlu.phrases import COMPARE_MARKERS, PASSIVE, PASSIVE_LEMMAS, PREFER_SUFFIXES, SCOPE_NEGATORS, STOP_LEMMAS
from actorsh.nlu.tokenize import Token

_NOISE_RE = re.compile(r"^[\x00-\x2f\x3a-\x40\x5b-\x60\x7b-\x7f\d]+$")
_QUIET_POS = frozenset({"副詞", "形状詞", "形容詞", "名詞", "接頭辞"})
T = TypeVar("T")
_EXCESS = frozenset({"過ぎる", "過ぎ"})


@dataclass
class Unit:
    """One content word (or prefix + word) of the input.

    Attributes
    ----------
    key
        Lemma-based key (``嬉しい``, ``上機嫌``; hiragana surface for unknown words).
    surface
        The characters typed for it, including trailing suffixes (嬉しげ, 怖がっ).
    reading
        Hiragana reading of the lemma (for unknown words, of the surface).
    pos
        UniDic part of speech of the head token.
    first, last
        Token positions covered (inclusive).
    clause
        Clause number; windows never join units of different clauses.
    stop
        Never an emotion candidate (歩く, 感じ, 為る …).
    negations
        How many negations (ない, ず, やめる, なし, NG …) follow it in its clause; odd = negated.
    negation_end
        Token position of the last negation (the phrase to ask about ends there).
    compared
        The feeling the walk should be less like (「AよりB」「AっていうよりB」).
    preferred
        Marked as the one meant (「悲しみ寄り」「むしろ…」).
    excess
        ``1`` after 過ぎる (悲しすぎる: very), ``-1`` when that is negated (落ち込みすぎないで: not
        too much — the feeling, weaker, not its negation); ``excess_at`` is the 過ぎ token.
    """

    key: str
    surface: str
    reading: str
    pos: str
    first: int
    last: int
    clause: int
    stop: bool = False
    negations: int = 0
    negation_end: int | None = None
    compared: bool = False
    preferred: bool = False
    excess: int = 0
    excess_at: int = -1

    @property
    def negated(self) -> bool:
        """An odd number of negations follows it in its clause (嬉しくない; not 嬉しくなくもない)."""
        return self.negations % 2 == 1

    @property
    def double_negated(self) -> bool:
        """Negated twice (嬉しくなくもない, 怖くないわけじゃない): weakly asserted."""
        return self.negations >= 2 and self.negations % 2 == 0


@dataclass
class Analysis:
    """The content units of a token list."""

    units: list[Unit] = field(default_factory=list)


def _key(token: Token, aliases: dict[str, str] | None = None) -> str:
    key = token.lemma if token.lemma else to_hiragana(token.surface)
    if aliases:  # a dialect word is its standard one (しんどい → 辛い, おっかない → 怖い)
        key = aliases.get(key.lower()) or aliases.get(token.surface.lower()) or key
    return key


def _reading(token: Token) -> str:
    return token.reading if token.reading else to_hiragana(token.surface)


def _is_noise(token: Token) -> bool:
    """Unknown tokens without letters: digits, ASCII punctuation, stray symbols."""
    return token.unknown and bool(_NOISE_RE.match(token.surface))


_KANA_RE = re.compile(r"^[\u3041-\u3096\u30a1-\u30fa\u30fcー]+$")


def _fragmented_reduplication(tokens: tuple[Token, ...], i: int, skip: frozenset[int]) -> int | None:
    """End (exclusive) of a reduplicated kana word the tokenizer broke into pieces, or None.

    Mimetic walking words are reduplications (ぴょこぴょこ, のそのそ …). One UniDic lacks may
    come out as single-kana fragments (ぴょろぴょろ → ぴ ょ ろ ぴ ょ ろ); read as one word,
    it can be asked about and learned. Only spans with a one-kana fragment: words UniDic
    knows (とぼとぼ とぼとぼ, のし|のし) stay as they are.
    """
    best = None
    text = ""
    for j in range(i, len(tokens)):
        if j in skip or not _KANA_RE.match(tokens[j].surface):
            break
        text += tokens[j].surface
        half = len(text) // 2
        if (j > i and len(text) % 2 == 0 and half >= 2 and text[:half] == text[half:]
                and any(len(t.surface) == 1 for t in tokens[i:j + 1])):
            best = j + 1
    return best


def _quiet_degree(token: Token, degree_words: frozenset[str]) -> bool:
    """A degree adverb or adjective (もっと, 少し, 控えめ): never a unit, for input and entries alike."""
    return token.pos in _QUIET_POS and bool({token.lemma or "", token.surface} & degree_words)


_SET_ASIDE = frozenset({"後回し", "二の次", "お預け", "脇役"})
"""A feeling put off (〜は後回しにして): compared, the line means another one."""
_FOREGROUND = frozenset({"前面", "メイン", "主役", "中心", "主体", "全面"})
"""A feeling put forward (〜を前面に, 〜をメインで): the one meant."""
_REMOVE_VERBS = frozenset({"消す", "無くす", "失くす", "除く", "取り除く", "外す", "省く", "抜く", "封印", "引っ込める", "捨てる"})
"""Verbs of taking out what precedes them (〜は消して, 〜を取り除いて): a negation of that feeling."""
_DISLIKED = frozenset({"嫌", "嫌い", "いや", "イヤ", "苦手"})
"""Dislike after a topic (〜のは嫌): the feeling before it is not wanted."""


_WANTING = frozenset({"思う", "欲しい", "求める", "考える", "望む", "狙う", "期待", "想像", "イメージ", "狙い", "理想"})


def _rather(tokens: tuple[Token, ...], i: int) -> bool:
    """The ば of 「どちらかといえば」「どっちかっていうと」: rather — the next feeling is the one meant."""
    if tokens[i].surface not in ("ば", "と") or i < 2 or (tokens[i - 1].lemma or "") != "言う":
        return False
    return any((t.lemma or t.surface) in ("何方", "どちら", "どっち", "何方か") or t.surface in ("どちらか", "どっちか")
               for t in tokens[max(0, i - 5) : i - 1])


def _wanted_topic(tokens: tuple[Token, ...], i: int) -> bool:
    """``tokens[i]`` is the は of 「思ってたのは」「欲しいのは」「イメージは」: the rest names what is wanted."""
    if tokens[i].surface != "は" or tokens[i].pos != "助詞" or i < 1:
        return False
    before = tokens[i - 1]
    if (before.lemma or before.surface) in _WANTING and before.pos == "名詞":
        return True
    if before.surface != "の" or i < 2:
        return False
    for k in range(i - 2, max(-1, i - 5), -1):
        if (tokens[k].lemma or "") in _WANTING:
            return True
        if tokens[k].pos not in ("助動詞",):
            return False
    return False


_REQUEST_VERBS = frozenset({"下さる", "頂く", "頂ける", "くれる", "呉れる", "貰う", "貰える", "もらえる", "いただける"})


def _extent_negation(tokens: tuple[Token, ...], i: int) -> bool:
    """The ない of 〜ほどでもない / 〜ほどじゃない / 〜ほどではない: an extent denied, the feeling kept."""
    k = i - 1
    while k >= 0 and tokens[k].surface in ("で", "も", "は", "じゃ", "では", "じゃあ", "だ"):
        k -= 1
    return k >= 1 and k < i - 1 and (tokens[k].lemma or tokens[k].surface) in ("程", "ほど") \
        and tokens[k - 1].surface not in ("って", "と")  # 「うきうきってほどじゃなく」 does negate


def _request_negation(tokens: tuple[Token, ...], i: int) -> bool:
    """The ない/ん of a request put as a negative question: 〜てくださいませんか, 〜てもらえない？."""
    k = i - 1
    if k >= 0 and (tokens[k].lemma or "") == "ます":
        k -= 1
    if k < 0 or (tokens[k].lemma or tokens[k].surface) not in _REQUEST_VERBS and tokens[k].surface not in _REQUEST_VERBS:
        return False
    rest = [t for t in tokens[i + 1 :] if t.pos != "補助記号"]
    return all(t.pos == "助詞" and t.surface in ("か", "かな", "の", "よ", "ね", "かしら") for t in rest)


def _scope_negator(tokens: tuple[Token, ...], i: int) -> bool:
    """なし/NG/駄目 after a feeling (イライラはなしで), 〜はもういい, or 嘘 in 「…と言ったら嘘になる」."""
    token = tokens[i]
    lemma = token.lemma or token.surface
    if token.surface in SCOPE_NEGATORS or lemma in SCOPE_NEGATORS:
        return token.pos in ("名詞", "形状詞", "形容詞")
    if lemma == "放し" and token.surface == "はなし" and i >= 1 and tokens[i - 1].pos == "名詞":
        return True  # 「感じはなしで」: UniDic reads は＋なし as the suffix 放し (開けっ放し is after a verb)
    if lemma in _REMOVE_VERBS and token.pos == "動詞" and i >= 1 and \
            (tokens[i - 1].surface in ("は", "を", "も") or is_boundary(tokens[i - 1])):
        return True  # 「喜んでる感じは消して」「怒りを取り除いて」「ウキウキ感、消して」: take it out
    if lemma in _DISLIKED and i >= 1 and tokens[i - 1].surface in ("は", "も") and token.pos in ("形状詞", "形容詞"):
        return True  # 「湿っぽいのは嫌だな」: not wanted (嫌 alone is still a feeling word)
    if lemma == "嘘":
        return any((t.lemma or "") == "成る" for t in tokens[i + 1 : i + 4])
    if (lemma in ("良い", "結構", "十分") or (lemma == "言う" and token.surface == "いい")) and i >= 2 \
            and tokens[i - 1].surface == "もう" and tokens[i - 2].surface == "は":
        return True  # 「怖がるのはもういい」: enough of it (UniDic may read that いい as 言う)
    return False


_LACKING = frozenset({"足りる", "物足りる"})
"""Verbs whose negation is a verdict of "not enough" (足りない): the feeling before it is wanted, more."""
_REJECT_LEMMAS = frozenset({"違う", "ちゃう"})
_TOPIC_MARKS = frozenset({"は", "って", "と"})


def _rejects_topic(tokens: tuple[Token, ...], i: int, skip: frozenset[int]) -> bool:
    """``tokens[i]`` is the first word of a 違う verdict (a feedback phrase, in ``skip``) right after
    a topic marker (は, って, と, とは): 「Xのは違う」「Xとちゃう」 reject X as a negation would — the
    verdict is on X, so a feeling named after it is the one wanted (「ハッピーなのとは違う、悲しく」)."""
    if i < 2 or i - 1 in skip or (tokens[i].lemma or tokens[i].surface) not in _REJECT_LEMMAS:
        return False
    return tokens[i - 1].surface in _TOPIC_MARKS and tokens[i - 1].pos == "助詞"


def _compare_marker(tokens: tuple[Token, ...], i: int) -> int:
    """Tokens used by a comparison marker at ``i`` (より; っていうか, というか), else 0."""
    token = tokens[i]
    if token.surface in COMPARE_MARKERS and (token.pos in ("助詞", "副詞")):
        return 1
    if token.surface in ("って", "と") and i + 2 < len(tokens) and (tokens[i + 1].lemma == "言う") \
            and tokens[i + 2].surface in ("か", "より"):
        return 3
    return 0


def analyse(tokens: tuple[Token, ...], skip: frozenset[int] = frozenset(), *,
            quiet: frozenset[int] = frozenset(), degree_words: frozenset[str] = frozenset(),
            stop_words: frozenset[str] = frozenset(), aliases: dict[str, str] | None = None) -> Analysis:
    """Content units of ``tokens``, ignoring positions in ``skip`` and ``quiet``.

    Parameters
    ----------
    tokens
        Tokens of the normalised input (or of a dictionary entry).
    skip
        Token positions already used by a feedback/command phrase; they also end a clause.
    quiet
        Positions used by a gait request or a degree phrase: ignored, the clause goes on.
    degree_words
        Degree adverbs and adjectives (``degrees.tsv``): never units, in input and entries.
    stop_words
        More lemmas that are never feelings (the keigo formulas of ``dialect.tsv``: 恐れ入る).
    aliases
        Dialect lemma → standard lemma (``dialect.tsv``), for input and entries alike.

    A passive verb's key gets :data:`~actorsh.nlu.phrases.PASSIVE` (踏まれる is ``踏む[受身]``);
    negations are counted per unit (:attr:`Unit.negations`); 「AよりB」「AっていうかB」 mark A
    :attr:`~Unit.compared`; 寄り/系 after a unit and むしろ before one mark it
    :attr:`~Unit.preferred`.
    """
    result = Analysis()
    clause = 0
    prefer_next = prefer_rest = False
    clause_start = 0
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if i in skip or is_boundary(token):
            if i in skip and _rejects_topic(tokens, i, skip):
                _negate_last(result.units, clause, i)  # 「楽しそうなのは違う、悲しく」: the topic is what is wrong
            clause += 1
            i += 1
            clause_start = i
            continue
        if i in quiet:
            i += 1
            continue
        end = _fragmented_reduplication(tokens, i, skip)
        if end is not None:
            surface = "".join(t.surface for t in tokens[i:end])
            result.units.append(Unit(to_hiragana(surface), surface, to_hiragana(surface), "副詞", i, end - 1, clause))
            i = end
            continue
        if is_negation(token) and _extent_negation(tokens, i):
            i += 1  # 「泣くほどでもない」「怒鳴るほどじゃない」: the feeling, not that far — not its negation
            continue
        if is_negation(token) and i - 1 in skip and (tokens[i - 1].lemma or "") in _LACKING:
            i += 1  # 「寂しさが足りない」: the ない of the verdict 足りない, not a negation of 寂しさ
            continue
        if is_negation(token) and _request_negation(tokens, i):
            i += 1  # 「歩いてくださいませんか」「やってもらえない？」: a polite request, nothing negated
            continue
        if is_negation(token) or (result.units and _scope_negator(tokens, i)):
            alone = not any(u.clause == clause and not u.stop for u in result.units)
            lie = (token.lemma or "") == "嘘" and alone
            bare = alone and (is_negation(token) or (tokens[i].lemma or "") in _REMOVE_VERBS) \
                and all(is_function(t) for t in tokens[clause_start:i])
            # 「…と言えば嘘になる」: past the ば; 「楽しげ、ではなく、…」: a clause of only では＋ない
            _negate_last(result.units, clause - 1 if lie or bare else clause, i)
            i += 1
            continue
        if _quiet_degree(token, degree_words):
            i += 1
            if i < len(tokens) and tokens[i].surface == "め" and tokens[i].lemma in ("目", "め"):
                i += 1  # あっさり|め, 強|め: the -め of a degree word
            continue
        used = _compare_marker(tokens, i)
        if used:
            _mark_last(result.units, clause, "compared")
            i += used
            continue
        if (token.lemma or "") in _EXCESS and result.units and result.units[-1].clause == clause \
                and result.units[-1].last >= i - 1 and not result.units[-1].stop:
            result.units[-1].excess, result.units[-1].excess_at = 1, i  # 悲しすぎる, 落ち込みすぎ
            i += 1
            continue
        if (token.lemma or token.surface) in _SET_ASIDE and token.pos == "名詞" and result.units:
            _mark_last(result.units, clause, "compared")  # 「怒りっぽさは後回しにして」: not now
            i += 1
            continue
        if (token.lemma or token.surface) in _FOREGROUND and token.pos == "名詞" and result.units:
            _mark_last(result.units, clause, "preferred")  # 「まず怖さを前面に」: the one meant
            i += 1
            continue
        if (token.lemma or token.surface) in ("寧ろ", "むしろ") or _rather(tokens, i):
            prefer_next = True
            i += 1
            continue
        if _wanted_topic(tokens, i):
            prefer_rest = True  # 「私が思ってたのは…寂しい感じ」: what is wanted, not the walk described before
        if prefer_rest and not is_function(token):
            prefer_next = True
        emoji_like = token.unknown and token.pos == "補助記号" and not _is_noise(token)
        if (is_function(token) and not emoji_like) or _is_noise(token):
            if result.units and result.units[-1].clause == clause and result.units[-1].last == i - 1:
                last = result.units[-1]
                if token.pos == "助動詞" and token.lemma in PASSIVE_LEMMAS and last.pos == "動詞" \
                        and not last.key.endswith(PASSIVE):
                    last.key += PASSIVE
                if (token.lemma or token.surface) in PREFER_SUFFIXES:
                    last.preferred = True
                if token.surface == "度" and token.pos == "接尾辞":
                    last.stop = True  # 満足度, 幸福度: a measure, not the feeling
                if token.pos in ("接尾辞",) or token.pos2 == "助動詞語幹":
                    last.surface += token.surface
                    last.last = i
            i += 1
            continue
        if token.surface == "度" and token.pos == "名詞" and result.units and result.units[-1].last == i - 1:
            result.units[-1].stop = True  # 満足度 as two words: still a measure
            i += 1
            continue
        if (token.lemma or token.surface) in PREFER_SUFFIXES and token.pos in ("名詞", "接尾辞") and result.units \
                and result.units[-1].clause == clause and result.units[-1].last == i - 1:
            result.units[-1].preferred = True
            i += 1
            continue
        if token.pos == "接頭辞" and i + 1 < len(tokens) and i + 1 not in skip and not is_function(tokens[i + 1]):
            head = tokens[i + 1]
            key = _key(token) + _key(head, aliases)
            unit = Unit(key, token.surface + head.surface, _reading(token) + _reading(head), head.pos, i, i + 1, clause)
            unit.stop = _key(head) in STOP_LEMMAS or _key(head) in stop_words  # お手数 is a formula too
            i += 2
        else:
            unit = Unit(_key(token, aliases), token.surface, _reading(token), token.pos, i, i, clause)
            i += 1
            unit.stop = (unit.key in STOP_LEMMAS or unit.key in stop_words or token.pos2 == "数詞"
                         or token.pos in ("代名詞", "接続詞", "感動詞"))
        if prefer_next and not unit.stop:
            unit.preferred, prefer_next = True, False
        result.units.append(unit)
    return result


def _mark_last(units: list[Unit], clause: int, flag: str) -> None:
    """Set ``flag`` on the nearest non-stop unit of ``clause``."""
    for unit in reversed(units):
        if unit.clause != clause:
            return
        if not unit.stop:
            setattr(unit, flag, True)
            return


def _negate_last(units: list[Unit], clause: int, position: int) -> None:
    """Count a negation on the nearest non-stop unit of ``clause`` (嬉しい感じじゃない → 嬉しい)."""
    for unit in reversed(units):
        if unit.clause != clause:
            return
        if not unit.stop:
            if unit.excess == 1 and 0 < position - unit.excess_at <= 2:
                unit.excess = -1  # 「〜すぎないで」: not too much
                return
            unit.negations += 1
            unit.negation_end = position
            return


def chain_key(units: list[Unit] | tuple[Unit, ...]) -> str:
    """The lookup key of a run of units (``肩|落とす``); ``¬`` marks a negated last unit."""
    key = "|".join(unit.key for unit in units)
    return key + "|¬" if units and units[-1].negated else key


def greedy_runs(units: Sequence[Unit], longest: int, shortest: int,
                match: Callable[[tuple[Unit, ...]], T | None],
                limit: Callable[[Unit], int] | None = None) -> tuple[list[tuple[tuple[Unit, ...], T]], list[Unit]]:
    """Greedy longest-first matching of runs of one clause's units: (matched runs, units left).

    At each unit, runs of ``longest`` (or ``limit(unit)``, the longest key that begins with it)
    down to ``shortest`` units are offered to ``match``; the first answer other than ``None``
    takes the run, else the unit is left and the next is tried.
    """
    found: list[tuple[tuple[Unit, ...], T]] = []
    left: list[Unit] = []
    by_clause: dict[int, list[Unit]] = {}
    for unit in units:
        by_clause.setdefault(unit.clause, []).append(unit)
    for clause_units in by_clause.values():
        start = 0
        while start < len(clause_units):
            top = longest if limit is None else min(longest, limit(clause_units[start]))
            for length in range(min(top, len(clause_units) - start), shortest - 1, -1):
                run = tuple(clause_units[start : start + length])
                answer = match(run)
                if answer is not None:
                    found.append((run, answer))
                    start += length
                    break
            else:
                left.append(clause_units[start])
                start += 1
    return found, left


def full_key(units: list[Unit] | tuple[Unit, ...]) -> str:
    """The key of a run *with* its stop words and a ``¬`` on every negated unit (頭|来る, 生きる|心地¬|為る)."""
    return "|".join(unit.key + ("¬" if unit.negated else "") for unit in units)


def base_chain_key(units: list[Unit] | tuple[Unit, ...]) -> str:
    """:func:`chain_key` without the negation mark."""
    return "|".join(unit.key for unit in units)


def candidates(analysis: Analysis) -> list[Unit]:
    """Units that may name an emotion (not stop words)."""
    return [unit for unit in analysis.units if not unit.stop]
