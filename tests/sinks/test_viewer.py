"""``--viewer CMD``: templates, no shell unless needed, never blocking, one warning when missing."""

from __future__ import annotations

import json
import os
import shlex
import sys
import time
from pathlib import Path

import pytest

from actorsh.errors import UsageError
from actorsh.sinks import SinkSet, build_sinks
from actorsh.sinks.base import PresentedWalk
from actorsh.sinks.viewer import ViewerSink, blender_script, expand_command, needs_shell
from tests.sinks.helpers import presented, walk_text

RECORDER = "import json, sys; json.dump(sys.argv[1:], open(sys.argv[1], 'w'))"


def wait_for(path: Path, timeout: float = 10.0) -> str:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if path.exists() and path.stat().st_size:
            return path.read_text()
        time.sleep(0.02)
    raise AssertionError(f"{path} never appeared")


def test_expand_command_forms(tmp_path: Path) -> None:
    walk = tmp_path / "my walk.bvh"
    assert expand_command("bvhview", walk) == (["bvhview", str(walk)], False)
    assert expand_command("viewer --file={} --loop", walk) == (["viewer", f"--file={walk}", "--loop"], False)
    assert expand_command("'my viewer' {} {}", walk) == (["my viewer", str(walk), str(walk)], False)
    command, shell = expand_command("cat {} | head -1 > /dev/null", walk)
    assert shell and command == f"cat {shlex.quote(str(walk))} | head -1 > /dev/null"
    assert needs_shell("a && b") and not needs_shell("blender --python x.py -- {}")
    preset, shell = expand_command("blender", walk)
    assert not shell and preset == ["blender", "--python", str(blender_script()), "--", str(walk), "--follow"]
    for bad in ("", "   ", "viewer 'unclosed"):
        with pytest.raises(UsageError):
            expand_command(bad, walk)


def test_viewer_gets_the_written_path_without_a_shell(tmp_path: Path) -> None:
    record = tmp_path / "argv.json"
    walk_file = tmp_path / "walk with space.bvh"
    walk_file.write_text(walk_text())
    template = f"{shlex.quote(sys.executable)} -c {shlex.quote(RECORDER)} {shlex.quote(str(record))} {{}}"
    warnings: list[str] = []
    sinks = build_sinks(viewer=template, warn=warnings.append)
    sinks.present(PresentedWalk(walk_file.read_text(), walk_file, {"id": "m1"}))
    argv = json.loads(wait_for(record))
    sinks.close()
    assert argv == [str(record), str(walk_file.resolve())]
    assert warnings == []


def test_walk_without_a_file_is_written_to_a_temporary_one(tmp_path: Path) -> None:
    record = tmp_path / "argv.json"
    template = f"{shlex.quote(sys.executable)} -c {shlex.quote(RECORDER)} {shlex.quote(str(record))}"
    sink = ViewerSink(template, SinkSet().warn_once)
    text = walk_text(seed=4)
    sink.present(presented(text))
    argv = json.loads(wait_for(record))
    assert Path(argv[1]).read_text() == text  # path appended when the template has no {}
    sink.close()


def test_shell_command_and_slow_viewer_do_not_block(tmp_path: Path) -> None:
    out = tmp_path / "copy.bvh"
    template = f"sleep 1; cp {{}} {shlex.quote(str(out))}"
    sink = ViewerSink(template, SinkSet().warn_once)
    text = walk_text()
    started = time.monotonic()
    for _ in range(20):
        sink.present(presented(text))
    assert time.monotonic() - started < 0.2
    assert wait_for(out) == text
    sink.close()


def test_missing_program_warns_once(tmp_path: Path) -> None:
    warnings: list[str] = []
    sinks = build_sinks(viewer="no-such-viewer-xyz {}", warn=warnings.append)
    for _ in range(3):
        sinks.present(presented(walk_text()))
    time.sleep(0.3)
    sinks.close()
    assert len(warnings) == 1 and "no-such-viewer-xyz" in warnings[0]


def test_failing_viewer_is_reported_once(tmp_path: Path) -> None:
    warnings: list[str] = []
    sinks = build_sinks(viewer=f"{shlex.quote(sys.executable)} -c 'raise SystemExit(3)'", warn=warnings.append)
    sinks.present(presented(walk_text()))
    deadline = time.monotonic() + 10
    while not warnings and time.monotonic() < deadline:
        time.sleep(0.05)
    sinks.close()
    assert len(warnings) == 1 and "3" in warnings[0]


FAKE_BLENDER = """#!{python}
import json, sys, time
with open({log!r}, "a") as log:
    log.write(json.dumps(sys.argv[1:]) + "\\n")
time.sleep(float({alive!r}))
"""


def _fake_blender(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, alive: float) -> Path:
    """A ``blender`` on PATH that logs its arguments and stays open ``alive`` seconds."""
    folder = tmp_path / "bin"
    folder.mkdir()
    log = tmp_path / "starts.jsonl"
    fake = folder / "blender"
    fake.write_text(FAKE_BLENDER.format(python=sys.executable, log=str(log), alive=alive))
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{folder}:{os.environ.get('PATH', '')}")
    return log


def _starts(log: Path) -> list[list[str]]:
    return [json.loads(line) for line in log.read_text().splitlines()] if log.exists() else []


def test_blender_preset_keeps_one_window_that_follows_the_newest_walk(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    log = _fake_blender(tmp_path, monkeypatch, alive=30.0)
    sink = ViewerSink("blender", SinkSet().warn_once)
    texts = [walk_text(seed=seed) for seed in (1, 2, 3)]
    try:
        sink.present(presented(texts[0]))
        wait_for(log)
        for text in texts[1:]:
            sink.present(presented(text))
        deadline = time.monotonic() + 10
        followed = None
        while time.monotonic() < deadline:
            starts = _starts(log)
            followed = Path(starts[0][starts[0].index("--") + 1])
            if followed.read_text() == texts[-1]:
                break
            time.sleep(0.05)
        starts = _starts(log)
        assert len(starts) == 1  # one window for three walks
        assert starts[0][:2] == ["--python", str(blender_script())] and starts[0][-1] == "--follow"
        assert followed is not None and followed.read_text() == texts[-1]
    finally:
        for process in sink.processes:
            process.kill()
        sink.close()


def test_blender_preset_opens_a_new_window_once_the_last_is_closed(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    log = _fake_blender(tmp_path, monkeypatch, alive=0.0)
    sink = ViewerSink("blender", SinkSet().warn_once)
    try:
        sink.present(presented(walk_text(seed=1)))
        wait_for(log)
        deadline = time.monotonic() + 10
        while sink.processes and any(p.poll() is None for p in sink.processes) and time.monotonic() < deadline:
            time.sleep(0.05)
        sink.present(presented(walk_text(seed=2)))
        while len(_starts(log)) < 2 and time.monotonic() < deadline:
            time.sleep(0.05)
        assert len(_starts(log)) == 2
    finally:
        sink.close()
