"""The interactive shell: a prompt_toolkit prompt around :class:`actorsh.shell.stage.Shell`.

Japanese prompt, persistent history in the person's data folder, completion of emotion
words (also by reading: とぼ → とぼとぼ, ふあん → 不安) and of the feedback phrases, a bottom
toolbar with the current walk (word, basic emotion, 18 / 72 / leaf position, turn), Ctrl-C
clears the line, Ctrl-D quits. What the shell prints goes through a rich ``Console``
(stderr with ``--pipe``, so that stdout carries BVH only).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

from actorsh.i18n import tr
from actorsh.shell.render import basic_name, print_turn, toolbar_text, welcome_text

PHRASES: tuple[tuple[str, str, str], ...] = (
    ("全然違う", "ぜんぜんちがう", "18"),
    ("ちょっと違う", "ちょっとちがう", "72"),
    ("惜しい", "おしい", "leaf"),
    ("決定", "けってい", "accept"),
    ("戻して", "もどして", "undo"),
    ("もう一回", "もういっかい", "replay"),
    ("ヘルプ", "へるぷ", "help"),
    ("終わり", "おわり", "quit"),
)
"""Instructions offered by completion: text, reading, what it does."""

_BREAKS = " \u3000、。,.!?！？"


@dataclass(frozen=True)
class Suggestion:
    """One completion: the text to insert and what to show beside it."""

    text: str
    meta: str


def _hiragana(text: str) -> str:
    return "".join(chr(ord(c) - 0x60) if "\u30a1" <= c <= "\u30f6" else c for c in text)


class WordIndex:
    """Emotion words and instructions searchable by prefix of spelling or reading.

    Parameters
    ----------
    entries
        ``(text, reading, meta)`` triples.
    """

    def __init__(self, entries: Iterable[tuple[str, str, str]]) -> None:
        seen: dict[str, tuple[str, str, str]] = {}
        for text, reading, meta in entries:
            if text and text not in seen:
                seen[text] = (text, _hiragana(reading or ""), meta)
        self.entries = tuple(seen.values())

    @classmethod
    def from_lexicon(cls, lexicon: Any, learned: dict[str, str] | None = None) -> "WordIndex":
        """Headwords (with readings and basic emotion), aliases, learned words, phrases."""
        rows: list[tuple[str, str, str]] = []
        for word in lexicon.words:
            rows.append((word.headword, word.reading, f"{word.reading} · {basic_name(word.basic)}"))
        by_head = {w.headword: w for w in lexicon.words}
        for variant, head in dict(lexicon.aliases).items():
            word = by_head.get(head)
            if word is not None:
                rows.append((variant, _hiragana(variant), f"→ {head} · {basic_name(word.basic)}"))
        for word, basic in (learned or {}).items():
            rows.append((word, _hiragana(word), tr(f"覚えた言葉 · {basic_name(basic)}", f"learned · {basic_name(basic)}")))
        for text, reading, what in PHRASES:
            rows.append((text, reading, tr(f"指示 · {what}", f"instruction · {what}")))
        return cls(rows)

    def suggest(self, fragment: str, limit: int = 30) -> list[Suggestion]:
        """Entries whose spelling or reading starts with ``fragment`` (kana folded to hiragana)."""
        key = _hiragana(fragment.strip())
        if not key:
            return []
        spelled, by_reading = [], []
        for text, reading, meta in self.entries:
            if _hiragana(text).startswith(key):
                if text != fragment:
                    spelled.append(Suggestion(text, meta))
            elif reading.startswith(key):
                by_reading.append(Suggestion(text, meta))
        return (spelled + by_reading)[:limit]


def current_fragment(text_before_cursor: str) -> str:
    """The word being typed: what follows the last space or punctuation."""
    for index in range(len(text_before_cursor) - 1, -1, -1):
        if text_before_cursor[index] in _BREAKS:
            return text_before_cursor[index + 1:]
    return text_before_cursor


def make_completer(index: WordIndex | Callable[[], WordIndex]):  # type: ignore[no-untyped-def]
    """A prompt_toolkit ``Completer`` over :meth:`WordIndex.suggest`.

    ``index`` may be a function returning the current index (so newly learned words appear).
    """
    from prompt_toolkit.completion import Completer, Completion

    current = index if callable(index) else (lambda: index)

    class EmotionCompleter(Completer):
        def get_completions(self, document, complete_event):  # type: ignore[no-untyped-def]
            fragment = current_fragment(document.text_before_cursor)
            for item in current().suggest(fragment):
                yield Completion(item.text, start_position=-len(fragment), display_meta=item.meta)

    return EmotionCompleter()


def prompt_message(kind: str) -> str:
    """The prompt for what the shell waits for."""
    if kind == "basic":
        return tr("どれ？(1〜4)> ", "which? (1-4)> ")
    if kind == "satisfaction":
        return tr("満足度(1〜5)> ", "satisfaction (1-5)> ")
    return tr("指示> ", "say> ")


def history_for(path: Path | None):  # type: ignore[no-untyped-def]
    """A ``FileHistory`` at ``path`` (folder created), or in-memory when it cannot be written."""
    from prompt_toolkit.history import FileHistory, InMemoryHistory

    if path is None:
        return InMemoryHistory()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "ab"), open(path, "rb"):  # can be appended to and read (not a folder, …)
            pass
        return FileHistory(str(path))
    except OSError:
        return InMemoryHistory()


def learning_index(shell: Any) -> Callable[[], WordIndex]:
    """The completion index of the shell's lexicons, rebuilt when a word has been learned."""
    cache: dict[str, Any] = {}

    def current() -> WordIndex:
        user = shell.session.user_lexicon
        if cache.get("user") is not user or "index" not in cache:
            learned = dict(getattr(user, "words", {}) or {})
            cache["index"], cache["user"] = WordIndex.from_lexicon(shell.session.lexicon, learned), user
        return cache["index"]

    return current


def make_prompt_session(shell: Any, index: WordIndex | Callable[[], WordIndex], history_path: Path | None, *,
                        input: Any = None, output: Any = None):  # type: ignore[no-untyped-def]
    """The ``PromptSession``: completer, toolbar, history; ``input``/``output`` for tests."""
    from prompt_toolkit import PromptSession
    from prompt_toolkit.auto_suggest import AutoSuggestFromHistory

    def toolbar() -> str:
        return toolbar_text(shell_info(shell), shell.session.turns + 1, shell.session.space.n_walks)

    return PromptSession(
        completer=make_completer(index), complete_while_typing=True, history=history_for(history_path),
        auto_suggest=AutoSuggestFromHistory(), bottom_toolbar=toolbar, input=input, output=output,
        reserve_space_for_menu=4,
    )


def shell_info(shell: Any) -> dict[str, Any] | None:
    """Labels of the walk shown now (for the toolbar), or ``None``."""
    from actorsh.shell.session import motion_info

    current = shell.session.current
    return None if current is None else motion_info(shell.session.space, current, shell.session)


def run_repl(shell: Any, console: Any, prompt_session: Any, *, weighted: bool, policy: str, library: bool = False) -> int:
    """Read lines until Ctrl-D or 終わり; show each turn. Returns the exit code (0).

    ``library``: the shell runs on an imported library, so the welcome also says what it holds.
    """
    from actorsh.shell.render import holdings_text, model_name

    console.print(welcome_text(model_name(weighted, policy), shell.session.space.n_walks))
    if library:
        console.print(holdings_text(shell.session.space), markup=False)
    folder = shell.stage.folder
    console.print(tr(f"歩行の BVH は {folder} に書き出します（最新は latest.bvh）。",
                     f"Walks are written to {folder} (the newest is latest.bvh)."), markup=False)
    first = True  # the first walk line is followed by how to read it
    while not shell.quit:
        try:
            text = prompt_session.prompt(prompt_message(shell.session.prompt_kind))
        except KeyboardInterrupt:  # Ctrl-C: the line is dropped, the shell goes on
            continue
        except EOFError:  # Ctrl-D
            break
        record = shell.run_line(text)
        presented = bool(shell.last and shell.last.presented and record.get("motion"))
        print_turn(console, record, presented=presented, first=first)
        first = first and not presented
    console.print(tr("またどうぞ。", "Bye."))
    return 0
