"""A better search policy: every piece of feedback is a constraint on where the target lies.

:class:`BeliefPolicy` (``--policy belief``) keeps a belief — a probability per corpus walk
that it is the walk closest to the one the person has in mind — and updates it with each
answer, instead of walking the tree:

* **Prior** (the word): the walks labelled with the word (or, for a basic emotion alone, that
  emotion's walks) get weight 1, the other walks of the same basic emotion
  :data:`PRIOR_BASIC`, every other walk :data:`PRIOR_OTHER`.
* **Likelihood** of an answer about the shown walk ``s`` for a candidate ``c``, from the rank
  ``r(s, c)`` ∈ [0, 1] of ``c`` among all walks ordered by the model's distance from ``s``
  (the system's own metric: F-weighted for system II, unweighted for I):
  「惜しい」 ``σ((A − r)/τ)``, 「全然違う」 ``σ((r − B)/τ)``, 「ちょっと違う」 the rest
  (:data:`FINE_RANK` A, :data:`COARSE_RANK` B, :data:`SOFTNESS` τ). Ranks, not raw
  distances, so the constraints adapt to how crowded the space is around ``s``.
* **Next walk**: among the walks not yet rejected in this search, the one with the smallest
  expected model distance to the target under the belief (the belief's "medoid"); a good
  answer therefore moves close to where the mass is, a bad one far from the shown walk.
* **Degree** (もっと / 少し): walks on the other side of the goal intensity (as in the
  paper's policy) are down-weighted by :data:`DEGREE_PENALTY`.

The policy presents corpus walks only, so it works in the shell as is (``--policy belief``)
and in ``actorsh eval --policy belief`` (registered by :mod:`actorsh.shell.policies`). ``Step.level`` keeps the paper's vocabulary
(``start`` ``18`` ``72`` ``leaf`` ``degree``) for the answer that led to the walk.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from actorsh.shell.search import FEEDBACK_KINDS, SearchSpace, StatePolicy, Step

PRIOR_BASIC = 0.25
PRIOR_OTHER = 0.02
FINE_RANK = 0.12
COARSE_RANK = 0.45
SOFTNESS = 0.05
DEGREE_PENALTY = 0.3
LEVEL_OF: dict[str, str] = {"coarse": "18", "medium": "72", "fine": "leaf", "refine": "leaf"}


# ---------------------------------------------------------------------------------------
# The geometry the policy reasons in


def model_distances(space: SearchSpace) -> np.ndarray:
    """Pairwise model distances of the corpus walks, shape ``(N, N)``.

    The model's own metric: the walks' features scaled as the tree was built
    (:meth:`~actorsh.model.EmotionModel.scaled`) when the model is the shipped corpus's;
    otherwise the tree's cophenetic (merge-height) distance.
    """
    model: Any = space.model
    feats = _shipped_features(model)
    if feats is not None:
        points = model.scaled(feats)
        sq = np.sum(points * points, axis=1)
        d2 = np.maximum(sq[:, None] + sq[None, :] - 2.0 * points @ points.T, 0.0)
        return np.sqrt(d2)
    from scipy.cluster.hierarchy import cophenet
    from scipy.spatial.distance import squareform

    units = squareform(cophenet(model.linkage))
    index = np.asarray(model.unit_of_motion)
    return units[np.ix_(index, index)]


def _shipped_features(model: Any) -> np.ndarray | None:
    try:
        from actorsh.model.source import shipped_source

        source = shipped_source()
        if tuple(source.ids) != tuple(model.ids) or (model.content_hash and model.content_hash != source.key):
            return None
        return source.features()
    except Exception:  # noqa: BLE001 — any problem: fall back on the tree itself
        return None


def rank_fractions(distances: np.ndarray) -> np.ndarray:
    """``R[s, c]``: fraction of walks nearer to ``s`` than ``c`` is (0 for ``s`` itself)."""
    n = distances.shape[0]
    order = np.argsort(distances, axis=1, kind="stable")
    ranks = np.empty_like(order)
    rows = np.arange(n)[:, None]
    ranks[rows, order] = np.arange(n)[None, :]
    return ranks / max(1, n - 1)


_GEOMETRY: dict[int, tuple[SearchSpace, np.ndarray, np.ndarray]] = {}


def _geometry(space: SearchSpace) -> tuple[np.ndarray, np.ndarray]:
    """Distances and rank fractions of a space, computed once per space object."""
    found = _GEOMETRY.get(id(space))
    if found is None or found[0] is not space:
        d = model_distances(space)
        found = _GEOMETRY[id(space)] = (space, d, rank_fractions(d))
    return found[1], found[2]


def word_prior(space: SearchSpace, word: str | None, basic: str | None) -> tuple[str | None, np.ndarray | None]:
    """The word's prior weight of every corpus walk ``(N,)`` (module docstring), and the word kept
    (``None`` when the corpus has no walk of it); ``None`` weights when nothing can be searched."""
    if word is not None and word not in space.by_word:
        word = None
    if word is None and (basic is None or basic not in space.by_basic):
        return word, None
    prior = np.full(space.n_walks, PRIOR_OTHER)
    if basic is not None:
        prior[np.array(space.basics) == basic] = PRIOR_BASIC if word is not None else 1.0
    if word is not None:
        prior[list(space.by_word[word])] = 1.0
    return word, prior


def answer_loglik(kind: str, ranks: np.ndarray) -> np.ndarray:
    """Log-likelihood of an answer for candidates at rank fractions ``ranks`` from the shown walk."""
    fine = 1.0 / (1.0 + np.exp(-(FINE_RANK - ranks) / SOFTNESS))
    coarse = 1.0 / (1.0 + np.exp(-(ranks - COARSE_RANK) / SOFTNESS))
    medium = np.clip(1.0 - fine - coarse, 0.0, 1.0)
    # 「いい感じ、もう少し」 (refine) says the shown walk is close: read as 惜しい
    p = {"fine": fine, "refine": fine, "medium": medium, "coarse": coarse}[kind]
    return np.log(np.maximum(p, 1e-4))


# ---------------------------------------------------------------------------------------
# The policy


@dataclass
class _Belief:
    word: str | None = None
    basic: str | None = None
    log_prior: np.ndarray | None = None
    log_lik: np.ndarray | None = None
    current: int | None = None
    rejected: set[int] = field(default_factory=set)


class BeliefPolicy(StatePolicy):
    """Feedback as constraints on a belief over corpus walks (see the module docstring).

    Parameters
    ----------
    space
        The tree and labels.
    seed
        Unused randomness seed (the policy is deterministic; kept for the factory signature).
    """

    name = "belief"

    def __init__(self, space: SearchSpace, seed: int | None = None) -> None:
        self.space = space
        self.distances, self.ranks = _geometry(space)
        self.state = _Belief()

    # ------------------------------------------------------------------ protocol
    def start(self, word: str | None, basic: str | None, intensity: float = 1.0, *,
              reject_current: bool = False) -> Step:
        """A new belief from the word's prior; present its medoid."""
        space, previous = self.space, self.state.current
        word, prior = word_prior(space, word, basic)
        if prior is None:
            return Step(None, "start")
        self.state = _Belief(word, basic, np.log(prior), np.zeros(space.n_walks), previous)
        if reject_current and previous is not None:
            self.state.rejected.add(previous)
        if intensity != 1.0:
            self._degree(intensity, previous)
        return self._present("start")

    def feedback(self, kind: str, intensity: float | None = None) -> Step:
        """Add the answer about the shown walk to the belief; present the new medoid."""
        if kind not in FEEDBACK_KINDS:
            raise ValueError(f"unknown feedback {kind!r}")
        state = self.state
        if state.current is None or state.log_lik is None:
            return Step(None, kind)
        shown = state.current
        state.rejected.add(shown)
        state.log_lik = state.log_lik + answer_loglik(kind, self.ranks[shown])
        if intensity is not None and intensity != 1.0:
            self._degree(intensity, shown)
        return self._present(LEVEL_OF[kind])

    def adjust(self, intensity: float) -> Step:
        """More or less of the searched emotion: down-weight walks on the wrong side."""
        state = self.state
        if state.current is None or state.log_lik is None:
            return Step(None, "degree")
        state.rejected.add(state.current)
        self._degree(intensity, state.current)
        return self._present("degree")

    # ------------------------------------------------------------------ helpers
    def posterior(self) -> np.ndarray:
        """The current belief, shape ``(N,)``, summing to 1."""
        state = self.state
        assert state.log_prior is not None and state.log_lik is not None
        log_p = state.log_prior + state.log_lik
        p = np.exp(log_p - log_p.max())
        return p / p.sum()

    def _degree(self, intensity: float, shown: int | None) -> None:
        state, space = self.state, self.space
        assert state.log_prior is not None
        values = np.array(space.intensities)
        reference = values[shown] if shown is not None and state.basic == space.basics[shown] else float(
            np.median(values[np.array(space.basics) == state.basic])) if state.basic else 1.0
        goal = reference * intensity
        wrong = values < goal if intensity > 1.0 else values > goal
        state.log_prior = state.log_prior + np.where(wrong, np.log(DEGREE_PENALTY), 0.0)

    def _present(self, level: str) -> Step:
        state = self.state
        allowed = np.ones(self.space.n_walks, dtype=bool)
        allowed[list(state.rejected)] = False
        messages: tuple[str, ...] = ()
        exhausted: tuple[str, ...] = ()
        if not allowed.any():
            from actorsh.i18n import tr

            state.rejected = {state.current} if state.current is not None else set()
            allowed[:] = True
            if state.current is not None:
                allowed[state.current] = False
            exhausted = ("walks",)
            messages = (tr("候補の歩行をすべて見せました。最初から見直します。",
                           "Every walk has been shown; starting over."),)
        expected = self.distances @ self.posterior()
        expected[~allowed] = np.inf
        chosen = int(np.argmin(expected))
        state.current = chosen
        return Step(chosen, level, exhausted, messages)

