"""How simulated people talk: lines drawn from ``user_phrasings.tsv``, typed through the real parser.

The table (package data, next to this module) was written blind by a Japanese-speaking
helper who never read the code: per kind of line — feedback (``coarse`` ``medium`` ``fine``
``refine``), ``accept``, ``more`` / ``less`` — many ways of saying it; emotion templates with
``{word}``; and word-less situations and idioms per basic emotion (``strength`` column =
the basic emotion). Nothing of it is shown to the parser's own tables.

A person's first line of a search (:func:`typed_emotion`) follows one of their *habits*:

=============  =========================================================================
``headword``   the word as in the lexicon (とぼとぼ)
``template``   the word in a sentence from the table (「とぼとぼした感じで歩いて」), the word
               in its attributive form (:func:`attributive`)
``alias``      another spelling or form of it from the lexicon (トボトボ)
``katakana``   a hiragana word in katakana (often no alias)
``basic``      only the basic emotion's name (悲しみ)
``situation``  a word-less situation or idiom of the basic emotion (「失恋した帰り道みたいに」)
=============  =========================================================================

A habit that does not apply (no alias; not hiragana) falls back to the headword.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from typing import Any, Mapping

import numpy as np

from actorsh.corpus.lexicon import BASIC_EMOTIONS, BASIC_JA
from actorsh.errors import DataError

PHRASINGS_FILE = "user_phrasings.tsv"
LINE_KINDS: tuple[str, ...] = ("coarse", "medium", "fine", "refine", "accept", "more", "less")
HEADER = ("kind", "strength", "text")


@dataclass(frozen=True)
class Phrasings:
    """The table, by kind.

    Attributes
    ----------
    lines
        Kind (:data:`LINE_KINDS`) → its lines.
    templates
        Emotion lines with one ``{word}``.
    situations
        Basic emotion → its word-less emotion lines.
    """

    lines: Mapping[str, tuple[str, ...]]
    templates: tuple[str, ...]
    situations: Mapping[str, tuple[str, ...]]

    def pick(self, kind: str, rng: np.random.Generator) -> str:
        """A random line of one kind."""
        options = self.lines[kind]
        return options[int(rng.integers(len(options)))]

    def template(self, rng: np.random.Generator) -> str:
        """A random emotion template (with ``{word}``)."""
        return self.templates[int(rng.integers(len(self.templates)))]

    def situation(self, basic: str, rng: np.random.Generator) -> str:
        """A random word-less line of a basic emotion."""
        options = self.situations[basic]
        return options[int(rng.integers(len(options)))]


def parse_phrasings(text: str, source: str = PHRASINGS_FILE) -> Phrasings:
    """Read the table (header ``kind strength text``; tab-separated; ``#`` comments).

    Raises
    ------
    DataError
        A bad header, row, kind or template, or a kind without lines.
    """
    lines: dict[str, list[str]] = {kind: [] for kind in LINE_KINDS}
    templates: list[str] = []
    situations: dict[str, list[str]] = {basic: [] for basic in BASIC_EMOTIONS}
    rows = [(n, raw) for n, raw in enumerate(text.splitlines(), start=1) if raw.strip() and not raw.startswith("#")]
    if not rows or tuple(rows[0][1].split("\t")) != HEADER:
        raise DataError(f"{source}: 見出しは {' '.join(HEADER)} です", f"{source}: the header must be {' '.join(HEADER)}")
    for number, raw in rows[1:]:
        cells = raw.split("\t")
        if len(cells) != 3 or not cells[2].strip():
            raise DataError(f"{source}:{number}: 3 列ではありません", f"{source}:{number}: not 3 columns")
        kind, strength, line = (c.strip() for c in cells)
        if kind in lines:
            lines[kind].append(line)
        elif kind == "emotion" and strength == "-":
            if line.count("{word}") != 1:
                raise DataError(f"{source}:{number}: {{word}} がちょうど 1 つ必要です",
                                f"{source}:{number}: a template needs exactly one {{word}}")
            templates.append(line)
        elif kind == "emotion" and strength in situations:
            situations[strength].append(line)
        else:
            raise DataError(f"{source}:{number}: 種類 {kind!r} / {strength!r} は使えません",
                            f"{source}:{number}: unknown kind {kind!r} / {strength!r}")
    empty = [k for k, v in [*lines.items(), *situations.items(), ("template", templates)] if not v]
    if empty:
        raise DataError(f"{source}: 行のない種類があります: {', '.join(empty)}", f"{source}: kinds without lines: {', '.join(empty)}")
    return Phrasings({k: tuple(v) for k, v in lines.items()}, tuple(templates),
                     {k: tuple(v) for k, v in situations.items()})


def load_phrasings() -> Phrasings:
    """The shipped table (package data: it is in the wheel too)."""
    path = resources.files("actorsh.evaluate") / PHRASINGS_FILE
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"{PHRASINGS_FILE} を読めません: {exc}", f"cannot read {PHRASINGS_FILE}: {exc}") from exc
    return parse_phrasings(text)


_NA_ENDINGS = ("げ", "か", "気", "嫌")


def attributive(headword: str, kind: str) -> str:
    """The form of a word that goes before 感じ / 雰囲気 / 人 (とぼとぼ → とぼとぼした).

    By the lexicon's ``kind``: an adjective as it is (嬉しい); a mimetic word + した; a noun +
    な when it reads as an adjectival noun (…げ, …か, …気, …嫌), else + の; a て-form verb or
    phrase in its た-form (肩を落として → 肩を落とした, 踏んで → 踏んだ); …ように → …ような; …く → …い;
    …で / …に → …の. Some results are clumsy, as people's are.
    """
    w = headword
    if kind == "adjective":
        return w
    if kind == "mimetic":
        return w + "した"
    if kind == "noun":
        return w + ("な" if w.endswith(_NA_ENDINGS) else "の")
    if w.endswith("ように") or w.endswith("そうに"):
        return w[:-1] + "な"
    if w.endswith("て"):
        return w[:-1] + "た"
    if w.endswith("で") and (kind == "verb" or w.endswith(("んで", "いで"))):
        return w[:-1] + "だ"
    if w.endswith("く"):
        return w[:-1] + "い"
    if w.endswith(("で", "に")):
        return w[:-1] + "の"
    return w + "な"


WORD_HABITS: dict[str, float] = {"headword": 0.25, "template": 0.35, "alias": 0.12, "katakana": 0.05,
                                 "basic": 0.08, "situation": 0.15}
"""Default probabilities of a person's ways of starting a search (module docstring)."""


def _katakana(text: str) -> str:
    return "".join(chr(ord(ch) + 0x60) if "\u3041" <= ch <= "\u3096" else ch for ch in text)


def _is_hiragana(text: str) -> bool:
    return all("\u3041" <= ch <= "\u309f" or ch == "ー" for ch in text)


def typed_emotion(lexicon: Any, phrasings: Phrasings, word: str, basic: str, habits: Mapping[str, float],
                  rng: np.random.Generator) -> tuple[str, str]:
    """The first line a person types for a search, and the habit that formed it.

    Returns
    -------
    text, habit
    """
    names = list(habits)
    probs = np.array([habits[n] for n in names], dtype=float)
    habit = names[int(rng.choice(len(names), p=probs / probs.sum()))]
    entry = lexicon.word(word)
    if habit == "template":
        return phrasings.template(rng).replace("{word}", attributive(word, entry.kind)), "template"
    if habit == "alias":
        variants = sorted(v for v, h in lexicon.aliases.items() if h == word)
        if variants:
            return variants[int(rng.integers(len(variants)))], "alias"
    if habit == "katakana" and _is_hiragana(word):
        return _katakana(word), "katakana"
    if habit == "basic":
        return BASIC_JA[basic], "basic"
    if habit == "situation":
        return phrasings.situation(basic, rng), "situation"
    return word, "headword"
