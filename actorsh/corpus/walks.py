"""Walk corpora: the shipped 450-walk corpus and files collected from people.

A corpus file is UTF-8 TSV, one walk per row (schema in ``data/README.md`` and
``docs/corpus.md``): the walk's labels (subject, situation, basic emotion, emotion word,
intensity), the generator seed and every generator parameter with four decimals. A row is
enough to regenerate its walk exactly (:func:`walk_motion`); no derived features are stored.

:func:`load_corpus` validates every row and raises :class:`~actorsh.errors.DataError` naming
the file, the line and the problem; :func:`save_corpus` writes atomically.
Emotion cues measured on the regenerated walks are in :mod:`actorsh.corpus.cues`
(``docs/corpus.md`` §4).
"""

from __future__ import annotations

import functools
import hashlib
import math
import re
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np

from actorsh.atomic import write_text_atomic
from actorsh.errors import DataError, os_reason
from actorsh.motion import gait
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, SPEC_BY_NAME
from actorsh.paths import DATA_DIR
from actorsh.corpus.lexicon import BASIC_EMOTIONS, MAX_INTENSITY, Lexicon, load_lexicon

CORPUS_FILE = "corpus.tsv"
CORPUS_PATH = DATA_DIR / CORPUS_FILE
"""The shipped corpus, rebuilt by ``actorsh corpus build``."""

LABEL_COLUMNS: tuple[str, ...] = ("id", "subject", "situation", "basic", "word", "intensity", "seed")
COLUMNS: tuple[str, ...] = LABEL_COLUMNS + PARAM_NAMES
"""Header of a corpus file: labels, then one column per generator parameter."""
PARAM_DECIMALS = 4
"""Parameters are written with ``%.4f`` so that the file (and its hash) is stable."""
INTENSITY_DECIMALS = 2
MAX_SEED = 2**32 - 1

_ID = re.compile(r"^m\d{4,}$")
_FORBIDDEN = re.compile(r"[\t\r\n]")


@dataclass(frozen=True)
class CorpusWalk:
    """One walk of a corpus: its labels, generator seed and generator parameters.

    ``params`` holds every parameter of :data:`actorsh.motion.params.PARAM_NAMES`, already
    rounded to :data:`PARAM_DECIMALS` decimals (what the file stores is what was generated).
    """

    id: str
    subject: str
    situation: str
    basic: str
    word: str
    intensity: float
    seed: int
    params: dict[str, float] = field(hash=False)


@dataclass(frozen=True)
class Corpus:
    """An ordered collection of walks. Build one in code or with :func:`load_corpus`."""

    walks: tuple[CorpusWalk, ...]
    comments: tuple[str, ...] = field(default=(), compare=False)
    """Lines written above the header (without ``# ``); not part of the content hash."""

    def __len__(self) -> int:
        return len(self.walks)

    @functools.cached_property
    def by_id(self) -> dict[str, CorpusWalk]:
        """Walks keyed by id."""
        return {walk.id: walk for walk in self.walks}

    def content_hash(self) -> str:
        """SHA-256 (hex) of the canonical header and rows (comments excluded).

        Equal for a corpus built in code and the same corpus loaded from its file, so a
        model cache keyed by it is rebuilt exactly when a label or parameter changes.
        """
        return hashlib.sha256(format_rows(self.walks).encode("utf-8")).hexdigest()

    def param_matrix(self) -> np.ndarray:
        """Parameters of every walk, shape ``(N, P)`` in :data:`PARAM_NAMES` order."""
        return np.array([[walk.params[name] for name in PARAM_NAMES] for walk in self.walks]).reshape(-1, len(PARAM_NAMES))


# ---------------------------------------------------------------------------------------
# Canonical numbers and text


def round_param(value: float) -> float:
    """A parameter value as the file stores it (``%.4f`` round trip; ``-0.0`` becomes ``0.0``)."""
    return float(f"{value:.{PARAM_DECIMALS}f}") + 0.0


def round_params(params: Mapping[str, float]) -> dict[str, float]:
    """Every parameter rounded as the file stores it, in :data:`PARAM_NAMES` order."""
    return {name: round_param(params[name]) for name in PARAM_NAMES}


def format_row(walk: CorpusWalk) -> str:
    """One walk as a TSV line (without the newline)."""
    cells = [
        walk.id, walk.subject, walk.situation, walk.basic, walk.word,
        f"{walk.intensity:.{INTENSITY_DECIMALS}f}", str(int(walk.seed)),
    ]
    cells.extend(f"{walk.params[name]:.{PARAM_DECIMALS}f}" for name in PARAM_NAMES)
    return "\t".join(cells)


def format_rows(walks: Iterable[CorpusWalk]) -> str:
    """Header and rows, newline-terminated: the part of the file the content hash covers."""
    return "".join(line + "\n" for line in ["\t".join(COLUMNS), *(format_row(walk) for walk in walks)])


def format_corpus(corpus: Corpus) -> str:
    """The whole file text: ``# `` comment lines, header, rows."""
    head = "".join(f"# {line}\n" if line else "#\n" for line in corpus.comments)
    return head + format_rows(corpus.walks)


def save_corpus(corpus: Corpus, path: str | Path) -> Path:
    """Write ``corpus`` to ``path`` atomically (temporary file, fsync, rename).

    Raises
    ------
    OutputError
        When the file cannot be written.
    """
    return write_text_atomic(path, format_corpus(corpus))


# ---------------------------------------------------------------------------------------
# Reading and validating


def _error(path: Path, line: int | None, ja: str, en: str) -> DataError:
    if line is None:
        return DataError(f"{path}: {ja}", f"{path}: {en}")
    return DataError(f"{path} の {line} 行目: {ja}", f"{path}, line {line}: {en}")


def _number(path: Path, line: int, column: str, raw: str) -> float:
    try:
        value = float(raw)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise _error(path, line, f"{column} の値 {raw!r} は数値ではありません", f"{column} value {raw!r} is not a number")
    return value


def parse_row(
    path: Path, line: int, cells: Sequence[str], lexicon: Lexicon, *, free_words: bool = False,
    param_columns: Sequence[str] = PARAM_NAMES,
) -> CorpusWalk:
    """Check one data row and return its walk.

    Parameters
    ----------
    path, line
        Where the row comes from (for messages).
    cells
        The row's cells, already split on tabs and trimmed.
    lexicon
        Situations (and, unless ``free_words``, words) are checked against it.
    free_words
        Accept any emotion word (files collected from people); otherwise the word must be
        a lexicon headword.
    param_columns
        The file's parameter columns (a file written before a parameter existed lacks it;
        the walk then has that parameter's default).

    Raises
    ------
    DataError
        Naming the file, the line and the problem.
    """
    columns = LABEL_COLUMNS + tuple(param_columns)
    if len(cells) != len(columns):
        raise _error(path, line, f"列の数が {len(cells)} です（{len(columns)} 列のはず、タブ区切り）",
                     f"has {len(cells)} columns, expected {len(columns)} (tab-separated)")
    for name, cell in zip(columns, cells):
        if not cell:
            raise _error(path, line, f"{name} が空です", f"{name} is empty")
    ident, subject, situation, basic, word, raw_intensity, raw_seed = cells[: len(LABEL_COLUMNS)]
    if not _ID.match(ident):
        raise _error(path, line, f"id {ident!r} は m0001 のような形ではありません", f"id {ident!r} is not of the form m0001")
    for column, text in (("subject", subject), ("word", word)):
        if unicodedata.normalize("NFKC", text) != text:
            raise _error(path, line, f"{column} {text!r} が NFKC 正規化されていません",
                         f"{column} {text!r} is not NFKC-normalised")
    if situation not in {s.id for s in lexicon.situations}:
        raise _error(path, line, f"状況 {situation!r} は語彙の situations.tsv にありません",
                     f"situation {situation!r} is not in the lexicon's situations.tsv")
    if basic not in BASIC_EMOTIONS:
        raise _error(path, line, f"基本感情 {basic!r} は不明です（{', '.join(BASIC_EMOTIONS)} のいずれか）",
                     f"unknown basic emotion {basic!r} (expected one of {', '.join(BASIC_EMOTIONS)})")
    if not free_words:
        try:
            lexicon.word(word)
        except KeyError:
            raise _error(path, line, f"感情語 {word!r} は語彙の words.tsv の見出し語ではありません",
                         f"word {word!r} is not a headword of the lexicon's words.tsv") from None
    intensity = _number(path, line, "intensity", raw_intensity)
    if not 0.0 <= intensity <= MAX_INTENSITY:
        raise _error(path, line, f"intensity {raw_intensity} は 0〜{MAX_INTENSITY:g} の範囲外です",
                     f"intensity {raw_intensity} is outside 0..{MAX_INTENSITY:g}")
    if not raw_seed.isdigit() or int(raw_seed) > MAX_SEED:
        raise _error(path, line, f"seed {raw_seed!r} は 0〜{MAX_SEED} の整数ではありません",
                     f"seed {raw_seed!r} is not an integer in 0..{MAX_SEED}")
    params: dict[str, float] = {name: round_param(DEFAULTS[name]) for name in PARAM_NAMES}
    for name, raw in zip(param_columns, cells[len(LABEL_COLUMNS):]):
        spec = SPEC_BY_NAME[name]
        value = _number(path, line, name, raw)
        if not spec.low <= value <= spec.high:
            raise _error(path, line, f"{name}={raw} は範囲外です（{spec.low:g}〜{spec.high:g} {spec.unit}）",
                         f"{name}={raw} is out of range ({spec.low:g}..{spec.high:g} {spec.unit})")
        params[name] = round_param(value)
    return CorpusWalk(ident, subject, situation, basic, word, round(intensity, INTENSITY_DECIMALS), int(raw_seed), params)


def parse_corpus(text: str, path: Path, lexicon: Lexicon, *, free_words: bool = False) -> Corpus:
    """Parse and validate a whole corpus file's text (see :func:`load_corpus`)."""
    comments: list[str] = []
    walks: list[CorpusWalk] = []
    header_seen = False
    first_id: dict[str, int] = {}
    first_pair: dict[tuple[str, str], int] = {}
    param_columns: tuple[str, ...] = PARAM_NAMES
    for number, raw in enumerate(text.lstrip("\ufeff").splitlines(), start=1):
        if not raw.strip():
            continue
        if raw.lstrip().startswith("#"):
            if not header_seen:
                comments.append(raw.lstrip()[1:].removeprefix(" "))
            continue
        cells = tuple(cell.strip() for cell in raw.split("\t"))
        if not header_seen:
            param_columns = cells[len(LABEL_COLUMNS):]
            # A file written before a parameter existed lacks its column (the walk gets its default).
            known = [name for name in PARAM_NAMES if name in param_columns]
            if cells[: len(LABEL_COLUMNS)] != LABEL_COLUMNS or list(param_columns) != known or not known:
                raise _error(path, number, f"見出し行は {' / '.join(COLUMNS)} のはずですが {' / '.join(cells)} です",
                             f"header must be {', '.join(COLUMNS)}, found {', '.join(cells)}")
            header_seen = True
            continue
        walk = parse_row(path, number, cells, lexicon, free_words=free_words, param_columns=param_columns)
        if walk.id in first_id:
            raise _error(path, number, f"id {walk.id} が重複しています（{first_id[walk.id]} 行目と同じ）",
                         f"duplicate id {walk.id} (same as line {first_id[walk.id]})")
        pair = (walk.subject, walk.situation)
        if pair in first_pair:
            raise _error(path, number,
                         f"被験者 {walk.subject} の状況 {walk.situation} が二度あります（{first_pair[pair]} 行目）",
                         f"subject {walk.subject} has situation {walk.situation} twice (see line {first_pair[pair]})")
        first_id[walk.id] = number
        first_pair[pair] = number
        walks.append(walk)
    if not header_seen:
        raise _error(path, None, "見出し行がありません", "has no header row")
    return Corpus(tuple(walks), tuple(comments))


def load_corpus(path: str | Path | None = None, *, lexicon: Lexicon | None = None, free_words: bool = False) -> Corpus:
    """Load and validate a corpus file (default: the shipped ``data/corpus.tsv``).

    Parameters
    ----------
    path
        The file; ``None`` for the shipped corpus.
    lexicon
        Checked against (default: the shipped lexicon).
    free_words
        Accept emotion words outside the lexicon (files from ``actorsh collect``).

    Raises
    ------
    DataError
        For a missing, unreadable or non-UTF-8 file, a bad header or any bad row; the
        message names the file, the line and the problem.
    """
    target = Path(path) if path is not None else CORPUS_PATH
    try:
        data = target.read_bytes()
    except FileNotFoundError:
        raise _error(target, None, "ファイルがありません（actorsh corpus build で作れます）",
                     "file is missing (actorsh corpus build makes it)") from None
    except OSError as exc:
        raise _error(target, None, f"読み込めません（{os_reason(exc)}）", f"cannot be read ({os_reason(exc)})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise _error(target, line, "UTF-8 として読めません", "is not valid UTF-8") from None
    return parse_corpus(text, target, lexicon if lexicon is not None else load_lexicon(), free_words=free_words)


# ---------------------------------------------------------------------------------------
# Regenerating walks and measuring their cues


def walk_motion(walk: CorpusWalk, cycles: int = 2, fps: float = 30.0) -> gait.Motion:
    """Regenerate a corpus walk from its row (parameters and seed)."""
    return gait.generate(walk.params, cycles=cycles, fps=fps, seed=walk.seed)
