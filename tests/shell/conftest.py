"""Fixtures for the shell tests: an isolated home and cache, a shell built like the CLI's."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Iterator

import pytest

from actorsh.i18n import set_language


@pytest.fixture(scope="session", autouse=True)
def _isolated_cache(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    """Model caches rebuilt by a test (stale shipped cache) go to a temporary folder."""
    old = os.environ.get("XDG_CACHE_HOME")
    os.environ["XDG_CACHE_HOME"] = str(tmp_path_factory.mktemp("cache"))
    yield
    if old is None:
        os.environ.pop("XDG_CACHE_HOME", None)
    else:
        os.environ["XDG_CACHE_HOME"] = old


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
