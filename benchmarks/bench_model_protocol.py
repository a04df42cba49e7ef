"""Model build time, memory and exact-vs-micro agreement on corpora from the protocol.

Large corpora are made the way the shipped one is: the collection protocol
(:func:`actorsh.corpus.protocol.run_protocol`) run again with other seeds — each run is 8 new
virtual subjects × 60 situations → 450 walks — until the wanted size is reached (20 000 walks
≈ 45 runs = 360 subjects). Features are computed from the generated walks exactly as for the
shipped corpus (:func:`actorsh.model.source.compute_features`), in 2 worker processes, and
cached in ``--cache`` so the timing runs can be repeated.

Then, each in a fresh subprocess (so that peak RSS is its own): the weighted model built
with ``method="auto"`` at every size (SciPy's exact Ward up to 8 000 walks, the matrix-free
exact tree of :mod:`actorsh.model.rnn` above), and at the agreement size (20 000) also
SciPy's exact Ward and the k-means micro-cluster approximation, with the adjusted Rand index
of each one's 18- and 72-cuts against SciPy's.

Usage::

    python benchmarks/bench_model_protocol.py --sizes 5000 20000 100000
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

RUN_SIZE = 450


def _one_run(seed: int) -> tuple[np.ndarray, list[str]]:
    from actorsh.corpus.protocol import run_protocol
    from actorsh.model.source import compute_features

    corpus = run_protocol(seed=seed).corpus
    return compute_features(corpus.walks), [walk.basic for walk in corpus.walks]


def protocol_features(n_walks: int, cache: Path, workers: int = 2) -> tuple[np.ndarray, list[str]]:
    """Features and basic-emotion labels of ``n_walks`` protocol walks (runs with seeds 1, 2, …)."""
    runs = -(-n_walks // RUN_SIZE)
    path = cache / f"protocol-{runs}.npz"
    if path.exists():
        data = np.load(path)
        return data["features"][:n_walks], list(data["labels"][:n_walks])
    started = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(_one_run, range(1, runs + 1), chunksize=4))
    features = np.concatenate([r[0] for r in results])
    labels = [label for r in results for label in r[1]]
    cache.mkdir(parents=True, exist_ok=True)
    np.savez(path, features=features, labels=np.array(labels))
    print(f"# generated {len(labels)} protocol walks ({runs} runs × 8 subjects) and their features "
          f"in {time.perf_counter() - started:.0f} s with {workers} processes", flush=True)
    return features[:n_walks], labels[:n_walks]


def _measure(args: argparse.Namespace) -> None:
    """Child process: build one model and report time, peak memory and its cuts."""
    import resource

    from actorsh.model import build_model

    data = np.load(args.features)
    features, labels = data["features"][: args.n], list(data["labels"][: args.n])
    ids = [f"w{i}" for i in range(len(labels))]
    started = time.perf_counter()
    model = build_model(features, labels, ids, weighted=True, method=args.method)
    seconds = time.perf_counter() - started
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    extra = {"points": model.scaled(features).astype(np.float32)} if args.method == "exact" else {}
    np.savez(args.cuts, c18=model.cluster18, c72=model.cluster72, **extra)
    print(json.dumps({"n": len(labels), "method": model.method, "seconds": seconds, "peak_mb": peak_mb}))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[450, 5000, 20000, 100000])
    parser.add_argument("--cache", type=Path, default=Path(".bench-cache"))
    parser.add_argument("--agreement-at", type=int, default=20000)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--features", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--cuts", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--n", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--method", default="auto", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        _measure(args)
        return

    largest = max(args.sizes)
    features, labels = protocol_features(largest, args.cache)
    print(f"machine: {os.cpu_count()} cores; Python {sys.version.split()[0]}")
    print("| walks | method | build s | peak MB |")
    print("|---|---|---|---|")
    cuts = {}
    for n in sorted(set(args.sizes)):
        methods = ["exact", "rnn", "micro"] if n == args.agreement_at else ["auto"]
        # Each child reads only its own walks, so its peak memory is the model's, not the cache's.
        feature_file = args.cache / f"features-{n}.npz"
        np.savez(feature_file, features=features[:n], labels=np.array(labels[:n]))
        for method in methods:
            cut_file = args.cache / f"cuts-{n}-{method}.npz"
            done = subprocess.run(
                [sys.executable, __file__, "--child", "--features", str(feature_file), "--cuts", str(cut_file),
                 "--n", str(n), "--method", method],
                capture_output=True, text=True, check=True,
            )
            result = json.loads(done.stdout.strip().splitlines()[-1])
            print(f"| {result['n']} | {result['method']} | {result['seconds']:.1f} | {result['peak_mb']:.0f} |", flush=True)
            cuts[(n, method)] = np.load(cut_file)
    if (args.agreement_at, "exact") in cuts:
        _agreement(labels[: args.agreement_at], cuts)


def _agreement(labels: list[str], cuts: dict) -> None:
    """ARI of each method's cuts against SciPy's exact Ward, beside Ward's objective.

    For scale, also the ARI between SciPy's tree and SciPy's tree of the same data with 1 %
    Gaussian noise (protocol corpora are a continuum, so Ward's cuts move with the data), and
    the within-cluster sum of squares (the quantity Ward minimises) relative to SciPy's.
    """
    from scipy.cluster.hierarchy import fcluster, linkage

    from actorsh.model.agreement import adjusted_rand_index

    n = len(labels)
    exact = cuts[(n, "exact")]
    points = exact["points"].astype(float)
    noisy = points + np.random.default_rng(1).normal(0.0, 0.01 * points.std(), points.shape)
    perturbed = linkage(noisy, method="ward")

    def sse(partition: np.ndarray) -> float:
        total = 0.0
        for cluster in np.unique(partition):
            members = points[partition == cluster]
            total += float(((members - members.mean(axis=0)) ** 2).sum())
        return total

    for level, count in (("c18", 18), ("c72", 72)):
        other = fcluster(perturbed, count, "maxclust")
        line = [f"{count}-cut at {n} walks, ARI vs SciPy exact:"]
        for method in ("rnn", "micro"):
            mine = cuts[(n, method)][level]
            line.append(f"{method} {adjusted_rand_index(exact[level], mine):.3f} "
                        f"(within-cluster SS / exact {sse(mine) / sse(exact[level]):.4f});")
        line.append(f"exact of data + 1 % noise {adjusted_rand_index(exact[level], other):.3f} "
                    f"(SS {sse(other) / sse(exact[level]):.4f})")
        print(" ".join(line))


if __name__ == "__main__":
    main()
