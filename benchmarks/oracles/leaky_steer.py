"""LEAKY ORACLE — not a policy of the shell. ``oracle-steer``: ``steer`` with the people's own eyes.

The former ``proto`` policy measured walks with the simulated people's own visible
properties (:mod:`actorsh.evaluate.percept`), which no real system has. This oracle keeps
that leak and nothing else: it is :class:`~actorsh.shell.policies.steer.SteerPolicy` whose
metric is the people's properties (standardised over the corpus, weighted equally; a
quadratic ridge regression from the controls places hypothetical walks) instead of the
shell's own. The difference between ``steer`` and ``oracle-steer`` is what the leak is worth.
Registered with the study only (:data:`actorsh.evaluate.run.EXTRA_POLICIES`), never with the
shell; ``benchmarks/eval_leaky_oracle.py`` runs it, labelled.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from actorsh.corpus.subjects import to_unit
from actorsh.shell.policies.geometry import bands
from actorsh.shell.policies.steer import SteerPolicy

RIDGE = 1e-4
_GEOMETRY: dict[int, tuple[Any, "LeakyGeometry"]] = {}


def quadratic_design(units: np.ndarray) -> np.ndarray:
    """``[u, u_i u_j (i ≤ j), 1]`` per row: shape ``(M, P + P(P+1)/2 + 1)``."""
    u = np.atleast_2d(units)
    i, j = np.triu_indices(u.shape[1])
    return np.hstack([u, u[:, i] * u[:, j], np.ones((u.shape[0], 1))])


class LeakyGeometry:
    """The people's visible properties as a metric, with the shell geometry's interface."""

    def __init__(self, units: np.ndarray, properties: np.ndarray, words: np.ndarray, basics: np.ndarray) -> None:
        from actorsh.evaluate.percept import property_scale

        z = (properties - properties.mean(axis=0)) / property_scale(properties) / np.sqrt(properties.shape[1])
        x = quadratic_design(units)
        self.coef = np.linalg.solve(x.T @ x + RIDGE * len(x) * np.eye(x.shape[1]), x.T @ z)
        self.points = z
        self.bands = bands(z, words, basics)

    def coords(self, units: np.ndarray) -> np.ndarray:
        """Predicted (scaled) properties of parameter units ``(M, P)`` or ``(P,)``."""
        out = quadratic_design(units) @ self.coef
        return out[0] if np.ndim(units) == 1 else out

    def nearest(self, point: np.ndarray) -> int:
        """The corpus walk nearest a point."""
        return int(np.argmin(np.sum((self.points - point) ** 2, axis=1)))


def leaky_geometry(space: Any) -> LeakyGeometry:
    """The oracle's metric for a space over the shipped corpus (built once)."""
    found = _GEOMETRY.get(id(space))
    if found is not None and found[0] is space:
        return found[1]
    from actorsh.evaluate.bank import corpus_properties
    from actorsh.model.source import shipped_corpus, shipped_source

    corpus = shipped_corpus()
    props, _ = corpus_properties(corpus, shipped_source().key)
    units = np.array([to_unit(w.params) for w in corpus.walks])
    geometry = LeakyGeometry(units, props, np.array(space.words), np.array(space.basics))
    _GEOMETRY[id(space)] = (space, geometry)
    return geometry


class OracleSteer(SteerPolicy):
    """``steer`` measuring walks with the simulated people's own properties (LEAKY)."""

    name = "oracle-steer"

    def __init__(self, space: Any, seed: int | None = None) -> None:
        super().__init__(space, seed)
        self.know = dataclasses.replace(self.know, geometry=leaky_geometry(space))


def register() -> None:
    """Make ``oracle-steer`` selectable in the study (never in the shell)."""
    from actorsh.evaluate.run import EXTRA_POLICIES

    EXTRA_POLICIES["oracle-steer"] = OracleSteer
