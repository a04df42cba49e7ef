"""Fixtures for the NLU tests: the shipped lexicon, a tiny injected one, an isolated home."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import pytest


@dataclass(frozen=True)
class MiniWord:
    """The fields of :class:`actorsh.corpus.lexicon.Word` the resolver reads."""

    headword: str
    reading: str
    basic: str


@dataclass(frozen=True)
class MiniLexicon:
    """A stand-in lexicon: the resolver takes any object with ``words`` and ``aliases``."""

    words: tuple[MiniWord, ...]
    aliases: Mapping[str, str] = field(default_factory=dict)


MINI = MiniLexicon(
    words=(
        MiniWord("うきうき", "うきうき", "joy"),
        MiniWord("嬉しい", "うれしい", "joy"),
        MiniWord("とぼとぼ", "とぼとぼ", "sad"),
        MiniWord("肩を落として", "かたをおとして", "sad"),
        MiniWord("怒って", "おこって", "angry"),
        MiniWord("のしのし", "のしのし", "angry"),
        MiniWord("おどおど", "おどおど", "fear"),
        MiniWord("怖い", "こわい", "fear"),
    ),
    aliases={"ウキウキ": "うきうき", "トボトボ": "とぼとぼ", "うなだれて": "肩を落として"},
)


@pytest.fixture(autouse=True)
def isolated_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Every test gets its own ``ACTORSH_HOME``: no test touches the real user data."""
    home = tmp_path / "home"
    monkeypatch.setenv("ACTORSH_HOME", str(home))
    return home


@pytest.fixture(autouse=True)
def japanese_messages() -> None:
    """Questions are checked in Japanese unless a test switches."""
    from actorsh.i18n import set_language

    set_language("ja")


@pytest.fixture
def mini_lexicon() -> MiniLexicon:
    """The injected eight-word lexicon."""
    return MINI


@pytest.fixture(scope="session")
def lexicon():  # type: ignore[no-untyped-def]
    """The shipped lexicon (220 words)."""
    vocab = pytest.importorskip("actorsh.corpus.lexicon")
    return vocab.load_lexicon()
