"""How fragile exact Ward's cuts are on protocol corpora: drop one walk, compare the cuts.

Reads the scaled points that ``bench_model_protocol.py`` saved with SciPy's exact cuts at
20 000 walks (``.bench-cache/cuts-20000-exact.npz``), builds SciPy's Ward tree again
without one walk (for a few walks), and prints the adjusted Rand index of the 18- and
72-cuts against the full tree's, on the walks both contain. Two builds run at a time
(SciPy's linkage uses one core); ≈ 50 s and 3.3 GB each.

Usage::

    python benchmarks/bench_model_protocol.py --sizes 20000   # once, makes the cache
    python benchmarks/ward_stability.py --drop 0 7777 13000 19999
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np


def _without(path: str, drop: int) -> tuple[int, float, float]:
    from scipy.cluster.hierarchy import fcluster, linkage

    from actorsh.model.agreement import adjusted_rand_index

    data = np.load(path)
    points = data["points"].astype(float)
    keep = np.ones(points.shape[0], dtype=bool)
    keep[drop] = False
    tree = linkage(points[keep], method="ward")
    return (drop, adjusted_rand_index(data["c18"][keep], fcluster(tree, 18, "maxclust")),
            adjusted_rand_index(data["c72"][keep], fcluster(tree, 72, "maxclust")))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cuts", type=Path, default=Path(".bench-cache/cuts-20000-exact.npz"))
    parser.add_argument("--drop", type=int, nargs="+", default=[0, 7777, 13000, 19999])
    args = parser.parse_args()
    with ProcessPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(_without, [str(args.cuts)] * len(args.drop), args.drop))
    print("| walk left out | ARI 18-cut | ARI 72-cut |")
    print("|---|---|---|")
    for drop, ari18, ari72 in results:
        print(f"| {drop} | {ari18:.3f} | {ari72:.3f} |")


if __name__ == "__main__":
    main()
