"""The certified nearest-neighbour search behind :mod:`actorsh.model.rnn`.

For every active cluster (centroid ``c``, size ``s``) find its ``keep`` Ward-cheapest other
clusters, ``Δ(i, j) = s_i·s_j/(s_i+s_j)·|c_i − c_j|²``, without a distance matrix:

* blocks of :data:`BLOCK` rows against all clusters, one float32 matrix product each
  (``|c_j|² − 2 c_i·c_j`` in one GEMM, the row's ``|c_i|²`` added afterwards); columns are
  grouped by cluster size so that the size factor is applied to few entries, and each group
  is dealt into chunks of :data:`CHUNK` whose minima point to the only places the cheapest
  entries can be (:func:`cheapest_columns`);
* every float32 winner is **certified**: the runner-up must trail it by more than the
  rigorous bound on the float32 error (:data:`UNIT_ROUNDOFF32`); else the picks are re-ranked
  with exact float64 costs (:func:`exact_costs`), and if even that cannot decide, the row is
  searched in float64 (:func:`exact_nearest`). Each row also gets a certified lower bound on
  the cost of every cluster not in its list.

The merge rounds that use these lists are in :mod:`actorsh.model.rnn`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BLOCK = 512
"""Rows per matrix product (a ``BLOCK × N`` float32 block: 200 MB at 100 000 walks)."""
CHUNK = 128
"""Columns per chunk when picking a row's cheapest clusters (see :func:`cheapest_columns`)."""
WIDE = 2
"""A cluster size held by more than ``WIDE × (KEEP + 1)`` clusters gets its own column group."""
UNIT_ROUNDOFF32 = 2.0 ** -24
"""float32 unit roundoff: a ``D``-term dot product errs by at most ``(D + 2)·u·Σ|x_k·y_k|``
in any summation order, so the certificate in :func:`nearest_clusters` holds for every BLAS."""
FLOAT64_TOLERANCE = 1e-9
"""Relative margin on float64 costs (their rounding is ≈ 1e-13 of them)."""


@dataclass
class Clusters:
    """The active clusters, with the float32 matrices of step 1 kept in step with them."""

    centroids: np.ndarray  # (m, D) float64
    sizes: np.ndarray  # (m,) float64
    representative: np.ndarray  # (m,) a leaf of each cluster (names the cluster in merges)
    height: np.ndarray  # (m,) height of each cluster's own top merge (0 for leaves)

    def prepare(self, wide: int) -> None:
        """Float32 left/right factors of the distance GEMM; columns grouped by cluster size.

        Sizes held by more than ``wide`` clusters get a group each (cost = one factor times
        the product); the rest share one mixed group at the end (factor per entry).
        """
        c32 = self.centroids.astype(np.float32)
        self.sq = (self.centroids * self.centroids).sum(axis=1)
        m = c32.shape[0]
        self.left = np.empty((m, c32.shape[1] + 1), dtype=np.float32)
        self.left[:, :-1] = c32
        self.left[:, -1] = 1.0
        _, size_index, size_count = np.unique(self.sizes, return_inverse=True, return_counts=True)
        narrow = size_count[size_index] <= wide
        self.by_size = np.lexsort((self.sizes, narrow))  # wide groups by size, then the rest
        right = np.empty((c32.shape[1] + 1, m), dtype=np.float32)
        right[:-1] = -2.0 * c32[self.by_size].T
        right[-1] = self.sq[self.by_size]
        self.right = right
        self.column_of = np.empty(m, dtype=np.int64)
        self.column_of[self.by_size] = np.arange(m)
        self.column_sizes = self.sizes[self.by_size]
        n_wide = int(np.count_nonzero(~narrow))
        wide_sizes = self.column_sizes[:n_wide]
        starts = np.flatnonzero(np.r_[True, wide_sizes[1:] != wide_sizes[:-1]]) if n_wide else np.zeros(0, int)
        self.groups: list[tuple[int, int, float | None]] = [
            (int(lo), int(hi), float(wide_sizes[lo])) for lo, hi in zip(starts, np.r_[starts[1:], n_wide])]
        if n_wide < m:
            self.groups.append((n_wide, m, None))
        self.size_max = float(self.sizes.max())


def ward_weight(size_rows: np.ndarray, size_group: float) -> np.ndarray:
    """Ward's size factor ``s_i·s_g/(s_i+s_g)``, shape like ``size_rows``."""
    return size_rows * size_group / (size_rows + size_group)


def exact_nearest(clusters: Clusters, rows: np.ndarray, keep: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``keep`` cheapest clusters of ``rows`` in float64 (the certificate's fallback).

    Returns ``(lists, bound)`` as :func:`nearest_clusters` does.
    """
    c = clusters.centroids
    cost = clusters.sq[rows, None] + clusters.sq[None, :] - 2.0 * (c[rows] @ c.T)
    cost *= ward_weight(clusters.sizes[rows, None], clusters.sizes[None, :])
    line = np.arange(rows.size)
    cost[line, rows] = np.inf
    take = min(keep + 1, cost.shape[1] - 1)
    part = np.argpartition(cost, take - 1, axis=1)[:, :take]
    # cheapest first; exact ties by index (keeps reciprocal pairs among tied points)
    order = np.lexsort((part, cost[line[:, None], part]), axis=1)
    part = part[line[:, None], order]
    lists = np.full((rows.size, keep), -1, dtype=np.int64)
    width = min(keep, take)
    lists[:, :width] = part[:, :width]
    if take > keep:
        bound = cost[line, part[:, keep]] * (1.0 - FLOAT64_TOLERANCE)
    else:  # every other cluster is in the list
        bound = np.full(rows.size, np.inf)
    return lists, bound


def cheapest_columns(clusters: Clusters, products: np.ndarray, row_sq: np.ndarray, row_size: np.ndarray,
              take: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``take`` cheapest columns of each row of a block, cheapest first.

    Within a size group the cost is an increasing function of the product, so each wide group's
    columns are dealt into chunks of :data:`CHUNK`, one pass takes every chunk's minimum, and
    only the ``take`` chunks with the smallest minima can hold the ``take`` smallest entries
    (any other chunk has ``take`` chunk minima below its own minimum).

    Parameters
    ----------
    products
        ``(B, m)`` float32, ``|c_col|² − 2 c_row·c_col`` with columns in size order.
    row_sq, row_size
        ``(B,)`` each.

    Returns
    -------
    columns : np.ndarray
        ``(B, take)`` column positions (in size order).
    costs : np.ndarray
        ``(B, take)`` their float32-based Ward costs (``inf`` where there are fewer columns).
    """
    count = products.shape[0]
    line = np.arange(count)
    found_cols, found_costs = [], []
    for lo, hi, size_group in clusters.groups:
        width = hi - lo
        if size_group is None:  # the mixed group: a size factor per entry
            cols = np.broadcast_to(np.arange(lo, hi), (count, width))
            factor = ward_weight(row_size[:, None], clusters.column_sizes[None, lo:hi])
            found_cols.append(cols)
            found_costs.append(factor * (row_sq[:, None] + products[:, lo:hi]))
            continue
        if width <= take:
            cols = np.broadcast_to(np.arange(lo, hi), (count, width))
            values = products[:, lo:hi]
        elif width <= take * CHUNK:
            part = np.argpartition(products[:, lo:hi], take - 1, axis=1)[:, :take]
            cols = lo + part
            values = np.take_along_axis(products[:, lo:hi], part, axis=1)
        else:
            # chunk c holds columns lo + c, lo + c + n, lo + c + 2n, … (n chunks): the minimum
            # over the middle axis runs along contiguous rows, which vectorises well
            n_chunks = -(-width // CHUNK)
            stripes = width // n_chunks  # complete rows of the (stripe, chunk) layout
            body = stripes * n_chunks
            minima = products[:, lo:lo + body].reshape(count, stripes, n_chunks).min(axis=1)
            if body < width:
                minima[:, :width - body] = np.minimum(minima[:, :width - body], products[:, lo + body:hi])
            chunks = np.argpartition(minima, take - 1, axis=1)[:, :take]
            cols = (lo + chunks)[:, :, None] + n_chunks * np.arange(stripes + 1)
            outside = cols >= hi  # the short last stripe
            cols = np.where(outside, hi - 1, cols).reshape(count, -1)
            values = np.take(products.ravel(), cols + (line * products.shape[1])[:, None])
            values[outside.reshape(count, -1)] = np.inf
            part = np.argpartition(values, take - 1, axis=1)[:, :take]
            cols = np.take_along_axis(cols, part, axis=1)
            values = np.take_along_axis(values, part, axis=1)
        found_cols.append(cols)
        found_costs.append(ward_weight(row_size, size_group)[:, None] * (row_sq[:, None] + values))
    cols = np.concatenate(found_cols, axis=1)
    cost = np.concatenate(found_costs, axis=1)
    if cost.shape[1] > take:
        part = np.argpartition(cost, take - 1, axis=1)[:, :take]
        cols, cost = np.take_along_axis(cols, part, axis=1), np.take_along_axis(cost, part, axis=1)
    order = np.argsort(cost, axis=1, kind="stable")
    cols, cost = np.take_along_axis(cols, order, axis=1), np.take_along_axis(cost, order, axis=1)
    if cost.shape[1] < take:  # fewer clusters than asked for
        pad = take - cost.shape[1]
        cols = np.concatenate([cols, np.zeros((count, pad), dtype=cols.dtype)], axis=1)
        cost = np.concatenate([cost, np.full((count, pad), np.inf)], axis=1)
    return cols, cost


def nearest_clusters(clusters: Clusters, rows: np.ndarray, keep: int) -> tuple[np.ndarray, np.ndarray, int]:
    """The ``keep`` Ward-cheapest clusters of each of ``rows``, and a bound on all the others.

    Returns
    -------
    lists : np.ndarray
        Shape ``(len(rows), keep)``, indices into the active clusters, cheapest first; the
        first is the row's certified nearest neighbour (``-1``: fewer clusters than ``keep``).
    bound : np.ndarray
        Shape ``(len(rows),)``: ``Δ(row, k) ≥ bound`` for every cluster ``k`` not in the list.
    redone : int
        Rows whose float32 winner could not be certified and were redone in float64.
    """
    # |c_j|² − 2c_i·c_j in float32 (inputs rounded too): error ≤ tol·(|c_i|² + |c_j|²)
    tol = (clusters.centroids.shape[1] + 4) * UNIT_ROUNDOFF32

    def block(start: int) -> tuple[np.ndarray, np.ndarray, int]:
        block_rows = rows[start:start + BLOCK]
        count = block_rows.size
        line = np.arange(count)
        # products[r, col] = |c_col|² − 2 c_row·c_col for columns in size order
        products = clusters.left[block_rows] @ clusters.right
        products[line, clusters.column_of[block_rows]] = np.inf  # never one's own neighbour
        row_sq = clusters.sq[block_rows]
        row_size = clusters.sizes[block_rows]
        picks, costs = cheapest_columns(clusters, products, row_sq, row_size, keep + 1)
        # The float32 error of d²_ij is ≤ tol·(|c_i|² + |c_j|²) ≤ tol·(3|c_i|² + 2d²_ij), and
        # the size factor of any pair ≤ w_max (row with the largest cluster): every cost moves
        # by at most 2·tol·cost + 3·tol·w_max·|c_i|².
        slack = 3.0 * tol * ward_weight(row_size, clusters.size_max) * row_sq
        runner_low = costs[:, 1] * (1.0 - 2.0 * tol) - slack
        block_lists = clusters.by_size[np.minimum(picks[:, :keep], clusters.sizes.size - 1)]
        block_lists[~np.isfinite(costs[:, :keep])] = -1
        block_bound = costs[:, keep] * (1.0 - 2.0 * tol) - slack
        doubtful = np.flatnonzero(~(runner_low > costs[:, 0] * (1.0 + 2.0 * tol) + slack))
        if doubtful.size:
            # Re-rank the keep + 1 picks exactly: everything else costs ≥ the bound, so if the
            # exact winner is below it the list is right. Otherwise search the row in float64.
            picked = clusters.by_size[np.minimum(picks[doubtful], clusters.sizes.size - 1)]
            picked[~np.isfinite(costs[doubtful])] = -1
            ranked, exact = exact_costs(clusters, block_rows[doubtful], picked)
            settled = exact[:, 0] < block_bound[doubtful]
            rows_settled = doubtful[settled]
            block_lists[rows_settled] = ranked[settled, :keep]
            block_bound[rows_settled] = np.minimum(block_bound[rows_settled], exact[settled, keep])
            unsettled = doubtful[~settled]
            if unsettled.size:
                block_lists[unsettled], block_bound[unsettled] = exact_nearest(clusters, block_rows[unsettled], keep)
        return block_lists, block_bound, int(doubtful.size)

    # (Two blocks in flight on two threads was measured 10 % slower: the matrix products
    # already use both cores and then compete.)
    results = [block(start) for start in range(0, rows.size, BLOCK)]
    if not results:
        return np.empty((0, keep), dtype=np.int64), np.empty(0), 0
    return (np.concatenate([r[0] for r in results]), np.concatenate([r[1] for r in results]),
            sum(r[2] for r in results))


def exact_costs(clusters: Clusters, rows: np.ndarray, entries: np.ndarray,
                 dedupe: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Exact costs of the clusters ``entries`` (``-1``: none) point to, cheapest first.

    Parameters
    ----------
    rows
        Shape ``(R,)``.
    entries
        Shape ``(R, E)``.
    dedupe
        Blank repeated entries (``-1``, cost ``inf``).

    Returns
    -------
    entries, costs : np.ndarray
        Shape ``(R, E)`` each, sorted by cost; ``-1`` / ``inf`` at the end for no entry.
    """
    valid = entries >= 0
    safe = np.where(valid, entries, 0)
    # |c_i − c_j|² = |c_i|² + |c_j|² − 2c_i·c_j in float64 (≈ 1e-16 of the norms, far inside
    # the float32 bounds it is compared with); batched products beat forming the differences
    dots = np.matmul(clusters.centroids[safe], clusters.centroids[rows][:, :, None])[:, :, 0]
    d2 = np.maximum(clusters.sq[rows][:, None] + clusters.sq[safe] - 2.0 * dots, 0.0)
    cost = d2 * ward_weight(clusters.sizes[rows][:, None], clusters.sizes[safe])
    cost[~valid] = np.inf
    order = np.argsort(cost, axis=1, kind="stable")
    entries = np.take_along_axis(entries, order, axis=1)
    cost = np.take_along_axis(cost, order, axis=1)
    if dedupe:  # equal targets sort next to each other (equal costs)
        repeat = np.zeros_like(valid)
        repeat[:, 1:] = entries[:, 1:] == entries[:, :-1]
        cost[repeat] = np.inf
        order = np.argsort(cost, axis=1, kind="stable")
        entries = np.take_along_axis(entries, order, axis=1)
        cost = np.take_along_axis(cost, order, axis=1)
    entries[~np.isfinite(cost)] = -1
    return entries, cost
