"""Fixtures for the whole suite: no test reads or writes the person's real folders.

Model caches (``XDG_CACHE_HOME``) and the person's data folder (``ACTORSH_HOME``) live in
temporary folders for the whole run, and every test starts and ends with Japanese messages
(an in-process ``--lang en`` would otherwise stick to the next test). The NLU's statistical
fallback is off (``ACTORSH_NLU_FALLBACK=off``): the grammar's tests test the grammar, and
``tests/nlu/test_fallback.py`` turns the fallback on where it tests it.

Under pytest-xdist the tests of a package whose session fixture is expensive (the study's
inputs, the protocol run) are sent to one worker (``--dist loadgroup``), so it is built once
per run, not once per worker.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Iterator

import pytest

from actorsh.i18n import set_language


TESTS = Path(__file__).resolve().parent
SHARED_FIXTURE_GROUPS = {"evaluate": "study-inputs", "corpus": "protocol-run"}
"""Test package → xdist group: the packages whose tests share an expensive session fixture."""


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    for item in items:
        path = item.path.resolve()
        parts = path.relative_to(TESTS).parts if path.is_relative_to(TESTS) else ()
        if len(parts) > 1 and parts[0] in SHARED_FIXTURE_GROUPS:
            item.add_marker(pytest.mark.xdist_group(SHARED_FIXTURE_GROUPS[parts[0]]))


@pytest.fixture(scope="session", autouse=True)
def _isolated_dirs(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    """Model caches and the person's data folder live in temporary folders for the whole run."""
    saved = {name: os.environ.get(name) for name in ("XDG_CACHE_HOME", "ACTORSH_HOME", "ACTORSH_LANG",
                                                     "ACTORSH_NLU_FALLBACK")}
    os.environ["XDG_CACHE_HOME"] = str(tmp_path_factory.mktemp("cache"))
    # the grammar's tests test the grammar: the statistical fallback (round 8) has its own tests,
    # tests/nlu/test_fallback.py, which turn it on
    os.environ["ACTORSH_NLU_FALLBACK"] = "off"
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
