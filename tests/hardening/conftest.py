"""Fixtures for the hardening tests: a fresh home per test, shells built like the CLI's.

The isolated cache and data folders of the whole run are in ``tests/conftest.py``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Iterator

import pytest

from actorsh.i18n import set_language

REPO = Path(__file__).resolve().parents[2]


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
