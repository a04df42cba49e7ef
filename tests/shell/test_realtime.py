"""``--script … --realtime``: each presented walk is waited out, so streams play every walk once."""

from __future__ import annotations

import io
import socket
import threading
import time
from pathlib import Path

import pytest

from actorsh.cli import main
from actorsh.shell.script import bvh_seconds, run_script
from tests.support import make_shell


def test_the_script_waits_as_long_as_each_presented_walk(tmp_path: Path) -> None:
    shell = make_shell("--json --seed 1 --cycles 2", tmp_path / "out")
    waits: list[float] = []
    try:
        run_script(shell, ["うきうき\n", "asdf\n", "全然違う\n"], as_json=True, out=io.StringIO(), human=io.StringIO(),
                   realtime=True, sleep=waits.append)
    finally:
        shell.close()
    walks = [tmp_path / "out" / "0001.bvh", tmp_path / "out" / "0002.bvh"]
    assert waits == [bvh_seconds(path.read_text(encoding="utf-8")) for path in walks]  # nothing for "asdf"
    assert all(1.0 < wait < 5.0 for wait in waits)


def test_bvh_seconds_reads_the_motion_header() -> None:
    assert bvh_seconds("HIERARCHY\nROOT Hips\n{\n}\nMOTION\nFrames: 30\nFrame Time: 0.0333333\n") == pytest.approx(1.0)
    assert bvh_seconds("MOTION\nFrames: x\n") == 0.0 and bvh_seconds("") == 0.0


def test_vmc_receives_the_whole_walk_in_real_time(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", 0))
        sock.settimeout(0.2)
        received: list[bytes] = []
        stop = threading.Event()

        def listen() -> None:
            while not stop.is_set():
                try:
                    received.append(sock.recv(65536))
                except TimeoutError:
                    pass

        listener = threading.Thread(target=listen)
        listener.start()
        script = tmp_path / "one.txt"
        script.write_text("うきうき\n", encoding="utf-8")
        started = time.monotonic()
        try:
            assert main(["--script", str(script), "--json", "--seed", "1", "--cycles", "1", "--realtime",
                         "--vmc", f"127.0.0.1:{sock.getsockname()[1]}", "--out", str(tmp_path / "o")]) == 0
        finally:
            time.sleep(0.1)
            stop.set()
            listener.join()
    seconds = bvh_seconds((tmp_path / "o" / "0001.bvh").read_text(encoding="utf-8"))
    assert time.monotonic() - started >= seconds
    frames = sum(datagram.count(b"/VMC/Ext/T\x00") for datagram in received)
    assert frames >= 0.7 * seconds * 30  # about every frame of the walk at 30 fps, not one
    assert "--realtime" not in capsys.readouterr().err  # no note when it is given


def test_a_stream_without_realtime_gets_a_note(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "one.txt"
    script.write_text("うきうき\n", encoding="utf-8")
    assert main(["--script", str(script), "--json", "--vmc", "127.0.0.1:9", "--out", str(tmp_path / "o")]) == 0
    assert "--realtime を付けてください" in capsys.readouterr().err
