"""Benchmark: synthesis + BVH text of one 4-second walk at 60 fps, pinned to one core.

Run: ``.venv/bin/python benchmarks/bench_walk.py [--repeats N]``. Prints median and p95
times of generation, text formatting and both together, and walks per second.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import numpy as np

from actorsh.bvh import format_bvh
from actorsh.motion import gait, params
from actorsh.motion.export import motion_to_document


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=300)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    rng = np.random.default_rng(0)
    settings = [params.random_params(rng) for _ in range(args.repeats)]
    gait.generate(seconds=4.0, fps=60.0)  # warm caches and imports
    generate_ms, format_ms, total_ms = [], [], []
    for index, values in enumerate(settings):
        start = time.perf_counter()
        motion = gait.generate(values, seconds=4.0, fps=60.0, seed=index)
        middle = time.perf_counter()
        format_bvh(motion_to_document(motion))
        end = time.perf_counter()
        generate_ms.append((middle - start) * 1e3)
        format_ms.append((end - middle) * 1e3)
        total_ms.append((end - start) * 1e3)

    def row(name: str, values: list[float]) -> str:
        p95 = float(np.percentile(values, 95))
        return f"| {name} | {statistics.median(values):.2f} | {p95:.2f} |"

    print(f"machine: {platform.machine()} {platform.processor() or ''} python {platform.python_version()} numpy {np.__version__}, one core")
    print(f"{args.repeats} random parameter vectors, 4 s walks at 60 fps (whole cycles; ~{motion.n_frames} frames)")
    print("| step | median ms | p95 ms |")
    print("|---|---|---|")
    print(row("synthesis", generate_ms))
    print(row("BVH text", format_ms))
    print(row("synthesis + BVH text", total_ms))
    print(f"walks per second (synthesis + text, one core): {1000.0 / statistics.mean(total_ms):.0f}")
    default_ms = []
    for index in range(args.repeats):
        start = time.perf_counter()
        motion = gait.generate(seconds=4.0, fps=60.0, seed=index)
        format_bvh(motion_to_document(motion))
        default_ms.append((time.perf_counter() - start) * 1e3)
    print(f"default parameters ({motion.n_frames} frames, {motion.n_frames / 60:.2f} s): "
          f"synthesis + text median {statistics.median(default_ms):.2f} ms, p95 {np.percentile(default_ms, 95):.2f} ms")


if __name__ == "__main__":
    main()
