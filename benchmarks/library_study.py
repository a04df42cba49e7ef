"""The Bandai Namco walk sample through ``corpus import``: F weights, 7-cluster purity and a
permutation test against shuffled style labels.

For the 28 walks (7 styles × 4 takes) it reports

* the style F weights ``F_k`` (top DOFs) of the weighted model,
* the purity of the Ward tree cut into 7 clusters (share of clips whose cluster's majority
  style is their own), weighted vs unweighted,
* leave-one-out 1-nearest-neighbour style accuracy, F weights computed without the held-out
  clip (the purity above uses F weights from all labels, so it is optimistic for the
  weighted tree),
* a permutation test: the style labels are shuffled ``--shuffles`` times; each time the
  weighted model is rebuilt (its F weights and so its tree depend on the labels) and the
  unweighted tree is re-scored (its tree does not). The p-value of an observed value ``x``
  is ``(1 + #{shuffled ≥ x}) / (1 + shuffles)``.

Usage::

    python benchmarks/library_study.py                      # imports the shared sample
    python benchmarks/library_study.py --library /tmp/lib   # an already imported library
    python benchmarks/library_study.py --shuffles 200 --json
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path
from typing import Sequence

import numpy as np

from actorsh.model.features import as_real
from actorsh.library import load_library
from actorsh.library.importer import import_library
from actorsh.model import build_model
from actorsh.model import weights
from actorsh.model.tree import cut
from actorsh.motion.skeleton import DOFS

SAMPLE = Path(__file__).resolve().parents[1].parent / "shared" / "samples" / "bandai-namco-walk"
PATTERN = r"walk_([a-z]+)_"


def purity(flat: np.ndarray, labels: Sequence[str]) -> float:
    """Share of items whose cluster's most frequent label is their own."""
    total = 0
    for cid in np.unique(flat):
        members = [labels[i] for i in np.flatnonzero(flat == cid)]
        total += Counter(members).most_common(1)[0][1]
    return total / len(labels)


def cut_purity(linkage: np.ndarray, labels: Sequence[str], n_clusters: int) -> float:
    """Purity of the tree cut into ``n_clusters``."""
    return purity(cut(linkage, len(labels), n_clusters), labels)


def loo_nearest_neighbour(features: np.ndarray, labels: Sequence[str], weighted: bool) -> float:
    """Leave-one-out 1-NN accuracy; the standardisation and F weights never see the held-out clip."""
    real = as_real(features)
    n, k = features.shape[0], features.shape[1]
    hits = 0
    for i in range(n):
        rest = np.delete(np.arange(n), i)
        mean, std = weights.column_stats(real[rest])
        rest_labels = [labels[j] for j in rest]
        f = weights.variance_ratio(weights.standardise(real[rest], mean, std), rest_labels, k) if weighted else np.ones(k)
        scale = weights.feature_scale(std, f)
        d = np.linalg.norm((real[rest] - real[i]) * scale, axis=1)
        hits += rest_labels[int(np.argmin(d))] == labels[i]
    return hits / n


def silhouette(points: np.ndarray, labels: Sequence[str]) -> float:
    """Mean silhouette of the label classes under the Euclidean distance of ``points`` ``(N, D)``."""
    d = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=-1)
    lab = np.asarray(labels)
    values = []
    for i in range(lab.size):
        same = (lab == lab[i]) & (np.arange(lab.size) != i)
        a = d[i, same].mean()
        b = min(d[i, lab == other].mean() for other in set(lab) - {lab[i]})
        values.append((b - a) / max(a, b))
    return float(np.mean(values))


def study(features: np.ndarray, labels: Sequence[str], ids: Sequence[str], shuffles: int, seed: int) -> dict:
    """All numbers of the study as a JSON-ready dict."""
    k = len(set(labels))
    weighted = build_model(features, labels, ids, weighted=True)
    unweighted = build_model(features, labels, ids, weighted=False)
    observed = {
        "purity_weighted": cut_purity(weighted.linkage, labels, k),
        "purity_unweighted": cut_purity(unweighted.linkage, labels, k),
        "mean_f": float(np.mean(weighted.f_ratio)),
    }
    loo = {"weighted": loo_nearest_neighbour(features, labels, True),
           "unweighted": loo_nearest_neighbour(features, labels, False)}
    rng = np.random.default_rng(seed)
    null = {key: np.empty(shuffles) for key in observed}
    for s in range(shuffles):
        perm = list(rng.permutation(np.asarray(labels)))
        model = build_model(features, perm, ids, weighted=True)
        null["purity_weighted"][s] = cut_purity(model.linkage, perm, k)
        null["purity_unweighted"][s] = cut_purity(unweighted.linkage, perm, k)
        null["mean_f"][s] = float(np.mean(model.f_ratio))
    order = np.argsort(-weighted.f_ratio)
    return {
        "clips": len(labels), "classes": k, "shuffles": shuffles, "seed": seed,
        "f_top": [{"dof": DOFS[i].name, "motion": DOFS[i].motion, "F": round(float(weighted.f_ratio[i]), 3)}
                  for i in order[:12]],
        "f_bottom": [{"dof": DOFS[i].name, "F": round(float(weighted.f_ratio[i]), 3)} for i in order[-5:]],
        "observed": {key: round(value, 4) for key, value in observed.items()},
        "null": {key: {"mean": round(float(v.mean()), 4), "p95": round(float(np.percentile(v, 95)), 4),
                       "max": round(float(v.max()), 4)} for key, v in null.items()},
        "p_value": {key: round(float((1 + np.sum(null[key] >= observed[key] - 1e-12)) / (1 + shuffles)), 4)
                    for key in observed},
        "loo_1nn": {key: round(value, 4) for key, value in loo.items()},
        "silhouette": {"weighted": round(silhouette(weighted.scaled(features), labels), 4),
                       "unweighted": round(silhouette(unweighted.scaled(features), labels), 4)},
        "clusters_weighted": _cluster_table(weighted.linkage, labels, k),
        "clusters_unweighted": _cluster_table(unweighted.linkage, labels, k),
    }


def _cluster_table(linkage: np.ndarray, labels: Sequence[str], k: int) -> list[dict[str, int]]:
    flat = cut(linkage, len(labels), k)
    return [dict(Counter(labels[i] for i in np.flatnonzero(flat == cid)).most_common())
            for cid in np.unique(flat)]


def markdown(result: dict) -> str:
    """The result as the tables of ``docs/library.md``."""
    lines = ["| DOF | motion | F |", "|---|---|---|"]
    lines += [f"| {row['dof']} | {row['motion']} | {row['F']:.2f} |" for row in result["f_top"]]
    lines += ["", "lowest: " + ", ".join(f"{row['dof']} {row['F']:.2f}" for row in result["f_bottom"]), ""]
    lines += ["| measure | observed | shuffled mean | shuffled 95th pct | shuffled max | p |", "|---|---|---|---|---|---|"]
    for key in ("purity_weighted", "purity_unweighted", "mean_f"):
        n = result["null"][key]
        lines.append(f"| {key} | {result['observed'][key]:.3f} | {n['mean']:.3f} | {n['p95']:.3f} | {n['max']:.3f} "
                     f"| {result['p_value'][key]:.4f} |")
    lines += ["", f"leave-one-out 1-NN style accuracy (F weights from the other 27 clips): weighted "
              f"{result['loo_1nn']['weighted']:.3f}, unweighted {result['loo_1nn']['unweighted']:.3f}",
              "", f"silhouette of the 7 styles under the model distance: weighted {result['silhouette']['weighted']:.3f}, "
              f"unweighted {result['silhouette']['unweighted']:.3f}"]
    for variant in ("weighted", "unweighted"):
        lines += ["", f"7 clusters, {variant}: " + "; ".join(
            ", ".join(f"{name} {count}" for name, count in cluster.items()) for cluster in result[f"clusters_{variant}"])]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--library", type=Path, help="an imported library (default: import the shared sample)")
    parser.add_argument("--shuffles", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.library
        if folder is None:
            if not SAMPLE.is_dir():
                print(f"sample not found: {SAMPLE}", file=sys.stderr)
                return 3
            folder = Path(tmp) / "library"
            import_library(SAMPLE, folder, label_pattern=PATTERN)
        library = load_library(folder)
        result = study(library.features, library.labels, library.ids, args.shuffles, args.seed)
        result["cycles"] = {clip["id"]: clip["cycles"] for clip in library.clips}
    result["seconds"] = round(time.perf_counter() - started, 1)
    print(json.dumps(result, ensure_ascii=False, indent=1) if args.json else markdown(result)
          + f"\n{result['clips']} clips, {sum(result['cycles'].values())} cycles, {result['seconds']} s\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
