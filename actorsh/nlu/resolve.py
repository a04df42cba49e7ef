"""Resolve content units to one of the lexicon's words or to a basic emotion.

For each clause, runs of up to :data:`MAX_WINDOW` candidate units are looked up longest
first, each run through these layers in order (the first that answers wins):

============  =========================================================  ==========
layer         key                                                        ``match``
============  =========================================================  ==========
headword      the typed characters equal a headword (とぼとぼ)            exact
alias         the typed characters equal an alias (トボトボ, ﾄﾎﾞﾄﾎﾞ)       variant
lemma         lemma chain equals a headword's (嬉しそうに → 嬉しい)      lemma
alias lemma   lemma chain equals an alias's                               variant
kana          hiragana of the typed characters equals a headword's        variant
reading       hiragana reading of a verb/adjective or unknown word equals a  reading
              word's (≥ 3 kana; おこってる → 怒って, never さっき → 殺気)
learned       the person's own lexicon                                    learned
basic name    喜び, 悲しみ, 怒り, 恐怖, joy … (``word`` stays ``None``)    exact
idiom         ``idioms.tsv`` and ``expressions.tsv`` (肩を落とす, 逆ギレ)    idiom
ML-Ask        the ML-Ask dictionary, mapped onto the 4 basic emotions     lexicon
============  =========================================================  ==========

The layers down to *idiom* are the **strong** phase, ML-Ask the **weak** one
(:func:`resolve_units` runs one phase at a time: the instruction lets a gait request such as
胸を張って claim its words before ML-Ask may read them as a feeling). A key that points at
words of different basic emotions is ambiguous: the resolution carries ``choices`` and the
instruction asks instead of guessing. :func:`event_votes` reads what is left as a situation
(``events.tsv``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Callable, Iterable, Protocol, Sequence

from actorsh.nlu.mlask_index import CLASS_JA, MlaskIndex, basic_of_classes
from actorsh.nlu.normalize import normalize, to_hiragana
from actorsh.nlu.phrase_match import is_function, is_negation
from actorsh.nlu.phrases import BASIC_NAMES, PASSIVE
from actorsh.nlu.entries import (  # re-exported (__all__): the resolver's public names
    LearnedIndex,
    TextIndex,
    entry_all_units,
    entry_units,
    event_votes,
    learned_index,
    text_index,
)
from actorsh.nlu.tables import Tables, TextEntry, load_tables
from actorsh.nlu.tokenize import Token
from actorsh.nlu.units import Unit, base_chain_key, chain_key, full_key, greedy_runs

MAX_WINDOW = 4
"""Longest run of units looked up as one phrase (肩を落として is 2)."""
MIN_READING_CHARS = 3
"""Shorter readings are too ambiguous to match on (かっ, いや …)."""


class WordLike(Protocol):
    """What the resolver needs from :class:`actorsh.corpus.lexicon.Word`."""

    headword: str
    reading: str
    basic: str


class LexiconLike(Protocol):
    """What the resolver needs from :class:`actorsh.corpus.lexicon.Lexicon`."""

    words: Sequence[WordLike]
    aliases: Any  # Mapping[str, str]: variant -> headword


@dataclass(frozen=True)
class Resolution:
    """What a run of units was understood as.

    Attributes
    ----------
    word
        Headword of the lexicon word, or ``None`` (basic name, ML-Ask, learned, ambiguous).
    basic
        The basic emotion, or ``None`` when ambiguous.
    match
        ``exact`` ``lemma`` ``reading`` ``variant`` ``learned`` ``lexicon``.
    source
        Which table answered: ``words`` ``aliases`` ``user`` ``basic`` ``mlask``.
    choices
        Basic emotions to offer when ambiguous (empty otherwise).
    detail
        Human-readable extra (the ML-Ask classes, the alias used …).
    negation_included
        The key itself carried the negation (a learned 「嬉しくない」), so the result is not
        negated again.
    """

    word: str | None
    basic: str | None
    match: str
    source: str
    choices: tuple[str, ...] = ()
    detail: str = ""
    negation_included: bool = False

    @property
    def ambiguous(self) -> bool:
        """Whether the resolution needs a question (no single basic emotion)."""
        return self.basic is None


@dataclass(frozen=True)
class Hit:
    """A run of units and its resolution."""

    units: tuple[Unit, ...]
    surface: str
    resolution: Resolution

    @property
    def negated(self) -> bool:
        """A negation follows the run and was not part of the matched key."""
        return any(u.negated for u in self.units) and not self.resolution.negation_included


@dataclass(frozen=True)
class WordIndex:
    """Lookup tables built once per lexicon (:func:`build_word_index`)."""

    exact: dict[str, tuple[WordLike, ...]]
    alias_exact: dict[str, tuple[WordLike, ...]]
    lemma: dict[str, tuple[WordLike, ...]]
    alias_lemma: dict[str, tuple[WordLike, ...]]
    kana: dict[str, tuple[WordLike, ...]]
    reading: dict[str, tuple[WordLike, ...]]
    full: dict[str, tuple[WordLike, ...]] = field(default_factory=dict)


def full_hits(tokens: tuple[Token, ...], units: Sequence[Unit], tables: Tables, words: WordIndex) -> list[Hit]:
    """Lexicon words and idioms matched *with* their stop words (頭に来た, 目を三角にして, 生きた心地が
    しない): runs of 2–5 units of a clause, by :func:`~actorsh.nlu.units.full_key`."""
    index = text_index(tables, "idioms")

    def match(run: tuple[Unit, ...]) -> Resolution | None:
        key = full_key(run)
        if run[0].stop and not all(u.stop for u in run):
            return None  # an idiom made only of stop words (気が気でない) is matched whole
        if key in words.full:
            found = _from_words(words.full[key], "lemma", "words")
        elif key in index.by_full:
            found = _from_entries(index.by_full[key], "idiom")
        else:
            return None
        return replace(found, negation_included=any(u.negated for u in run))

    hits = [Hit(run, "".join(t.surface for t in tokens[run[0].first : run[-1].last + 1]), found)
            for run, found in greedy_runs(units, 5, 2, match)[0]]
    return hits


def _from_entries(entries: tuple[TextEntry, ...], match: str, negation_included: bool = False) -> Resolution:
    basics = tuple(b for b in ("joy", "sad", "angry", "fear") if any(b in e.basics for e in entries))
    detail = entries[0].kind + ": " + entries[0].text
    if len(basics) == 1:
        return Resolution(None, basics[0], match, entries[0].kind, detail=detail, negation_included=negation_included)
    return Resolution(None, None, match, entries[0].kind, basics, detail=detail, negation_included=negation_included)


def _add(table: dict[str, list[WordLike]], key: str, word: WordLike) -> None:
    if key:
        bucket = table.setdefault(key, [])
        if word not in bucket:
            bucket.append(word)


def build_word_index(lexicon: LexiconLike) -> WordIndex:
    """Index every word by typed form, lemma chain, hiragana form and reading."""
    exact: dict[str, list[WordLike]] = {}
    alias_exact: dict[str, list[WordLike]] = {}
    lemma: dict[str, list[WordLike]] = {}
    alias_lemma: dict[str, list[WordLike]] = {}
    kana: dict[str, list[WordLike]] = {}
    reading: dict[str, list[WordLike]] = {}
    full: dict[str, list[WordLike]] = {}
    by_headword = {word.headword: word for word in lexicon.words}
    for word in lexicon.words:
        typed = normalize(word.headword).kana_text
        _add(exact, typed, word)
        _add(kana, to_hiragana(typed), word)
        every = entry_all_units(word.headword)
        units = [u for u in every if not u.stop]
        if len(units) == 1 < len(every):  # 頭に来て is not every 頭: matched with its stop words
            _add(full, full_key(every), word)
        else:
            _add(lemma, chain_key(units), word)
        given = to_hiragana(normalize(word.reading).kana_text) if word.reading else ""
        derived = "" if any(u.negated for u in units) else "".join(unit.reading for unit in units)
        for key in (given, derived):
            if len(key) >= MIN_READING_CHARS:
                _add(reading, key, word)
    for variant, headword in dict(lexicon.aliases).items():
        word = by_headword.get(headword)
        if word is None:
            continue
        typed = normalize(variant).kana_text
        _add(alias_exact, typed, word)
        _add(kana, to_hiragana(typed), word)
        every = entry_all_units(variant)
        units = [u for u in every if not u.stop]
        if len(units) == 1 < len(every):
            _add(full, full_key(every), word)
        else:
            _add(alias_lemma, chain_key(units), word)

    def freeze(table: dict[str, list[WordLike]]) -> dict[str, tuple[WordLike, ...]]:
        return {k: tuple(v) for k, v in table.items()}

    return WordIndex(
        freeze(exact), freeze(alias_exact), freeze(lemma), freeze(alias_lemma), freeze(kana), freeze(reading),
        freeze(full),
    )


_INDEX_CACHE: dict[int, tuple[object, WordIndex]] = {}


def word_index(lexicon: LexiconLike) -> WordIndex:
    """:func:`build_word_index`, cached per lexicon object (a few are kept)."""
    cached = _INDEX_CACHE.get(id(lexicon))
    if cached is not None and cached[0] is lexicon:
        return cached[1]
    index = build_word_index(lexicon)
    if len(_INDEX_CACHE) >= 8:
        _INDEX_CACHE.clear()
    _INDEX_CACHE[id(lexicon)] = (lexicon, index)
    return index


def _from_words(words: tuple[WordLike, ...], match: str, source: str, detail: str = "") -> Resolution:
    basics = list(dict.fromkeys(word.basic for word in words))
    if len(basics) == 1:
        return Resolution(words[0].headword, basics[0], match, source, detail=detail)
    heads = "/".join(word.headword for word in words)
    return Resolution(None, None, match, source, tuple(basics), detail=f"ambiguous: {heads}")


def _span_texts(tokens: tuple[Token, ...], units: tuple[Unit, ...]) -> list[str]:
    """Typed text of the run, alone and with up to 4 trailing function/negation tokens."""
    first, last = units[0].first, units[-1].last
    texts = ["".join(t.surface for t in tokens[first : last + 1])]
    for extra in range(1, 5):
        end = last + extra
        if end >= len(tokens) or not (is_function(tokens[end]) or is_negation(tokens[end])):
            break
        texts.append("".join(t.surface for t in tokens[first : end + 1]))
    return texts


def lookup(
    tokens: tuple[Token, ...],
    units: tuple[Unit, ...],
    index: WordIndex,
    learned: LearnedIndex,
    mlask: Callable[[], MlaskIndex],
    phase: str = "all",
) -> Resolution | None:
    """Resolve one run of units through the layers (module docstring), or ``None``.

    ``phase``: ``strong`` (down to the idioms), ``weak`` (ML-Ask only) or ``all``. ``mlask`` is
    called only when every other layer failed (the index is built lazily).
    """
    texts = _span_texts(tokens, units)
    base = base_chain_key(units)
    negated = units[-1].negated
    if phase == "weak":
        return _lookup_mlask(units, texts, base, negated, mlask)
    if negated:
        neg_key = chain_key(units)
        if neg_key in learned.by_key:
            return Resolution(None, learned.by_key[neg_key], "learned", "user", negation_included=True)
        for table, match, source in ((index.lemma, "lemma", "words"), (index.alias_lemma, "variant", "aliases")):
            if neg_key in table:  # headwords that contain a negation: 元気なく, やるせない
                found = _from_words(table[neg_key], match, source)
                return Resolution(found.word, found.basic, found.match, found.source, found.choices,
                                  found.detail, negation_included=True)
    for text in texts:
        if text in index.exact:
            return _from_words(index.exact[text], "exact", "words")
    for text in texts:
        if text in index.alias_exact:
            return _from_words(index.alias_exact[text], "variant", "aliases", detail=text)
    if base in index.lemma:
        return _from_words(index.lemma[base], "lemma", "words")
    if base in index.alias_lemma:
        return _from_words(index.alias_lemma[base], "variant", "aliases")
    for text in texts:
        hira = to_hiragana(text)
        if hira in index.kana:
            return _from_words(index.kana[hira], "variant", "words", detail=hira)
    reading = "".join(unit.reading for unit in units)
    conjugating = all(unit.pos in ("動詞", "形容詞") or tokens[unit.first].unknown for unit in units) \
        and not any(unit.key.endswith(PASSIVE) for unit in units)  # 怒られた is no 怒って: the passive has its own key
    if conjugating and len(reading) >= MIN_READING_CHARS and reading in index.reading:
        return _from_words(index.reading[reading], "reading", "words", detail=reading)
    if base in learned.by_key:
        return Resolution(None, learned.by_key[base], "learned", "user")
    for text in texts:
        if text in learned.by_text:
            return Resolution(None, learned.by_text[text], "learned", "user")
    for text in [texts[0], base]:
        basic = BASIC_NAMES.get(text.lower())
        if basic is not None:
            return Resolution(None, basic, "exact", "basic")
    idioms = text_index(load_tables(), "idioms")
    if negated and chain_key(units) in idioms.by_key:
        return _from_entries(idioms.by_key[chain_key(units)], "idiom", negation_included=True)
    if texts[0] in idioms.by_text:  # the typed span is normalised text already
        return _from_entries(idioms.by_text[texts[0]], "idiom")
    if base in idioms.by_key:
        return _from_entries(idioms.by_key[base], "idiom")
    if phase == "strong":
        return None
    return _lookup_mlask(units, texts, base, negated, mlask)


def _lookup_mlask(units: tuple[Unit, ...], texts: list[str], base: str, negated: bool,
                  mlask: Callable[[], MlaskIndex]) -> Resolution | None:
    if len(texts[0]) == 1 and "ぁ" <= texts[0] <= "ヺ":
        return None  # one kana (ぽんぽこぴー's ぴ, UniDic's ぴっ): a piece, not a word of feeling
    ml = mlask()
    if negated and chain_key(units) in ml.by_key:
        return _mlask(ml.by_key[chain_key(units)], negation_included=True)
    classes = ml.by_key.get(base) or ml.by_surface.get(texts[0])
    if classes:
        return _mlask(classes)
    return None


def _mlask(classes: frozenset[str], negation_included: bool = False) -> Resolution:
    basic, choices = basic_of_classes(classes)
    detail = "ML-Ask " + "".join(CLASS_JA[c] for c in sorted(classes, key=list(CLASS_JA).index))
    return Resolution(None, basic, "lexicon", "mlask", choices, detail, negation_included)


def resolve_units(
    tokens: tuple[Token, ...],
    units: Iterable[Unit],
    index: WordIndex,
    learned: LearnedIndex,
    mlask: Callable[[], MlaskIndex],
    phase: str = "all",
) -> tuple[list[Hit], list[Unit]]:
    """Greedy longest-first lookup over each clause: (hits, units left unresolved).

    A run is tried only as long as the longest key that begins with its first unit's key
    (most words begin none: their runs are one unit).
    """
    units = list(units)
    if not units:  # nothing to read: no index is built for it (ML-Ask takes ≈ 0.2–0.6 s)
        return [], []
    sources = [ml.by_key for ml in (mlask(),)] if phase == "weak" else \
        [index.lemma, index.alias_lemma, learned.by_key, text_index(load_tables(), "idioms").by_key]
    if phase == "all":
        sources.append(mlask().by_key)
    longest = _longest_keys(sources)
    found, unresolved = greedy_runs(list(units), MAX_WINDOW, 1,
                                    lambda run: lookup(tokens, run, index, learned, mlask, phase),
                                    lambda unit: longest.get(unit.key, 1))
    hits = [Hit(run, "".join(t.surface for t in tokens[run[0].first : run[-1].last + 1]), resolution)
            for run, resolution in found]
    return hits, unresolved


_LONGEST: dict[tuple[int, ...], tuple[tuple[object, ...], dict[str, int]]] = {}


def _longest_keys(sources: Sequence[Any]) -> dict[str, int]:
    """First unit key → the most units of a key beginning with it, over the ``sources`` tables."""
    marker = tuple(id(s) for s in sources)
    cached = _LONGEST.get(marker)
    if cached is not None and all(a is b for a, b in zip(cached[0], sources)):
        return cached[1]
    longest: dict[str, int] = {}
    for table in sources:
        for key in table:
            parts = [p for p in key.split("|") if p != "¬"]
            if len(parts) > 1 and len(parts) > longest.get(parts[0], 1):
                longest[parts[0]] = len(parts)
    if len(_LONGEST) >= 16:
        _LONGEST.clear()
    _LONGEST[marker] = (tuple(sources), longest)
    return longest


def lookup_whole_text(text: str, index: WordIndex) -> Resolution | None:
    """The whole input as exactly one headword or alias (満足げ, 激おこ), or ``None``.

    Parameters
    ----------
    text
        The normalised input without trailing punctuation.
    """
    if text in index.exact:
        return _from_words(index.exact[text], "exact", "words")
    if text in index.alias_exact:
        return _from_words(index.alias_exact[text], "variant", "aliases", detail=text)
    return None


def lookup_symbols(text: str, mlask: Callable[[], MlaskIndex]) -> Resolution | None:
    """An input that ML-Ask lists verbatim (kaomoji such as ``(>_<)``), or ``None``."""
    classes = mlask().by_surface.get(text)
    return _mlask(classes) if classes else None


__all__ = [
    "Hit", "LearnedIndex", "LexiconLike", "Resolution", "TextIndex", "WordIndex", "WordLike", "build_word_index",
    "entry_all_units", "entry_units", "event_votes", "full_hits", "learned_index", "lookup", "lookup_symbols",
    "lookup_whole_text", "resolve_units", "text_index", "word_index",
]
