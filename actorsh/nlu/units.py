"""Turn tokens into content units (emotion candidates), degree factors and negation marks.

The same function reads user input *and* dictionary entries (our 220 words, aliases, the
ML-Ask lexicon, learned words), so both sides reduce to identical keys: 嬉しそうに,
嬉しげ, うれしさ and 嬉しくて all become the unit key ``嬉しい``; 上機嫌/不機嫌 keep their
prefix (``上機嫌``/``不機嫌``); light verbs, 歩く, 感じ … are stop units.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from actorsh.nlu.normalize import to_hiragana
from actorsh.nlu.phrase_match import is_function, is_negation
from actorsh.nlu.phrases import A_LITTLE_MORE, DEGREE, MORE_PREFIX_LEMMAS, STOP_LEMMAS
from actorsh.nlu.tokenize import Token

_BOUNDARY_SURFACES = frozenset("、。,.!?！？;；:：…・")
_CONTINUING_CONJUNCTIVES = frozenset({"て", "で"})
_NOISE_RE = re.compile(r"^[\x00-\x2f\x3a-\x40\x5b-\x60\x7b-\x7f\d]+$")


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
    negated
        A negation (ない, ず, やめる …) follows it in its clause.
    negation_end
        Token position of that negation (the phrase to ask about ends there).
    """

    key: str
    surface: str
    reading: str
    pos: str
    first: int
    last: int
    clause: int
    stop: bool = False
    negated: bool = False
    negation_end: int | None = None


@dataclass
class Analysis:
    """Units plus the degree words found around them."""

    units: list[Unit] = field(default_factory=list)
    degrees: list[tuple[str, float]] = field(default_factory=list)


def _is_boundary(token: Token) -> bool:
    if token.pos == "空白" or token.surface in _BOUNDARY_SURFACES:
        return True
    return token.pos == "助詞" and token.pos2 == "接続助詞" and token.surface not in _CONTINUING_CONJUNCTIVES


def _key(token: Token) -> str:
    return token.lemma if token.lemma else to_hiragana(token.surface)


def _reading(token: Token) -> str:
    return token.reading if token.reading else to_hiragana(token.surface)


def _degree(tokens: tuple[Token, ...], i: int) -> tuple[float, int] | None:
    """(factor, tokens used) when a degree word starts at ``i``."""
    key = _key(tokens[i])
    if key in MORE_PREFIX_LEMMAS and i + 1 < len(tokens):
        following = _key(tokens[i + 1])
        if DEGREE.get(following, 1.0) < 1.0:
            return A_LITTLE_MORE, 2
    if key in DEGREE:
        return DEGREE[key], 1
    if tokens[i].surface in DEGREE:
        return DEGREE[tokens[i].surface], 1
    return None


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


def analyse(tokens: tuple[Token, ...], skip: frozenset[int] = frozenset()) -> Analysis:
    """Content units and degree words of ``tokens``, ignoring positions in ``skip``.

    Parameters
    ----------
    tokens
        Tokens of the normalised input (or of a dictionary entry).
    skip
        Token positions already used by a feedback/command phrase; they also end a clause.
    """
    result = Analysis()
    clause = 0
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if i in skip or _is_boundary(token):
            clause += 1
            i += 1
            continue
        end = _fragmented_reduplication(tokens, i, skip)
        if end is not None:
            surface = "".join(t.surface for t in tokens[i:end])
            result.units.append(Unit(to_hiragana(surface), surface, to_hiragana(surface), "副詞", i, end - 1, clause))
            i = end
            continue
        degree = _degree(tokens, i)
        if degree is not None and not any(j in skip for j in range(i, i + degree[1])):
            factor, used = degree
            result.degrees.append(("".join(t.surface for t in tokens[i : i + used]), factor))
            i += used
            continue
        if is_negation(token):
            _negate_last(result.units, clause, i)
            i += 1
            continue
        emoji_like = token.unknown and token.pos == "補助記号" and not _is_noise(token)
        if (is_function(token) and not emoji_like) or _is_noise(token):
            if result.units and result.units[-1].clause == clause and result.units[-1].last == i - 1:
                last = result.units[-1]
                if token.pos in ("接尾辞",) or token.pos2 == "助動詞語幹":
                    last.surface += token.surface
                    last.last = i
            i += 1
            continue
        if token.pos == "接頭辞" and i + 1 < len(tokens) and i + 1 not in skip and not is_function(tokens[i + 1]):
            head = tokens[i + 1]
            key = _key(token) + _key(head)
            unit = Unit(key, token.surface + head.surface, _reading(token) + _reading(head), head.pos, i, i + 1, clause)
            i += 2
        else:
            unit = Unit(_key(token), token.surface, _reading(token), token.pos, i, i, clause)
            i += 1
        unit.stop = unit.key in STOP_LEMMAS or token.pos2 == "数詞" or token.pos in ("代名詞", "接続詞", "感動詞")
        result.units.append(unit)
    return result


def _negate_last(units: list[Unit], clause: int, position: int) -> None:
    """Mark the nearest non-stop unit of ``clause`` as negated (嬉しい感じじゃない → 嬉しい)."""
    for unit in reversed(units):
        if unit.clause != clause:
            return
        if not unit.stop:
            unit.negated = True
            unit.negation_end = position
            return


def chain_key(units: list[Unit] | tuple[Unit, ...]) -> str:
    """The lookup key of a run of units (``肩|落とす``); ``¬`` marks a negated last unit."""
    key = "|".join(unit.key for unit in units)
    return key + "|¬" if units and units[-1].negated else key


def base_chain_key(units: list[Unit] | tuple[Unit, ...]) -> str:
    """:func:`chain_key` without the negation mark."""
    return "|".join(unit.key for unit in units)


def candidates(analysis: Analysis) -> list[Unit]:
    """Units that may name an emotion (not stop words)."""
    return [unit for unit in analysis.units if not unit.stop]
