"""The REPL through a real ``PromptSession`` (pipe input, dummy output) and its completion."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from prompt_toolkit.application import create_app_session
from prompt_toolkit.document import Document
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput
from rich.console import Console

from actorsh.model.source import shipped_lexicon
from actorsh.shell.repl import (WordIndex, current_fragment, make_completer, make_prompt_session, prompt_message,
                            run_repl)
from actorsh.shell.render import toolbar_text
from actorsh.shell.log import read_log
from tests.shell.conftest import make_shell


def drive(shell, keys: str, history: Path) -> str:  # type: ignore[no-untyped-def]
    """Type ``keys`` into the real prompt loop; returns what the console printed."""
    console = Console(file=io.StringIO(), width=80, color_system=None, legacy_windows=False)
    with create_pipe_input() as pipe:
        pipe.send_text(keys)
        with create_app_session(input=pipe, output=DummyOutput()):
            index = WordIndex.from_lexicon(shipped_lexicon())
            session = make_prompt_session(shell, index, history, input=pipe, output=DummyOutput())
            assert run_repl(shell, console, session, weighted=True, policy="paper") == 0
    return console.file.getvalue()  # type: ignore[attr-defined]


def test_repl_word_feedback_and_ctrl_d(tmp_path: Path) -> None:
    shell = make_shell("--seed 1", tmp_path / "out")
    try:
        shown = drive(shell, "うきうき\r全然違う\r惜しい\r\x04", tmp_path / "history")
    finally:
        shell.close()
    assert "actorsh" in shown and "Ctrl-D" in shown  # welcome
    walks = [line for line in shown.splitlines() if line.startswith("▶")]
    assert len(walks) == 3 and "うきうき" in walks[0]
    assert all(len(line) <= 80 for line in shown.splitlines())
    turns = [r for r in read_log(tmp_path / "out" / "session.jsonl") if r["event"] == "turn"]
    assert [t["intent"] for t in turns] == ["emotion", "feedback", "feedback"]
    assert sorted(p.name for p in (tmp_path / "out").glob("*.bvh")) == ["0001.bvh", "0002.bvh", "0003.bvh", "latest.bvh"]
    assert (tmp_path / "out" / "latest.bvh").read_text() == (tmp_path / "out" / "0003.bvh").read_text()
    assert "うきうき" in (tmp_path / "history").read_text(encoding="utf-8")


def test_repl_question_satisfaction_ctrl_c_and_quit(tmp_path: Path) -> None:
    # built like `actorsh` at a terminal: the REPL saves what it is taught (a script needs --learn)
    shell = make_shell("--seed 2 --learn", tmp_path / "out")
    try:
        # an unknown word and its answer, Ctrl-C on a half-typed line, 決定 + satisfaction, 終わり
        shown = drive(shell, "てくてく\r2\rとぼ\x03決定\r4\r終わり\rうきうき\r", tmp_path / "history")
    finally:
        shell.close()
    assert "てくてく" in shown and "覚えました" in shown and "満足度 4" in shown
    turns = [r for r in read_log(tmp_path / "out" / "session.jsonl") if r["event"] == "turn"]
    assert [t["input"] for t in turns] == ["てくてく", "2", "決定", "4", "終わり"]  # Ctrl-C dropped 'とぼ'
    assert turns[3]["satisfaction"] == 4
    learned = json.loads((tmp_path / "home" / "learned_words.json").read_text(encoding="utf-8"))
    assert learned["words"]["てくてく"]["basic"] == "sad"


@pytest.mark.parametrize("typed, expected", [
    ("とぼ", "とぼとぼ"), ("トボ", "とぼとぼ"), ("ふあん", "不安"), ("ぜんぜん", "全然違う"), ("おし", "惜しい"),
])
def test_completion_by_spelling_and_reading(typed: str, expected: str) -> None:
    index = WordIndex.from_lexicon(shipped_lexicon())
    assert expected in [s.text for s in index.suggest(typed)]


def test_completer_replaces_only_the_word_being_typed() -> None:
    completer = make_completer(WordIndex.from_lexicon(shipped_lexicon()))
    completions = list(completer.get_completions(Document("もっと、とぼ"), None))
    assert any(c.text == "とぼとぼ" and c.start_position == -2 for c in completions)
    assert current_fragment("全然違う ふあ") == "ふあ"
    assert list(completer.get_completions(Document(""), None)) == []


def test_learned_words_are_offered() -> None:
    index = WordIndex.from_lexicon(shipped_lexicon(), {"てくてく": "joy"})
    assert "てくてく" in [s.text for s in index.suggest("てく")]


def test_prompt_and_toolbar_texts() -> None:
    assert prompt_message("instruction") == "指示> "
    assert "1〜4" in prompt_message("basic") and "1〜5" in prompt_message("satisfaction")
    assert "まだ" in toolbar_text(None, 1)
    info = {"id": "m0001", "word": "うきうき", "basic": "joy", "cluster18": 5, "cluster72": 21, "leaf": 213}
    text = toolbar_text(info, 3, 450)
    assert "うきうき（喜び）" in text and "18:5 › 72:21" in text and "並び 213/450" in text and "3 手目" in text
    assert _columns(text) <= 80


def _columns(text: str) -> int:
    import unicodedata

    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)


@pytest.mark.parametrize("lang", ["ja", "en"])
def test_help_and_welcome_fit_80_columns(lang: str) -> None:
    from actorsh.i18n import set_language
    from actorsh.shell.render import model_name, welcome_text
    from actorsh.shell.session import help_text

    set_language(lang)
    for weighted in (True, False):
        text = help_text() + "\n" + welcome_text(model_name(weighted, "paper"), 450)
        assert max(_columns(line) for line in text.splitlines()) <= 80


def test_a_learned_word_is_completed_at_once(tmp_path: Path) -> None:
    from actorsh.shell.repl import learning_index

    shell = make_shell("--seed 1", tmp_path / "out")
    try:
        index = learning_index(shell)
        assert "てくてく" not in [s.text for s in index().suggest("てく")]
        shell.run_line("てくてく")
        shell.run_line("1")
        assert "てくてく" in [s.text for s in index().suggest("てく")]
    finally:
        shell.close()
