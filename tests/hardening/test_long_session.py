"""A long session in-process: bounded memory, stable turn latency, undo still works.

The full 10,000-turn figures come from ``benchmarks/bench_long_session.py`` (see
``docs/reliability.md``); this is the lighter guard: 2,000 turns of the same realistic
script through :meth:`actorsh.shell.stage.Shell.run_line`.
"""

from __future__ import annotations

import importlib.util
import statistics
import time
from pathlib import Path
from types import ModuleType

import pytest

from tests.hardening.conftest import REPO

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)

TURNS = 2_000
WARMUP = 200
BLOCK = 450
MAX_GROWTH_MB = 20.0


def _bench() -> ModuleType:
    spec = importlib.util.spec_from_file_location("bench_long_session", REPO / "benchmarks" / "bench_long_session.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_two_thousand_turns_keep_memory_and_latency_flat(tmp_path: Path, home: Path) -> None:
    """RSS grows < 20 MB after warm-up; the last block's median latency ≤ 2× the first's."""
    from actorsh.shell.history import UNDO_LIMIT

    bench = _bench()
    shell = bench.build(tmp_path / "out", home)
    lines = list(bench.script(TURNS, seed=3))
    medians: list[float] = []
    block: list[float] = []
    try:
        for number, line in enumerate(lines, start=1):
            started = time.perf_counter()
            shell.run_line(line)
            elapsed = time.perf_counter() - started
            if number == WARMUP:
                rss_warm = bench.rss_mb()
            elif number > WARMUP:
                block.append(elapsed)
                if len(block) == BLOCK:
                    medians.append(statistics.median(block))
                    block = []
        growth = bench.rss_mb() - rss_warm
        assert len(shell.session.history) <= UNDO_LIMIT
        undo = shell.run_line("戻して")
        assert undo["intent"] == "undo" and undo["motion"] is not None
    finally:
        shell.close()
    print(f"\nlong session: {TURNS} turns, RSS growth {growth:.1f} MB, block medians "
          + ", ".join(f"{m * 1000:.2f} ms" for m in medians))
    assert growth < MAX_GROWTH_MB
    assert medians[-1] <= 2 * medians[0] + 0.002  # + 2 ms: fsync jitter on a shared machine


def test_undo_history_is_bounded_but_undo_keeps_working(tmp_path: Path, home: Path,
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    """With a small limit: history never exceeds it, and 戻して walks back through it to the end."""
    from actorsh.shell import history as history_module
    from tests.hardening.conftest import make_shell

    monkeypatch.setattr(history_module, "UNDO_LIMIT", 5)
    shell = make_shell("--json --seed 2", tmp_path / "out")
    try:
        shown = [shell.run_line(text)["motion"]["id"] for text in ["うきうき"] + ["惜しい"] * 12]
        assert len(shell.session.history) == 5
        back = [shell.run_line("戻して") for _ in range(7)]
    finally:
        shell.close()
    assert [r["motion"]["id"] for r in back[:5]] == shown[-2:-7:-1]
    assert all(r["intent"] == "undo" for r in back)
    assert back[5]["motion"]["id"] == back[4]["motion"]["id"]  # nothing more to go back to: stays
