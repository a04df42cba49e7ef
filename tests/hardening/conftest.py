"""Fixtures for the hardening tests: an isolated home and cache, shells built like the CLI's."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Iterator

import pytest

from actorsh.i18n import set_language

REPO = Path(__file__).resolve().parents[2]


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
    """Every test starts and ends with Japanese messages (``--lang en`` in-process sticks)."""
    set_language("ja")
    yield
    set_language("ja")


@pytest.fixture
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A fresh ``ACTORSH_HOME`` for one test; Japanese messages."""
    folder = tmp_path / "home"
    monkeypatch.setenv("ACTORSH_HOME", str(folder))
    set_language("ja")
    yield folder
    set_language("ja")




def child_env(home: Path, **extra: str) -> dict[str, str]:
    """Environment for an ``actorsh`` child process: no inherited ACTORSH_* settings."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("ACTORSH")}
    env["ACTORSH_HOME"] = str(home)
    env["PYTHONPATH"] = str(REPO)
    env.update(extra)
    return env


def run_actorsh(args: list[str], cwd: Path, *, home: Path | None = None, stdin: bytes | str = b"",
                env: dict[str, str] | None = None, timeout: float = 120) -> subprocess.CompletedProcess[bytes]:
    """``python -m actorsh ARGS`` in ``cwd``; stdout and stderr captured as bytes."""
    data = stdin.encode("utf-8") if isinstance(stdin, str) else stdin
    return subprocess.run([sys.executable, "-m", "actorsh", *args], input=data, capture_output=True,
                          env=env or child_env(home or cwd / "home"), cwd=cwd, timeout=timeout)


from tests.support import make_shell  # noqa: E402,F401 — re-exported for the tests here
