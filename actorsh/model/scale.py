"""Ward over weighted points, and an approximate tree over k-means micro-clusters.

SciPy's exact Ward needs the ``N(N−1)/2`` distance matrix: ≈ 0.6 GB and 6 s at 8 000 walks,
≈ 3 GB and 50 s at 20 000, beyond 24 GB at 100 000. Above :data:`EXACT_MAX_MOTIONS`
``build_model`` uses the same exact tree built without the matrix (:mod:`actorsh.model.rnn`,
which ends with :func:`weighted_ward` here). ``method="micro"`` is a faster approximation:

1. **micro-clustering** the scaled feature vectors with Lloyd's k-means (``m`` ≤ 4 000
   centroids, BLAS distance blocks in float32, random distinct points as seeds, empty
   clusters reseeded with the worst-fitting points);
2. **exact Ward over the micro-clusters**: each micro-cluster is an atom of size ``n_a`` at
   centroid ``c_a``; merging clusters of sizes ``a``, ``b`` costs
   ``Δ = a·b/(a+b)·|c_a − c_b|²`` (the increase of the within-cluster sum of squares), which
   is Ward's criterion evaluated exactly on the motions they hold. The agglomeration is a
   nearest-neighbour chain with the Lance–Williams update on the ``m × m`` cost matrix;
   heights are reported as ``sqrt(2Δ)``, SciPy's Ward height, so for singletons the result
   equals ``scipy.cluster.hierarchy.linkage(method="ward")``;
3. motions **inherit** their micro-cluster's cuts; the leaf order is the micro tree's leaf
   order, and within a micro-cluster the leaf order of an exact Ward tree of its members.

The only approximation is step 1 (motions of one micro-cluster can never be separated).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

EXACT_MAX_MOTIONS = 8000
"""Above this many motions ``method="auto"`` builds the exact tree with :mod:`actorsh.model.rnn`
instead of SciPy (SciPy at 8 000: ≈ 6 s, 0.6 GB here)."""
MAX_MICRO_CLUSTERS = 4000
MOTIONS_PER_MICRO = 5
"""Target mean micro-cluster size below ``MAX_MICRO_CLUSTERS · MOTIONS_PER_MICRO`` motions."""


def micro_count(n_motions: int, at_least: int = 72) -> int:
    """Number of micro-clusters for ``n_motions``: ``n/5`` capped at 4 000, ≥ ``at_least``."""
    return int(min(n_motions, max(at_least, min(MAX_MICRO_CLUSTERS, n_motions // MOTIONS_PER_MICRO))))


def _sq_distances(points32: np.ndarray, centroids: np.ndarray, point_sq: np.ndarray,
                  start: int, stop: int) -> np.ndarray:
    """Squared distances of points ``start:stop`` to all centroids, shape ``(stop−start, m)``."""
    c32 = centroids.astype(np.float32)
    block = points32[start:stop] @ c32.T
    block *= -2.0
    block += point_sq[start:stop, None]
    block += (c32 * c32).sum(axis=1)[None, :]
    return block


def _assign(points32: np.ndarray, centroids: np.ndarray, point_sq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Nearest centroid and squared distance to it of every point."""
    n, m = points32.shape[0], centroids.shape[0]
    chunk = max(256, (1 << 24) // max(m, 1))
    labels = np.empty(n, dtype=np.int64)
    best = np.empty(n, dtype=np.float32)
    for start in range(0, n, chunk):
        stop = min(n, start + chunk)
        block = _sq_distances(points32, centroids, point_sq, start, stop)
        labels[start:stop] = block.argmin(axis=1)
        best[start:stop] = block[np.arange(stop - start), labels[start:stop]]
    return labels, best


def kmeans(points: np.ndarray, n_centroids: int, rng: np.random.Generator,
           max_iter: int = 12, tol: float = 2e-3) -> tuple[np.ndarray, np.ndarray]:
    """Lloyd's k-means with BLAS distance blocks.

    Parameters
    ----------
    points
        Shape ``(N, D)``.
    n_centroids
        ``m`` ≤ ``N``.
    rng
        Seeds the choice of initial centroids.
    max_iter, tol
        Stop after ``max_iter`` rounds, or once fewer than ``tol · N`` points change cluster.

    Returns
    -------
    centroids : np.ndarray
        Shape ``(m', D)`` float64, ``m' ≤ m`` (empty clusters dropped).
    assignment : np.ndarray
        Shape ``(N,)``: centroid index of every point.
    """
    import scipy.sparse  # here, not at import: the shell loads cached trees without SciPy's start-up cost
    n = points.shape[0]
    m = min(n_centroids, n)
    points32 = np.ascontiguousarray(points, dtype=np.float32)
    point_sq = (points32 * points32).sum(axis=1)
    centroids = points[rng.choice(n, size=m, replace=False)].astype(float)
    labels = np.full(n, -1, dtype=np.int64)
    rows = np.arange(n)
    for _ in range(max_iter):
        new_labels, best = _assign(points32, centroids, point_sq)
        changed = int(np.count_nonzero(new_labels != labels))
        labels = new_labels
        onehot = scipy.sparse.csr_matrix((np.ones(n), (labels, rows)), shape=(m, n))
        counts = np.bincount(labels, minlength=m)
        sums = onehot @ points
        empty = np.flatnonzero(counts == 0)
        filled = counts > 0
        centroids[filled] = sums[filled] / counts[filled, None]
        if empty.size:
            worst = np.argsort(best)[::-1][: empty.size]
            centroids[empty] = points[worst]
        if changed <= tol * n and empty.size == 0:
            break
    labels, _ = _assign(points32, centroids, point_sq)
    used, labels = np.unique(labels, return_inverse=True)
    counts = np.bincount(labels)
    onehot = scipy.sparse.csr_matrix((np.ones(n), (labels, rows)), shape=(used.size, n))
    return (onehot @ points) / counts[:, None], labels


def weighted_ward(centroids: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    """Exact Ward agglomeration of weighted points (nearest-neighbour chain).

    Parameters
    ----------
    centroids
        Shape ``(m, D)``.
    sizes
        Shape ``(m,)``: how many motions each point stands for (> 0).

    Returns
    -------
    np.ndarray
        SciPy linkage, shape ``(m − 1, 4)``: rows sorted by height ``sqrt(2Δ)``; column 3 counts
        the weighted points (leaves) under the new node, as SciPy requires, not the motions.
    """
    m = centroids.shape[0]
    if m < 2:
        return np.empty((0, 4))
    c = np.asarray(centroids, dtype=float)
    size = np.asarray(sizes, dtype=float).copy()
    sq = (c * c).sum(axis=1)
    cost = sq[:, None] + sq[None, :] - 2.0 * (c @ c.T)
    np.maximum(cost, 0.0, out=cost)
    cost *= (size[:, None] * size[None, :]) / (size[:, None] + size[None, :])
    np.fill_diagonal(cost, np.inf)
    active = np.ones(m, dtype=bool)
    slot_height = np.zeros(m)
    merges: list[tuple[int, int, float]] = []
    chain: list[int] = []
    while len(merges) < m - 1:
        if not chain:
            chain.append(int(np.flatnonzero(active)[0]))
        a = chain[-1]
        row = cost[a]
        b = int(row.argmin())
        if len(chain) > 1 and row[chain[-2]] <= row[b]:
            b = chain[-2]
        if len(chain) > 1 and b == chain[-2]:
            chain.pop()
            chain.pop()
            delta = float(cost[a, b])
            na, nb = size[a], size[b]
            updated = ((na + size) * cost[a] + (nb + size) * cost[b] - size * delta) / (na + nb + size)
            updated[~active] = np.inf
            updated[a] = np.inf
            updated[b] = np.inf
            cost[a, :] = updated
            cost[:, a] = updated
            cost[b, :] = np.inf
            cost[:, b] = np.inf
            active[b] = False
            size[a] = na + nb
            height = max(float(np.sqrt(2.0 * max(delta, 0.0))), slot_height[a], slot_height[b])
            slot_height[a] = height
            merges.append((a, b, height))
        else:
            chain.append(b)
    return linkage_from_merges(merges, m)


def linkage_from_merges(merges: list[tuple[int, int, float]], m: int) -> np.ndarray:
    """Merges between representative leaves → SciPy linkage (sorted by height, stable)."""
    order = sorted(range(len(merges)), key=lambda i: merges[i][2])
    parent = np.arange(m)
    node = np.arange(m)
    count = np.ones(m)

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = int(parent[x])
        return x

    z = np.empty((len(merges), 4))
    for row, index in enumerate(order):
        a, b, height = merges[index]
        ra, rb = find(a), find(b)
        na, nb = int(node[ra]), int(node[rb])
        z[row] = (min(na, nb), max(na, nb), height, count[ra] + count[rb])
        parent[rb] = ra
        count[ra] += count[rb]
        node[ra] = m + row
    return z


@dataclass(frozen=True)
class MicroTree:
    """Result of :func:`micro_ward`.

    Attributes
    ----------
    unit_of_motion
        Shape ``(N,)``: micro-cluster of every motion (a leaf of ``linkage``).
    linkage
        Shape ``(m − 1, 4)`` over the ``m`` micro-clusters.
    motion_order
        Shape ``(N,)``: motions in leaf order.
    """

    unit_of_motion: np.ndarray
    linkage: np.ndarray
    motion_order: np.ndarray


def micro_ward(points: np.ndarray, n_micro: int, seed: int = 0) -> MicroTree:
    """Ward tree over k-means micro-clusters of ``points`` (shape ``(N, D)``)."""
    from scipy.cluster.hierarchy import leaves_list, linkage
    rng = np.random.default_rng(seed)
    centroids, unit = kmeans(points, n_micro, rng)
    sizes = np.bincount(unit, minlength=centroids.shape[0])
    z = weighted_ward(centroids, sizes)
    unit_order = leaves_list(z) if centroids.shape[0] > 1 else np.arange(centroids.shape[0])
    by_unit = np.argsort(unit, kind="stable")
    bounds = np.concatenate([[0], np.cumsum(sizes)])
    pieces = []
    for u in unit_order:
        members = by_unit[bounds[u]:bounds[u + 1]]
        if members.size > 2:
            members = members[leaves_list(linkage(points[members], method="ward"))]
        pieces.append(members)
    return MicroTree(unit, z, np.concatenate(pieces))
