"""Long sessions: memory growth and turn latency over 10,000 turns of one script.

Runs a realistic mixed script (emotion words, the three feedback phrases, degree words,
決定 with satisfaction, undo, replay, unknown words and their answers, help, noise) through
:meth:`actorsh.shell.stage.Shell.run_line` — the core of ``actorsh --script FILE --json`` —
writing walks and the session log into a temporary folder, exactly as the CLI does.

Reports, per block of 1,000 turns: RSS at the block's end (``/proc/self/status`` VmRSS,
else ``resource`` peak), and the median / p95 / max turn latency. Growth is measured from
the end of a warm-up (the first 200 turns: lazy indexes, first walks) to the end.

Usage::

    python benchmarks/bench_long_session.py [--turns 10000] [--block 1000] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path
from typing import Any, Iterator

WARMUP = 200

_WORDS = ["うきうき", "とぼとぼ", "嬉しそうに歩いて", "もっと怒って", "ずかずか", "びくびく", "わくわく", "しょんぼり", "ぷんぷん",
          "おどおど", "楽しい", "悲しい", "怖い", "イライラ", "のしのし", "ルンルン"]
_FEEDBACK = ["全然違う", "ちょっと違う", "惜しい", "惜しい", "ちょっと違う", "全然違う、もっと怒って", "もっと", "少し"]
_OTHER = ["戻して", "もう一回", "?", "asdf", "", "😊", "てくてく", "1", "ぽてぽて", "3"]


def script(turns: int, seed: int = 0) -> Iterator[str]:
    """A realistic mixed script of ``turns`` lines (deterministic for a seed)."""
    rng = random.Random(seed)
    count = 0
    while count < turns:
        search = [rng.choice(_WORDS)]
        search += [rng.choice(_FEEDBACK) for _ in range(rng.randrange(1, 9))]
        if rng.random() < 0.3:
            search.append(rng.choice(_OTHER))
        search.append(rng.choice(["決定 4", "決定", "いいね 5"]))
        if search[-1] == "決定":
            search.append(str(rng.randrange(1, 6)))
        for line in search:
            if count >= turns:
                return
            count += 1
            yield line


def rss_mb() -> float:
    """Resident set size now, in MB (``/proc/self/status``), else peak RSS from ``resource``."""
    try:
        with open("/proc/self/status", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    import resource

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


def build(out: Path, home: Path) -> Any:
    """A shell assembled exactly as ``actorsh --script - --json --seed 1 --out OUT`` would."""
    os.environ["ACTORSH_HOME"] = str(home)
    from actorsh.cli import build_parser
    from actorsh.shell.main import build_shell

    args = build_parser().parse_args(["--script", "-", "--json", "--seed", "1", "--out", str(out)])
    return build_shell(args)


def run(turns: int, block: int, trace: bool = False) -> dict[str, Any]:
    """Run the benchmark; the result as a JSON-ready dict."""
    with tempfile.TemporaryDirectory(prefix="actorsh-long-") as tmp:
        shell = build(Path(tmp) / "out", Path(tmp) / "home")
        if trace:
            tracemalloc.start()
        blocks: list[dict[str, Any]] = []
        latencies: list[float] = []
        rss_warm = rss_start = rss_mb()
        traced_warm = 0
        started = time.perf_counter()
        try:
            for number, line in enumerate(script(turns), start=1):
                t0 = time.perf_counter()
                record = shell.run_line(line)
                latencies.append(time.perf_counter() - t0)
                json.dumps(record, ensure_ascii=False)
                if number == WARMUP:
                    rss_warm = rss_mb()
                    traced_warm = tracemalloc.get_traced_memory()[0] if trace else 0
                if number % block == 0 or number == turns:
                    ms = sorted(x * 1000 for x in latencies)
                    blocks.append({
                        "turns": number, "rss_mb": round(rss_mb(), 1),
                        "median_ms": round(statistics.median(ms), 2),
                        "p95_ms": round(ms[int(0.95 * (len(ms) - 1))], 2), "max_ms": round(ms[-1], 1),
                        **({"traced_mb": round(tracemalloc.get_traced_memory()[0] / 2**20, 1)} if trace else {}),
                    })
                    latencies = []
        finally:
            shell.close()
        elapsed = time.perf_counter() - started
        walks = len(list((Path(tmp) / "out").glob("[0-9]*.bvh")))
    result = {
        "turns": turns, "seconds": round(elapsed, 1), "walks_written": walks,
        "rss_start_mb": round(rss_start, 1), "rss_after_warmup_mb": round(rss_warm, 1),
        "rss_end_mb": blocks[-1]["rss_mb"], "growth_mb": round(blocks[-1]["rss_mb"] - rss_warm, 1),
        "first_block_median_ms": blocks[0]["median_ms"], "last_block_median_ms": blocks[-1]["median_ms"],
        "blocks": blocks,
    }
    if trace:
        result["traced_growth_mb"] = round((tracemalloc.get_traced_memory()[0] - traced_warm) / 2**20, 1)
        tracemalloc.stop()
    return result


def main(argv: list[str] | None = None) -> int:
    """Command line: print the table (or JSON)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--turns", type=int, default=10_000)
    parser.add_argument("--block", type=int, default=1_000)
    parser.add_argument("--trace", action="store_true", help="also measure with tracemalloc (slower)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    os.environ.setdefault("XDG_CACHE_HOME", tempfile.mkdtemp(prefix="actorsh-cache-"))
    result = run(args.turns, args.block, args.trace)
    if args.json:
        print(json.dumps(result, ensure_ascii=False))
        return 0
    print(f"{result['turns']} turns in {result['seconds']} s, {result['walks_written']} walks written")
    print(f"RSS: start {result['rss_start_mb']} MB, after {WARMUP} turns {result['rss_after_warmup_mb']} MB, "
          f"end {result['rss_end_mb']} MB → growth {result['growth_mb']} MB")
    if "traced_growth_mb" in result:
        print(f"tracemalloc growth after warm-up: {result['traced_growth_mb']} MB")
    print(f"{'turns':>7} {'RSS MB':>8} {'median ms':>10} {'p95 ms':>8} {'max ms':>8}")
    for row in result["blocks"]:
        print(f"{row['turns']:>7} {row['rss_mb']:>8} {row['median_ms']:>10} {row['p95_ms']:>8} {row['max_ms']:>8}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
