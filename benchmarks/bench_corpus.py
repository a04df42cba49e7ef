"""Time of ``actorsh corpus build`` and of its stages.

Stages: the whole protocol (480 walks generated at 2 cycles × 30 fps and checked),
generation alone, the physical check alone, writing the file, and the cue measurement of
``docs/corpus.md``. Each is the best of ``--repeat`` runs.

Usage::

    python benchmarks/bench_corpus.py             # 3 repeats
    python benchmarks/bench_corpus.py --repeat 1 --json
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path
from typing import Callable

from actorsh.cli import main as actorsh_main
from actorsh.corpus.protocol import CHECK_CYCLES, CHECK_FPS, physical_check, run_protocol
from actorsh.corpus.cues import corpus_cues
from actorsh.motion import gait


def best_of(repeat: int, job: Callable[[], object]) -> float:
    """Smallest wall time of ``repeat`` runs of ``job``, seconds."""
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        job()
        times.append(time.perf_counter() - started)
    return min(times)


def main() -> None:
    """Print the timings."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    collection = run_protocol(0)  # warm caches (lexicon, imports)
    trials = collection.trials
    motions = [gait.generate(t.params, cycles=CHECK_CYCLES, fps=CHECK_FPS, seed=t.seed) for t in trials]
    with tempfile.TemporaryDirectory() as folder:
        results = {
            "corpus_build_command_s": best_of(args.repeat, lambda: actorsh_main(["corpus", "build", "--out", folder])),
            "protocol_s": best_of(args.repeat, lambda: run_protocol(0)),
            "generate_480_s": best_of(args.repeat, lambda: [
                gait.generate(t.params, cycles=CHECK_CYCLES, fps=CHECK_FPS, seed=t.seed) for t in trials]),
            "check_480_s": best_of(args.repeat, lambda: [physical_check(m) for m in motions]),
            "cues_450_s": best_of(args.repeat, lambda: corpus_cues(collection.corpus)),
        }
        results["file_bytes"] = (Path(folder) / "corpus.tsv").stat().st_size
    if args.json:
        print(json.dumps(results))
        return
    for name, value in results.items():
        print(f"{name:<24} {value:10.3f}" if isinstance(value, float) else f"{name:<24} {value:10d}")


if __name__ == "__main__":
    main()
