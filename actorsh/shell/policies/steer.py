"""``steer``: a particle belief over the generator's parameter space, moved by every answer.

:class:`SteerPolicy` believes in a cloud of walks the person may have in mind and shows the
one most likely to be accepted — a synthesised walk, not only a corpus walk, so it can go
where the corpus never went (a real walk is far from every corpus walk):

1. **Prior.** :data:`PARTICLES` walks: most from the word (``steer``: the lexicon's gait
   prototype at intensities, styles and noise estimated from the corpus,
   :class:`~actorsh.shell.policies.prior.ProtocolPrior`; ``steer-corpus``: the corpus's own
   walks of the word, :class:`~actorsh.shell.policies.prior.CorpusPrior`), and a share
   :data:`BROAD` from a broad cloud around the corpus walks of the basic emotion
   (:data:`BROAD_SPREAD` × the corpus's spread of every control): a person's walk may be unlike any the
   protocol made, and 「全然違う」 must be able to send the search there.
2. **Answers** (:func:`~actorsh.shell.policies.geometry.answer_loglik`): each is a band on
   the distance, in the shell's own metric (:mod:`~actorsh.shell.policies.geometry`: the
   controls, scaled by the corpus; √F-weighted on system II), from the shown walk to the
   imagined one; every particle is weighted by the answer's probability at its distance.
   「いい感じ、もう少し」 (``refine``) is the 決定-or-惜しい band.
3. **Next walk**: among the cloud's weighted mean and its :data:`CANDIDATES` heaviest
   particles, the one most likely to be accepted under the belief — synthesised under a new
   walk index ``N, N+1, …`` — unless a corpus walk not yet shown in this search is at least
   as likely (then that real walk is shown: while the belief is wide, the corpus's walks
   are where people's walks were found).
4. **Degree** (もっと / 少し): particles on the wrong side of the shown walk's intensity lose
   weight (:data:`DEGREE_PENALTY`).
5. **The person's style** (``steer`` and ``steer-corpus``): on 「決定」 the accepted walk is a
   last answer, and the posterior of the particles' offsets from their word updates an
   estimate of the person's style that the next searches' priors use.

It reads only the shell's lines (word, basic emotion, answers), the corpus, the lexicon and
the model's tree (for the clusters of a synthesised walk: those of its nearest corpus walk).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from actorsh.corpus.subjects import from_unit, to_unit
from actorsh.shell.policies.geometry import BLUR, PolicyGeometry, answer_loglik, build_geometry, distance
from actorsh.shell.policies.prior import Style, build_corpus_prior, build_prior, update_style
from actorsh.shell.search import FEEDBACK_KINDS, SearchSpace, StatePolicy, Step

PARTICLES = 1500
CANDIDATES = 40
BROAD = 0.25
BROAD_SPREAD = 1.0
DEGREE_PENALTY = 0.2
CORPUS_CANDIDATES = True
REPRESENTATIVES = 200
"""Particles that stand for the belief when the next walk is chosen (:func:`representatives`)."""
LEVEL_OF: dict[str, str] = {"coarse": "18", "medium": "72", "fine": "leaf", "refine": "leaf"}


@dataclass(frozen=True)
class Knowledge:
    """What the policy knows of a search space: the lexicon, a prior, the metric, the corpus's controls."""

    lexicon: Any = field(repr=False)
    prior: Any = field(repr=False)
    geometry: PolicyGeometry
    units: np.ndarray = field(repr=False)
    basics: np.ndarray = field(repr=False)
    intensities: np.ndarray = field(repr=False)
    spread: np.ndarray = field(repr=False)


_KNOWLEDGE: dict[tuple[int, str], tuple[SearchSpace, Knowledge]] = {}


def knowledge(space: SearchSpace, prior_kind: str = "lexicon") -> Knowledge:
    """:class:`Knowledge` of a space over the shipped corpus (``ValueError`` otherwise).

    ``prior_kind``: ``lexicon`` (the words' gait prototypes,
    :class:`~actorsh.shell.policies.prior.ProtocolPrior`) or ``corpus`` (its walks alone,
    :class:`~actorsh.shell.policies.prior.CorpusPrior`: no prototype is read).
    """
    found = _KNOWLEDGE.get((id(space), prior_kind))
    if found is not None and found[0] is space:
        return found[1]
    from actorsh.model.source import shipped_corpus, shipped_lexicon

    corpus = shipped_corpus()
    if tuple(w.id for w in corpus.walks) != tuple(space.model.ids):  # type: ignore[attr-defined]
        raise ValueError("the steer policy needs the shipped corpus (an imported library has no generator parameters)")
    units = np.array([to_unit(w.params) for w in corpus.walks])
    basics = np.array(space.basics)
    geometry = build_geometry(units, np.array(space.words), basics, bool(getattr(space.model, "weighted", True)))
    lexicon = shipped_lexicon()
    prior = build_prior(corpus, lexicon) if prior_kind == "lexicon" else build_corpus_prior(corpus)
    result = Knowledge(lexicon, prior, geometry, units, basics, np.array(space.intensities), units.std(axis=0))
    _KNOWLEDGE[(id(space), prior_kind)] = (space, result)
    return result


@dataclass
class _Belief:
    word: str | None = None
    basic: str | None = None
    units: np.ndarray | None = None
    base: np.ndarray | None = None
    intensity: np.ndarray | None = None
    coords: np.ndarray | None = None
    log_w: np.ndarray | None = None
    current: int | None = None
    shown: np.ndarray | None = None  # coordinates of the walk shown
    shown_k: float = 1.0
    accepted: bool = False
    rejected: frozenset[int] = frozenset()  # corpus walks shown in this search (replaced, never changed)

    def weights(self) -> np.ndarray:
        """Normalised particle weights."""
        assert self.log_w is not None
        w = np.exp(self.log_w - self.log_w.max())
        return w / w.sum()


@dataclass(frozen=True)
class _Shown:
    params: dict[str, float]
    seed: int
    anchor: int
    word: str | None
    basic: str | None


class SteerPolicy(StatePolicy):
    """Particle belief over parameter space (module docstring).

    Parameters
    ----------
    space
        The tree and labels (the shipped corpus's).
    seed
        Seeds the particle clouds and the synthesised walks' generator seeds.
    """

    name = "steer"
    prior_kind = "lexicon"
    deep_snapshots = False  # arrays and sets are replaced, never changed in place

    def __init__(self, space: SearchSpace, seed: int | None = None) -> None:
        self.space = space
        self.know = knowledge(space, self.prior_kind)
        self.seed = 0 if seed is None else int(seed)
        self.state = _Belief()
        self.searches = 0
        self.shown: dict[int, _Shown] = {}
        self.style = Style(np.zeros_like(self.know.prior.style_spread), self.know.prior.style_spread ** 2)

    # ------------------------------------------------------------------ protocol
    def start(self, word: str | None, basic: str | None, intensity: float = 1.0, *,
              reject_current: bool = False) -> Step:
        """A new cloud for the word (or basic emotion); show its most acceptable walk."""
        if word is not None:
            try:
                basic = basic or self.know.lexicon.word(word).basic
            except KeyError:
                word = None
        if word is None and basic not in set(self.know.basics.tolist()):
            return Step(None, "start")
        self.searches += 1
        key = zlib.crc32(f"{word}|{basic}".encode("utf-8"))
        rng = np.random.default_rng([self.seed & 0xFFFFFFFF, self.searches, key])
        units, k, base = self._particles(word, basic, rng)
        previous = self.state.current
        self.state = _Belief(word, basic, units, base, k, self.know.geometry.coords(units), np.zeros(len(units)),
                             previous)
        if intensity != 1.0:
            self._degree(intensity, float(np.median(k)))
        return self._present("start")

    def feedback(self, kind: str, intensity: float | None = None) -> Step:
        """Weight the particles by the answer about the shown walk; show the next one."""
        if kind not in FEEDBACK_KINDS:
            raise ValueError(f"unknown feedback {kind!r}")
        state = self.state
        if state.log_w is None or state.shown is None:
            return Step(None, kind)
        state.log_w = state.log_w + answer_loglik(kind, distance(state.coords, state.shown), self.know.geometry.bands)
        if intensity is not None and intensity != 1.0:
            self._degree(intensity, state.shown_k)
        return self._present(LEVEL_OF[kind])

    def adjust(self, intensity: float) -> Step:
        """もっと / 少し: the shown walk was close but not it; the intensity lies beyond (or below)."""
        state = self.state
        if state.log_w is None or state.shown is None:
            return Step(None, "degree")
        state.log_w = state.log_w + answer_loglik("fine", distance(state.coords, state.shown), self.know.geometry.bands)
        self._degree(intensity, state.shown_k)
        return self._present("degree")

    def accepted(self) -> None:
        """「決定」: a last answer, and a lesson about the person's style (once per search)."""
        state = self.state
        if state.accepted or state.log_w is None or state.shown is None:
            return
        state.accepted = True
        state.log_w = state.log_w + answer_loglik("accept", distance(state.coords, state.shown),
                                                  self.know.geometry.bands)
        assert state.units is not None and state.base is not None
        w = state.weights()
        residual = state.units - state.base
        mean = w @ residual
        self.style = update_style(self.style, mean, w @ (residual - mean) ** 2, self.know.prior)

    # ------------------------------------------------------------------ shell and study hooks
    def synthesised_walk(self, index: int) -> tuple[dict[str, float], int]:
        """Generator parameters and seed of a presented walk ``index`` ≥ N."""
        shown = self.shown[index]
        return dict(shown.params), shown.seed

    def anchor(self, index: int) -> int:
        """The corpus walk nearest a presented walk in the policy's metric (itself for a corpus walk)."""
        shown = self.shown.get(index)
        return index if shown is None else shown.anchor

    def describe(self, index: int) -> dict[str, Any]:
        """``motion_info`` of a synthesised walk: id ``sNNNN``, the search's word (its anchor's for a
        search by basic emotion alone) and basic emotion, the clusters and leaf of its anchor,
        ``synthesised: true``."""
        shown, space = self.shown[index], self.space
        word = shown.word or space.words[shown.anchor]
        return {"id": f"s{index - space.n_walks + 1:04d}", "word": word, "basic": shown.basic,
                "cluster18": space.cluster18[shown.anchor], "cluster72": space.cluster72[shown.anchor],
                "leaf": space.rank[shown.anchor] + 1, "synthesised": True}

    # ------------------------------------------------------------------ helpers
    def _particles(self, word: str | None, basic: str | None, rng: np.random.Generator
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The prior cloud: the word's share and the broad share (module docstring)."""
        know = self.know
        broad = int(round(BROAD * PARTICLES))
        units, k, _, base = know.prior.sample(word, basic, PARTICLES - broad, rng, self.style)
        rows = np.flatnonzero(know.basics == basic) if basic is not None else np.arange(len(know.basics))
        picks = rows[rng.integers(0, rows.size, broad)]
        wide = np.clip(know.units[picks] + rng.normal(0.0, 1.0, (broad, units.shape[1])) * (BROAD_SPREAD * know.spread),
                       0.0, 1.0)
        return (np.vstack([units, wide]), np.concatenate([k, know.intensities[picks]]),
                np.vstack([base, know.units[picks]]))

    def _degree(self, factor: float, reference: float) -> None:
        state = self.state
        assert state.log_w is not None and state.intensity is not None
        goal = reference * factor
        wrong = state.intensity < goal if factor > 1.0 else state.intensity > goal
        state.log_w = state.log_w + np.where(wrong, np.log(DEGREE_PENALTY), 0.0)

    def _present(self, level: str) -> Step:
        state, geometry, know = self.state, self.know.geometry, self.know
        assert state.units is not None and state.coords is not None and state.intensity is not None
        w = state.weights()
        top = np.argsort(-w, kind="stable")[:CANDIDATES]
        mean = np.clip(w @ state.units, 0.0, 1.0)
        candidates = np.vstack([mean[None, :], state.units[top]])
        coords = geometry.coords(candidates)
        sample = state.coords[representatives(w, REPRESENTATIVES)]
        hit = accept_probability(coords, sample, geometry.bands[0]).mean(axis=1)
        best = int(np.argmax(hit))
        corpus_hit = accept_probability(geometry.points, sample, geometry.bands[0]).mean(axis=1)
        corpus_hit[sorted(state.rejected)] = -1.0
        walk = int(np.argmax(corpus_hit))
        if CORPUS_CANDIDATES and corpus_hit[walk] >= hit[best]:  # a real walk is as likely: show it
            state.rejected = state.rejected | {walk}
            state.current, state.shown, state.shown_k = walk, geometry.points[walk], float(know.intensities[walk])
            return Step(walk, level)
        index = self.space.n_walks + len(self.shown)
        params = from_unit(candidates[best])
        seed = int((self.seed * 1_000_003 + index * 7919) % (2**31 - 1))
        shown = geometry.coords(to_unit(params))
        self.shown[index] = _Shown(params, seed, geometry.nearest(shown), state.word, state.basic)
        state.current, state.shown, state.shown_k = index, shown, float(w @ state.intensity)
        return Step(index, level)


def representatives(weights: np.ndarray, k: int) -> np.ndarray:
    """``k`` particle indices by systematic resampling of ``weights`` (an equal-weight summary of the
    belief: expectations over them are expectations under the belief, without any randomness)."""
    cumulative = np.cumsum(weights)
    positions = (np.arange(k) + 0.5) / k * cumulative[-1]
    return np.minimum(np.searchsorted(cumulative, positions), weights.size - 1)


def accept_probability(candidates: np.ndarray, particles: np.ndarray, edge: float) -> np.ndarray:
    """``(C, M)``: probability that a walk at each candidate is accepted if the person imagines
    each particle — ``Φ((ln edge − ln d) / BLUR)``, the 決定 band of the answer model."""
    from scipy.special import ndtr

    # in place, and ln d as ½ ln d²: this is a fifth of a steer study's time (docs/benchmarks.md)
    z = candidates @ (-2.0 * particles.T)
    z += np.sum(candidates * candidates, axis=1)[:, None]
    z += np.sum(particles * particles, axis=1)[None, :]
    np.maximum(z, 1e-12, out=z)
    np.log(z, out=z)
    z *= -0.5 / BLUR
    z += np.log(edge) / BLUR
    return ndtr(z, out=z)


class SteerCorpusPolicy(SteerPolicy):
    """:class:`SteerPolicy` whose prior comes from the corpus walks alone (no lexicon prototype)."""

    name = "steer-corpus"
    prior_kind = "corpus"
