"""Exact Ward linkage without the distance matrix: rounds of reciprocal nearest neighbours.

SciPy's Ward needs the ``N(N−1)/2`` distance matrix (≈ 3 GB at 20 000 walks, ≈ 40 GB at
100 000). Ward's criterion needs only each cluster's centroid ``c`` and size ``s``: merging
``a`` and ``b`` costs ``Δ(a, b) = s_a·s_b/(s_a+s_b)·|c_a − c_b|²`` (the increase of the
within-cluster sum of squares) and SciPy reports the height ``sqrt(2Δ)``.

Ward is *reducible*: ``Δ(i, a∪b) ≥ min(Δ(i, a), Δ(i, b))``. Hence two clusters that are each
other's nearest neighbour (a reciprocal pair) are merged by the greedy algorithm sooner or
later whatever else happens, and all reciprocal pairs can be merged at once — the tree is
the same (this is what makes SciPy's nearest-neighbour chain exact). Identical points are
merged first, at height 0, as SciPy does (many copies would otherwise tie everywhere and merge
one pair per round). Then:

1. search every cluster's :data:`KEEP` Ward-cheapest clusters — blocks of rows against all
   clusters, one float32 matrix product each (``|c_j|² − 2 c_i·c_j`` in one GEMM, the row's
   ``|c_i|²`` added afterwards); columns are grouped by cluster size so that the size factor
   is applied to few entries, and each group is dealt into chunks whose minima point to the
   only places the cheapest entries can be (:func:`actorsh.model.rnn_search.cheapest_columns`);
2. **certify** the float32 winner: the runner-up must trail it by more than the rigorous
   bound on the float32 error; else (near-ties) the picks are re-ranked with exact float64
   costs, and if even that cannot decide the row is searched in float64. Each row also keeps
   a certified lower bound on the cost of every cluster not in its list;
3. merge all reciprocal pairs at once;
4. re-search only what changed. A row whose neighbour was merged recomputes the exact costs
   of the clusters its list now points to; if the cheapest is within its bound it is the new
   nearest neighbour (anything else is made of clusters that cost at least the bound, and by
   reducibility costs at least that too). A merged cluster inherits both lists and a
   Lance–Williams bound. Everything else is searched again;
5. repeat until :data:`HANDOVER` clusters are left, then finish with the matrix
   nearest-neighbour chain over the weighted centroids
   (:func:`actorsh.model.scale.weighted_ward`, exact for any sizes).

Memory is ``O(N·D + BLOCK·N)`` (1.4 GB and 73 s at 100 000 walks on 2 cores,
``benchmarks/rnn_stats.py``). The result is SciPy's Ward tree up to rounding: the tests
compare heights and cuts with ``linkage(points, "ward")``, and on 20 000 protocol walks the
18- and 72-cuts are identical (``docs/model.md`` §6).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actorsh.model.rnn_search import WIDE, Clusters, exact_costs, nearest_clusters, ward_weight
from actorsh.model.scale import linkage_from_merges, weighted_ward

HANDOVER = 2000
"""Clusters left when the matrix chain takes over (its ``m × m`` matrix: ≈ 0.3 GB)."""
KEEP = 4
"""Cheapest clusters remembered per row: when a row's neighbour merges, the merged cluster or
another remembered one usually stays provably nearest, which saves searching the row again."""


@dataclass(frozen=True)
class RnnStats:
    """What a build did: rounds of reciprocal merges, rows searched, float64 redos."""

    rounds: int
    rows_searched: int
    redone: int
    handed_over: int


def rnn_ward_linkage(points: np.ndarray, handover: int = HANDOVER, keep: int = KEEP) -> tuple[np.ndarray, RnnStats]:
    """Exact Ward linkage of ``points`` without a distance matrix.

    Parameters
    ----------
    points
        Shape ``(N, D)``, already scaled (Euclidean distance is the model's distance).
    handover
        Clusters left when the matrix nearest-neighbour chain takes over (≥ 2).
    keep
        Cheapest clusters remembered per row (≥ 1).

    Returns
    -------
    linkage : np.ndarray
        SciPy linkage, shape ``(N − 1, 4)``, rows sorted by height ``sqrt(2Δ)``.
    stats : RnnStats
    """
    points = np.asarray(points, dtype=float)
    n = points.shape[0]
    if n < 2:
        return np.empty((0, 4)), RnnStats(0, 0, 0, n)
    handover = max(2, handover)
    merges, clusters = _merge_duplicates(points)
    m = clusters.sizes.size
    rounds = searched = redone = 0
    lists = np.full((m, keep), -1, dtype=np.int64)  # cheapest known clusters, nearest first
    bound = np.zeros(m)  # Δ(i, k) ≥ bound[i] for every k not in lists[i]
    stale = np.ones(m, dtype=bool)  # rows whose neighbours must be searched
    while clusters.sizes.size > handover:
        clusters.prepare(wide=WIDE * (keep + 1))
        rows = np.flatnonzero(stale)
        lists[rows], bound[rows], doubtful = nearest_clusters(clusters, rows, keep)
        searched += rows.size
        redone += doubtful
        m = clusters.sizes.size
        index = np.arange(m)
        nearest = lists[:, 0]
        first = np.flatnonzero((nearest[nearest] == index) & (index < nearest))
        second = nearest[first]
        if first.size == 0:  # only through exact ties computed unequally: merge the cheapest pair
            first, second = _cheapest_pair(clusters, nearest)
        rounds += 1
        size_second = clusters.sizes[second].copy()
        done, delta = _merge(clusters, first, second)
        merges.extend(done)
        merged = np.zeros(m + 1, dtype=bool)  # index −1 (no entry) reads the spare last slot
        merged[first] = True
        slot = np.append(index, -1)
        slot[second] = first  # where each cluster is now
        lists = slot[lists]
        # A row keeps a certified nearest neighbour while, among the clusters its list now
        # points to (exact costs), the cheapest costs no more than its bound: a cluster
        # outside the list was made only of clusters that cost ≥ the bound, so it costs ≥ the
        # bound too (reducibility).
        stale = np.zeros(m, dtype=bool)
        gone = np.zeros(m, dtype=bool)
        gone[second] = True
        moved = np.flatnonzero(~merged[:m] & ~gone & merged[lists[:, 0]])
        ranked, cost = exact_costs(clusters, moved, lists[moved])
        lists[moved] = ranked
        stale[moved[cost[:, 0] > bound[moved]]] = True
        # A merged cluster a∪b inherits both lists; by Lance–Williams any other cluster k
        # costs ≥ ((s_a+s_k)·L_a + (s_b+s_k)·L_b − s_k·Δ_ab)/(s_a+s_b+s_k), monotone in s_k.
        inherited = np.concatenate([lists[first], lists[second]], axis=1)
        inherited[inherited == first[:, None]] = -1
        ranked, cost = exact_costs(clusters, first, inherited, dedupe=True)
        lists[first] = ranked[:, :keep]
        cheapest, dropped = cost[:, 0], cost[:, keep]
        size_a, size_b = clusters.sizes[first] - size_second, size_second
        spread = bound[first] + bound[second] - delta
        inherit_bound = np.minimum(
            *((size_a * bound[first] + size_b * bound[second] + s_k * spread) / (size_a + size_b + s_k)
              for s_k in (1.0, float(clusters.sizes.max()))))
        bound[first] = np.minimum(inherit_bound, dropped)
        stale[first[cheapest > bound[first]]] = True
        keep_mask = np.ones(m, dtype=bool)
        keep_mask[second] = False
        renumber = np.append(np.cumsum(keep_mask) - 1, -1)
        lists = renumber[lists[keep_mask]]
        bound, stale = bound[keep_mask], stale[keep_mask]
        clusters = Clusters(clusters.centroids[keep_mask], clusters.sizes[keep_mask],
                             clusters.representative[keep_mask], clusters.height[keep_mask])
    tail = weighted_ward(clusters.centroids, clusters.sizes)
    node_leaf = list(clusters.representative.tolist())
    for a, b, height in tail[:, :3]:
        left, right = node_leaf[int(a)], node_leaf[int(b)]
        merges.append((left, right, float(height)))
        node_leaf.append(left)
    return linkage_from_merges(merges, n), RnnStats(rounds, searched, redone, int(clusters.sizes.size))


def _merge_duplicates(points: np.ndarray) -> tuple[list[tuple[int, int, float]], Clusters]:
    """Identical points merge first, at height 0 (as in SciPy); the rest start as clusters.

    Without this, many identical points would tie everywhere and merge one pair per round.
    """
    unique, first_index, inverse, counts = np.unique(points, axis=0, return_index=True,
                                                     return_inverse=True, return_counts=True)
    by_group = np.argsort(inverse.reshape(-1), kind="stable")
    ends = np.cumsum(counts)
    merges: list[tuple[int, int, float]] = []
    for group in np.flatnonzero(counts > 1):
        members = by_group[ends[group] - counts[group]:ends[group]]
        merges.extend((int(members[0]), int(other), 0.0) for other in members[1:])
    clusters = Clusters(unique - points.mean(axis=0), counts.astype(float), first_index,
                         np.zeros(unique.shape[0]))
    return merges, clusters


def _cheapest_pair(clusters: Clusters, nearest: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The globally cheapest pair ``(row, nearest[row])``, as one-element arrays (a greedy step)."""
    diff = clusters.centroids - clusters.centroids[nearest]
    cost = np.einsum("ij,ij->i", diff, diff) * ward_weight(clusters.sizes, clusters.sizes[nearest])
    row = int(np.argmin(cost))
    return np.array([row]), np.array([int(nearest[row])])


def _merge(clusters: Clusters, first: np.ndarray,
           second: np.ndarray) -> tuple[list[tuple[int, int, float]], np.ndarray]:
    """Merge the reciprocal pairs ``first[i]``–``second[i]`` into the ``first`` slots.

    Returns the merges ``(leaf, leaf, height)`` and their costs ``Δ``, shape ``(len(first),)``.
    """
    size_a, size_b = clusters.sizes[first], clusters.sizes[second]
    diff = clusters.centroids[first] - clusters.centroids[second]
    delta = size_a * size_b / (size_a + size_b) * np.einsum("ij,ij->i", diff, diff)
    height = np.sqrt(2.0 * delta)
    # heights never fall below a child's (reducibility; guards the last bits of rounding)
    height = np.maximum(height, np.maximum(clusters.height[first], clusters.height[second]))
    total = size_a + size_b
    clusters.centroids[first] = (size_a[:, None] * clusters.centroids[first]
                                 + size_b[:, None] * clusters.centroids[second]) / total[:, None]
    clusters.sizes[first] = total
    clusters.height[first] = height
    clusters.sq[first] = np.einsum("ij,ij->i", clusters.centroids[first], clusters.centroids[first])
    return list(zip(clusters.representative[first].tolist(), clusters.representative[second].tolist(),
                    height.tolist())), delta
