"""A policy that synthesises in-between walks: a belief over the generator's parameter space.

:class:`SynthPolicy` (``actorsh eval --policy synth``) reasons like
:class:`~actorsh.shell.policies.belief.BeliefPolicy`, but over a cloud of points of the
generator's parameter space (in units of each parameter's range) instead of the corpus walks
alone:

* **Candidates**: every corpus walk, plus :data:`MIXES_PER_WALK` in-between points per walk —
  ``u_i + λ (u_j − u_i)`` with ``j`` another walk of the same basic emotion and
  λ ∈ [−0.3, 0.7] (interpolation and a little extrapolation) — plus a small jitter. Each
  candidate inherits the prior weight of the corpus walk it was made from (word / basic /
  other, as in the belief policy).
* **Metric**: the system's own model distance carried into parameter space. The scaled
  model features of the corpus walks (F-weighted for system II) are regressed linearly on
  the parameters (``Y ≈ U B + c``); the distance of two parameter points is ``‖(x − y) B‖``.
  Only the model and the corpus are used — never a user's weights.
* **Answers** constrain the belief through the rank of each candidate among all candidates
  ordered by distance from the shown point (as in the belief policy).
* **Next walk**: the candidate with the smallest expected distance to the target under the
  belief, among the :data:`TOP` most probable. A corpus candidate is shown as that corpus
  walk; any other is **synthesised**: its parameters (rounded as the corpus stores them) and
  the generator seed of the walk it came from, under a new walk index ``N, N+1, …``
  (:meth:`SynthPolicy.synthesised_walk`; :meth:`SynthPolicy.anchor` is the nearest corpus
  walk, used for Table 2's "own cluster").

In the shell a walk index ≥ N is rendered from :meth:`SynthPolicy.synthesised_walk` and
described by :meth:`SynthPolicy.describe` (``docs/evaluation.md``), so it is registered with
the shell (``actorsh --policy synth``, :mod:`actorsh.shell.policies`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from actorsh.corpus.subjects import from_unit, to_unit
from actorsh.shell.policies.belief import LEVEL_OF, _shipped_features, answer_loglik, word_prior
from actorsh.shell.search import FEEDBACK_KINDS, SearchSpace, StatePolicy, Step

MIXES_PER_WALK = 6
JITTER = 0.02
TOP = 300


def _corpus_units(space: SearchSpace) -> tuple[np.ndarray, np.ndarray] | None:
    """Parameter units ``(N, P)`` and seeds ``(N,)`` of the shipped corpus walks behind ``space``."""
    from actorsh.model.source import shipped_corpus

    corpus = shipped_corpus()
    if tuple(w.id for w in corpus.walks) != tuple(space.model.ids):  # type: ignore[attr-defined]
        return None
    units = np.array([to_unit(w.params) for w in corpus.walks])
    return units, np.array([w.seed for w in corpus.walks])


def metric_matrix(units: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """``B`` of the least-squares fit ``targets ≈ units · B + c``, shape ``(P, D)``."""
    design = np.hstack([units, np.ones((units.shape[0], 1))])
    coef, *_ = np.linalg.lstsq(design, targets, rcond=None)
    return coef[:-1]


@dataclass
class _Cloud:
    units: np.ndarray
    points: np.ndarray
    origin: np.ndarray
    corpus: np.ndarray  # candidate → corpus index, or −1


_CLOUDS: dict[int, tuple[SearchSpace, _Cloud]] = {}


def _metric_targets(space: SearchSpace) -> np.ndarray | None:
    """What the metric regresses on: the model's scaled features of the corpus walks."""
    feats = _shipped_features(space.model)
    return None if feats is None else space.model.scaled(feats)  # type: ignore[attr-defined]


def _cloud(space: SearchSpace, seed: int = 0) -> _Cloud:
    found = _CLOUDS.get(id(space))
    if found is not None and found[0] is space:
        return found[1]
    corpus = _corpus_units(space)
    targets = _metric_targets(space)
    if corpus is None or targets is None:
        raise ValueError("the synth policy needs the shipped corpus and its model")
    units, _ = corpus
    b = metric_matrix(units, targets)
    rng = np.random.default_rng(seed)
    basics = np.array(space.basics)
    n = units.shape[0]
    origin, mixed = [np.arange(n)], [units]
    for _ in range(MIXES_PER_WALK):
        partner = np.array([rng.choice(np.flatnonzero(basics == basics[i])) for i in range(n)])
        lam = rng.uniform(-0.3, 0.7, (n, 1))
        mixed.append(np.clip(units + lam * (units[partner] - units) + rng.normal(0.0, JITTER, units.shape), 0, 1))
        origin.append(np.arange(n))
    all_units = np.vstack(mixed)
    # ‖(x − y) B‖ = ‖(x − y) L‖ with L Lᵀ = B Bᵀ: the same distances in P dimensions
    values, vectors = np.linalg.eigh(b @ b.T)
    root = vectors * np.sqrt(np.maximum(values, 0.0))
    cloud = _Cloud(all_units, all_units @ root, np.concatenate(origin),
                   np.concatenate([np.arange(n), np.full(n * MIXES_PER_WALK, -1)]))
    _CLOUDS[id(space)] = (space, cloud)
    return cloud


@dataclass
class _State:
    word: str | None = None
    basic: str | None = None
    log_prior: np.ndarray | None = None
    log_lik: np.ndarray | None = None
    current: int | None = None
    shown_candidate: int | None = None
    rejected: set[int] = field(default_factory=set)


class SynthPolicy(StatePolicy):
    """Belief over parameter space with synthesised walks (see the module docstring)."""

    name = "synth"

    def __init__(self, space: SearchSpace, seed: int | None = None) -> None:
        self.space = space
        self.cloud = _cloud(space)
        corpus = _corpus_units(space)
        assert corpus is not None
        self.seeds = corpus[1]
        self.state = _State()
        self.walks: dict[int, int] = {}  # presented index ≥ N → candidate
        self.index_of: dict[int, int] = {}  # candidate → presented index
        self.labels: dict[int, tuple[str | None, str | None]] = {}  # presented index → (word, basic)

    def synthesised_walk(self, index: int) -> tuple[dict[str, float], int]:
        """Generator parameters and seed of a synthesised walk."""
        candidate = self.walks[index]
        return from_unit(self.cloud.units[candidate]), int(self.seeds[self.cloud.origin[candidate]])

    def anchor(self, index: int) -> int:
        """The corpus walk nearest (model metric) to a presented walk."""
        candidate = self.walks.get(index)
        if candidate is None:
            return index
        n = self.space.n_walks
        d = np.linalg.norm(self.cloud.points[:n] - self.cloud.points[candidate], axis=1)
        return int(np.argmin(d))

    def describe(self, index: int) -> dict[str, Any]:
        """``motion_info`` of a synthesised walk: id ``sNNNN``, the word and basic emotion of the
        search that made it, the clusters and leaf of its anchor, ``synthesised: true``."""
        anchor, space = self.anchor(index), self.space
        word, basic = self.labels.get(index, (None, None))
        return {"id": f"s{index - space.n_walks + 1:04d}", "word": word or space.words[anchor],
                "basic": basic or space.basics[anchor], "cluster18": space.cluster18[anchor],
                "cluster72": space.cluster72[anchor], "leaf": space.rank[anchor] + 1, "synthesised": True}

    # ------------------------------------------------------------------ protocol
    def start(self, word: str | None, basic: str | None, intensity: float = 1.0, *,
              reject_current: bool = False) -> Step:
        """A new belief from the word's prior."""
        space, previous = self.space, self.state
        word, prior = word_prior(space, word, basic)
        if prior is None:
            return Step(None, "start")
        m = self.cloud.units.shape[0]
        self.state = _State(word, basic, np.log(prior)[self.cloud.origin], np.zeros(m), previous.current,
                            previous.shown_candidate)
        if reject_current and previous.shown_candidate is not None:
            self.state.rejected.add(previous.shown_candidate)
        return self._present("start")

    def feedback(self, kind: str, intensity: float | None = None) -> Step:
        """Constrain the belief by the answer about the shown walk."""
        if kind not in FEEDBACK_KINDS:
            raise ValueError(f"unknown feedback {kind!r}")
        state = self.state
        if state.shown_candidate is None or state.log_lik is None:
            return Step(None, kind)
        shown = state.shown_candidate
        state.rejected.add(shown)
        d = np.linalg.norm(self.cloud.points - self.cloud.points[shown], axis=1)
        ranks = np.argsort(np.argsort(d, kind="stable"), kind="stable") / max(1, d.size - 1)
        state.log_lik = state.log_lik + answer_loglik(kind, ranks)
        return self._present(LEVEL_OF[kind])

    def adjust(self, intensity: float) -> Step:
        """もっと / 少し: treated as 「ちょっと違う」 about the shown walk."""
        return self.feedback("medium")

    # ------------------------------------------------------------------ helpers
    def _present(self, level: str) -> Step:
        state = self.state
        assert state.log_prior is not None and state.log_lik is not None
        log_p = state.log_prior + state.log_lik
        p = np.exp(log_p - log_p.max())
        p /= p.sum()
        top = np.argsort(-p, kind="stable")[:TOP]
        weights = p[top] / p[top].sum()
        pts = self.cloud.points[top]
        sq = np.sum(pts * pts, axis=1)
        pair = np.sqrt(np.maximum(sq[:, None] + sq[None, :] - 2.0 * pts @ pts.T, 0.0))
        expected = pair @ weights
        for i, candidate in enumerate(top):
            if int(candidate) in state.rejected:
                expected[i] = np.inf
        if not np.isfinite(expected).any():
            state.rejected.clear()
            return self._present(level)
        candidate = int(top[int(np.argmin(expected))])
        state.shown_candidate = candidate
        corpus_index = int(self.cloud.corpus[candidate])
        if corpus_index >= 0:
            walk = corpus_index
        else:
            walk = self.index_of.get(candidate)
            if walk is None:
                walk = self.space.n_walks + len(self.walks)
                self.walks[walk] = candidate
                self.index_of[candidate] = walk
                self.labels[walk] = (state.word, state.basic)
        state.current = walk
        return Step(walk, level)
