"""Fixtures for the whole suite: no test reads or writes the person's real folders.

Model caches (``XDG_CACHE_HOME``) and the person's data folder (``ACTORSH_HOME``) live in
temporary folders for the whole run, and every test starts and ends with Japanese messages
(an in-process ``--lang en`` would otherwise stick to the next test).
"""

from __future__ import annotations

import os
from typing import Iterator

import pytest

from actorsh.i18n import set_language


@pytest.fixture(scope="session", autouse=True)
def _isolated_dirs(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    """Model caches and the person's data folder live in temporary folders for the whole run."""
    saved = {name: os.environ.get(name) for name in ("XDG_CACHE_HOME", "ACTORSH_HOME", "ACTORSH_LANG")}
    os.environ["XDG_CACHE_HOME"] = str(tmp_path_factory.mktemp("cache"))
    os.environ["ACTORSH_HOME"] = str(tmp_path_factory.mktemp("home"))
    os.environ.pop("ACTORSH_LANG", None)
    set_language("ja")
    yield
    for name, value in saved.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value
    set_language("ja")


@pytest.fixture(autouse=True)
def _japanese() -> Iterator[None]:
    """Every test starts and ends with Japanese messages."""
    set_language("ja")
    yield
    set_language("ja")
