"""LEAKY ORACLE — not a policy of the shell. ``oracle-proto``: the former ``proto`` policy.

It measures every walk with the simulated users' own visible properties
(:mod:`actorsh.evaluate.percept`, via :mod:`leaky_seen`), which no real system has: its
metric agrees with the users' distances far better than any model could. Kept only as a
labelled upper reference for ``benchmarks/eval_leaky_oracle.py``; registered with the study
(:data:`actorsh.evaluate.run.EXTRA_POLICIES`), never with the shell.

What follows is the original description.

``proto``: start from the word's own gait prototype; every answer constrains parameter space.

:class:`ProtoPolicy` keeps a belief over the *generator's parameter space* as a particle
cloud and synthesises the walk it believes in, instead of choosing among corpus walks:

1. **Prior** (:mod:`actorsh.evaluate.prior`): :data:`PARTICLES` walks a person typing the
   word may imagine — the word's prototype at intensities, style biases and dialing noise
   estimated from the corpus (a basic emotion alone: a mixture over that emotion's words).
   The first walk shown is the cloud's centre: the word's prototype at a typical intensity.
2. **Answers** (:mod:`actorsh.evaluate.seen`): every shown walk is measured (visible
   properties of the generated motion; the system made it, so it may look at it). An
   answer is a band on the distance from the shown walk to where the imagined walk lies —
   「惜しい」 close, 「ちょっと違う」 medium, 「全然違う」 far — with the bands calibrated on
   the protocol's spread. Each particle is weighted by the probability of the answer at
   its (predicted) distance from the shown walk.
3. **Next walk**: among the posterior mean and the :data:`CANDIDATES` heaviest particles,
   the point of least expected distance to the target under the belief; synthesised with
   the generator and shown under a new walk index ``N, N+1, …``.
4. **Degree** (もっと / 少し): particles on the wrong side of the shown walk's intensity
   lose weight (:data:`DEGREE_PENALTY`).

The policy reads only what the shell gives it — the word, the basic emotion and the
answers — plus the corpus, the lexicon and the model. It never sees a simulated user's
weights, noise or thresholds, nor the target (tested).

For the shell and the study it offers :meth:`ProtoPolicy.synthesised_walk` (parameters and
seed of a presented walk ≥ N), :meth:`ProtoPolicy.anchor` (the corpus walk the model's tree
puts it next to: nearest in the model's own scaled features, F-weighted on system II) and
:meth:`ProtoPolicy.describe` (its ``motion`` JSON).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from actorsh.corpus.subjects import from_unit, to_unit
from actorsh.shell.policies.prior import ProtocolPrior, Style, build_prior, update_style
from leaky_seen import SeenGeometry, answer_loglik, build_geometry, seen_distance  # type: ignore[import-not-found]
from actorsh.shell.search import FEEDBACK_KINDS, SearchSpace, StatePolicy, Step

PARTICLES = 3000
CANDIDATES = 60
DEGREE_PENALTY = 0.2
LEVEL_OF: dict[str, str] = {"coarse": "18", "medium": "72", "fine": "leaf", "refine": "leaf"}


# ---------------------------------------------------------------------------------------
# What the policy knows: corpus, lexicon, model — built once per search space


@dataclass(frozen=True)
class Knowledge:
    """The corpus-derived prior and geometry, and the model's view of the corpus walks."""

    prior: ProtocolPrior
    geometry: SeenGeometry
    model_points: np.ndarray = field(repr=False)
    """``(N, D)`` the corpus walks in the model's scaled feature space."""


_KNOWLEDGE: dict[int, tuple[SearchSpace, Knowledge]] = {}


def knowledge(space: SearchSpace) -> Knowledge:
    """:class:`Knowledge` of a space over the shipped corpus (``ValueError`` otherwise)."""
    found = _KNOWLEDGE.get(id(space))
    if found is not None and found[0] is space:
        return found[1]
    from actorsh.evaluate.bank import corpus_properties
    from actorsh.shell.policies.belief import _shipped_features
    from actorsh.model.source import shipped_corpus, shipped_lexicon, shipped_source

    corpus = shipped_corpus()
    feats = _shipped_features(space.model)
    if feats is None or tuple(w.id for w in corpus.walks) != tuple(space.model.ids):  # type: ignore[attr-defined]
        raise ValueError("the proto policy needs the shipped corpus and its model")
    lexicon = shipped_lexicon()
    props, _ = corpus_properties(corpus, shipped_source().key)
    units = np.array([to_unit(w.params) for w in corpus.walks])
    geometry = build_geometry(units, props, np.array(space.words), np.array(space.basics))
    result = Knowledge(build_prior(corpus, lexicon), geometry, space.model.scaled(feats))  # type: ignore[attr-defined]
    _KNOWLEDGE[id(space)] = (space, result)
    return result


def model_anchor(space: SearchSpace, model_points: np.ndarray, motion: Any) -> int:
    """The corpus walk nearest a generated walk in the model's own scaled features."""
    from actorsh.model.features import cycle_starts_from_phase, gait_features

    feats = gait_features(motion.dof_angles(), cycle_starts_from_phase(motion.phase), periodic=True)
    point = space.model.scaled(feats[None])[0]  # type: ignore[attr-defined]
    return int(np.argmin(np.sum((model_points - point) ** 2, axis=1)))


# ---------------------------------------------------------------------------------------
# The belief


@dataclass
class _Belief:
    word: str | None = None
    basic: str | None = None
    units: np.ndarray | None = None
    base: np.ndarray | None = None
    intensity: np.ndarray | None = None
    words: np.ndarray | None = None
    names: tuple[str, ...] = ()
    seen: np.ndarray | None = None  # predicted standardised properties of the particles
    log_w: np.ndarray | None = None
    current: int | None = None
    shown_z: np.ndarray | None = None
    shown_k: float = 1.0
    accepted: bool = False

    def weights(self) -> np.ndarray:
        """Normalised particle weights."""
        assert self.log_w is not None
        w = np.exp(self.log_w - self.log_w.max())
        return w / w.sum()


@dataclass(frozen=True)
class _Shown:
    params: dict[str, float]
    seed: int
    z: np.ndarray
    anchor: int
    word: str | None
    basic: str | None


class ProtoPolicy(StatePolicy):
    """Particle belief over parameter space, started at the word's prototype (module docstring).

    Parameters
    ----------
    space
        The tree and labels (the shipped corpus's; its model gives the anchors).
    seed
        Seeds the particle clouds and the synthesised walks' generator seeds.
    """

    name = "oracle-proto"
    deep_snapshots = False  # the particle arrays are never changed in place (answers make new weights)
    personal = True
    """Learn the person's style from the walks they accept (:meth:`accepted`)."""

    def __init__(self, space: SearchSpace, seed: int | None = None) -> None:
        self.space = space
        self.know = knowledge(space)
        self.seed = 0 if seed is None else int(seed)
        self.state = _Belief()
        self.searches = 0
        self.shown: dict[int, _Shown] = {}
        self.style: Style = Style.unknown(self.know.prior)

    # ------------------------------------------------------------------ protocol
    def start(self, word: str | None, basic: str | None, intensity: float = 1.0, *,
              reject_current: bool = False) -> Step:
        """A new cloud from the protocol's prior for the word (or basic emotion); show its centre."""
        prior = self.know.prior
        if word is not None:
            try:
                basic = basic or prior.lexicon.word(word).basic
            except KeyError:
                word = None
        if word is None and basic not in prior.word_counts:
            return Step(None, "start")
        self.searches += 1
        key = zlib.crc32(f"{word}|{basic}".encode("utf-8"))
        rng = np.random.default_rng([self.seed & 0xFFFFFFFF, self.searches, key])
        units, k, chosen, base = prior.sample(word, basic, PARTICLES, rng, self.style if self.personal else None)
        names = (word,) if word is not None else prior.word_counts[str(basic)][0]
        previous = self.state.current
        self.state = _Belief(word, basic, units, base, k, chosen, names, self.know.geometry.predict(units),
                             np.zeros(PARTICLES), previous)
        if intensity != 1.0:
            self._degree(intensity, float(np.median(k)))
        return self._present("start")

    def feedback(self, kind: str, intensity: float | None = None) -> Step:
        """Weight the particles by the answer about the shown walk; show the new best point."""
        if kind not in FEEDBACK_KINDS:
            raise ValueError(f"unknown feedback {kind!r}")
        state = self.state
        if state.log_w is None or state.shown_z is None:
            return Step(None, kind)
        distance = seen_distance(state.seen, state.shown_z)
        state.log_w = state.log_w + answer_loglik("fine" if kind == "refine" else kind, distance, self.know.geometry.bands)
        if intensity is not None and intensity != 1.0:
            self._degree(intensity, state.shown_k)
        return self._present(LEVEL_OF[kind])

    def adjust(self, intensity: float) -> Step:
        """もっと / 少し: the shown walk was not it, and the intensity lies beyond (or below) it."""
        state = self.state
        if state.log_w is None or state.shown_z is None:
            return Step(None, "degree")
        distance = seen_distance(state.seen, state.shown_z)
        state.log_w = state.log_w + answer_loglik("fine", distance, self.know.geometry.bands)
        self._degree(intensity, state.shown_k)
        return self._present("degree")

    def accepted(self) -> None:
        """「決定」: the shown walk is close enough — a last answer, and a lesson about the person.

        The belief takes the acceptance as an answer (the imagined walk lies within the
        accept band of the shown one); the posterior mean and variance of the particles'
        style + noise (``units − base``) then update the person's style
        (:func:`~actorsh.evaluate.prior.update_style`), which the next searches' priors use.
        Once per search.
        """
        state = self.state
        if state.accepted or state.log_w is None or state.shown_z is None or not self.personal:
            return
        state.accepted = True
        distance = seen_distance(state.seen, state.shown_z)
        state.log_w = state.log_w + answer_loglik("accept", distance, self.know.geometry.bands)
        assert state.units is not None and state.base is not None
        w = state.weights()
        residual = state.units - state.base
        mean = w @ residual
        var = w @ (residual - mean) ** 2
        self.style = update_style(self.style, mean, var, self.know.prior)

    # ------------------------------------------------------------------ shell and study hooks
    def synthesised_walk(self, index: int) -> tuple[dict[str, float], int]:
        """Generator parameters and seed of a presented walk ``index`` ≥ N."""
        shown = self.shown[index]
        return dict(shown.params), shown.seed

    def anchor(self, index: int) -> int:
        """The corpus walk nearest a presented walk in the model's metric (itself for a corpus walk)."""
        shown = self.shown.get(index)
        return index if shown is None else shown.anchor

    def describe(self, index: int) -> dict[str, Any]:
        """``motion_info`` of a synthesised walk: id ``sNNNN``, the search's word and basic emotion,
        the clusters and leaf of its anchor, ``synthesised: true``."""
        shown = self.shown[index]
        space, anchor = self.space, shown.anchor
        return {"id": f"s{index - space.n_walks + 1:04d}", "word": shown.word, "basic": shown.basic,
                "cluster18": space.cluster18[anchor], "cluster72": space.cluster72[anchor],
                "leaf": space.rank[anchor] + 1, "synthesised": True}

    # ------------------------------------------------------------------ helpers
    def _degree(self, factor: float, reference: float) -> None:
        state = self.state
        assert state.log_w is not None and state.intensity is not None
        goal = reference * factor
        wrong = state.intensity < goal if factor > 1.0 else state.intensity > goal
        state.log_w = state.log_w + np.where(wrong, np.log(DEGREE_PENALTY), 0.0)

    def _present(self, level: str) -> Step:
        state, geometry = self.state, self.know.geometry
        assert state.units is not None and state.seen is not None
        w = state.weights()
        top = np.argsort(-w, kind="stable")[:CANDIDATES]
        mean = np.clip(w @ state.units, 0.0, 1.0)
        candidates = np.vstack([mean[None, :], state.units[top]])
        predicted = geometry.predict(candidates)
        hit = np.array([w @ np.exp(answer_loglik("accept", seen_distance(state.seen, c), geometry.bands))
                        for c in predicted])
        best = candidates[int(np.argmax(hit))]
        index = self.space.n_walks + len(self.shown)
        params = from_unit(best)
        seed = int((self.seed * 1_000_003 + index * 7919) % (2**31 - 1))
        z, motion = geometry.measure(params, seed)
        word = state.word
        if word is None and state.words is not None:
            mass = np.bincount(state.words, weights=w, minlength=len(state.names))
            word = state.names[int(np.argmax(mass))]
        anchor = model_anchor(self.space, self.know.model_points, motion)
        self.shown[index] = _Shown(params, seed, z, anchor, word, state.basic)
        assert state.intensity is not None
        state.current, state.shown_z, state.shown_k = index, z, float(w @ state.intensity)
        return Step(index, level)


class FreshProtoPolicy(ProtoPolicy):
    """:class:`ProtoPolicy` that does not learn the person's style (every search starts afresh)."""

    name = "oracle-proto-fresh"
    personal = False


def register() -> None:
    """Make ``oracle-proto`` and ``oracle-proto-fresh`` selectable in the study (never in the shell)."""
    from actorsh.evaluate.run import EXTRA_POLICIES

    EXTRA_POLICIES["oracle-proto"] = ProtoPolicy
    EXTRA_POLICIES["oracle-proto-fresh"] = FreshProtoPolicy
