"""Measures that do not hinge on a threshold: anytime curves, turns to criterion, gap share.

All take the noise-free distances of the walks a search showed to the walk the person first
had in mind (their own weights: :func:`~actorsh.evaluate.users.true_distance`) and the
distance ``d*`` of the corpus walk nearest to it (the best a corpus search can show: the
*oracle*).

* **Best-so-far** after ``k`` turns (:func:`best_so_far`): the smallest distance among the
  first ``k`` walks shown; after the search ended, its last value (the person has their
  walk). A search that showed nothing counts as its ``fallback`` (the mean distance from the
  target to the corpus walks: no better than a blind pick).
* **Anytime area** ``A`` (:func:`anytime_area`): the mean of the best-so-far curve over
  ``k = 1 … K`` (``K`` the turn limit); the oracle's is ``d*``.
* **Gap share** (:func:`gap_share`): ``(ΣA_paper − ΣA_policy) / (ΣA_paper − Σd*)`` over the same
  searches — 0 = no better than the paper's policy, 1 = as good as showing the nearest
  corpus walk at once (a synthesising policy can pass 1).
* **Turns to criterion** (:func:`turns_to_criterion`): the first turn whose walk is within
  :data:`CRITERION` × ``d*``; a search that ends first is *censored* at its last turn.
  Summarised by a Kaplan–Meier curve (:func:`kaplan_meier`), its median and its restricted
  mean up to ``K`` (:func:`restricted_mean`).

Every function takes optional bootstrap weights ``(B, S)`` (:mod:`actorsh.evaluate.bootstrap`)
and then returns one value per replicate.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

CRITERION = 1.1
"""A walk within this factor of the nearest corpus walk's distance meets the criterion."""


def best_so_far(true: Sequence[float], horizon: int, fallback: float) -> np.ndarray:
    """Best-so-far distance after ``k = 1 … horizon`` turns, shape ``(horizon,)``."""
    values = np.asarray(true, dtype=float)[:horizon]
    if values.size == 0:
        return np.full(horizon, float(fallback))
    curve = np.minimum.accumulate(values)
    return np.concatenate([curve, np.full(horizon - curve.size, curve[-1])])


def anytime_area(curves: np.ndarray) -> np.ndarray:
    """Mean of each best-so-far curve over its turns: ``(S, K)`` → ``(S,)``."""
    return np.asarray(curves, dtype=float).mean(axis=1)


def turns_to_criterion(true: Sequence[float], d_star: float) -> tuple[int, bool]:
    """``(turn, reached)``: the first turn within :data:`CRITERION` × ``d_star``, or the last turn (censored)."""
    values = np.asarray(true, dtype=float)
    hits = np.flatnonzero(values <= CRITERION * d_star + 1e-12)
    if hits.size:
        return int(hits[0]) + 1, True
    return int(values.size), False


def _weights(weights: np.ndarray | None, n: int) -> np.ndarray:
    return np.ones((1, n)) if weights is None else np.atleast_2d(np.asarray(weights, dtype=float))


def weighted_mean(values: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """``Σ w v / Σ w`` per replicate: values ``(S,)``, weights ``(B, S)`` → ``(B,)``."""
    w = _weights(weights, len(values))
    return (w @ np.asarray(values, dtype=float)) / w.sum(axis=1)


def gap_share(area_paper: np.ndarray, area_policy: np.ndarray, d_star: np.ndarray,
              weights: np.ndarray | None = None) -> np.ndarray:
    """Share of the paper-to-oracle gap a policy closes, per replicate ``(B,)`` (NaN without a gap)."""
    w = _weights(weights, len(d_star))
    gap = w @ (np.asarray(area_paper) - np.asarray(d_star))
    gain = w @ (np.asarray(area_paper) - np.asarray(area_policy))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(gap > 1e-12, gain / gap, np.nan)


def kaplan_meier(times: np.ndarray, events: np.ndarray, horizon: int, weights: np.ndarray | None = None
                 ) -> np.ndarray:
    """Survival ``S(k) = P(turns to criterion > k)`` for ``k = 0 … horizon``: ``(B, horizon + 1)``.

    Parameters
    ----------
    times, events
        ``(S,)``: turn reached (or censored at) and whether it was reached.
    """
    t = np.asarray(times, dtype=int)
    e = np.asarray(events, dtype=bool)
    w = _weights(weights, t.size)
    steps = np.arange(1, horizon + 1)
    at_risk = w @ (t[:, None] >= steps[None, :]).astype(float)  # (B, K)
    dying = w @ ((t[:, None] == steps[None, :]) & e[:, None]).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        hazard = np.where(at_risk > 0, dying / at_risk, 0.0)
    survival = np.cumprod(1.0 - hazard, axis=1)
    return np.hstack([np.ones((w.shape[0], 1)), survival])


def restricted_mean(survival: np.ndarray) -> np.ndarray:
    """Restricted mean turns to criterion, ``Σ_{k=0}^{K−1} S(k)`` (turns ≥ 1; ``K`` if never): ``(B,)``."""
    return np.asarray(survival)[:, :-1].sum(axis=1)


def km_median(survival: np.ndarray) -> np.ndarray:
    """Smallest ``k`` with ``S(k) ≤ ½`` per replicate (NaN when the curve never gets there)."""
    s = np.asarray(survival)
    below = s <= 0.5
    first = np.argmax(below, axis=1).astype(float)
    first[~below.any(axis=1)] = np.nan
    return first
