"""Build time and peak memory of the emotion model at 450 … 100 000 walks.

Every measurement runs in a fresh subprocess, so its peak resident memory (``ru_maxrss``) is
its own. Features are synthetic: 40 DOFs × (DC + 3 harmonics), a Gaussian mixture of
4 classes × 55 sub-styles (220 components, as the paper's 220 emotion words); 10 DOFs carry
the class, 8 are loud nuisance DOFs (what the F_k weights are for), the rest are noise.

At 20 000 walks the exact and the micro-cluster trees are built on the same data and their
18- and 72-cuts compared by the adjusted Rand index. A second design with only 12 sub-styles
per class (48 components, fewer than 72) shows that its 72-cut is unstable in itself: the
exact tree of the same data perturbed by 1 % of the noise already disagrees with it about
as much as the micro tree does.

Usage::

    python benchmarks/bench_model.py            # the full table (≈ 6 minutes, 3.5 GB peak)
    python benchmarks/bench_model.py --quick    # 450 and 5 000 only
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

from actorsh.model.agreement import adjusted_rand_index

CLASSES = ("joy", "sad", "angry", "fear")


def synthetic_corpus(n: int, seed: int = 0, n_dofs: int = 40, styles: int = 55,
                     perturb: float = 0.0) -> tuple[np.ndarray, list[str]]:
    """Gaussian-mixture features.

    Returns
    -------
    features : np.ndarray
        Complex, shape ``(n, n_dofs, 4)``; DC terms real.
    labels : list[str]
        ``n`` basic-emotion labels.
    """
    rng = np.random.default_rng(seed)
    shape = (n_dofs, 4)

    def cplx(scale: np.ndarray | float, size: tuple[int, ...]) -> np.ndarray:
        return scale * (rng.normal(size=size) + 1j * rng.normal(size=size))

    informative = np.zeros(n_dofs)
    informative[:10] = 1.0
    nuisance = np.full(n_dofs, 0.5)
    nuisance[-8:] = 2.5
    class_means = cplx(1.5 * informative[:, None], (4, *shape))
    style_means = cplx(0.7, (4, styles, *shape))
    cls = rng.integers(0, 4, size=n)
    sty = rng.integers(0, styles, size=n)
    noise = cplx(nuisance[:, None], (n, *shape))
    feats = class_means[cls] + style_means[cls, sty] + noise
    if perturb:
        feats += cplx(perturb * nuisance[:, None], (n, *shape))
    feats[:, :, 0] = feats[:, :, 0].real + 10.0
    return feats, [CLASSES[c] for c in cls]


def _child(n: int, method: str, styles: int, perturb: float, out: str | None) -> None:
    """Build one model and print ``{"seconds", "peak_mb", ...}`` as JSON."""
    from actorsh.model import build_model

    feats, labels = synthetic_corpus(n, styles=styles, perturb=perturb)
    ids = [f"m{i:06d}" for i in range(n)]
    start = time.perf_counter()
    model = build_model(feats, labels, ids, weighted=True, method=method)
    seconds = time.perf_counter() - start
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    if out:
        np.savez(out, cluster18=model.cluster18, cluster72=model.cluster72)
    print(json.dumps({"n": n, "method": method, "seconds": seconds, "peak_mb": peak_mb,
                      "units": model.n_units, "c18": model.n_clusters(18), "c72": model.n_clusters(72)}))


def _run(n: int, method: str, styles: int = 55, perturb: float = 0.0, out: str | None = None) -> dict:
    cmd = [sys.executable, os.path.abspath(__file__), "--child", str(n), method, str(styles), str(perturb)]
    done = subprocess.run(cmd + ([out] if out else []), capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def _load_time(n: int, repeats: int = 20) -> float:
    """Median seconds of :func:`load_model` for an ``n``-walk model (in this process)."""
    from actorsh.model import build_model, load_model, save_model

    feats, labels = synthetic_corpus(n)
    model = build_model(feats, labels, [f"m{i:06d}" for i in range(n)], content_hash="bench")
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "model.npz")
        save_model(model, path)
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            load_model(path, "bench")
            times.append(time.perf_counter() - start)
    return float(np.median(times))


def _ari_lines(tmp: str, title: str, a: str, b: str) -> list[str]:
    first, second = np.load(os.path.join(tmp, a)), np.load(os.path.join(tmp, b))
    return [f"  {title}, {level} clusters: ARI {adjusted_rand_index(first[f'cluster{level}'], second[f'cluster{level}']):.3f}"
            for level in (18, 72)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--child", nargs="+", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        c = args.child
        _child(int(c[0]), c[1], int(c[2]), float(c[3]), c[4] if len(c) > 4 else None)
        return 0
    # (walks, method, sub-styles per class, perturbation, file for the cuts)
    plan = [(450, "exact", 55, 0.0, None), (5000, "exact", 55, 0.0, None)]
    if not args.quick:
        plan += [(20000, "exact", 55, 0.0, "w-exact.npz"), (20000, "micro", 55, 0.0, "w-micro.npz"),
                 (100000, "micro", 55, 0.0, None),
                 (20000, "exact", 12, 0.0, "b-exact.npz"), (20000, "micro", 12, 0.0, "b-micro.npz"),
                 (20000, "exact", 12, 0.01, "b-perturbed.npz")]
    print(f"{'walks':>7} {'method':<6} {'styles':>6} {'perturb':>7} {'units':>6} {'build s':>8} {'peak MB':>8}")
    with tempfile.TemporaryDirectory() as tmp:
        for n, method, styles, perturb, out in plan:
            row = _run(n, method, styles, perturb, os.path.join(tmp, out) if out else None)
            print(f"{n:>7} {method:<6} {4 * styles:>6} {perturb:>7.2f} {row['units']:>6} "
                  f"{row['seconds']:>8.1f} {row['peak_mb']:>8.0f}", flush=True)
        if not args.quick:
            print("agreement at 20000 walks:")
            for line in (_ari_lines(tmp, "220 components, exact vs micro", "w-exact.npz", "w-micro.npz")
                         + _ari_lines(tmp, "48 components, exact vs micro", "b-exact.npz", "b-micro.npz")
                         + _ari_lines(tmp, "48 components, exact vs exact of data + 1 % noise",
                                      "b-exact.npz", "b-perturbed.npz")):
                print(line)
    for n in (450, 5000):
        print(f"load_model, {n} walks: {1000 * _load_time(n):.1f} ms (median of 20)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
