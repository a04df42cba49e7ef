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
functions in :mod:`actorsh.corpus.collect`; :func:`run_session` is the thin prompt_toolkit loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

from actorsh.corpus.collect import (
    KEYS,
    Tuning,
    add_walk,
    apply_action,
    basic_name,
    check_subject,
    clean_word,
    done_situations,
    fold,
    format_tuning,
    help_line,
    load_or_new,
    make_walk,
    match_word,
    next_situation,
    parse_basic,
    situation_order,
    start_tuning,
    walk_seed,
    write_latest,
)
from actorsh.corpus.lexicon import BASIC_EMOTIONS, Lexicon, Word
from actorsh.corpus.walks import save_corpus
from actorsh.errors import ActorshError
from actorsh.i18n import tr

if TYPE_CHECKING:
    from prompt_toolkit import PromptSession
    from prompt_toolkit.input import Input
    from prompt_toolkit.key_binding import KeyBindings
    from prompt_toolkit.output import Output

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
