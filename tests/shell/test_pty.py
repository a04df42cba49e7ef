"""End to end through a pseudo-terminal: the installed ``actorsh`` console script, typed at."""

from __future__ import annotations

import fcntl
import os
import select
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

import pytest

ACTORSH = Path(sys.executable).parent / "actorsh"

pytestmark = pytest.mark.skipif(not ACTORSH.exists() or sys.platform == "win32",
                                reason="needs the installed console script and a POSIX pty")


class Terminal:
    """A child process on a pty of 80 × 24 with a transcript of what it printed."""

    def __init__(self, argv: list[str], env: dict[str, str], cwd: Path) -> None:
        self.master, slave = os.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
        self.process = subprocess.Popen(argv, stdin=slave, stdout=slave, stderr=slave, env=env, cwd=cwd,
                                        close_fds=True, start_new_session=True)
        os.close(slave)
        self.seen = b""

    def expect(self, text: str, count: int = 1, after: str | None = None, timeout: float = 20.0) -> None:
        """Wait until ``text`` was printed ``count`` times (only counting after the last ``after``)."""
        deadline = time.monotonic() + timeout
        needle = text.encode("utf-8")

        def seen() -> int:
            start = self.seen.rfind(after.encode("utf-8")) if after else 0
            return self.seen[max(start, 0):].count(needle) if start >= 0 else 0

        while seen() < count:
            left = deadline - time.monotonic()
            if left <= 0:
                raise AssertionError(f"did not see {text!r} ×{count}; got:\n{self.seen.decode('utf-8', 'replace')}")
            ready, _, _ = select.select([self.master], [], [], left)
            if ready:
                try:
                    chunk = os.read(self.master, 65536)
                except OSError:
                    chunk = b""
                if not chunk and self.process.poll() is not None:
                    raise AssertionError(f"exited before {text!r}:\n{self.seen.decode('utf-8', 'replace')}")
                if b"\x1b[6n" in chunk:  # answer the cursor-position request like a terminal
                    os.write(self.master, b"\x1b[10;1R")
                self.seen += chunk

    def type(self, text: str) -> None:
        os.write(self.master, text.encode("utf-8"))

    def wait(self, timeout: float = 20.0) -> int:
        deadline = time.monotonic() + timeout
        while self.process.poll() is None and time.monotonic() < deadline:
            ready, _, _ = select.select([self.master], [], [], 0.1)
            if ready:
                try:
                    self.seen += os.read(self.master, 65536)
                except OSError:
                    pass
        if self.process.poll() is None:
            self.process.kill()
            raise AssertionError("the shell did not exit:\n" + self.seen.decode("utf-8", "replace"))
        return self.process.returncode

    def close(self) -> None:
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()
        os.close(self.master)


@pytest.mark.slow
def test_type_a_word_a_feedback_and_ctrl_d(tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("ACTORSH", "XDG_"))}
    env.update(ACTORSH_HOME=str(tmp_path / "home"), XDG_CACHE_HOME=os.environ.get("XDG_CACHE_HOME", str(tmp_path)),
               TERM="xterm-256color", COLUMNS="80", LINES="24")
    terminal = Terminal([str(ACTORSH), "--seed", "3", "--out", str(tmp_path / "out")], env, tmp_path)
    try:
        terminal.expect("指示>")
        terminal.type("うきうき\r")
        terminal.expect("▶")
        terminal.expect("指示>", after="▶")
        terminal.expect("手目", after="▶")  # the bottom toolbar shows the walk and the turn
        seen = terminal.seen.decode("utf-8", "replace")
        assert "うきうき（喜び） · 18:" in seen and "/450 · " in seen
        assert "読み方: 18:" in seen  # the first walk line is explained
        terminal.type("全然違う\r")
        terminal.expect("▶", count=2)
        terminal.expect("指示>", after="▶")  # the next prompt is up: the terminal is in raw mode again
        terminal.type("\x04")
        assert terminal.wait() == 0
    finally:
        terminal.close()
    assert (tmp_path / "out" / "0002.bvh").exists() and (tmp_path / "out" / "latest.bvh").exists()
    assert (tmp_path / "home" / "history").exists()
