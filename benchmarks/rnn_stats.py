"""What the matrix-free Ward build does on protocol corpora: rounds, searches, float64 redos.

Scales the cached protocol features exactly as ``build_model`` does (weighted), runs
:func:`actorsh.model.rnn.rnn_ward_linkage` and prints its statistics and time, plus the
throughput of one of its float32 matrix products (a 512-row block against all walks).

Usage::

    python benchmarks/bench_model_protocol.py --sizes 20000 100000   # once, for the cache
    python benchmarks/rnn_stats.py [--sizes 20000 100000]
"""

from __future__ import annotations

import argparse
import resource
import time
from pathlib import Path

import numpy as np


def scaled_points(n: int, cache: Path) -> np.ndarray:
    """The weighted model's scaled feature vectors of the first ``n`` cached walks."""
    from actorsh.model.features import as_real
    from actorsh.model import weights

    data = np.load(cache / f"features-{n}.npz")
    features, labels = data["features"], tuple(str(v) for v in data["labels"])
    real = as_real(features)
    mean, std = weights.column_stats(real)
    f_ratio = weights.variance_ratio(weights.standardise(real, mean, std), labels, features.shape[1])
    scale = weights.feature_scale(std, f_ratio)
    used = scale > 0
    return ((real - mean) * scale)[:, used]


def gemm_rate(points: np.ndarray, rows: int = 512, repeats: int = 5) -> float:
    """Multiply-adds per second of ``(rows × D+1) @ (D+1 × N)`` in float32."""
    left = np.ascontiguousarray(points[:rows], dtype=np.float32)
    left = np.concatenate([left, np.ones((rows, 1), np.float32)], axis=1)
    right = np.ascontiguousarray(np.concatenate([points, np.ones((points.shape[0], 1))], axis=1).T, dtype=np.float32)
    left @ right  # warm up the BLAS threads
    started = time.perf_counter()
    for _ in range(repeats):
        left @ right
    seconds = (time.perf_counter() - started) / repeats
    return rows * right.shape[0] * right.shape[1] / seconds


def main() -> None:
    from actorsh.model.rnn import rnn_ward_linkage

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[20000, 100000])
    parser.add_argument("--cache", type=Path, default=Path(".bench-cache"))
    args = parser.parse_args()
    print("| walks | rounds | row searches | per walk | float64 redos | handed over | build s | GEMM G multiply-adds/s |")
    print("|---|---|---|---|---|---|---|---|")
    for n in args.sizes:
        points = scaled_points(n, args.cache)
        started = time.perf_counter()
        _, stats = rnn_ward_linkage(points)
        seconds = time.perf_counter() - started
        print(f"| {n} | {stats.rounds} | {stats.rows_searched} | {stats.rows_searched / n:.2f} | "
              f"{stats.redone} ({100 * stats.redone / stats.rows_searched:.1f} %) | {stats.handed_over} | "
              f"{seconds:.1f} | {gemm_rate(points) / 1e9:.0f} |", flush=True)
    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
