"""Intervals over people and targets: a nested bootstrap, percentile intervals, paired differences.

Searches are grouped by person; each person searched for their own targets. A replicate
draws the people with replacement and, within each drawn person, their targets with
replacement (a two-stage bootstrap, so both sources of variation are in the interval); a
search's weight is how often it was drawn. Every system and policy of one cell met the same
people and targets, so the same weights give **paired** differences.

A 95 % interval is the 2.5 and 97.5 percentiles of the replicates' statistic. For a
percentage the replicates are percentages too, so the interval never leaves [0, 100].
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

REPLICATES = 1000
LEVEL = 0.95
SEED = 20061
"""The bootstrap's own seed: the same study always gives the same intervals."""


def nested_weights(people: Sequence[object], replicates: int = REPLICATES, seed: int = SEED) -> np.ndarray:
    """Weights ``(B, S)`` of a two-stage bootstrap: people, then each person's searches.

    Parameters
    ----------
    people
        ``(S,)``: the person of every search (any hashable id).
    """
    ids = list(people)
    groups: dict[object, list[int]] = {}
    for index, person in enumerate(ids):
        groups.setdefault(person, []).append(index)
    members = [np.asarray(rows) for rows in groups.values()]
    rng = np.random.default_rng(seed)
    # how often each person is drawn; each draw then picks that many of their searches, so a
    # person drawn c times contributes Multinomial(c · n, uniform) picks of their n searches
    drawn = np.apply_along_axis(np.bincount, 1, rng.integers(0, len(members), (replicates, len(members))),
                                minlength=len(members))
    weights = np.zeros((replicates, len(ids)))
    for g, rows in enumerate(members):
        weights[:, rows] = rng.multinomial(drawn[:, g] * rows.size, np.full(rows.size, 1.0 / rows.size))
    return weights


def percentile_interval(replicates: np.ndarray, level: float = LEVEL) -> tuple[float, float]:
    """``(low, high)`` percentiles of the finite replicates (NaN when there are none)."""
    values = np.asarray(replicates, dtype=float)
    values = values[np.isfinite(values)]
    if values.size == 0:
        return float("nan"), float("nan")
    tail = 50.0 * (1.0 - level)
    low, high = np.percentile(values, [tail, 100.0 - tail])
    return float(low), float(high)


def weighted_median(values: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Median of ``values (S,)`` under each row of ``weights (B, S)``: ``(B,)``."""
    order = np.argsort(values, kind="stable")
    v = np.asarray(values, dtype=float)[order]
    w = np.atleast_2d(weights)[:, order]
    cumulative = np.cumsum(w, axis=1)
    half = cumulative[:, -1:] / 2.0
    low = np.argmax(cumulative >= half, axis=1)
    high = np.argmax(cumulative > half, axis=1)
    return (v[low] + v[high]) / 2.0
