"""How alike two walks are, as the *system* sees them: the generator's controls, scaled.

A policy that synthesises walks needs a distance between any two points of the generator's
parameter space, and must not borrow the study's perception (DESIGN §4). This is the
shell's own, built from the corpus alone:

* **Coordinates**: every control parameter in units of its spread (standard deviation) over
  the corpus walks — how much people's walks differ in it.
* **System II** weights each control by √F, F its variance ratio between and within the
  four basic emotions over the corpus (the paper's weighting rule, applied to the controls
  instead of the DFT coefficients); System I weights all equally.
* **Answer bands** (:func:`bands`) from the corpus's own spread in this metric: 「決定」 below
  the median distance of a corpus walk to its nearest neighbour, 「惜しい」 below the median
  distance of two walks of the same word, 「ちょっと違う」 below the midpoint of the medians
  within and across basic emotions, 「全然違う」 beyond.

The controls were chosen over the model's DFT features because a hypothetical walk (a
particle) is then placed exactly, without generating it: a quadratic regression from the
controls to the model's features leaves an error about as large as the 「決定」 band.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

F_FLOOR = 0.05
"""Smallest F weight: a control that does not separate the emotions still counts a little."""


def bands(points: np.ndarray, words: np.ndarray, basics: np.ndarray) -> tuple[float, float, float]:
    """Band edges ``(accept, fine, medium)`` from the corpus walks' spread (module docstring)."""
    sq = np.sum(points * points, axis=1)
    d = np.sqrt(np.maximum(sq[:, None] + sq[None, :] - 2.0 * points @ points.T, 0.0))
    upper = np.triu_indices(len(points), 1)
    same_word = (words[:, None] == words[None, :])[upper]
    same_basic = (basics[:, None] == basics[None, :])[upper]
    pairs = d[upper]
    np.fill_diagonal(d, np.inf)
    accept = float(np.median(d.min(axis=1)))
    fine = max(float(np.median(pairs[same_word])) if same_word.any() else 0.0, 1.05 * accept)
    cross = pairs[~same_basic] if (~same_basic).any() else pairs
    within = pairs[same_basic & ~same_word] if (same_basic & ~same_word).any() else pairs
    medium = max(0.5 * float(np.median(within) + np.median(cross)), 1.05 * fine)
    return accept, fine, medium


def control_weights(units: np.ndarray, basics: np.ndarray) -> np.ndarray:
    """F of every control (between / within the basic emotions, floored at :data:`F_FLOOR`), ``(P,)``."""
    labels = np.asarray(basics)
    grand = units.mean(axis=0)
    between = np.zeros(units.shape[1])
    within = np.zeros(units.shape[1])
    for label in np.unique(labels):
        rows = units[labels == label]
        between += len(rows) * (rows.mean(axis=0) - grand) ** 2
        within += ((rows - rows.mean(axis=0)) ** 2).sum(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(within > 1e-12, between / within, 0.0)
    return np.maximum(f, F_FLOOR)


@dataclass(frozen=True)
class PolicyGeometry:
    """The fitted metric.

    Attributes
    ----------
    mean, scale
        ``(P,)``: corpus mean of the parameter units and the multiplier ``√F / spread``.
    points
        ``(N, P)``: the corpus walks' coordinates.
    bands
        ``(accept, fine, medium)`` edges.
    """

    mean: np.ndarray = field(repr=False)
    scale: np.ndarray = field(repr=False)
    points: np.ndarray = field(repr=False)
    bands: tuple[float, float, float]

    def coords(self, units: np.ndarray) -> np.ndarray:
        """Coordinates of parameter units ``(M, P)`` (or ``(P,)``)."""
        return (np.asarray(units) - self.mean) * self.scale

    def nearest(self, point: np.ndarray) -> int:
        """The corpus walk nearest a point ``(P,)`` of coordinates."""
        return int(np.argmin(np.sum((self.points - point) ** 2, axis=1)))


def distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance of coordinates (broadcasts over rows)."""
    diff = np.asarray(a) - np.asarray(b)
    return np.sqrt(np.sum(diff * diff, axis=-1))


def build_geometry(units: np.ndarray, words: np.ndarray, basics: np.ndarray, weighted: bool) -> PolicyGeometry:
    """Fit the metric on the corpus walks' parameter units ``(N, P)`` and labels."""
    spread = np.maximum(units.std(axis=0), 1e-6)
    weights = np.sqrt(control_weights(units, basics)) if weighted else np.ones(units.shape[1])
    scale = weights / spread
    # normalise so that a unit of distance means the same on both trees (mean per-walk spread 1)
    mean = units.mean(axis=0)
    points = (units - mean) * scale
    points_norm = float(np.sqrt(np.mean(np.sum(points * points, axis=1))))
    scale = scale / points_norm
    points = points / points_norm
    return PolicyGeometry(mean, scale, points, bands(points, np.asarray(words), np.asarray(basics)))


BLUR = 0.35
"""Std of the log of the person's distance over the system's, in the answer model: the
person's eye noise and how far their eye is from this metric (larger than any eye noise)."""
ANSWER_FLOOR = 1e-3
"""Smallest probability of any answer (a slip, a misread line, a misjudged walk)."""
ORDER: tuple[str, ...] = ("accept", "fine", "medium", "coarse")


def answer_loglik(kind: str, distance: np.ndarray, edges: tuple[float, float, float], blur: float = BLUR
                  ) -> np.ndarray:
    """Log-probability of an answer at system distances: an ordinal model with a log-normal blur.

    The person sees ``distance · exp(N(0, blur²))`` and answers by the band it falls in
    (``accept`` ``fine`` ``medium`` ``coarse``); ``refine`` (「いい感じ、もう少し」) says the walk
    is close — accept or fine. Floored at :data:`ANSWER_FLOOR`.
    """
    from scipy.special import log_ndtr

    log_d = np.log(np.maximum(np.asarray(distance, dtype=float), 1e-6))
    cuts = [-np.inf, *np.log(edges), np.inf]
    lo_index, hi_index = (0, 2) if kind == "refine" else (ORDER.index(kind), ORDER.index(kind) + 1)
    lo, hi = cuts[lo_index], cuts[hi_index]
    upper = log_ndtr((hi - log_d) / blur) if np.isfinite(hi) else np.zeros_like(log_d)
    p = np.exp(upper) - (np.exp(log_ndtr((lo - log_d) / blur)) if np.isfinite(lo) else 0.0)
    return np.log(np.maximum(p, ANSWER_FLOOR))
