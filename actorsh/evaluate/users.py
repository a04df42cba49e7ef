"""Simulated users: a person with a target walk in mind — their eyes and their thresholds.

A :class:`SimulatedUser` judges "how different" a shown walk is from the walk they imagine
with a **perceptual distance of their own** (:func:`perceived_distance`): a weighted
root-mean-square of the differences of the visible properties of
:mod:`actorsh.evaluate.percept`, each difference in units of that property's spread over the
corpus. The weights are personal (a base salience per property × a log-normal personal
factor, normalised to sum 1), and every judgement is noisy (the distance is multiplied by
``exp(N(0, noise²))``, a fresh draw per look). The model's DFT features and F weights are
never used.

The user's answer is a band of how far off the walk looks (:func:`phrase_for`: close
enough to accept, 惜しい, ちょっと違う, 全然違う); what they then *do* with it is their kind
(:mod:`actorsh.evaluate.people`) and how they say it the phrasing table
(:mod:`actorsh.evaluate.phrasings`). Their acceptance threshold grows slowly with the number
of walks seen (people settle): ``accept(n) = accept · (1 + patience · (n − 1))``.

All thresholds are in the same unit: a perceived distance of 1 is one corpus standard
deviation on every property at once. Two random corpus walks are ≈ 1.2 apart; a target's
nearest corpus walk is typically ≈ 0.3–0.5 away (``docs/evaluation.md`` §2).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from actorsh.evaluate.percept import PROPERTIES
from actorsh.evaluate.phrasings import WORD_HABITS

SALIENCE: dict[str, float] = {
    "speed": 1.0, "stride": 0.6, "cadence": 0.5, "head_pitch": 0.9, "trunk_flexion": 0.8,
    "arm_swing": 0.8, "elbow_flexion": 0.4, "bounce": 0.5, "sway": 0.3, "crouch": 0.4,
    "foot_lift": 0.4, "look_around": 0.5, "hunch": 0.5, "arm_width": 0.2,
}
"""Base salience of each visible property (what most people notice first: speed, posture, arms)."""
WEIGHT_SPREAD = 0.5
"""Standard deviation of the log personal factor on each salience."""
NOISE_RANGE = (0.08, 0.18)
"""Range of a user's judgement noise (std of the log of the perceived/true distance ratio)."""
ACCEPT_RANGE = (0.40, 0.52)
"""Range of a user's initial acceptance threshold."""
FINE_FACTOR = (1.6, 2.0)
"""「惜しい」 up to ``accept × f`` (range of f)."""
MEDIUM_FACTOR = (2.6, 3.4)
"""「ちょっと違う」 up to ``accept × f``; beyond: 「全然違う」."""
PATIENCE_RANGE = (0.04, 0.10)
"""Growth of the acceptance threshold per walk seen."""


@dataclass(frozen=True)
class SimulatedUser:
    """One simulated person.

    Attributes
    ----------
    name
        ``u1`` …
    weights
        Shape ``(len(PROPERTIES),)``: personal weights, summing to 1.
    noise
        Judgement noise (std of the log ratio perceived/true distance).
    accept, fine, medium
        Thresholds of the perceived distance: accept (決定) ≤ ``accept`` (grows with
        ``patience``), 「惜しい」 ≤ ``fine``, 「ちょっと違う」 ≤ ``medium``, else 「全然違う」.
    patience
        Relative growth of ``accept`` per walk seen.
    habit
        Probabilities of each way of starting a search
        (:data:`~actorsh.evaluate.phrasings.WORD_HABITS` keys).
    """

    name: str
    weights: np.ndarray = field(compare=False)
    noise: float
    accept: float
    fine: float
    medium: float
    patience: float
    habit: dict[str, float] = field(compare=False, default_factory=lambda: dict(WORD_HABITS))

    def accept_threshold(self, seen: int) -> float:
        """Acceptance threshold after ``seen`` walks (1 for the first walk)."""
        return self.accept * (1.0 + self.patience * max(0, seen - 1))


def make_user(name: str, rng: np.random.Generator) -> SimulatedUser:
    """Draw one user: personal weights, noise and thresholds (ranges: module constants)."""
    base = np.array([SALIENCE[p] for p in PROPERTIES])
    weights = base * np.exp(rng.normal(0.0, WEIGHT_SPREAD, base.size))
    accept = float(rng.uniform(*ACCEPT_RANGE))
    return SimulatedUser(
        name=name,
        weights=weights / weights.sum(),
        noise=float(rng.uniform(*NOISE_RANGE)),
        accept=accept,
        fine=accept * float(rng.uniform(*FINE_FACTOR)),
        medium=accept * float(rng.uniform(*MEDIUM_FACTOR)),
        patience=float(rng.uniform(*PATIENCE_RANGE)),
    )


def make_users(n: int, seed_sequence: np.random.SeedSequence) -> tuple[SimulatedUser, ...]:
    """``n`` users, each from its own child of ``seed_sequence``."""
    return tuple(make_user(f"u{i + 1}", np.random.default_rng(s)) for i, s in enumerate(seed_sequence.spawn(n)))


def true_distance(weights: np.ndarray, target: np.ndarray, shown: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """Noise-free perceptual distance(s).

    Parameters
    ----------
    weights
        ``(P,)`` personal weights (sum 1).
    target
        ``(P,)`` visible properties of the imagined walk.
    shown
        ``(P,)`` or ``(M, P)`` properties of the shown walk(s).
    scale
        ``(P,)`` corpus spread of each property.

    Returns
    -------
    np.ndarray
        Shape ``()`` or ``(M,)``: ``sqrt(Σ_p w_p ((shown_p − target_p) / scale_p)²)``.
    """
    z = (np.asarray(shown) - target) / scale
    return np.sqrt(np.sum(weights * z * z, axis=-1))


def perceived_distance(user: SimulatedUser, target: np.ndarray, shown: np.ndarray, scale: np.ndarray,
                       rng: np.random.Generator) -> np.ndarray:
    """One noisy look (or one per row of ``shown``): the true distance × ``exp(N(0, noise²))``."""
    d = true_distance(user.weights, target, shown, scale)
    return d * np.exp(rng.normal(0.0, user.noise, np.shape(d)))


def phrase_for(user: SimulatedUser, distance: float, seen: int) -> str | None:
    """What the user says about a walk at perceived ``distance`` after ``seen`` walks.

    Returns
    -------
    str or None
        ``None`` when the walk is close enough to accept; otherwise the feedback kind
        ``fine`` (惜しい), ``medium`` (ちょっと違う) or ``coarse`` (全然違う).
    """
    if distance <= user.accept_threshold(seen):
        return None
    if distance <= user.fine:
        return "fine"
    if distance <= user.medium:
        return "medium"
    return "coarse"


SATISFACTION_STEPS: tuple[float, ...] = (0.5, 1.0, 1.5, 2.25)
"""Satisfaction 5 / 4 / 3 / 2 while ``distance / accept`` is ≤ these; 1 beyond."""
GIVE_UP_CAP = 2
"""Highest satisfaction of a search that hit the turn limit (the user settles, unhappy)."""


def satisfaction(user: SimulatedUser, distance: float, gave_up: bool = False) -> int:
    """Satisfaction 1–5 from the final perceived distance relative to the user's initial accept threshold."""
    ratio = distance / user.accept
    score = 1
    for value, step in zip((5, 4, 3, 2), SATISFACTION_STEPS):
        if ratio <= step:
            score = value
            break
    return min(score, GIVE_UP_CAP) if gave_up else score
