"""Fixtures for the shell tests: a fresh home per test, a shell built like the CLI's."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import pytest

from actorsh.i18n import set_language


@pytest.fixture(autouse=True)
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """``ACTORSH_HOME`` in a temporary folder; Japanese messages; language restored after."""
    folder = tmp_path / "home"
    monkeypatch.setenv("ACTORSH_HOME", str(folder))
    monkeypatch.delenv("ACTORSH_LANG", raising=False)
    set_language("ja")
    yield folder
    set_language("ja")


from tests.support import make_shell  # noqa: E402,F401 — re-exported for the tests here
