"""Agreement between two flat clusterings of the same items."""

from __future__ import annotations

import numpy as np


def _pairs(counts: np.ndarray) -> float:
    """Σ n·(n−1)/2 over ``counts``."""
    counts = np.asarray(counts, dtype=float)
    return float((counts * (counts - 1.0) / 2.0).sum())


def adjusted_rand_index(a: np.ndarray, b: np.ndarray) -> float:
    """Adjusted Rand index (Hubert & Arabie 1985) of two labelings.

    Parameters
    ----------
    a, b
        Shape ``(N,)``: cluster labels of the same ``N`` items (any hashable values).

    Returns
    -------
    float
        1 for identical partitions (up to renaming), ≈ 0 for independent ones.
    """
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.ndim != 1:
        raise ValueError("labelings must be 1-D and of equal length")
    _, ai = np.unique(a, return_inverse=True)
    _, bi = np.unique(b, return_inverse=True)
    table = np.zeros((ai.max(initial=0) + 1, bi.max(initial=0) + 1))
    np.add.at(table, (ai, bi), 1.0)
    index = _pairs(table)
    rows, cols = _pairs(table.sum(axis=1)), _pairs(table.sum(axis=0))
    total = _pairs(np.array([a.size]))
    expected = rows * cols / total if total else 0.0
    maximum = (rows + cols) / 2.0
    if maximum == expected:
        return 1.0
    return (index - expected) / (maximum - expected)
