"""A full or read-only disk under ``--out``: a clear error, and the session goes on.

Read-only is played by a path whose parent is a file (ENOTDIR, works as root) and, when not
root, by a directory with mode 0555. A full disk is ``os.fsync`` (used by every atomic write
and by the session log) or ``tempfile.mkstemp`` raising ``ENOSPC`` in-process for a few lines.
"""

from __future__ import annotations

import errno
import http.client
import io
import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any, Iterator

import pytest

from actorsh import cli
from actorsh.errors import EXIT_OK, EXIT_OUTPUT
from tests.hardening.conftest import make_shell

IS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


class _Disk:
    """Switchable ENOSPC on ``os.fsync`` and ``tempfile.mkstemp``."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        self.full = False
        self.failures = 0
        real_fsync, real_mkstemp = os.fsync, tempfile.mkstemp

        def fsync(fd: int) -> None:
            if self.full:
                self.failures += 1
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            real_fsync(fd)

        def mkstemp(*args: Any, **kwargs: Any) -> Any:
            if self.full and self.failures % 2:  # sometimes the file cannot even be created
                self.failures += 1
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            return real_mkstemp(*args, **kwargs)

        monkeypatch.setattr(os, "fsync", fsync)
        monkeypatch.setattr(tempfile, "mkstemp", mkstemp)


@pytest.fixture
def disk(monkeypatch: pytest.MonkeyPatch) -> Iterator[_Disk]:
    """The disk, not yet full."""
    yield _Disk(monkeypatch)


def _get(port: int, path: str) -> tuple[int, bytes]:
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    conn.request("GET", path)
    response = conn.getresponse()
    body = response.read()
    conn.close()
    return response.status, body


def test_a_full_disk_mid_session_is_answered_and_the_web_view_still_gets_the_walk(tmp_path: Path, home: Path,
                                                                                  disk: _Disk) -> None:
    """ENOSPC for two lines: both answered (``bvh: null``, the reason), the web view switches anyway."""
    out = tmp_path / "out"
    shell = make_shell("--json --seed 3 --web 127.0.0.1:0", out)
    try:
        web = shell.stage.sinks.sinks[0]
        first = shell.run_line("うきうき")
        assert first["motion"]["bvh"] and Path(first["motion"]["bvh"]).is_file()
        disk.full = True
        failed = [shell.run_line(text) for text in ("全然違う", "とぼとぼ", "asdf")]
        disk.full = False
        after = shell.run_line("惜しい")
        status, body = _get(web.port, "/info.json")
    finally:
        shell.close()
    assert disk.failures >= 2
    for record in failed[:2]:
        assert record["motion"] is not None and record["motion"]["bvh"] is None
        assert "書き込めません" in record["message"] or "書けません" in record["message"], record["message"]
        assert "ディスクの空きがありません" in record["message"]  # the OS reason in our words
    assert failed[2]["intent"] == "unknown"
    assert after["motion"]["bvh"] is not None and Path(after["motion"]["bvh"]).is_file()
    assert shell.output_failed
    assert status == 200 and json.loads(body)["seq"] == 4  # every presented walk reached the web view
    from actorsh.shell.log import read_log

    inputs = [r["input"] for r in read_log(out / "session.jsonl") if r["event"] == "turn"]
    assert inputs[0] == "うきうき" and inputs[-1] == "惜しい"  # the log goes on once there is room again
    assert not list(out.glob(".*.tmp"))  # failed writes leave no temporary files


def test_a_full_disk_through_the_script_runner_exits_4(tmp_path: Path, home: Path, disk: _Disk,
                                                       monkeypatch: pytest.MonkeyPatch,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    """``actorsh --script - --json`` with the disk full after the start: every line answered, exit 4."""
    from actorsh.shell import stage
    real_present = stage.Stage.present

    def present(self: Any, walk: int, info: dict[str, Any]) -> Path:
        disk.full = True  # the disk fills up right after the session started
        return real_present(self, walk, info)

    monkeypatch.setattr(stage.Stage, "present", present)
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO("うきうき\n全然違う\n?\n".encode()), encoding="utf-8"))
    code = cli.main(["--script", "-", "--json", "--out", str(tmp_path / "out")])
    captured = capsys.readouterr()
    records = [json.loads(line) for line in captured.out.splitlines()]
    assert code == EXIT_OUTPUT
    assert [r["line"] for r in records] == [1, 2, 3]
    assert records[0]["motion"]["bvh"] is None and "ディスクの空きがありません" in records[0]["message"]
    assert "Traceback" not in captured.err


@pytest.mark.parametrize("where", ["parent-is-file", "out-is-file"])
def test_an_out_folder_that_cannot_exist_stops_at_start_with_4(tmp_path: Path, where: str,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    """``--out`` under a file (read-only stand-in): exit 4 at start, the path named, no traceback."""
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    out = blocker / "sub" if where == "parent-is-file" else blocker
    code = cli.main(["--script", os.devnull, "--json", "--out", str(out)])
    captured = capsys.readouterr()
    assert code == EXIT_OUTPUT and str(blocker) in captured.err and "Traceback" not in captured.err
    assert blocker.read_text() == "not a folder"


def test_an_out_folder_that_disappears_mid_session(tmp_path: Path, home: Path) -> None:
    """The out folder replaced by a file mid-session: every line still answered, with the reason."""
    import shutil

    out = tmp_path / "out"
    shell = make_shell("--json --seed 4", out)
    try:
        assert shell.run_line("うきうき")["motion"]["bvh"]
        shutil.rmtree(out)
        out.write_text("now a file")
        records = [shell.run_line(text) for text in ("全然違う", "惜しい", "決定 3")]
    finally:
        shell.close()
    assert all(r["motion"] is not None for r in records)
    assert records[0]["motion"]["bvh"] is None and str(out) in records[0]["message"]
    assert records[2]["intent"] == "accept" and records[2]["satisfaction"] == 3
    assert shell.output_failed and out.read_text() == "now a file"


@pytest.mark.skipif(IS_ROOT, reason="root writes into 0555 folders; the parent-is-a-file cases cover read-only")
def test_a_read_only_out_folder(tmp_path: Path, home: Path) -> None:
    """Mode 0555 (non-root only): lines answered with the reason, exit state 'output failed'."""
    out = tmp_path / "out"
    out.mkdir()
    shell = make_shell("--json --seed 4", tmp_path / "logs")
    shell.stage.folder = out
    out.chmod(0o555)
    try:
        record = shell.run_line("うきうき")
    finally:
        out.chmod(0o755)
        shell.close()
    assert record["motion"]["bvh"] is None and str(out) in record["message"]


def test_walk_to_a_full_disk_exits_4(tmp_path: Path, disk: _Disk, capsys: pytest.CaptureFixture[str]) -> None:
    """``actorsh walk -o FILE`` on a full disk: exit 4, the file named, no file left behind."""
    disk.full = True
    code = cli.main(["walk", "-o", str(tmp_path / "w.bvh")])
    captured = capsys.readouterr()
    assert code == EXIT_OUTPUT and "w.bvh" in captured.err and "Traceback" not in captured.err
    assert list(tmp_path.iterdir()) == []
    disk.full = False
    assert cli.main(["walk", "-o", str(tmp_path / "w.bvh")]) == EXIT_OK
