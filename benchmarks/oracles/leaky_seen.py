"""LEAKY — part of the ``oracle-proto`` reference (``leaky_proto.py``): it measures walks with
the simulated users' own visible properties, which is why it is not a policy of the shell.

What a walk looks like, as the *system* may know it: visible properties of its own walks.

The system generates every walk it shows, so it may measure it — the same measurements a
person's eye would pick up (:mod:`actorsh.evaluate.percept`: speed, stride, posture, arm
swing …). What the system does **not** know is how a given person weighs them, how noisy
their eye is or where their thresholds lie (:mod:`actorsh.evaluate.users` keeps those
private). So the metric here is a designer's neutral guess: every property standardised by
its spread over the corpus walks and **weighted equally**, distance = root-mean-square
difference (:func:`seen_distance`).

* :class:`SeenGeometry` — the corpus walks' measured properties, a quadratic ridge
  regression from parameter units to standardised properties (to place hypothetical walks
  — particles — without generating each one), and the answer bands.
* **Bands** (:func:`protocol_bands`) are calibrated on the protocol's own spread, never on
  a user's thresholds: 「決定」 below the typical distance of a corpus walk to its nearest
  neighbour (the corpus cannot offer closer), 「惜しい」 below the typical distance of two
  renditions of the *same word* by different subjects, 「ちょっと違う」 below the midpoint of
  the typical distances within and across basic emotions, 「全然違う」 beyond.
* :func:`answer_loglik` — an ordinal model of the answers: the person sees the distance
  with a log-normal blur (:data:`BLUR`) and answers by the band it falls in.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from actorsh.evaluate.percept import property_scale, visible_properties
from actorsh.motion import gait

RIDGE = 1e-4
"""Ridge penalty of the property regression (× number of walks)."""
BLUR = 0.25
"""Std of the log of perceived / system distance in the answer model (eye noise + metric mismatch)."""


def quadratic_design(units: np.ndarray) -> np.ndarray:
    """``[u, u_i u_j (i ≤ j), 1]`` per row: shape ``(M, P + P(P+1)/2 + 1)``."""
    u = np.atleast_2d(units)
    i, j = np.triu_indices(u.shape[1])
    return np.hstack([u, u[:, i] * u[:, j], np.ones((u.shape[0], 1))])


def seen_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Root-mean-square difference of standardised properties (broadcasts over rows)."""
    diff = np.asarray(a) - np.asarray(b)
    return np.sqrt(np.mean(diff * diff, axis=-1))


def protocol_bands(z: np.ndarray, words: np.ndarray, basics: np.ndarray) -> tuple[float, float, float]:
    """Band edges ``(accept, fine, medium)`` from the corpus walks' spread (module docstring).

    Parameters
    ----------
    z
        ``(N, Q)`` standardised properties of the corpus walks.
    words, basics
        ``(N,)`` their labels.
    """
    sq = np.sum(z * z, axis=1)
    d = np.sqrt(np.maximum(sq[:, None] + sq[None, :] - 2.0 * z @ z.T, 0.0) / z.shape[1])
    upper = np.triu_indices(len(z), 1)
    same_word = (words[:, None] == words[None, :])[upper]
    same_basic = (basics[:, None] == basics[None, :])[upper]
    pairs = d[upper]
    np.fill_diagonal(d, np.inf)
    accept = float(np.median(d.min(axis=1)))
    fine = float(np.median(pairs[same_word]))
    medium = 0.5 * float(np.median(pairs[same_basic & ~same_word]) + np.median(pairs[~same_basic]))
    return accept, fine, medium


def answer_loglik(kind: str, distance: np.ndarray, bands: tuple[float, float, float]) -> np.ndarray:
    """The shell's ordinal answer model (:func:`actorsh.shell.policies.geometry.answer_loglik`) with this oracle's blur."""
    from actorsh.shell.policies.geometry import answer_loglik as shell_answer_loglik

    return shell_answer_loglik(kind, distance, bands, blur=BLUR)


@dataclass(frozen=True)
class SeenGeometry:
    """Corpus properties, the units → properties regression and the bands.

    Attributes
    ----------
    mean, scale
        ``(Q,)`` corpus mean and spread of each visible property.
    z
        ``(N, Q)`` standardised properties of the corpus walks.
    coef
        Regression coefficients on :func:`quadratic_design`, ``(D, Q)``.
    bands
        ``(accept, fine, medium)`` edges of :func:`protocol_bands`.
    """

    mean: np.ndarray = field(repr=False)
    scale: np.ndarray = field(repr=False)
    z: np.ndarray = field(repr=False)
    coef: np.ndarray = field(repr=False)
    bands: tuple[float, float, float]

    def standardise(self, properties: np.ndarray) -> np.ndarray:
        """Raw visible properties → standardised (corpus mean 0, spread 1)."""
        return (np.asarray(properties) - self.mean) / self.scale

    def predict(self, units: np.ndarray) -> np.ndarray:
        """Standardised properties of hypothetical walks at parameter units ``(M, P)`` → ``(M, Q)``."""
        return quadratic_design(units) @ self.coef

    def measure(self, params: Mapping[str, float], seed: int) -> tuple[np.ndarray, Any]:
        """Generate a walk (as the study measures walks) and return its standardised properties and the motion."""
        from actorsh.evaluate.bank import MEASURE_CYCLES, MEASURE_FPS

        motion = gait.generate(dict(params), cycles=MEASURE_CYCLES, fps=MEASURE_FPS, seed=int(seed))
        return self.standardise(visible_properties(motion)), motion


def build_geometry(units: np.ndarray, properties: np.ndarray, words: np.ndarray, basics: np.ndarray
                   ) -> SeenGeometry:
    """Fit the geometry on the corpus: units ``(N, P)``, measured properties ``(N, Q)``, labels."""
    mean = properties.mean(axis=0)
    scale = property_scale(properties)
    z = (properties - mean) / scale
    x = quadratic_design(units)
    gram = x.T @ x + RIDGE * len(x) * np.eye(x.shape[1])
    coef = np.linalg.solve(gram, x.T @ z)
    return SeenGeometry(mean, scale, z, coef, protocol_bands(z, words, basics))
