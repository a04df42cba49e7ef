"""The shipped emotion lexicon: 220 emotion words, 60 situations and their aliases.

The data lives in ``lexicon/`` (schema in ``lexicon/README.md`` and
``docs/lexicon.md``); this module reads and validates it. Every damaged row raises
:class:`~actorsh.errors.DataError` naming the file, the line and the problem, so a person
editing the files by hand is told exactly what to fix.

Each :class:`Word` carries a *prototype*: the walk-generator parameters
(:mod:`actorsh.motion.params`) that differ from the defaults when the word is acted at full
intensity. :meth:`Word.params` scales that offset for weaker or stronger renditions.
"""

from __future__ import annotations

import functools
import hashlib
import math
import re
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Callable, Iterable, Iterator, Mapping

from actorsh.errors import DataError, UsageError, os_reason
from actorsh.motion.params import DEFAULTS, SPEC_BY_NAME
from actorsh.paths import LEXICON_DIR

BASIC_EMOTIONS: tuple[str, ...] = ("joy", "sad", "angry", "fear")
"""The paper's four basic emotions, in the paper's order."""
BASIC_JA: dict[str, str] = {"joy": "喜び", "sad": "悲しみ", "angry": "怒り", "fear": "恐怖"}
"""Japanese names of the basic emotions, as presented to the subjects."""
KINDS: tuple[str, ...] = ("mimetic", "adjective", "verb", "phrase", "noun")
"""Word kinds: 擬態語, 形容詞, 動詞, 句, 名詞・形状詞."""
ALIAS_TYPES: tuple[str, ...] = ("spelling", "inflection", "synonym")
"""Kinds of alias row."""

WORDS_FILE = "words.tsv"
SITUATIONS_FILE = "situations.tsv"
ALIASES_FILE = "aliases.tsv"
FILES: tuple[str, ...] = (WORDS_FILE, SITUATIONS_FILE, ALIASES_FILE)

WORD_COLUMNS: tuple[str, ...] = ("headword", "reading", "basic", "kind", "gloss", "prototype", "source")
SITUATION_COLUMNS: tuple[str, ...] = ("id", "basic", "intensity", "text")
ALIAS_COLUMNS: tuple[str, ...] = ("variant", "headword", "type")

MAX_INTENSITY = 1.5
"""Largest intensity :meth:`Word.params` accepts (exaggerated beyond the acted prototype)."""
SITUATION_INTENSITY_RANGE: tuple[float, float] = (0.3, 1.0)

_HIRAGANA = re.compile(r"^[\u3041-\u3096\u309d\u309e\u30fc]+$")
_SITUATION_ID = re.compile(r"^s\d{2,}$")


@dataclass(frozen=True)
class Word:
    """One emotion word with the walk it stands for.

    ``prototype`` holds generator overrides at intensity 1.0 (only parameters that differ
    from :data:`actorsh.motion.params.DEFAULTS`).
    """

    headword: str
    reading: str
    basic: str
    kind: str
    gloss: str
    prototype: Mapping[str, float] = field(hash=False)
    source: str

    def params(self, intensity: float = 1.0) -> dict[str, float]:
        """Every generator parameter for this word at ``intensity``.

        ``defaults + intensity · (prototype − defaults)``, each clipped to its range.
        ``intensity`` 0 is the neutral walk, 1 the acted prototype, up to 1.5 exaggerated.

        Raises
        ------
        UsageError
            If ``intensity`` is not a finite number in [0, 1.5].
        """
        level = float(intensity)
        if not math.isfinite(level) or not 0.0 <= level <= MAX_INTENSITY:
            raise UsageError(
                f"強さ {intensity} は範囲外です（0〜{MAX_INTENSITY:g}）",
                f"intensity {intensity} is out of range (0..{MAX_INTENSITY:g})",
            )
        result: dict[str, float] = {}
        for name, default in DEFAULTS.items():
            spec = SPEC_BY_NAME[name]
            value = default + level * (self.prototype.get(name, default) - default)
            result[name] = min(max(value, spec.low), spec.high)
        return result


@dataclass(frozen=True)
class Situation:
    """One presented situation (paper §2.1, step 1): a moment in which someone walks."""

    id: str
    basic: str
    intensity: float
    text: str


@dataclass(frozen=True)
class Lexicon:
    """The loaded lexicon. Build it with :func:`load_lexicon`."""

    words: tuple[Word, ...]
    situations: tuple[Situation, ...]
    aliases: Mapping[str, str] = field(hash=False)
    """variant → headword."""
    _hash: str = field(default="", repr=False, compare=False)

    @functools.cached_property
    def _by_headword(self) -> dict[str, Word]:
        return {word.headword: word for word in self.words}

    def word(self, headword: str) -> Word:
        """The word with this exact headword; ``KeyError`` if there is none."""
        return self._by_headword[headword]

    def words_of(self, basic: str) -> tuple[Word, ...]:
        """The words of one basic emotion, in file order; ``KeyError`` for an unknown emotion."""
        if basic not in BASIC_EMOTIONS:
            raise KeyError(basic)
        return tuple(word for word in self.words if word.basic == basic)

    def content_hash(self) -> str:
        """SHA-256 (hex) over the bytes of the three files, for keying model caches.

        A lexicon built in code (not by :func:`load_lexicon`) hashes its contents instead.
        """
        if self._hash:
            return self._hash
        text = repr((self.words, self.situations, sorted(dict(self.aliases).items())))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()


# ---------------------------------------------------------------------------------------
# Reading rows


@dataclass(frozen=True)
class _Row:
    path: Path
    line: int
    cells: tuple[str, ...]


def _error(path: Path, line: int | None, ja: str, en: str) -> DataError:
    """A :class:`DataError` prefixed with the file (and line)."""
    if line is None:
        return DataError(f"{path}: {ja}", f"{path}: {en}")
    return DataError(f"{path} の {line} 行目: {ja}", f"{path}, line {line}: {en}")


def _read_bytes(path: Path) -> bytes:
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise _error(path, None, "ファイルがありません", "file is missing") from None
    except OSError as exc:
        raise _error(path, None, f"読み込めません（{os_reason(exc)}）", f"cannot be read ({os_reason(exc)})") from None


def _rows(path: Path, data: bytes, columns: tuple[str, ...]) -> Iterator[_Row]:
    """Data rows of a TSV file after checking its header; blank and ``#`` lines skipped."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise _error(path, line, "UTF-8 として読めません", "is not valid UTF-8") from None
    header_seen = False
    for number, raw in enumerate(text.lstrip("\ufeff").splitlines(), start=1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        cells = tuple(cell.strip() for cell in raw.split("\t"))
        if not header_seen:
            if cells != columns:
                raise _error(
                    path, number,
                    f"見出し行は {' / '.join(columns)} のはずですが {' / '.join(cells)} です",
                    f"header must be {', '.join(columns)}, found {', '.join(cells)}",
                )
            header_seen = True
            continue
        if len(cells) != len(columns):
            raise _error(
                path, number,
                f"列の数が {len(cells)} です（{len(columns)} 列のはず、タブ区切り）",
                f"has {len(cells)} columns, expected {len(columns)} (tab-separated)",
            )
        for name, cell in zip(columns, cells):
            if not cell:
                raise _error(path, number, f"{name} が空です", f"{name} is empty")
        yield _Row(path, number, cells)
    if not header_seen:
        raise _error(path, None, "見出し行がありません", "has no header row")


def read_table(path: Path, columns: tuple[str, ...]) -> list[tuple[int, tuple[str, ...]]]:
    """``(line, cells)`` of every data row of a lexicon TSV file, checked like the files above.

    For the NLU's own tables in ``lexicon/`` (``actorsh.nlu.tables``): same header, comment and
    empty-cell rules, same :class:`DataError` messages.
    """
    return [(row.line, row.cells) for row in _rows(path, _read_bytes(path), columns)]


def table_error(path: Path, line: int | None, ja: str, en: str) -> DataError:
    """A :class:`DataError` naming ``path`` and ``line`` (for rows :func:`read_table` returned)."""
    return _error(path, line, ja, en)


# ---------------------------------------------------------------------------------------
# Parsing cells


def _check_basic(row: _Row, value: str) -> str:
    if value not in BASIC_EMOTIONS:
        raise _error(
            row.path, row.line,
            f"基本感情 {value!r} は不明です（{', '.join(BASIC_EMOTIONS)} のいずれか）",
            f"unknown basic emotion {value!r} (expected one of {', '.join(BASIC_EMOTIONS)})",
        )
    return value


def _check_text(row: _Row, column: str, value: str) -> str:
    if unicodedata.normalize("NFKC", value) != value:
        raise _error(
            row.path, row.line,
            f"{column} {value!r} に半角カナなど正規化されていない文字があります",
            f"{column} {value!r} is not NFKC-normalised (half-width kana or similar)",
        )
    return value


def _parse_prototype(row: _Row, text: str) -> Mapping[str, float]:
    """``name=value;name=value`` → checked overrides."""
    proto: dict[str, float] = {}
    for item in text.split(";"):
        item = item.strip()
        if not item:
            continue
        name, sep, raw = item.partition("=")
        name = name.strip()
        if not sep:
            raise _error(row.path, row.line, f"prototype の {item!r} は 名前=値 の形ではありません",
                         f"prototype item {item!r} is not NAME=VALUE")
        spec = SPEC_BY_NAME.get(name)
        if spec is None:
            raise _error(row.path, row.line, f"prototype のパラメータ {name!r} はありません",
                         f"prototype names unknown parameter {name!r}")
        if name in proto:
            raise _error(row.path, row.line, f"prototype に {name} が二度あります",
                         f"prototype sets {name} twice")
        try:
            value = float(raw)
        except ValueError:
            raise _error(row.path, row.line, f"prototype の {name} の値 {raw!r} は数値ではありません",
                         f"prototype value {raw!r} of {name} is not a number") from None
        if not math.isfinite(value) or not spec.low <= value <= spec.high:
            raise _error(
                row.path, row.line,
                f"prototype の {name}={raw} は範囲外です（{spec.low:g}〜{spec.high:g} {spec.unit}）",
                f"prototype {name}={raw} is out of range ({spec.low:g}..{spec.high:g} {spec.unit})",
            )
        proto[name] = value
    if not proto:
        raise _error(row.path, row.line, "prototype にパラメータがありません", "prototype sets no parameter")
    return MappingProxyType(proto)


def _to_hiragana(text: str) -> str:
    """Katakana → hiragana (for comparing spellings of one word)."""
    return "".join(chr(ord(ch) - 0x60) if "\u30a1" <= ch <= "\u30f6" else ch for ch in text)


def _parse_word(row: _Row) -> Word:
    headword, reading, basic, kind, gloss, prototype, source = row.cells
    _check_text(row, "headword", headword)
    if not _HIRAGANA.match(reading):
        raise _error(row.path, row.line, f"読み {reading!r} がひらがなではありません",
                     f"reading {reading!r} is not hiragana")
    if kind not in KINDS:
        raise _error(row.path, row.line, f"種類 {kind!r} は不明です（{', '.join(KINDS)} のいずれか）",
                     f"unknown kind {kind!r} (expected one of {', '.join(KINDS)})")
    return Word(headword, reading, _check_basic(row, basic), kind, gloss,
                _parse_prototype(row, prototype), source)


def _parse_situation(row: _Row) -> Situation:
    ident, basic, raw_intensity, text = row.cells
    if not _SITUATION_ID.match(ident):
        raise _error(row.path, row.line, f"id {ident!r} は s01 のような形ではありません",
                     f"id {ident!r} is not of the form s01")
    low, high = SITUATION_INTENSITY_RANGE
    try:
        intensity = float(raw_intensity)
    except ValueError:
        intensity = math.nan
    if not low <= intensity <= high:
        raise _error(row.path, row.line, f"強さ {raw_intensity!r} は {low:g}〜{high:g} の数値ではありません",
                     f"intensity {raw_intensity!r} is not a number in {low:g}..{high:g}")
    return Situation(ident, _check_basic(row, basic), intensity, _check_text(row, "text", text))


# ---------------------------------------------------------------------------------------
# Whole files


def _unique(rows: list[_Row], key: Callable[[_Row], str], what_ja: str, what_en: str) -> None:
    """Raise on the first row whose key repeats an earlier row's."""
    first: dict[str, int] = {}
    for row in rows:
        value = key(row)
        if value in first:
            raise _error(row.path, row.line,
                         f"{what_ja} {value!r} が重複しています（{first[value]} 行目と同じ）",
                         f"duplicate {what_en} {value!r} (same as line {first[value]})")
        first[value] = row.line


def _load_words(path: Path, data: bytes) -> tuple[Word, ...]:
    rows = list(_rows(path, data, WORD_COLUMNS))
    words = tuple(_parse_word(row) for row in rows)
    _unique(rows, lambda row: row.cells[0], "見出し語", "headword")
    _unique(rows, lambda row: _to_hiragana(row.cells[0]), "（かな表記を揃えた）見出し語",
            "headword (after kana normalisation)")
    return words


def _load_situations(path: Path, data: bytes) -> tuple[Situation, ...]:
    rows = list(_rows(path, data, SITUATION_COLUMNS))
    situations = tuple(_parse_situation(row) for row in rows)
    _unique(rows, lambda row: row.cells[0], "id", "id")
    return situations


def _load_aliases(path: Path, data: bytes, headwords: set[str]) -> Mapping[str, str]:
    aliases: dict[str, str] = {}
    lines: dict[str, int] = {}
    for row in _rows(path, data, ALIAS_COLUMNS):
        variant, headword, kind = row.cells
        _check_text(row, "variant", variant)
        if kind not in ALIAS_TYPES:
            raise _error(row.path, row.line, f"種類 {kind!r} は不明です（{', '.join(ALIAS_TYPES)} のいずれか）",
                         f"unknown alias type {kind!r} (expected one of {', '.join(ALIAS_TYPES)})")
        if headword not in headwords:
            raise _error(row.path, row.line, f"見出し語 {headword!r} は {WORDS_FILE} にありません",
                         f"headword {headword!r} is not in {WORDS_FILE}")
        if variant in headwords:
            raise _error(row.path, row.line, f"異表記 {variant!r} はそれ自体が見出し語です",
                         f"variant {variant!r} is itself a headword")
        if variant in aliases:
            raise _error(row.path, row.line,
                         f"異表記 {variant!r} が重複しています（{lines[variant]} 行目と同じ）",
                         f"duplicate variant {variant!r} (same as line {lines[variant]})")
        aliases[variant] = headword
        lines[variant] = row.line
    return MappingProxyType(aliases)


def file_stamps(directory: Path, names: Iterable[str]) -> tuple[tuple[int, int], ...]:
    """(mtime, size) of each file, so a cache notices edits; (-1, -1) for a missing file."""
    stamps = []
    for name in names:
        try:
            stat = (directory / name).stat()
            stamps.append((stat.st_mtime_ns, stat.st_size))
        except OSError:
            stamps.append((-1, -1))
    return tuple(stamps)


def _file_stamp(directory: Path) -> tuple[tuple[int, int], ...]:
    return file_stamps(directory, FILES)


@functools.lru_cache(maxsize=16)
def _load_cached(directory: Path, _stamp: tuple[tuple[int, int], ...]) -> Lexicon:
    blobs = {name: _read_bytes(directory / name) for name in FILES}
    words = _load_words(directory / WORDS_FILE, blobs[WORDS_FILE])
    situations = _load_situations(directory / SITUATIONS_FILE, blobs[SITUATIONS_FILE])
    aliases = _load_aliases(directory / ALIASES_FILE, blobs[ALIASES_FILE], {w.headword for w in words})
    digest = hashlib.sha256()
    for name in FILES:
        digest.update(name.encode("utf-8") + b"\0" + len(blobs[name]).to_bytes(8, "big") + blobs[name])
    return Lexicon(words, situations, aliases, digest.hexdigest())


def load_lexicon(directory: Path | None = None) -> Lexicon:
    """Load and validate the lexicon in ``directory`` (default: the shipped one).

    Results are cached per resolved directory and refreshed when a file changes.

    Raises
    ------
    DataError
        For a missing or unreadable file, or any bad row (the message names file and line).
    """
    folder = Path(directory if directory is not None else LEXICON_DIR).resolve()
    return _load_cached(folder, _file_stamp(folder))
