"""Dictionary entries read like input: their units, the text tables' index, learned words, cues.

Every entry — a headword, an alias, a learned word, an idiom, a situation cue — is tokenized
and reduced by :func:`actorsh.nlu.units.analyse` exactly as a line of input is, so both sides
meet on the same keys. This module builds those keys and the indexes that need no lexicon
object: the text tables of ``lexicon/`` (:func:`text_index`), the person's learned words
(:func:`learned_index`), and the situation votes of a line (:func:`event_votes`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from actorsh.nlu.normalize import normalize
from actorsh.nlu.tables import Tables, TextEntry, load_tables
from actorsh.nlu.tokenize import tokenize
from actorsh.nlu.units import Unit, analyse, chain_key, full_key, greedy_runs
from actorsh.nlu.user_lexicon import UserLexicon


def entry_all_units(text: str) -> list[Unit]:
    """Every unit of a dictionary entry, stop words included (for :class:`TextIndex` full keys)."""
    tables = load_tables()
    return analyse(tokenize(normalize(text).kana_text), degree_words=tables.degree_words,
                   stop_words=tables.fillers, aliases=tables.dialect).units


def entry_units(text: str) -> list[Unit]:
    """Candidate units of a dictionary entry (headword, alias, learned word, idiom, cue)."""
    return [unit for unit in entry_all_units(text) if not unit.stop]


@dataclass(frozen=True)
class TextIndex:
    """Entries of a text table by normalised text, by unit chain key and by *full* key.

    The full key keeps the stop words (頭|に来る → ``頭|来る``): an idiom whose feeling words
    are light verbs would otherwise collapse to one common noun (頭) and match any 頭.
    """

    by_text: dict[str, tuple[TextEntry, ...]]
    by_key: dict[str, tuple[TextEntry, ...]]
    by_full: dict[str, tuple[TextEntry, ...]]


_TEXT_INDEX: dict[tuple[int, str], tuple[object, TextIndex]] = {}


def text_index(tables: Tables, name: str) -> TextIndex:
    """The ``idioms`` + ``expressions`` (``name="idioms"``) or ``events`` index, built once per tables."""
    cached = _TEXT_INDEX.get((id(tables), name))
    if cached is not None and cached[0] is tables:
        return cached[1]
    entries = (*tables.idioms, *tables.expressions) if name == "idioms" else tables.events
    by_text: dict[str, list[TextEntry]] = {}
    by_key: dict[str, list[TextEntry]] = {}
    by_full: dict[str, list[TextEntry]] = {}
    for entry in entries:
        by_text.setdefault(normalize(entry.text).kana_text, []).append(entry)
        every = entry_all_units(entry.text)
        units = [u for u in every if not u.stop]
        if len(units) < len(every) and len(every) >= 2:
            by_full.setdefault(full_key(every), []).append(entry)
        if units and (name == "events" or not len(units) == 1 < len(every)):  # the idiom 頭に来る is not 頭
            by_key.setdefault(chain_key(units), []).append(entry)
    index = TextIndex(*({k: tuple(v) for k, v in table.items()} for table in (by_text, by_key, by_full)))
    _TEXT_INDEX[(id(tables), name)] = (tables, index)
    return index


@dataclass(frozen=True)
class LearnedIndex:
    """The person's lexicon by typed form and by unit chain."""

    by_text: dict[str, str]
    by_key: dict[str, str]


_NO_WORDS = LearnedIndex({}, {})
_LEARNED_CACHE: dict[tuple[tuple[str, str], ...], LearnedIndex] = {}


def learned_index(user_lexicon: UserLexicon | None) -> LearnedIndex:
    """Index the learned words (cached by content)."""
    if user_lexicon is None or not user_lexicon.words:
        return _NO_WORDS
    signature = tuple(sorted(user_lexicon.words.items()))
    cached = _LEARNED_CACHE.get(signature)
    if cached is not None:
        return cached
    by_text: dict[str, str] = {}
    by_key: dict[str, str] = {}
    for text, basic in signature:
        by_text[normalize(text).kana_text] = basic
        units = entry_units(text)
        if units:
            by_key.setdefault(chain_key(units), basic)
    index = LearnedIndex(by_text, by_key)
    if len(_LEARNED_CACHE) >= 8:
        _LEARNED_CACHE.clear()
    _LEARNED_CACHE[signature] = index
    return index


def event_votes(units: Sequence[Unit], tables: Tables) -> tuple[dict[str, float], list[tuple[Unit, TextEntry]]]:
    """Situation cues (``events.tsv``) among ``units``: weight per basic emotion, and the cues found.

    Runs of up to three units of one clause are looked up longest first (足を踏まれる before
    踏まれる); a negated unit only matches a cue written with its negation (謝られない), so
    負けなかった is no cue of 負ける. A cue of two emotions gives each half its weight.
    """
    votes: dict[str, float] = {}
    found: list[tuple[Unit, TextEntry]] = []
    if not units:
        return votes, found
    index = text_index(tables, "events")
    for run, entries in greedy_runs(units, 3, 1, lambda run: index.by_key.get(chain_key(run)))[0]:
        entry = entries[0]
        for basic in entry.basics:
            votes[basic] = votes.get(basic, 0.0) + entry.weight / len(entry.basics)
        found.append((run[0], entry))
    return votes, found
