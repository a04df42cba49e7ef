"""SIGKILL at random moments while actorsh writes: no destination file is ever partial.

A forked child writes in a loop through the real code paths — ``write_text_atomic``,
``Stage.present`` (``NNNN.bvh`` + ``latest.bvh``), ``SessionLog.turn`` and
``UserLexicon.learn`` — and reports each completed operation on a pipe. The parent kills it
with SIGKILL after a random delay, then checks every destination: absent or complete (BVH
passes ``validate_bvh_text`` and equals a text that was written; JSON parses), the log is
valid JSONL up to its last complete record (a torn last line is skipped by the reader with a
warning) and nothing the child reported as done is missing. The next child restarts in the
same folders, as a person would after a crash. A last test kills the real
``actorsh --script - --json`` mid-session.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import random
import select
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import pytest

from tests.hardening.conftest import child_env

KILLS_PER_WRITER = 10
"""Kills per writer in the default run (4 writers → 40 kills)."""
SLOW_KILLS_PER_WRITER = 50


def _texts() -> list[str]:
    """Three different complete BVH walks (≈ 40–120 kB)."""
    from actorsh.bvh import format_bvh
    from actorsh.motion import gait
    from actorsh.motion.export import motion_to_document

    return [format_bvh(motion_to_document(gait.generate(None, cycles=cycles, fps=30.0, seed=seed)))
            for cycles, seed in ((1, 1), (2, 2), (3, 3))]


TEXTS: list[str] = []


# ---------------------------------------------------------------------------------------
# Writers (run in the forked child; ``done()`` reports one completed operation)


def _write_atomic(folder: Path, done: Callable[[], None]) -> None:
    from actorsh.atomic import write_text_atomic

    rng = random.Random(os.getpid())
    while True:
        write_text_atomic(folder / f"walk{rng.randrange(3)}.bvh", TEXTS[rng.randrange(len(TEXTS))])
        done()


def _write_stage(folder: Path, done: Callable[[], None]) -> None:
    from actorsh.shell.stage import Stage

    stage = Stage(folder, lambda walk: TEXTS[walk % len(TEXTS)], None)
    walk = 0
    while True:
        stage.present(walk, {"id": f"m{walk:04d}"})
        walk += 1
        done()


def _write_log(folder: Path, done: Callable[[], None]) -> None:
    from actorsh.shell.log import SessionLog

    rng = random.Random(os.getpid())
    log = SessionLog(folder / "session.jsonl", {"weighted": True, "seed": os.getpid()})
    line = 0
    while True:
        line += 1
        log.turn({"line": line, "input": "うきうき" * rng.randrange(1, 4000), "intent": "emotion", "search": 1,
                  "presented": True, "motion": "m0001"})
        done()


def _write_lexicon(folder: Path, done: Callable[[], None]) -> None:
    from actorsh.nlu.user_lexicon import UserLexicon

    lexicon = UserLexicon.load(folder / "learned_words.json")
    number = len(lexicon.words)
    while True:
        lexicon = lexicon.learn(f"ことば{number:05d}", ("joy", "sad", "angry", "fear")[number % 4])
        number += 1
        done()


WRITERS = {"atomic": _write_atomic, "stage": _write_stage, "log": _write_log, "lexicon": _write_lexicon}


def _child(kind: str, folder: str, fd: int) -> None:
    """Entry point of the forked child: say "ready", then write forever."""
    os.write(fd, b"R")
    WRITERS[kind](Path(folder), lambda: os.write(fd, b"."))


# ---------------------------------------------------------------------------------------
# Checks of what a killed writer left


def _check_bvh(path: Path) -> None:
    """The file is byte for byte one of :data:`TEXTS` (each of which passes ``validate_bvh_text``)."""
    assert path.read_text(encoding="utf-8") in TEXTS, path


def _check(kind: str, folder: Path, confirmed: int, previous: int) -> int:
    """Assert the destinations are whole; return the number of complete records / entries."""
    if kind == "atomic":
        for path in folder.glob("walk*.bvh"):
            _check_bvh(path)
        return 0
    if kind == "stage":
        numbered = sorted(folder.glob("[0-9][0-9][0-9][0-9].bvh"))
        for path in numbered:
            _check_bvh(path)
        latest = folder / "latest.bvh"
        if numbered:
            assert latest.exists()
        if latest.exists():
            _check_bvh(latest)
        assert len(numbered) >= previous + confirmed
        return len(numbered)
    if kind == "log":
        from actorsh.shell.log import read_log

        data = (folder / "session.jsonl").read_bytes()
        lines = data.split(b"\n")
        complete, tail = lines[:-1], lines[-1]
        for number, raw in enumerate(complete):
            try:
                json.loads(raw)
            except ValueError:  # torn by an earlier kill: the next session starts on its own line
                assert json.loads(complete[number + 1])["event"] == "start", number
        warnings: list[str] = []
        turns = [r for r in read_log(folder / "session.jsonl", warn=warnings.append) if r["event"] == "turn"]
        if tail:
            assert warnings and "session.jsonl" in warnings[0]
        assert len(turns) >= previous + confirmed
        return len(turns)
    from actorsh.nlu.user_lexicon import UserLexicon

    path = folder / "learned_words.json"
    if not path.exists():
        assert confirmed == 0 and previous == 0
        return 0
    json.loads(path.read_text(encoding="utf-8"))
    words = len(UserLexicon.load(path).words)  # strict: raises on a damaged file
    assert words >= previous + confirmed
    return words


def _kill_many(kind: str, folder: Path, kills: int, seed: int) -> dict[str, float]:
    """Fork, kill after a random delay, check; ``kills`` times. Returns counts for the report."""
    if not TEXTS:
        from actorsh.bvh import validate_bvh_text

        TEXTS.extend(_texts())
        for text in TEXTS:
            assert not [issue for issue in validate_bvh_text(text) if issue.severity == "error"]
    context = multiprocessing.get_context("fork")
    rng = random.Random(seed)
    total = previous = 0
    delays = []
    for _ in range(kills):
        read_fd, write_fd = os.pipe()
        child = context.Process(target=_child, args=(kind, str(folder), write_fd), daemon=True)
        child.start()
        os.close(write_fd)
        ready, _, _ = select.select([read_fd], [], [], 10)
        assert ready and os.read(read_fd, 1) == b"R"
        delay = rng.uniform(0.0, 0.25)
        delays.append(delay)
        time.sleep(delay)
        assert child.pid is not None
        os.kill(child.pid, signal.SIGKILL)
        child.join(10)
        assert child.exitcode == -signal.SIGKILL
        confirmed = 0
        while True:
            chunk = os.read(read_fd, 65536)
            if not chunk:
                break
            confirmed += chunk.count(b".")
        os.close(read_fd)
        total += confirmed
        previous = _check(kind, folder, confirmed, previous)
    torn = 0
    if kind == "log":
        for raw in (folder / "session.jsonl").read_bytes().split(b"\n"):
            try:
                json.loads(raw or b"{}")
            except ValueError:
                torn += 1
    return {"kills": kills, "operations": total, "mean_delay": round(sum(delays) / len(delays), 3),
            "torn_log_lines": torn, "temp_files_left": len(list(folder.glob(".*.tmp")))}


@pytest.mark.slow
@pytest.mark.parametrize("kind", sorted(WRITERS))
def test_sigkill_never_leaves_a_partial_file(tmp_path: Path, kind: str) -> None:
    """10 kills per writer (40 in all) at random moments: every destination whole, nothing done lost."""
    stats = _kill_many(kind, tmp_path, KILLS_PER_WRITER, seed=sum(map(ord, kind)))
    assert stats["operations"] > 0  # the child did get work done between kills
    print(f"\n{kind}: {stats}")


@pytest.mark.slow
@pytest.mark.parametrize("kind", sorted(WRITERS))
def test_sigkill_never_leaves_a_partial_file_many(tmp_path: Path, kind: str) -> None:
    """The same with 50 kills per writer (200 in all)."""
    stats = _kill_many(kind, tmp_path, SLOW_KILLS_PER_WRITER, seed=7)
    print(f"\n{kind}: {stats}")


@pytest.mark.slow
def test_killing_the_real_shell_mid_session(tmp_path: Path) -> None:
    """``actorsh --script - --json`` fed continuously and SIGKILLed, 4 times in the same folder."""
    from actorsh.bvh import validate_bvh_text
    from actorsh.nlu.user_lexicon import UserLexicon
    from actorsh.shell.log import read_log

    env = child_env(tmp_path / "home")
    out = tmp_path / "out"
    rng = random.Random(4)
    script = "".join(f"{w}\n" for w in ["うきうき", "全然違う", "惜しい", "ちょっと違う", "とぼとぼ", "もっと", "てくてく", "2",
                                        "ずかずか", "戻して", "もう一回"] * 40)
    answered_total = 0
    for round_ in range(4):
        child = subprocess.Popen([sys.executable, "-m", "actorsh", "--script", "-", "--json", "--out", str(out)],
                                 stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env,
                                 cwd=tmp_path)
        assert child.stdin is not None and child.stdout is not None
        try:
            child.stdin.write(script.encode("utf-8"))
            child.stdin.flush()
        except BrokenPipeError:
            pass
        first = child.stdout.readline()  # started and answering
        assert json.loads(first)["line"] == 1
        time.sleep(rng.uniform(0.05, 0.6))
        child.send_signal(signal.SIGKILL)
        rest = child.stdout.read()
        child.wait(10)
        answered = 1 + rest.count(b"\n")
        answered_total += answered
        turns = [r for r in read_log(out / "session.jsonl") if r["event"] == "turn"]
        starts = [r for r in read_log(out / "session.jsonl") if r["event"] == "start"]
        assert len(starts) == round_ + 1  # every session's start record survives the previous torn line
        assert len(turns) >= answered_total  # every answered line was logged first
        for path in out.glob("*.bvh"):
            text = path.read_text(encoding="utf-8")
            assert not [i for i in validate_bvh_text(text) if i.severity == "error"], path
        learned = tmp_path / "home" / "learned_words.json"
        if learned.exists():
            UserLexicon.load(learned)
