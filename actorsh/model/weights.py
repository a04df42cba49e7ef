"""Standardised Euclidean distance and the per-DOF variance ratio F_k.

Definitions (also in ``docs/model.md``):

* **Standardisation.** Each real feature column ``c`` (see :func:`actorsh.model.features.as_real`)
  is centred on its corpus mean and divided by its corpus standard deviation ``s_c``
  (population, ``ddof=0``). A column whose spread is ≤ ``1e-12 · (1 + |mean|)`` — e.g. the
  imaginary part of every DC term, which is 0 by construction — is *constant*: its scale is
  0, so it adds nothing to any distance.
* **Variance ratio.** With classes ``g`` of sizes ``n_g`` (``N`` motions in all) and ``z`` the
  standardised values, per column ``σ²_B,c = Σ_g n_g/N (mean_g z_c − mean z_c)²`` and
  ``σ²_W,c = Σ_g n_g/N var_g z_c``. For DOF ``k`` with its 8 real columns ``C_k``:

  ``F_k = Σ_{c∈C_k} σ²_B,c / Σ_{c∈C_k} σ²_W,c``.

  Since every non-constant standardised column has ``σ²_B + σ²_W = 1``, this is the share of
  a DOF's variance that separates the classes, over the share that does not. The ANOVA
  F statistic with degrees of freedom would be ``F_k · (N − G)/(G − 1)``: a factor common to
  every DOF, which scales all distances alike and changes neither the tree nor its cuts.
  A DOF whose columns are all constant gets ``F_k = 0``; a DOF with no within-class spread
  but some between-class spread gets ``F_k = F_MAX``.
* **Weighted distance.** ``d²(x, y) = Σ_k F_k Σ_{c∈C_k} ((x_c − y_c)/s_c)²``; equivalently
  the Euclidean distance of the vectors ``(x − mean) · scale`` with
  ``scale_c = sqrt(F_k) / s_c``. The unweighted distance uses ``F_k = 1``.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from actorsh.errors import DataError

F_MAX = 1e6
"""F_k of a DOF whose classes have no within-class spread at all."""


def column_stats(real: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Corpus mean and standard deviation of each real feature column.

    Parameters
    ----------
    real
        Shape ``(N, D)``.

    Returns
    -------
    mean, std : np.ndarray
        Shape ``(D,)`` each; ``std`` is 0 for constant columns.
    """
    mean = real.mean(axis=0)
    std = real.std(axis=0)
    std = np.where(std <= 1e-12 * (1.0 + np.abs(mean)), 0.0, std)
    return mean, std


def standardise(real: np.ndarray, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
    """Centred columns divided by their std; constant columns become 0. Shape ``(N, D)``."""
    inv = np.divide(1.0, std, out=np.zeros_like(std), where=std > 0)
    return (real - mean) * inv


def variance_ratio(z: np.ndarray, labels: Sequence[str], n_dofs: int) -> np.ndarray:
    """Per-DOF variance ratio ``F_k = σ²_B,k / σ²_W,k`` of standardised features.

    Parameters
    ----------
    z
        Shape ``(N, K*8)``: standardised features (:func:`standardise`).
    labels
        ``N`` class labels (any strings, any number of classes ≥ 2).
    n_dofs
        ``K``.

    Returns
    -------
    np.ndarray
        Shape ``(K,)``, ≥ 0.

    Raises
    ------
    DataError
        Fewer than two classes (no between-class variance can be defined).
    """
    labels_arr = np.asarray(labels)
    classes, index = np.unique(labels_arr, return_inverse=True)
    if classes.size < 2:
        raise DataError(
            "重み F_k には 2 種類以上の基本感情ラベルが必要です",
            "the weights F_k need at least two distinct class labels",
        )
    n = z.shape[0]
    sizes = np.bincount(index, minlength=classes.size).astype(float)  # (G,)
    sums = np.zeros((classes.size, z.shape[1]))
    np.add.at(sums, index, z)
    class_means = sums / sizes[:, None]  # (G, D)
    grand = z.mean(axis=0)
    between = (sizes[:, None] * (class_means - grand) ** 2).sum(axis=0) / n  # (D,)
    within = ((z - class_means[index]) ** 2).sum(axis=0) / n  # (D,)
    b_k = between.reshape(n_dofs, -1).sum(axis=1)
    w_k = within.reshape(n_dofs, -1).sum(axis=1)
    total = b_k + w_k
    ratio = np.zeros(n_dofs)
    tiny = 1e-12 * np.maximum(total, 1.0)
    spread = total > 1e-12
    regular = spread & (w_k > tiny)
    ratio[regular] = b_k[regular] / w_k[regular]
    ratio[spread & ~regular] = F_MAX
    return ratio


def feature_scale(std: np.ndarray, dof_weights: np.ndarray) -> np.ndarray:
    """Multiplier per real column: ``sqrt(F_k) / s_c`` (0 for constant columns).

    Parameters
    ----------
    std
        Shape ``(K*8,)``.
    dof_weights
        Shape ``(K,)``: ``F_k`` (or ones for the unweighted distance).

    Returns
    -------
    np.ndarray
        Shape ``(K*8,)``.
    """
    per_column = np.repeat(np.sqrt(np.asarray(dof_weights, dtype=float)), std.size // dof_weights.size)
    inv = np.divide(1.0, std, out=np.zeros_like(std), where=std > 0)
    return per_column * inv
