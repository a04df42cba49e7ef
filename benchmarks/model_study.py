"""The paper's §2.3 comparison on the shipped corpus: weighted (System II) vs unweighted (I).

For the 18- and 72-cluster cuts of both trees: how many clusters carry a clear label
(one basic emotion ≥ 2/3), a mixed label "(X)" (≥ 1/3), or none; whether the anger
clusters sit next to each other in leaf order (how many separate runs of A/(A) clusters
there are); purity (share of walks in their cluster's majority emotion) and the mean
entropy of the clusters' emotion mix (bits, size-weighted). The F_k weights' top DOFs too.

Run: ``.venv/bin/python benchmarks/model_study.py`` (prints Markdown; pasted into docs/model.md).
"""

from __future__ import annotations

import math

import numpy as np

from actorsh.model import default_model
from actorsh.motion.skeleton import DOF_NAMES

BASICS = ("joy", "sad", "angry", "fear")


def cluster_summary(model, level: int) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Label kinds, anger adjacency, purity and entropy of one cut."""
    clear = mixed = unlabelled = 0
    majority = 0
    entropy = 0.0
    anger_flags = []
    for cid in model.clusters_in_leaf_order(level):
        counts = model.cluster_counts(level, cid)
        label = model.label_of_cluster(level, cid)
        size = sum(counts.values())
        if label.startswith("("):
            mixed += 1
        elif label:
            clear += 1
        else:
            unlabelled += 1
        anger_flags.append(label.strip("()") == "A")
        majority += max(counts.values())
        shares = [c / size for c in counts.values() if c]
        entropy += size * -sum(p * math.log2(p) for p in shares)
    runs = sum(1 for i, flag in enumerate(anger_flags) if flag and (i == 0 or not anger_flags[i - 1]))
    n = model.n_motions
    return {
        "clear": clear, "mixed": mixed, "unlabelled": unlabelled,
        "anger_clusters": sum(anger_flags), "anger_runs": runs,
        "purity": majority / n, "entropy": entropy / n,
    }


def main() -> None:
    models = {"I (unweighted)": default_model(False), "II (weighted)": default_model(True)}
    for level in (18, 72):
        print(f"\n**{level} clusters**\n")
        print("| system | clear label | mixed (X) | unlabelled | anger clusters | anger runs in leaf order | purity | mean entropy (bits) |")
        print("|---|---|---|---|---|---|---|---|")
        for name, model in models.items():
            s = cluster_summary(model, level)
            print(f"| {name} | {s['clear']} | {s['mixed']} | {s['unlabelled']} | {s['anger_clusters']} | "
                  f"{s['anger_runs']} | {s['purity']:.3f} | {s['entropy']:.3f} |")
    weighted = models["II (weighted)"]
    order = np.argsort(weighted.f_ratio)[::-1]
    print("\n**Largest F_k** (weighted model): " + ", ".join(
        f"{DOF_NAMES[k]} {weighted.f_ratio[k]:.2f}" for k in order[:8]))
    print("\n**Smallest F_k**: " + ", ".join(f"{DOF_NAMES[k]} {weighted.f_ratio[k]:.3f}" for k in order[-5:]))
    for name, model in models.items():
        labels = [model.label_of_cluster(18, cid) or "·" for cid in model.clusters_in_leaf_order(18)]
        print(f"\n{name}, 18 clusters in leaf order: " + " ".join(labels))


if __name__ == "__main__":
    main()
