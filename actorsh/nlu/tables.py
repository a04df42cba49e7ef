"""The NLU's own tables in ``lexicon/``: phrases, degrees, dialect, idioms, expressions, events, gait.

Each file is UTF-8 TSV with a header (schema: ``lexicon/README.md``), read and checked with the
lexicon's own reader (:func:`actorsh.corpus.lexicon.read_table`): a bad row stops loading with
a :class:`~actorsh.errors.DataError` naming the file and the line. The tables are loaded on the
first parse (not at import) and reloaded when a file changes. They are not part of the model's
cache key: nothing here changes a walk.

Two notations:

* **patterns** (``phrases.tsv``, ``degrees.tsv``, ``gait.tsv``): one element per significant
  token, over UniDic lemmas (a token also matches by surface or hiragana surface); ``a|b``
  alternatives, ``X?`` optional, ``X¬`` negated (:class:`Element`);
* **text** (``idioms.tsv``, ``expressions.tsv``, ``events.tsv``): a phrase in dictionary form,
  read with the input's own tokenizer when the index is built (``actorsh.nlu.resolve``), so
  肩を落とした matches 肩を落とす and a passive cue (壊される) only a passive.
"""

from __future__ import annotations

import functools
import re
import time
from dataclasses import dataclass
from pathlib import Path

import jaconv

from actorsh.nlu.basics import BASICS
from actorsh.nlu.normalize import normalize
from actorsh.paths import LEXICON_DIR

ACTS: tuple[str, ...] = ("feedback", "positive", "accept", "continue", "undo", "replay", "help", "quit",
                         "chitchat")
"""What a phrase of ``phrases.tsv`` says (:mod:`actorsh.nlu.acts` combines them into an intent)."""
FEEDBACK_VALUES: tuple[str, ...] = ("coarse", "medium", "fine", "refine")
GAIT_KINDS: tuple[str, ...] = ("phrase", "part", "size", "keep", "action")
DIALECT_KINDS: tuple[str, ...] = ("lemma", "text", "filler")
EXPRESSION_KINDS: tuple[str, ...] = ("word", "slang", "kaomoji", "exclamation")

FILES: dict[str, tuple[str, ...]] = {
    "phrases.tsv": ("act", "value", "pattern", "flags"),
    "degrees.tsv": ("role", "pattern", "factor", "scale"),
    "dialect.tsv": ("kind", "variant", "standard", "region"),
    "idioms.tsv": ("idiom", "basic", "gloss", "source"),
    "expressions.tsv": ("expression", "basic", "kind", "note"),
    "events.tsv": ("cue", "basic", "weight", "note"),
    "gait.tsv": ("kind", "pattern", "param", "sign"),
}


@dataclass(frozen=True)
class Element:
    """One pattern element: the keys it accepts, whether it may be absent or must be negated."""

    keys: frozenset[str]
    optional: bool = False
    negated: bool = False


Pattern = tuple[Element, ...]


@dataclass(frozen=True)
class PhraseRule:
    """A row of ``phrases.tsv`` (``exact`` rows live in :attr:`Tables.fixed` instead)."""

    act: str
    value: str
    pattern: Pattern
    whole: bool
    weak: bool
    ask: bool
    hopeful: bool = False
    """The judgement says the direction is right (いい線): with a go-on part the line is refine."""


@dataclass(frozen=True)
class DegreeRule:
    """A row of ``degrees.tsv``: ``mod`` (factor alone, scale before a ``dir``) or ``dir``."""

    role: str
    pattern: Pattern
    factor: float
    scale: float


@dataclass(frozen=True)
class GaitRule:
    """A row of ``gait.tsv``: ``param`` is ``None`` for size/keep rows and actions without one."""

    kind: str
    pattern: Pattern
    param: str | None
    sign: int


@dataclass(frozen=True)
class TextEntry:
    """A row of the text tables: the phrase, its basic emotion(s), a weight, what it is."""

    text: str
    basics: tuple[str, ...]
    weight: float
    kind: str
    note: str


@dataclass(frozen=True)
class Tables:
    """Every NLU table, parsed."""

    phrases: tuple[PhraseRule, ...]
    fixed: dict[str, tuple[str, str]]
    degrees: tuple[DegreeRule, ...]
    dialect: dict[str, str]
    rewrites: tuple[tuple[str, str, bool], ...]
    fillers: frozenset[str]
    idioms: tuple[TextEntry, ...]
    expressions: tuple[TextEntry, ...]
    kaomoji: tuple[TextEntry, ...]
    exclamations: dict[str, TextEntry]
    events: tuple[TextEntry, ...]
    gait: tuple[GaitRule, ...]

    @functools.cached_property
    def degree_words(self) -> frozenset[str]:
        """Every one-token degree word (もっと, 少し, 控えめ …): never a feeling of its own."""
        return frozenset(key for rule in self.degrees if len(rule.pattern) == 1 for key in rule.pattern[0].keys)


def parse_pattern(text: str) -> Pattern:
    """``"もう 少し|一寸 ¬"`` notation → elements (see the module docstring).

    >>> [sorted(e.keys) for e in parse_pattern("もう 少し|一寸")]
    [['もう'], ['一寸', '少し']]
    >>> parse_pattern("悪い¬")[0].negated, parse_pattern("御?")[0].optional
    (True, True)
    """
    elements = []
    for raw in text.split():
        optional = negated = False
        while raw and raw[-1] in "?¬":
            optional |= raw[-1] == "?"
            negated |= raw[-1] == "¬"
            raw = raw[:-1]
        keys = frozenset(alt.lower() for alt in raw.split("|") if alt)
        if keys:
            elements.append(Element(keys, optional, negated))
    return tuple(elements)


def _bad(path: Path, line: int, ja: str, en: str) -> Exception:
    from actorsh.corpus.lexicon import table_error

    return table_error(path, line, ja, en)


def read_table(path: Path, columns: tuple[str, ...]) -> list[tuple[int, tuple[str, ...]]]:
    """Rows of one table, read and checked by the lexicon's reader (imported when first needed:
    it pulls in the generator's parameters, which parsing a line never needs)."""
    from actorsh.corpus.lexicon import read_table as read

    return read(path, columns)


def _choice(path: Path, line: int, column: str, value: str, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise _bad(path, line, f"{column} は {' / '.join(allowed)} のどれかです: {value!r}",
                   f"{column} must be one of {', '.join(allowed)}: {value!r}")
    return value


def _number(path: Path, line: int, column: str, value: str, low: float, high: float) -> float:
    try:
        number = float(value)
    except ValueError:
        number = float("nan")
    if not low <= number <= high:
        raise _bad(path, line, f"{column} は {low:g}〜{high:g} の数です: {value!r}",
                   f"{column} must be a number in {low:g}..{high:g}: {value!r}")
    return number


_KANJI_RE = re.compile(r"[一-鿿々]")


@functools.lru_cache(maxsize=4096)
def _reading(key: str) -> str | None:
    """The hiragana reading of a one-word kanji key (決定 → けってい), ≥ 3 kana, else ``None``."""
    from actorsh.nlu.tokenize import tokenize_uncached

    tokens = tokenize_uncached(key)
    if len(tokens) == 1 and tokens[0].reading and len(tokens[0].reading) >= 3 and not tokens[0].unknown:
        return tokens[0].reading
    return None


def _pattern(path: Path, line: int, text: str) -> Pattern:
    """A pattern cell; kanji keys also match their kana reading (けってい typed for 決定)."""
    pattern = parse_pattern(text)
    if not pattern or all(e.optional for e in pattern):
        raise _bad(path, line, f"パターンが空です: {text!r}", f"empty pattern: {text!r}")
    expanded = []
    for element in pattern:
        readings = {r for key in element.keys if _KANJI_RE.search(key) for r in (_reading(key),) if r}
        expanded.append(Element(element.keys | readings, element.optional, element.negated))
    return tuple(expanded)


def _basics(path: Path, line: int, text: str) -> tuple[str, ...]:
    parts = tuple(text.split("|"))
    for part in parts:
        _choice(path, line, "basic", part, BASICS)
    return tuple(b for b in BASICS if b in parts)


def _load_phrases(path: Path) -> tuple[tuple[PhraseRule, ...], dict[str, tuple[str, str]]]:
    rules, fixed = [], {}
    for line, (act, value, pattern, flags) in read_table(path, FILES["phrases.tsv"]):
        _choice(path, line, "act", act, ACTS)
        if act == "feedback" or (act == "continue" and value != "-"):
            _choice(path, line, "value", value, FEEDBACK_VALUES)
        names = set(flags.split(",")) - {"-"}
        unknown = names - {"whole", "weak", "exact", "ask", "hopeful"}
        if unknown:
            raise _bad(path, line, f"flags が不正です: {flags!r}", f"bad flags: {flags!r}")
        if "exact" in names:
            for text in pattern.split("|"):
                fixed[normalize(text).text.lower()] = (act, value)
            continue
        rules.append(PhraseRule(act, value, _pattern(path, line, pattern), "whole" in names, "weak" in names,
                                "ask" in names, "hopeful" in names))
    rules.sort(key=lambda rule: -len(rule.pattern))
    return tuple(rules), fixed


def _load_degrees(path: Path) -> tuple[DegreeRule, ...]:
    rules = []
    for line, (role, pattern, factor, scale) in read_table(path, FILES["degrees.tsv"]):
        _choice(path, line, "role", role, ("mod", "dir", "fault"))
        rules.append(DegreeRule(role, _pattern(path, line, pattern), _number(path, line, "factor", factor, 0.3, 2.0),
                                1.0 if scale == "-" else _number(path, line, "scale", scale, 0.1, 3.0)))
    rules.sort(key=lambda rule: -len(rule.pattern))
    return tuple(rules)


def _load_dialect(path: Path) -> tuple[dict[str, str], tuple[tuple[str, str, bool], ...], frozenset[str]]:
    lemmas: dict[str, str] = {}
    rewrites: list[tuple[str, str, bool]] = []
    fillers: set[str] = set()
    for line, (kind, variant, standard, _region) in read_table(path, FILES["dialect.tsv"]):
        _choice(path, line, "kind", kind, DIALECT_KINDS)
        if kind == "lemma":
            lemmas[variant.lower()] = standard
        elif kind == "text":  # a final "$": only at the end of the line (よろ, not inside よろしく)
            at_end = variant.endswith("$")
            spelled = normalize(variant.rstrip("$")).text
            for form in dict.fromkeys((spelled, jaconv.hira2kata(spelled))):  # ﾓｳｲｯｶｲ too
                rewrites.append((form, normalize(standard).text, at_end))
        else:
            fillers.add(variant)
    rewrites.sort(key=lambda pair: -len(pair[0]))
    return lemmas, tuple(rewrites), frozenset(fillers)


def _load_text(path: Path, name: str) -> tuple[TextEntry, ...]:
    entries = []
    for line, (text, basic, third, fourth) in read_table(path, FILES[name]):
        if name == "idioms.tsv":
            kind, weight, note = "idiom", 2.0, third
        elif name == "expressions.tsv":
            kind, weight, note = _choice(path, line, "kind", third, EXPRESSION_KINDS), 2.0, fourth
        else:
            kind, weight, note = "event", _number(path, line, "weight", third, 0.5, 3.0), fourth
        entries.append(TextEntry(normalize(text).text, _basics(path, line, basic), weight, kind, note))
    return tuple(entries)


def _load_gait(path: Path) -> tuple[GaitRule, ...]:
    from actorsh.motion.params import PARAM_NAMES

    rules = []
    for line, (kind, pattern, param, sign) in read_table(path, FILES["gait.tsv"]):
        _choice(path, line, "kind", kind, GAIT_KINDS)
        if param != "-":
            _choice(path, line, "param", param, PARAM_NAMES)
        elif kind in ("phrase", "part"):
            raise _bad(path, line, "param がありません", "param is missing")
        _choice(path, line, "sign", sign, ("+", "-"))
        rules.append(GaitRule(kind, _pattern(path, line, pattern), None if param == "-" else param,
                              1 if sign == "+" else -1))
    rules.sort(key=lambda rule: -len(rule.pattern))
    return tuple(rules)


def _stamp(directory: Path) -> tuple[tuple[int, int], ...]:
    from actorsh.corpus.lexicon import file_stamps

    return file_stamps(directory, FILES)


@functools.lru_cache(maxsize=4)
def _load(directory: Path, _stamp: tuple[tuple[int, int], ...]) -> Tables:
    phrases, fixed = _load_phrases(directory / "phrases.tsv")
    dialect, rewrites, fillers = _load_dialect(directory / "dialect.tsv")
    expressions = _load_text(directory / "expressions.tsv", "expressions.tsv")
    return Tables(
        phrases=phrases, fixed=fixed, degrees=_load_degrees(directory / "degrees.tsv"),
        dialect=dialect, rewrites=rewrites, fillers=fillers,
        idioms=_load_text(directory / "idioms.tsv", "idioms.tsv"),
        expressions=tuple(e for e in expressions if e.kind not in ("kaomoji", "exclamation")),
        kaomoji=tuple(e for e in expressions if e.kind == "kaomoji"),
        exclamations={normalize(e.text).kana_text: e for e in expressions if e.kind == "exclamation"},
        events=_load_text(directory / "events.tsv", "events.tsv"),
        gait=_load_gait(directory / "gait.tsv"),
    )


_RECHECK_SECONDS = 1.0
_checked: dict[Path | None, tuple[float, Tables]] = {}


def load_tables(directory: Path | None = None) -> Tables:
    """The tables in ``directory`` (default: the shipped ``lexicon/``), cached until a file changes.

    The files' stamps are looked at again at most once a second (a parse asks many times).

    Raises
    ------
    DataError
        For a missing or unreadable file or a bad row (file and line named).
    """
    now = time.monotonic()
    recent = _checked.get(directory)
    if recent is not None and now - recent[0] < _RECHECK_SECONDS:
        return recent[1]
    folder = Path(directory if directory is not None else LEXICON_DIR).resolve()
    tables = _load(folder, _stamp(folder))
    _checked[directory] = (now, tables)
    return tables
