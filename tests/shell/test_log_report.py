"""Session log (fsync per turn, survives a kill) and ``actorsh report`` (the paper's Table 1)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from actorsh import cli
from actorsh.shell.report import summarise, table1
from actorsh.shell.log import SessionLog, read_log


@pytest.mark.slow
def test_killing_the_process_loses_no_completed_turn(tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if not k.startswith("ACTORSH")}
    env["ACTORSH_HOME"] = str(tmp_path / "home")
    child = subprocess.Popen([sys.executable, "-m", "actorsh", "--script", "-", "--json", "--out", str(tmp_path / "o")],
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
    assert child.stdin is not None and child.stdout is not None
    for line in ("うきうき", "全然違う", "惜しい"):
        child.stdin.write(line + "\n")
        child.stdin.flush()
        json.loads(child.stdout.readline())  # the turn is complete once its JSON line is out
    child.send_signal(signal.SIGKILL)
    child.wait(timeout=10)
    turns = [r for r in read_log(tmp_path / "o" / "session.jsonl") if r["event"] == "turn"]
    assert [t["input"] for t in turns] == ["うきうき", "全然違う", "惜しい"]
    assert (tmp_path / "o" / "0003.bvh").exists()


def test_a_torn_last_line_is_skipped(tmp_path: Path) -> None:
    log = SessionLog(tmp_path / "s.jsonl", {"weighted": True})
    log.turn({"line": 1, "intent": "emotion"})
    log.close()
    with open(tmp_path / "s.jsonl", "a", encoding="utf-8") as handle:
        handle.write('{"event": "turn", "li')
    assert [r["event"] for r in read_log(tmp_path / "s.jsonl")] == ["start", "turn"]


def _session(path: Path, weighted: bool, turns: list[tuple[float, str, int, bool, int | None]]) -> None:
    clock = iter([0.0] + [t for t, *_ in turns])
    log = SessionLog(path, {"weighted": weighted}, clock=lambda: next(clock))
    for number, (_, intent, search, presented, score) in enumerate(turns, start=1):
        log.turn({"line": number, "intent": intent, "search": search, "presented": presented,
                  "motion": "m0001" if search else None, "satisfaction": score})
    log.close()


def test_table1_from_logs(tmp_path: Path) -> None:
    _session(tmp_path / "a.jsonl", True, [
        (1.0, "emotion", 1, True, None), (5.0, "feedback", 1, True, None), (11.0, "accept", 1, False, None),
        (12.0, "accept", 1, False, 4),                      # satisfaction on the next line
        (20.0, "emotion", 2, True, None), (40.0, "accept", 2, False, 5),
        (50.0, "emotion", 3, True, None),                   # never accepted
    ])
    _session(tmp_path / "b.jsonl", False, [(2.0, "emotion", 1, True, None), (32.0, "feedback", 1, True, None),
                                           (42.0, "accept", 1, False, 3)])
    table = table1(summarise([tmp_path / "a.jsonl", tmp_path / "b.jsonl"]))
    assert table["II"]["sessions"] == 1 and table["II"]["found"] == 2 and table["II"]["abandoned"] == 1
    assert table["II"]["time"] == pytest.approx((10.0 + 20.0) / 2)
    assert table["II"]["satisfaction"] == pytest.approx(4.5)
    assert table["II"]["turns"] == pytest.approx((3 + 2) / 2) and table["II"]["walks"] == pytest.approx(1.5)
    assert table["I"]["time"] == pytest.approx(40.0) and table["I"]["satisfaction"] == pytest.approx(3.0)


def test_report_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _session(tmp_path / "s" / "session.jsonl", True, [(1.0, "emotion", 1, True, None), (3.5, "accept", 1, False, 4)])
    assert cli.main(["report", str(tmp_path / "s")]) == 0
    text = capsys.readouterr().out
    assert "表 1" in text and "2.50" in text and "25.23" in text
    assert all(len(line) <= 80 for line in text.splitlines())
    assert cli.main(["report", str(tmp_path / "s" / "session.jsonl"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["II"]["satisfaction"] == 4.0
    assert cli.main(["report", str(tmp_path / "missing.jsonl")]) == 3
