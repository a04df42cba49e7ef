"""Ward tree, its cuts into a fixed number of clusters, and leaf order.

Conventions:

* A *linkage* is SciPy's ``(U − 1, 4)`` matrix over ``U`` leaves ("units": motions for the
  exact tree, micro-clusters for the scalable one), rows sorted by merge height.
* A cut into ``c`` clusters undoes the top ``c − 1`` merges. It is computed with
  ``fcluster(criterion="maxclust")``; when equal merge heights make that return fewer than
  ``c`` clusters, the top-merge cut (exact by construction) is used instead.
* Cluster ids are ``1 … c`` numbered by first appearance in the tree's leaf order
  (``leaves_list``, left to right as in ``dendrogram``), so cluster 1 is the leftmost and
  ids of adjacent clusters differ by one. Cuts of one tree always nest; :func:`check_nesting`
  verifies it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def ward_linkage(points: np.ndarray) -> np.ndarray:
    """Exact Ward linkage of points (SciPy).

    Parameters
    ----------
    points
        Shape ``(U, D)``, already scaled (Euclidean distance is the model's distance).

    Returns
    -------
    np.ndarray
        Shape ``(U − 1, 4)``; ``(0, 4)`` for a single point.
    """
    from scipy.cluster.hierarchy import linkage  # here, not at import: SciPy costs ≈ 0.5 s of start-up
    if points.shape[0] < 2:
        return np.empty((0, 4))
    return linkage(points, method="ward")


def leaf_order(z: np.ndarray, n_units: int) -> np.ndarray:
    """Leaves left to right, shape ``(U,)``."""
    from scipy.cluster.hierarchy import leaves_list
    if n_units < 2:
        return np.arange(n_units)
    return leaves_list(z)


def top_merge_cut(z: np.ndarray, n_units: int, n_clusters: int) -> np.ndarray:
    """Flat clusters after undoing the top ``n_clusters − 1`` merges.

    Returns
    -------
    np.ndarray
        Shape ``(U,)``, ids ``0 … n_clusters − 1`` in no particular order.
    """
    parent = np.arange(2 * n_units - 1)
    keep = n_units - n_clusters  # merges that stay done
    for row in range(keep):
        a, b = int(z[row, 0]), int(z[row, 1])
        parent[a] = parent[b] = n_units + row
    roots = np.arange(n_units)
    # follow parents up (merge rows only ever point to higher node ids)
    for _ in range(n_units):
        nxt = parent[roots]
        if np.array_equal(nxt, roots):
            break
        roots = nxt
    _, flat = np.unique(roots, return_inverse=True)
    return flat


def cut(z: np.ndarray, n_units: int, n_clusters: int) -> np.ndarray:
    """Exactly ``min(n_clusters, U)`` flat clusters of the tree.

    Returns
    -------
    np.ndarray
        Shape ``(U,)``, raw ids (renumber with :func:`renumber_in_leaf_order`).
    """
    from scipy.cluster.hierarchy import fcluster
    c = min(n_clusters, n_units)
    if n_units < 2 or c <= 1:
        return np.zeros(n_units, dtype=int)
    flat = fcluster(z, t=c, criterion="maxclust")
    if np.unique(flat).size != c:
        flat = top_merge_cut(z, n_units, c)
    return flat


def renumber_in_leaf_order(flat: np.ndarray, order: np.ndarray) -> np.ndarray:
    """Cluster ids ``1 … c`` by first appearance along ``order``.

    Parameters
    ----------
    flat
        Shape ``(U,)``: any cluster ids.
    order
        Shape ``(U,)``: leaf order.

    Returns
    -------
    np.ndarray
        Shape ``(U,)``, int.
    """
    seen: dict[int, int] = {}
    for unit in order:
        seen.setdefault(int(flat[unit]), len(seen) + 1)
    return np.array([seen[int(v)] for v in flat], dtype=int)


def check_nesting(fine: np.ndarray, coarse: np.ndarray) -> None:
    """Raise ``RuntimeError`` unless every fine cluster lies inside one coarse cluster."""
    pairs = np.unique(np.column_stack([fine, coarse]), axis=0)
    if np.unique(pairs[:, 0]).size != pairs.shape[0]:
        raise RuntimeError("cuts of the tree do not nest")


def check_contiguous(clusters_in_order: np.ndarray) -> None:
    """Raise ``RuntimeError`` unless ids along leaf order run 1, 1, …, 2, …, c without gaps."""
    if clusters_in_order.size == 0:
        return
    steps = np.diff(clusters_in_order)
    if clusters_in_order[0] != 1 or np.any((steps != 0) & (steps != 1)):
        raise RuntimeError("clusters are not contiguous in leaf order")


@dataclass(frozen=True)
class CutTree:
    """The part of the tree above a cut: its clusters as leaves.

    Attributes
    ----------
    n_clusters
        ``c``.
    children
        Shape ``(c − 1, 2)``: node ids of each merge, left then right. Node ``i < c`` is cluster
        ``i + 1``; node ``c + r`` is merge ``r``. Left subtrees hold the smaller cluster ids.
    heights
        Shape ``(c − 1,)``: merge heights (dissimilarity), non-decreasing.
    """

    n_clusters: int
    children: np.ndarray
    heights: np.ndarray


def cut_tree(z: np.ndarray, unit_clusters: np.ndarray, n_clusters: int) -> CutTree:
    """The merges above a cut, with cut clusters as leaves.

    Parameters
    ----------
    z
        Linkage, shape ``(U − 1, 4)``.
    unit_clusters
        Shape ``(U,)``: renumbered cluster id (1 … c) of every unit at this cut.
    n_clusters
        ``c`` (as produced by :func:`cut`).
    """
    n_units = unit_clusters.size
    c = n_clusters
    if c <= 1:
        return CutTree(c, np.empty((0, 2), dtype=int), np.empty(0))
    representative = np.concatenate([np.arange(n_units), np.zeros(max(n_units - 1, 0), dtype=int)])
    for row in range(n_units - 1):
        representative[n_units + row] = representative[int(z[row, 0])]
    first_top = n_units - c  # rows first_top … U-2 are the merges above the cut
    children = np.empty((c - 1, 2), dtype=int)
    for r in range(c - 1):
        for side in range(2):
            node = int(z[first_top + r, side])
            if node >= n_units + first_top:
                children[r, side] = c + (node - n_units - first_top)
            else:
                children[r, side] = unit_clusters[representative[node]] - 1
    return CutTree(c, children, z[first_top:, 2].astype(float).copy())
