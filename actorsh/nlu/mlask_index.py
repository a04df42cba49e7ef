"""The ML-Ask emotion dictionary (mlask-official, BSD-3), re-indexed with our own tagger.

Only the installed data files ``mlask_official/emotions/*_{uncoded,modern}.txt`` are read;
ML-Ask's analyser is never imported (with UniDic it reads every する sentence as emotional
and its "representative" emotion can be wrong — see ``reference/japanese-nlp.md`` §2).
Each entry is tokenized with :mod:`actorsh.nlu.tokenize` and reduced by
:func:`actorsh.nlu.units.analyse`, so entries in mixed forms (しょんぼりと, うきうきする,
嬉しいがる) get the same keys as user input. Entries that reduce to nothing (only light
verbs or stop words — the cause of ML-Ask's own する bug) are dropped.

Class mapping onto our four basic emotions (:data:`CLASS_TO_BASIC`):

=========  ====  ===========  ====================================================
class      kanji  maps to      why
=========  ====  ===========  ====================================================
yorokobi   喜     joy          gladness
suki       好     (ask)        liking and longing: fond (好き → joy) or missing
                                 someone (恋しい, 切ない思い → sad); the class does
                                 not say which, so the person is asked (joy first)
aware      哀     sad          sorrow
ikari      怒     angry        anger
kowa       怖     fear         fear
iya        厭     (ask)        dislike spans anger, sadness and fatigue
                                 (へとへと, ぐったり are 厭 only)
takaburi   昂     (ask)        excitement: eager joy, agitation or nervousness
yasu       安     joy (weak)   relief and calm (ほっと, 安心): the pleasant side;
                                 used only when no unclear class is listed too
odoroki    驚     (ask)        surprise: joyful or fearful
haji       恥     (ask)        shame/shyness: sad or fearful
=========  ====  ===========  ====================================================

Decision (:func:`basic_of_classes`): the strong classes (喜 哀 怒 怖) of an entry decide
when they name exactly one basic emotion (しょんぼり = 哀 + 厭 → sad); two or more → ask
between them; none → 安 alone gives joy, anything else → ask.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from actorsh.nlu.normalize import normalize
from actorsh.nlu.tokenize import tokenize_uncached
from actorsh.nlu.tables import load_tables
from actorsh.nlu.tokenize import Token
from actorsh.nlu.units import Unit, analyse, candidates, chain_key

CLASSES: tuple[str, ...] = (
    "yorokobi", "suki", "aware", "ikari", "kowa", "iya", "takaburi", "yasu", "odoroki", "haji",
)
CLASS_TO_BASIC: dict[str, str | None] = {
    "yorokobi": "joy",
    "aware": "sad",
    "ikari": "angry",
    "kowa": "fear",
    "suki": None,
    "iya": None,
    "takaburi": None,
    "yasu": "joy",
    "odoroki": None,
    "haji": None,
}
STRONG_CLASSES = frozenset({"yorokobi", "aware", "ikari", "kowa"})
WEAK_CLASSES = frozenset({"yasu"})
CLASS_JA: dict[str, str] = {
    "yorokobi": "喜", "suki": "好", "aware": "哀", "ikari": "怒", "kowa": "怖",
    "iya": "厭", "takaburi": "昂", "yasu": "安", "odoroki": "驚", "haji": "恥",
}
UNCLEAR_HINTS: dict[str, tuple[str, ...]] = {
    "suki": ("joy", "sad"),
    "iya": ("angry", "sad"),
    "takaburi": ("joy", "angry", "fear"),
    "odoroki": ("joy", "fear"),
    "haji": ("sad", "fear"),
}
"""For an entry in unclear classes only, the basic emotions offered first in the question."""


@dataclass(frozen=True)
class MlaskIndex:
    """ML-Ask entries by key.

    Attributes
    ----------
    by_key
        Unit chain key (see :func:`actorsh.nlu.units.chain_key`) → ML-Ask classes.
    by_surface
        Normalised entry text → classes (emoji, kaomoji, exact strings).
    entries
        Number of distinct entry strings read.
    """

    by_key: dict[str, frozenset[str]]
    by_surface: dict[str, frozenset[str]]
    entries: int


def data_dir() -> Path | None:
    """The folder of the installed ``mlask_official`` package, without importing it."""
    spec = importlib.util.find_spec("mlask_official")
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(next(iter(spec.submodule_search_locations)))


def read_entries(directory: Path) -> dict[str, set[str]]:
    """Entry string → classes, from ``emotions/<class>_uncoded.txt`` and ``_modern.txt``."""
    entries: dict[str, set[str]] = {}
    for name in CLASSES:
        for suffix in ("uncoded", "modern"):
            path = directory / "emotions" / f"{name}_{suffix}.txt"
            try:
                lines = path.read_text("utf-8").splitlines()
            except (OSError, UnicodeDecodeError):
                continue
            for line in lines:
                entry = line.strip()
                if entry and not entry.startswith("#"):
                    entries.setdefault(entry, set()).add(name)
    return entries


def build_index(entries: dict[str, set[str]]) -> MlaskIndex:
    """Re-index ``entries`` with our tagger (about 0.2 s for the 4,400 ML-Ask entries; built on first need)."""
    by_key: dict[str, set[str]] = {}
    by_surface: dict[str, set[str]] = {}
    tables = load_tables()
    degree_words = tables.degree_words
    for entry, classes in entries.items():
        text = normalize(entry).kana_text
        if not text:
            continue
        by_surface.setdefault(text, set()).update(classes)
        tokens = tokenize_uncached(text)
        units = candidates(analyse(tokens, degree_words=degree_words, stop_words=tables.fillers,
                                   aliases=tables.dialect))
        if units and not _bound_noun(tokens, units):
            by_key.setdefault(chain_key(units), set()).update(classes)
    return MlaskIndex(
        by_key={k: frozenset(v) for k, v in by_key.items()},
        by_surface={k: frozenset(v) for k, v in by_surface.items()},
        entries=len(entries),
    )


_BINDING = frozenset({"が", "に", "の"})


def _bound_noun(tokens: tuple[Token, ...], units: list[Unit]) -> bool:
    """A set phrase whose only feeling-word left is a plain noun bound by が/に/の/を to the words
    dropped as light (頭にくる → 頭, 胸がいっぱいになる → 胸, 目がない → 目, 心を遣る → 心 once
    遣る is a filler): the feeling is the phrase's, not the noun's — keyed by the noun it would
    read 頭から流して as anger. 〜を言う keeps its noun (文句を言う: the 文句 is the feeling)."""
    if len(units) != 1 or units[0].pos != "名詞" or units[0].last + 1 >= len(tokens):
        return False
    after = tokens[units[0].last + 1]
    if after.pos != "助詞" or units[0].last + 2 >= len(tokens):
        return False
    if after.surface == "を":  # 心を遣る (遣る a filler) → 心; but 文句を言う is about the 文句
        return (tokens[units[0].last + 2].lemma or "") != "言う"
    return after.surface in _BINDING


@lru_cache(maxsize=1)
def default_index() -> MlaskIndex:
    """The index of the installed mlask-official data (empty when it is not installed)."""
    directory = data_dir()
    if directory is None:
        return MlaskIndex({}, {}, 0)
    return build_index(read_entries(directory))


def basic_of_classes(classes: frozenset[str]) -> tuple[str | None, tuple[str, ...]]:
    """(basic emotion, choices to offer): a basic when the classes are clear, else choices.

    >>> basic_of_classes(frozenset({"aware", "iya"}))
    ('sad', ())
    >>> basic_of_classes(frozenset({"iya"}))
    (None, ('angry', 'sad'))
    """
    strong = sorted({CLASS_TO_BASIC[c] for c in classes & STRONG_CLASSES})  # type: ignore[type-var]
    if len(strong) == 1:
        return strong[0], ()
    if len(strong) > 1:
        return None, tuple(b for b in ("joy", "sad", "angry", "fear") if b in strong)
    unclear = classes - STRONG_CLASSES - WEAK_CLASSES
    if classes & WEAK_CLASSES and not unclear:
        return "joy", ()
    hints: list[str] = []
    for name in sorted(unclear):
        hints.extend(b for b in UNCLEAR_HINTS.get(name, ()) if b not in hints)
    if classes & WEAK_CLASSES and "joy" not in hints:
        hints.insert(0, "joy")  # relief beside an unclear class: joy is still offered
    return None, tuple(b for b in ("joy", "sad", "angry", "fear") if b in hints)
