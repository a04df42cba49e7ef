"""The four basic emotions as the NLU names them, and how a person's answer names one.

Kept here (not imported from :mod:`actorsh.corpus.lexicon`) so that understanding text depends on a
:class:`~actorsh.corpus.lexicon.Lexicon` object only, never on data loaded at import time.
"""

from __future__ import annotations

import unicodedata

from actorsh.i18n import tr

BASICS: tuple[str, ...] = ("joy", "sad", "angry", "fear")
"""Basic emotions in the order of the 1-4 answer numbers."""

_LABELS: dict[str, tuple[str, str]] = {
    "joy": ("喜び", "joy"),
    "sad": ("悲しみ", "sadness"),
    "angry": ("怒り", "anger"),
    "fear": ("恐怖", "fear"),
}

_ANSWERS: dict[str, str] = {
    "1": "joy", "喜び": "joy", "よろこび": "joy", "喜": "joy", "joy": "joy", "happy": "joy",
    "2": "sad", "悲しみ": "sad", "かなしみ": "sad", "哀": "sad", "悲": "sad", "sad": "sad", "sadness": "sad",
    "3": "angry", "怒り": "angry", "いかり": "angry", "怒": "angry", "angry": "angry", "anger": "angry",
    "4": "fear", "恐怖": "fear", "きょうふ": "fear", "怖": "fear", "fear": "fear", "afraid": "fear",
}


def label(basic: str) -> str:
    """The basic emotion's name in the current language (``joy`` → 喜び)."""
    ja, en = _LABELS[basic]
    return tr(ja, en)


def labels(basics: tuple[str, ...] | list[str], *, numbered: bool = False) -> str:
    """Names joined for a question, e.g. ``喜び・悲しみ`` or ``1 喜び / 2 悲しみ``."""
    if numbered:
        return " / ".join(f"{BASICS.index(b) + 1} {label(b)}" for b in basics)
    return tr("・", ", ").join(label(b) for b in basics)


def parse_basic_answer(text: str) -> str | None:
    """The basic emotion an answer names: ``1``-``4``, 喜び/悲しみ/怒り/恐怖, joy … or ``None``.

    >>> parse_basic_answer("４")
    'fear'
    >>> parse_basic_answer("怒り") , parse_basic_answer("maybe")
    ('angry', None)
    """
    key = unicodedata.normalize("NFKC", text).strip().strip("。.!！?？").lower()
    return _ANSWERS.get(key)
