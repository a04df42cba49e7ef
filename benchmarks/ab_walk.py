"""Interleaved A/B of walk synthesis in two source trees, by CPU time, on one core.

Run: ``.venv/bin/python benchmarks/ab_walk.py TREE_A TREE_B [--rounds N] [--batch M]``, e.g. main's
tree exported with ``git -C /work/main archive HEAD | tar -x -C /tmp/mainA`` against this checkout.

On a machine shared with other jobs, wall-clock timings of two runs a minute apart differ by
±50 %. Here one worker process per tree (``PYTHONPATH`` = the tree) generates the same batches of
``bench_walk.py``'s walks (random parameter vectors, 4 s at 60 fps) in turn, A then B, then B
then A, both pinned to the same core, and each walk is timed by the process's CPU time, which
excludes the time the worker waits for the core. Prints each tree's median of batch medians and
the median of the per-round ratios B / A with its interquartile range.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

WALKS = 300


def worker() -> None:
    """Read ``start count`` lines; answer each with the median CPU ms of those walks."""
    import numpy as np

    from actorsh.motion import gait, params

    rng = np.random.default_rng(0)
    settings = [params.random_params(rng) for _ in range(WALKS)]
    gait.generate(seconds=4.0, fps=60.0)  # warm caches and imports
    print(gait.__file__, flush=True)
    for line in sys.stdin:
        start, count = map(int, line.split())
        times = []
        for index in range(start, start + count):
            begin = time.process_time()
            gait.generate(settings[index % WALKS], seconds=4.0, fps=60.0, seed=index % WALKS)
            times.append((time.process_time() - begin) * 1e3)
        print(statistics.median(times), flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tree_a")
    parser.add_argument("tree_b")
    parser.add_argument("--rounds", type=int, default=40)
    parser.add_argument("--batch", type=int, default=30)
    args = parser.parse_args()
    core = {sorted(os.sched_getaffinity(0))[0]}

    def spawn(tree: str) -> subprocess.Popen[str]:
        process = subprocess.Popen(
            [sys.executable, os.path.abspath(__file__), "--worker"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            text=True, env=dict(os.environ, PYTHONPATH=os.path.abspath(tree)), cwd=os.path.abspath(tree),
            preexec_fn=lambda: os.sched_setaffinity(0, core),
        )
        print(f"{tree}: {process.stdout.readline().strip()}")  # which gait.py it imported
        return process

    workers = {"a": spawn(args.tree_a), "b": spawn(args.tree_b)}
    medians: dict[str, list[float]] = {"a": [], "b": []}
    ratios = []
    for round_index in range(args.rounds):
        start = (round_index * args.batch) % WALKS
        for name in ("a", "b") if round_index % 2 == 0 else ("b", "a"):
            workers[name].stdin.write(f"{start} {args.batch}\n")
            workers[name].stdin.flush()
            medians[name].append(float(workers[name].stdout.readline()))
        ratios.append(medians["b"][-1] / medians["a"][-1])
    for process in workers.values():
        process.stdin.close()
        process.wait()
    ratios.sort()
    print(f"{args.rounds} rounds of {args.batch} walks, CPU time, one core")
    print(f"A median {statistics.median(medians['a']):.3f} ms, B median {statistics.median(medians['b']):.3f} ms; "
          f"B / A median {statistics.median(ratios):.3f} (IQR {ratios[len(ratios) // 4]:.3f}–{ratios[3 * len(ratios) // 4]:.3f})")


if __name__ == "__main__":
    if sys.argv[1:] == ["--worker"]:
        worker()
    else:
        main()
