"""The collection protocol for real people at the terminal (``actorsh collect``).

For each situation (in a seeded order per person, resuming after the last saved one) the
person picks a basic emotion, types an emotion word, then tunes the walk from the keyboard:

====================  ==============================================
↑ ↓ (k j)             choose a parameter
→ ← (l h, + -)        nudge it up / down by 1/20 of its range
] [                   nudge by 1/5 of its range
r / 0                 reset this parameter / all to the starting walk
Enter                 save the walk and go to the next situation
s                     skip this situation (it comes back next run)
q, Ctrl-D, Ctrl-C     quit; everything saved so far stays saved
====================  ==============================================

Every change rewrites the walk as BVH to ``latest.bvh`` (atomically) so a viewer can watch it.
Enter rewrites the person's corpus file atomically (same format as ``corpus.tsv``).

The logic — situation order, parsing answers, nudging, making and saving rows — is pure
functions at the top of this module; :func:`run_session` is the thin prompt_toolkit loop.
"""

from __future__ import annotations

import functools
import hashlib
import re
import unicodedata
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Collection, Mapping

import jaconv
import numpy as np

from actorsh.atomic import write_text_atomic
from actorsh.bvh import format_bvh
from actorsh.corpus import Corpus, CorpusWalk, load_corpus, round_param, round_params, save_corpus
from actorsh.errors import ActorshError, UsageError
from actorsh.i18n import language, tr
from actorsh.motion import gait
from actorsh.motion.export import motion_to_document
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, PARAM_SPECS, SPEC_BY_NAME
from actorsh.paths import user_data_dir
from actorsh.vocab import BASIC_EMOTIONS, BASIC_JA, Lexicon, Word

if TYPE_CHECKING:
    from prompt_toolkit import PromptSession
    from prompt_toolkit.input import Input
    from prompt_toolkit.key_binding import KeyBindings
    from prompt_toolkit.output import Output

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
    return Corpus((), (f"actorsh collect: walks dialed by {subject} (same format as actorsh/data/corpus.tsv).",))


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


# ---------------------------------------------------------------------------------------
# The loop


@dataclass
class SessionResult:
    """What a session did."""

    saved: list[str]
    skipped: list[str]
    finished: bool
    """True when every situation has been saved."""


class _Quit(Exception):
    pass


def _key_bindings(state: dict[str, Any], on_change: Callable[[], None]) -> "KeyBindings":
    from prompt_toolkit.key_binding import KeyBindings
    from prompt_toolkit.keys import Keys

    bindings = KeyBindings()

    @bindings.add(Keys.Any)
    def _ignore(event: Any) -> None:
        """Other keys do nothing (nothing is typed here)."""

    def bind(action: str, key: str) -> None:
        @bindings.add(key)
        def _handler(event: Any) -> None:
            if action in ("save", "skip", "quit"):
                event.app.exit(result=action)
                return
            before = state["tuning"]
            state["tuning"] = apply_action(before, action)
            if state["tuning"].params != before.params:
                on_change()

    for action, keys in KEYS.items():
        for key in keys:
            bind(action, key)
    return bindings


def run_session(
    subject: str,
    out_path: Path,
    bvh_path: Path,
    lexicon: Lexicon,
    *,
    seed: int = 0,
    input: "Input | None" = None,
    output: "Output | None" = None,
    echo: Callable[[str], None] | None = None,
) -> SessionResult:
    """Run the interactive protocol until the person quits or every situation is saved.

    Parameters
    ----------
    subject
        The person's name (checked with :func:`check_subject`).
    out_path
        Their corpus file (created on the first save; resumed when it exists).
    bvh_path
        Where the walk being tuned is written after every change.
    lexicon
        Situations to present and words to start from.
    seed
        Seed of the presentation order (with the name).
    input, output
        prompt_toolkit input and output (tests pass a pipe input and ``DummyOutput``).
    echo
        Where messages go (default: printed on ``output``).
    """
    from prompt_toolkit import PromptSession, print_formatted_text

    name = check_subject(subject)
    session: PromptSession[str] = PromptSession(input=input, output=output)
    # A second session for the tuning screen: its key bindings must not leak into the line
    # prompts (prompt() remembers its arguments), and its screen is erased after each walk.
    tune_session: PromptSession[str] = PromptSession(input=input, output=output, erase_when_done=True)
    say = echo if echo is not None else (lambda text: print_formatted_text(text, output=session.output))
    corpus = load_or_new(out_path, name, lexicon)
    order = situation_order(name, lexicon, seed)
    situations = {s.id: s for s in lexicon.situations}
    result = SessionResult([], [], False)
    say(tr(f"{name} さんの記録: {out_path}", f"{name}'s file: {out_path}"))
    say(tr(f"調整中の歩行は {bvh_path} に書き出します（ビューアで開いてください）",
           f"the walk being tuned is written to {bvh_path} (open it in a viewer)"))
    try:
        while True:
            done = done_situations(corpus, name)
            current = next_situation(order, done, result.skipped)
            if current is None:
                result.finished = len(done) == len(order)
                say(tr("すべての状況が終わりました。ありがとうございました。", "all situations are done. Thank you.")
                    if result.finished else tr("飛ばした状況だけが残っています（次回また出ます）。",
                                               "only skipped situations are left (they come back next time)."))
                break
            situation = situations[current]
            say("")
            say(tr(f"[{len(done) + 1}/{len(order)}] 状況 {current}: {situation.text}",
                   f"[{len(done) + 1}/{len(order)}] situation {current}: {situation.text}"))
            say(tr("この状況で歩く姿を思い浮かべてください。", "picture yourself walking in this situation."))
            basic = _ask_basic(session, say)
            if basic == "skip":
                result.skipped.append(current)
                continue
            word_text, word = _ask_word(session, say, lexicon)
            tuning = start_tuning(word)
            action, tuning = _tune(tune_session, tuning, bvh_path, walk_seed(name, current),
                                   header=tr(f"状況 {current} ／ {basic_name(basic)} ／ 「{word_text}」",
                                             f"situation {current} / {basic_name(basic)} / '{word_text}'"))
            if action == "skip":
                result.skipped.append(current)
                continue
            walk = make_walk(corpus, name, current, basic, word.headword if word else word_text, tuning, lexicon)
            corpus = add_walk(corpus, walk)
            save_corpus(corpus, out_path)
            result.saved.append(walk.id)
            say(tr(f"保存しました（{walk.id}、{out_path}）", f"saved ({walk.id}, {out_path})"))
    except (_Quit, KeyboardInterrupt, EOFError):
        say(tr(f"終了します。保存済み: {len(done_situations(corpus, name))} 件（次回はここから再開します）",
               f"quitting. Saved so far: {len(done_situations(corpus, name))} (the next run resumes here)"))
    return result


def _ask_basic(session: "PromptSession[str]", say: Callable[[str], None]) -> str:
    """Ask until a basic emotion, ``skip`` or quit (raises :class:`_Quit`)."""
    choices = "  ".join(f"{i}={basic_name(b)}" for i, b in enumerate(BASIC_EMOTIONS, start=1))
    while True:
        answer = session.prompt(tr(f"基本感情は？ {choices}（s=飛ばす q=終了）> ",
                                   f"basic emotion? {choices} (s=skip q=quit)> "))
        key = fold(answer)
        if key in ("q", "quit", "exit", "終了"):
            raise _Quit
        if key in ("s", "skip", "飛ばす"):
            return "skip"
        basic = parse_basic(answer)
        if basic is not None:
            say(tr(f"→ {basic_name(basic)}", f"→ {basic}"))
            return basic
        say(tr("1〜4 か 喜び・悲しみ・怒り・恐怖 で答えてください。", "answer 1–4 or joy, sad, angry, fear."))


def _ask_word(session: "PromptSession[str]", say: Callable[[str], None], lexicon: Lexicon) -> tuple[str, Word | None]:
    """Ask for the emotion word; show it back with where the walk starts from."""
    while True:
        text = clean_word(session.prompt(tr("その歩き方を表す感情語は？> ", "an emotion word for that walk?> ")))
        if text is None:
            say(tr("感情語を入力してください（40 字まで）。", "type an emotion word (up to 40 characters)."))
            continue
        word = match_word(text, lexicon)
        if word is not None:
            say(tr(f"「{text}」: 語彙の「{word.headword}」の歩き方から始めます。",
                   f"'{text}': starting from the lexicon walk of '{word.headword}'."))
        else:
            say(tr(f"「{text}」: 語彙にない語です。ふつうの歩き方から始めます。",
                   f"'{text}': not in the lexicon; starting from a neutral walk."))
        return text, word


def _tune(session: "PromptSession[str]", tuning: Tuning, bvh_path: Path, seed: int, header: str) -> tuple[str, Tuning]:
    """The key-driven tuning screen; returns (``save`` | ``skip``, final tuning)."""
    state = {"tuning": tuning, "status": ""}

    def write() -> None:
        try:
            write_latest(bvh_path, state["tuning"].params, seed)
            state["status"] = ""
        except ActorshError as exc:
            state["status"] = exc.message

    write()

    def message() -> str:
        status = f"\n{state['status']}" if state["status"] else ""
        return f"{header}\n{format_tuning(state['tuning'])}\n{help_line()}\nBVH: {bvh_path}{status}\n> "

    action = session.prompt(message, key_bindings=_key_bindings(state, write))
    if action == "quit":
        raise _Quit
    return action, state["tuning"]
