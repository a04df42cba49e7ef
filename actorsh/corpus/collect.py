"""The collection protocol for real people: the pure logic behind ``actorsh collect``.

Situation order per person (seeded, resuming after the last saved one), reading the answers
(basic emotion, emotion word), tuning the walk's parameters by keyboard steps, and making and
saving corpus rows. No terminal here: :mod:`actorsh.corpus.collect_tui` is the prompt_toolkit
loop around these functions.
"""

from __future__ import annotations

import functools
import hashlib
import re
import unicodedata
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Collection, Mapping

import jaconv
import numpy as np

from actorsh.atomic import write_text_atomic
from actorsh.bvh import format_bvh
from actorsh.corpus.lexicon import BASIC_EMOTIONS, BASIC_JA, Lexicon, Word
from actorsh.corpus.walks import Corpus, CorpusWalk, load_corpus, round_param, round_params
from actorsh.errors import UsageError
from actorsh.i18n import language, tr
from actorsh.motion import gait
from actorsh.motion.export import motion_to_document
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, PARAM_SPECS, SPEC_BY_NAME
from actorsh.paths import user_data_dir

STEPS_PER_RANGE = 20
BIG_STEPS_PER_RANGE = 5
VIEW_CYCLES = 4
VIEW_FPS = 60.0
_SUBJECT = re.compile(r"^[\w.-]{1,40}$")

# ---------------------------------------------------------------------------------------
# Paths and names


def check_subject(name: str) -> str:
    """A subject name as stored: NFKC, 1–40 letters, digits, ``_ . -`` (any script).

    Raises
    ------
    UsageError
        For an empty name or one with spaces or other symbols.
    """
    value = unicodedata.normalize("NFKC", name).strip()
    if not _SUBJECT.match(value):
        raise UsageError(
            f"被験者名 {name!r} は使えません（文字・数字・_ . - で 40 字まで）",
            f"subject name {name!r} is not usable (letters, digits, _ . -; up to 40)",
        )
    return value


def default_out(subject: str) -> Path:
    """``user_data_dir()/collect/<subject>.tsv``."""
    return user_data_dir() / "collect" / f"{subject}.tsv"


# ---------------------------------------------------------------------------------------
# Situations: order and resuming


def _stable_int(*parts: object) -> int:
    digest = hashlib.sha256("\0".join(str(p) for p in parts).encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big")


def situation_order(subject: str, lexicon: Lexicon, seed: int = 0) -> tuple[str, ...]:
    """The person's presentation order of the situation ids: random, fixed by name and seed."""
    ids = [situation.id for situation in lexicon.situations]
    rng = np.random.default_rng(_stable_int("order", seed, subject))
    return tuple(ids[i] for i in rng.permutation(len(ids)))


def next_situation(order: tuple[str, ...], done: Collection[str], skipped: Collection[str] = ()) -> str | None:
    """The first situation of ``order`` neither saved (``done``) nor skipped this session."""
    for ident in order:
        if ident not in done and ident not in skipped:
            return ident
    return None


def walk_seed(subject: str, situation: str) -> int:
    """Generator seed of a collected walk, fixed by person and situation."""
    return _stable_int("walk", subject, situation) % (2**31 - 1)


# ---------------------------------------------------------------------------------------
# Answers


def fold(text: str) -> str:
    """Comparison key: NFKC, trimmed, katakana → hiragana, lower case."""
    return jaconv.kata2hira(unicodedata.normalize("NFKC", text).strip()).lower()


_BASIC_ANSWERS: dict[str, str] = {}
for _number, _basic in enumerate(BASIC_EMOTIONS, start=1):
    _BASIC_ANSWERS[str(_number)] = _basic
    _BASIC_ANSWERS[_basic] = _basic
    _BASIC_ANSWERS[fold(BASIC_JA[_basic])] = _basic
for _alias, _basic in {
    "よろこび": "joy", "うれしい": "joy", "嬉しい": "joy", "happy": "joy", "happiness": "joy", "j": "joy",
    "かなしみ": "sad", "悲しい": "sad", "かなしい": "sad", "sadness": "sad", "unhappy": "sad",
    "いかり": "angry", "怒": "angry", "anger": "angry", "mad": "angry", "a": "angry",
    "きょうふ": "fear", "恐い": "fear", "怖い": "fear", "こわい": "fear", "afraid": "fear", "scared": "fear", "f": "fear",
}.items():
    _BASIC_ANSWERS[fold(_alias)] = _basic


def parse_basic(text: str) -> str | None:
    """The basic emotion an answer names: ``1``–``4``, 喜び/悲しみ/怒り/恐怖, joy/sad/…, or None."""
    return _BASIC_ANSWERS.get(fold(text))


def basic_name(basic: str) -> str:
    """The basic emotion's name in the current language."""
    return BASIC_JA[basic] if language() == "ja" else basic


def clean_word(text: str) -> str | None:
    """A typed emotion word as stored (NFKC, spaces collapsed), or None if empty/unusable."""
    value = " ".join(unicodedata.normalize("NFKC", text).split())
    if not value or len(value) > 40 or value.startswith("#"):
        return None
    return value


@functools.lru_cache(maxsize=4)
def _spellings(lexicon: Lexicon) -> dict[str, str]:
    table: dict[str, str] = {}
    for word in lexicon.words:
        table.setdefault(fold(word.headword), word.headword)
    for variant, headword in lexicon.aliases.items():
        table.setdefault(fold(variant), headword)
    for word in lexicon.words:
        table.setdefault(fold(word.reading), word.headword)
    return table


def match_word(text: str, lexicon: Lexicon) -> Word | None:
    """The lexicon word ``text`` spells: headword, alias or reading, kana- and width-folded."""
    headword = _spellings(lexicon).get(fold(text))
    return lexicon.word(headword) if headword is not None else None


# ---------------------------------------------------------------------------------------
# Tuning


@dataclass(frozen=True)
class Tuning:
    """The walk being tuned: current and starting parameters, and the selected one."""

    params: Mapping[str, float]
    start: Mapping[str, float]
    selected: int = 0

    @property
    def name(self) -> str:
        """The selected parameter's name."""
        return PARAM_NAMES[self.selected]


def start_tuning(word: Word | None) -> Tuning:
    """Start from the word's prototype (intensity 1) if it is a lexicon word, else neutral."""
    params = round_params(word.params(1.0) if word is not None else DEFAULTS)
    return Tuning(params, params, 0)


def select(tuning: Tuning, delta: int) -> Tuning:
    """Move the selection by ``delta`` parameters (wrapping around)."""
    return replace(tuning, selected=(tuning.selected + delta) % len(PARAM_NAMES))


def nudge(tuning: Tuning, steps: float, per_range: int = STEPS_PER_RANGE) -> Tuning:
    """Change the selected parameter by ``steps`` × range / ``per_range``, clipped and rounded."""
    spec = SPEC_BY_NAME[tuning.name]
    value = tuning.params[tuning.name] + steps * (spec.high - spec.low) / per_range
    params = dict(tuning.params)
    params[tuning.name] = round_param(min(max(value, spec.low), spec.high))
    return replace(tuning, params=params)


def reset(tuning: Tuning, everything: bool = False) -> Tuning:
    """Back to the starting walk: the selected parameter, or all of them."""
    if everything:
        return replace(tuning, params=dict(tuning.start))
    params = dict(tuning.params)
    params[tuning.name] = tuning.start[tuning.name]
    return replace(tuning, params=params)


ACTIONS: tuple[str, ...] = ("up", "down", "inc", "dec", "inc_big", "dec_big", "reset", "reset_all", "save", "skip", "quit")
KEYS: dict[str, tuple[str, ...]] = {
    "up": ("up", "k"), "down": ("down", "j"),
    "inc": ("right", "l", "+"), "dec": ("left", "h", "-"),
    "inc_big": ("]",), "dec_big": ("[",),
    "reset": ("r",), "reset_all": ("0",),
    "save": ("enter",), "skip": ("s",), "quit": ("q", "c-d", "c-c"),
}
"""prompt_toolkit key names of each action."""


def apply_action(tuning: Tuning, action: str) -> Tuning:
    """The tuning after an editing action (``save``/``skip``/``quit`` leave it unchanged)."""
    if action == "up":
        return select(tuning, -1)
    if action == "down":
        return select(tuning, 1)
    if action in ("inc", "dec"):
        return nudge(tuning, 1 if action == "inc" else -1)
    if action in ("inc_big", "dec_big"):
        return nudge(tuning, 1 if action == "inc_big" else -1, BIG_STEPS_PER_RANGE)
    if action in ("reset", "reset_all"):
        return reset(tuning, everything=action == "reset_all")
    return tuning


def format_tuning(tuning: Tuning) -> str:
    """The parameter list with the selected one marked, in the current language."""
    lines = []
    for index, spec in enumerate(PARAM_SPECS):
        mark = "▶" if index == tuning.selected else " "
        changed = "*" if tuning.params[spec.name] != tuning.start[spec.name] else " "
        meaning = spec.ja if language() == "ja" else spec.en
        lines.append(f"{mark} {spec.name:<16}{tuning.params[spec.name]:>9.4f}{changed} {spec.unit:<12} {meaning}")
    return "\n".join(lines)


def help_line() -> str:
    """One-line key help."""
    return tr(
        "↑↓ 選ぶ  ←→ 調整（[ ] で大きく）  r/0 元に戻す  Enter 保存  s 飛ばす  q 終了",
        "↑↓ choose  ←→ adjust ([ ] big)  r/0 reset  Enter save  s skip  q quit",
    )


# ---------------------------------------------------------------------------------------
# Rows and files


def next_id(corpus: Corpus) -> str:
    """The id after the largest ``m####`` in the corpus."""
    numbers = [int(walk.id[1:]) for walk in corpus.walks]
    return f"m{max(numbers, default=0) + 1:04d}"


def make_walk(
    corpus: Corpus, subject: str, situation_id: str, basic: str, word: str, tuning: Tuning, lexicon: Lexicon
) -> CorpusWalk:
    """The row a saved answer becomes (intensity = the situation's)."""
    situation = {s.id: s for s in lexicon.situations}[situation_id]
    return CorpusWalk(next_id(corpus), subject, situation_id, basic, word, situation.intensity,
                      walk_seed(subject, situation_id), round_params(tuning.params))


def add_walk(corpus: Corpus, walk: CorpusWalk) -> Corpus:
    """The corpus with ``walk`` appended."""
    return Corpus(corpus.walks + (walk,), corpus.comments)


def empty_corpus(subject: str) -> Corpus:
    """A new person's file: no walks yet."""
    return Corpus((), (f"actorsh collect: walks dialed by {subject} (same format as data/corpus.tsv).",))


def load_or_new(path: Path, subject: str, lexicon: Lexicon) -> Corpus:
    """The person's corpus file if it exists (validated), else an empty one."""
    if path.exists():
        return load_corpus(path, lexicon=lexicon, free_words=True)
    return empty_corpus(subject)


def done_situations(corpus: Corpus, subject: str) -> set[str]:
    """Situation ids this subject already saved."""
    return {walk.situation for walk in corpus.walks if walk.subject == subject}


def write_latest(path: Path, params: Mapping[str, float], seed: int) -> Path:
    """Generate the walk (4 cycles, 60 fps) and write it as BVH atomically."""
    motion = gait.generate(params, cycles=VIEW_CYCLES, fps=VIEW_FPS, seed=seed)
    return write_text_atomic(path, format_bvh(motion_to_document(motion)))
