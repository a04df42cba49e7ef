"""The collection protocol of paper §2.1 with virtual subjects: 8 × 60 trials → 450 walks.

Each virtual subject is a small model of a person at the walking generator:

* a **personal vocabulary** — a subset of the 220 lexicon words, overlapping with the other
  subjects' (every word belongs to at least two vocabularies), with favourite words weighted up;
* a **style bias** — a personal offset in (normalised) parameter space: a habitual speed,
  posture and arm swing that colours every walk they dial;
* a **noise level** — how precisely they dial; an **expressiveness** gain on the intensity;
* a **mis-dial rate** — how often a trial is an obvious failure (a parameter turned the wrong
  way or knocked to a random value).

A trial (one subject, one situation) follows the paper's steps: the situation is presented;
the subject picks a basic emotion (:data:`CONFUSION`: mostly the one the situation was written
for), picks a word of that emotion from their vocabulary, and dials the generator to
``word.params(intensity × gain)`` + bias + noise, clipped into range and rounded as the corpus
file stores it. The walk is generated (2 cycles at 30 fps) and checked by
:func:`physical_check`. Of the 480 trials, exactly :data:`DROPPED` = 30 are dropped by
:func:`choose_drops` (physical failures first, then the least consistent walks), leaving 450.

Everything is a pure function of one seed (``numpy.random.SeedSequence`` children); no I/O.
The documented choices and the numbers they give are in ``docs/corpus.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from actorsh.corpus import Corpus, CorpusWalk, round_params
from actorsh.motion import gait, skeleton
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, PARAM_SPECS
from actorsh.motion.quality import Quality, measure, world_positions
from actorsh.vocab import BASIC_EMOTIONS, MAX_INTENSITY, Lexicon, Situation, load_lexicon

N_SUBJECTS = 8
TARGET_WALKS = 450
DROPPED = 30
"""Trials dropped from 8 × 60 = 480 so that 450 remain (paper §2.1)."""
CHECK_CYCLES = 2
CHECK_FPS = 30.0

CONFUSION: dict[str, dict[str, float]] = {
    # situation's intended emotion → probability of the emotion the subject picks
    "joy":   {"joy": 0.90, "sad": 0.02, "angry": 0.05, "fear": 0.03},
    "sad":   {"joy": 0.02, "sad": 0.86, "angry": 0.04, "fear": 0.08},
    "angry": {"joy": 0.03, "sad": 0.05, "angry": 0.86, "fear": 0.06},
    "fear":  {"joy": 0.03, "sad": 0.08, "angry": 0.05, "fear": 0.84},
}
"""Basic-emotion choice given the situation's intended emotion.

Confusions follow the affective neighbours of the circumplex: joy ↔ anger share high arousal
(an exciting scene read as 気合い), sadness ↔ fear share negative valence and low dominance
(a lonely night read as 不安), anger ↔ fear share negative, aroused states; joy ↔ sadness is
rare. Columns sum so that each emotion receives about a quarter of the trials.
"""

# Safety limits of the self-intersection check (cm), radii of the capsules around bone axes.
TRUNK_RADIUS_CM = 10.0
"""Hand points closer than this to the Hips→Neck axis are inside the trunk (depth ≈ 20 cm)."""
THIGH_RADIUS_CM = 5.0
"""Hand points closer than this to a hip→knee axis pass through the thigh (≈ 6–8 cm real)."""
MAX_SKATING = 0.02
MAX_PENETRATION_CM = 0.5

MISDIAL_PARAMS = 3
"""How many parameters one mis-dial spoils."""
HABIT_PARAMS: tuple[str, ...] = ("speed", "walk_ratio", "arm_swing", "trunk_lean", "head_pitch")
"""Parameters that carry a subject's habitual style (larger personal bias)."""
HABIT_BIAS_STD = 0.05
BIAS_STD = 0.015
"""Standard deviations of the personal bias, in units of each parameter's range."""
NOISE_RANGE = (0.015, 0.05)
GAIN_RANGE = (0.85, 1.15)
MISDIAL_RANGE = (0.03, 0.07)
VOCAB_EXTRA_RANGE = (0.15, 0.35)
"""Probability range of a word (beyond the two guaranteed owners) joining a vocabulary."""
POPULARITY_STD = 0.8
FAVOURITE_STD = 0.8
FAVOURITE_POWER = 1.0
SCORE_TOP = 3
"""The consistency score averages this many largest standardised deviations."""
SCALE_FLOOR = 0.02

_LOW = np.array([spec.low for spec in PARAM_SPECS])
_SPAN = np.array([spec.high - spec.low for spec in PARAM_SPECS])
_DEFAULT_U = (np.array([DEFAULTS[name] for name in PARAM_NAMES]) - _LOW) / _SPAN


@dataclass(frozen=True)
class VirtualSubject:
    """One virtual subject of the protocol.

    ``vocabulary`` maps a basic emotion to the headwords this subject uses for it; ``weights``
    gives each of those words its (unnormalised) preference. ``bias`` has shape ``(P,)`` in
    units of each parameter's range, :data:`PARAM_NAMES` order.
    """

    name: str
    vocabulary: Mapping[str, tuple[str, ...]] = field(hash=False)
    weights: Mapping[str, float] = field(hash=False)
    bias: np.ndarray = field(hash=False, compare=False)
    noise: float
    gain: float
    misdial_rate: float
    order: tuple[str, ...]
    """The subject's presentation order of the 60 situation ids."""


@dataclass(frozen=True)
class PhysicalCheck:
    """Result of :func:`physical_check` for one walk."""

    quality: Quality
    hand_clearance_cm: float
    """Smallest margin of a hand point outside the trunk/thigh capsules (negative = inside)."""

    @property
    def reasons(self) -> tuple[str, ...]:
        """Names of the failed criteria (empty when the walk passes)."""
        failed = []
        if self.quality.skating_ratio > MAX_SKATING:
            failed.append("skating")
        if self.quality.penetration_cm > MAX_PENETRATION_CM:
            failed.append("penetration")
        if self.quality.limit_violation_deg > 0.0:
            failed.append("joint_limit")
        if self.hand_clearance_cm < 0.0:
            failed.append("self_intersection")
        return tuple(failed)

    @property
    def ok(self) -> bool:
        """Whether every criterion passes."""
        return not self.reasons


@dataclass(frozen=True)
class Trial:
    """One subject × situation trial, before the drop rule."""

    index: int
    subject: str
    situation: str
    intended: str
    basic: str
    word: str
    intensity: float
    seed: int
    params: dict[str, float] = field(hash=False)
    misdial: str | None
    """``None``, ``"reversed"`` (offsets dialed the wrong way) or ``"slip"`` (random values)."""
    check: PhysicalCheck


@dataclass(frozen=True)
class Collection:
    """The whole protocol run: subjects, 480 trials, the drops and the resulting corpus."""

    seed: int
    subjects: tuple[VirtualSubject, ...]
    trials: tuple[Trial, ...]
    scores: np.ndarray = field(compare=False)
    """Consistency score per trial, shape ``(480,)`` (NaN for physical failures)."""
    dropped: Mapping[int, str] = field(hash=False)
    """Trial index → ``"physical"`` or ``"inconsistent"``."""
    corpus: Corpus


# ---------------------------------------------------------------------------------------
# Geometry: the self-intersection check


def _segment_distance(points: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Distance of points to segments, all shape ``(F, 3)`` → ``(F,)``."""
    axis = end - start
    t = np.clip(np.einsum("fi,fi->f", points - start, axis) / np.einsum("fi,fi->f", axis, axis), 0.0, 1.0)
    return np.linalg.norm(points - (start + t[:, None] * axis), axis=1)


def hand_clearance(positions: np.ndarray, rotations: np.ndarray) -> float:
    """Smallest margin (cm) by which the hands stay outside the trunk and the thighs.

    Hand points are the wrist (``Hand`` joint), the middle of the hand and the fingertips
    (the hand's End Site), both sides. The trunk is a capsule of radius
    :data:`TRUNK_RADIUS_CM` around the Hips→Neck segment; each thigh a capsule of radius
    :data:`THIGH_RADIUS_CM` around the hip→knee segment. The margin is the minimum over
    frames, hands, points and capsules of (distance to the axis − radius).

    Parameters
    ----------
    positions, rotations
        World joint positions ``(F, J, 3)`` and rotations ``(F, J, 3, 3)`` from FK.
    """
    index = skeleton.JOINT_INDEX
    trunk = (positions[:, index["Hips"]], positions[:, index["Neck"]])
    thighs = [(positions[:, index[f"{s}UpLeg"]], positions[:, index[f"{s}Leg"]]) for s in ("Left", "Right")]
    margin = np.inf
    for side in ("Left", "Right"):
        hand = index[f"{side}Hand"]
        tip_offset = np.array(skeleton.JOINTS[hand].end_site)
        wrist = positions[:, hand]
        tip = wrist + rotations[:, hand] @ tip_offset
        for point in (wrist, 0.5 * (wrist + tip), tip):
            margin = min(margin, float(_segment_distance(point, *trunk).min()) - TRUNK_RADIUS_CM)
            for thigh in thighs:
                margin = min(margin, float(_segment_distance(point, *thigh).min()) - THIGH_RADIUS_CM)
    return margin


def physical_check(motion: gait.Motion) -> PhysicalCheck:
    """The documented physical criteria of a walk.

    Skating ratio ≤ :data:`MAX_SKATING`, penetration ≤ :data:`MAX_PENETRATION_CM`, no DOF
    beyond its documented limit (:func:`actorsh.motion.quality.measure`), and no hand inside
    the trunk or a thigh (:func:`hand_clearance` ≥ 0).
    """
    positions, rotations = world_positions(motion.euler, motion.root_positions)
    return PhysicalCheck(
        quality=measure(motion.euler, motion.root_positions, motion.fps),
        hand_clearance_cm=hand_clearance(positions, rotations),
    )


# ---------------------------------------------------------------------------------------
# Parameters in normalised units


def to_unit(params: Mapping[str, float]) -> np.ndarray:
    """Parameters as fractions of their ranges, shape ``(P,)``."""
    return (np.array([params[name] for name in PARAM_NAMES]) - _LOW) / _SPAN


def from_unit(units: np.ndarray) -> dict[str, float]:
    """Fractions of ranges (clipped to [0, 1]) → parameter values rounded as in the file."""
    values = _LOW + np.clip(units, 0.0, 1.0) * _SPAN
    return round_params(dict(zip(PARAM_NAMES, values.tolist())))


# ---------------------------------------------------------------------------------------
# Subjects


def make_subjects(lexicon: Lexicon, seed_sequence: np.random.SeedSequence) -> tuple[VirtualSubject, ...]:
    """The 8 virtual subjects: vocabularies, favourites, style, noise, mis-dial rate, order.

    Vocabularies: every word is first given to two distinct subjects chosen at random, so
    that every word can be used and vocabularies overlap; then each subject adds every other
    word with probability ``p_s · popularity`` (``p_s`` drawn from :data:`VOCAB_EXTRA_RANGE`,
    popularity log-normal, shared between subjects: common words are common to many).
    Preference weight of a word = (popularity × personal liking)^:data:`FAVOURITE_POWER`,
    personal liking log-normal, so each subject has a few favourites.
    """
    shared_seq, *subject_seqs = seed_sequence.spawn(N_SUBJECTS + 1)
    shared = np.random.default_rng(shared_seq)
    headwords = [word.headword for word in lexicon.words]
    popularity = np.exp(shared.normal(0.0, POPULARITY_STD, len(headwords)))
    popularity /= popularity.mean()
    owners = np.zeros((N_SUBJECTS, len(headwords)), dtype=bool)
    for column in range(len(headwords)):
        owners[shared.choice(N_SUBJECTS, size=2, replace=False), column] = True
    situation_ids = [situation.id for situation in lexicon.situations]
    subjects = []
    for number, sequence in enumerate(subject_seqs, start=1):
        rng = np.random.default_rng(sequence)
        extra = rng.uniform(*VOCAB_EXTRA_RANGE)
        joins = rng.random(len(headwords)) < np.minimum(1.0, extra * popularity)
        member = owners[number - 1] | joins
        liking = np.exp(rng.normal(0.0, FAVOURITE_STD, len(headwords)))
        weights = {headwords[i]: float((popularity[i] * liking[i]) ** FAVOURITE_POWER)
                   for i in np.flatnonzero(member)}
        vocabulary = {
            basic: tuple(word.headword for word in lexicon.words_of(basic) if word.headword in weights)
            for basic in BASIC_EMOTIONS
        }
        bias = rng.normal(0.0, BIAS_STD, len(PARAM_NAMES))
        for name in HABIT_PARAMS:
            bias[PARAM_NAMES.index(name)] = rng.normal(0.0, HABIT_BIAS_STD)
        subjects.append(VirtualSubject(
            name=f"s{number}",
            vocabulary=vocabulary,
            weights=weights,
            bias=bias,
            noise=float(rng.uniform(*NOISE_RANGE)),
            gain=float(rng.uniform(*GAIN_RANGE)),
            misdial_rate=float(rng.uniform(*MISDIAL_RANGE)),
            order=tuple(situation_ids[i] for i in rng.permutation(len(situation_ids))),
        ))
    return tuple(subjects)


# ---------------------------------------------------------------------------------------
# One trial


def choose_basic(intended: str, rng: np.random.Generator) -> str:
    """The basic emotion a subject picks for a situation written for ``intended``."""
    row = CONFUSION[intended]
    return str(BASIC_EMOTIONS[int(rng.choice(len(BASIC_EMOTIONS), p=[row[b] for b in BASIC_EMOTIONS]))])


def choose_word(subject: VirtualSubject, basic: str, covered: Mapping[str, int], rng: np.random.Generator) -> str:
    """A word of ``basic`` from the subject's vocabulary.

    Words that no earnest, physically valid walk carries yet (``covered[w] == 0``) are
    chosen first, among themselves by preference; once all of the subject's words of this
    emotion are covered, any of them by preference (favourites recur).
    """
    candidates = subject.vocabulary[basic]
    uncovered = [word for word in candidates if covered.get(word, 0) == 0]
    pool = uncovered or list(candidates)
    weights = np.array([subject.weights[word] for word in pool])
    return pool[int(rng.choice(len(pool), p=weights / weights.sum()))]


def dial(
    subject: VirtualSubject, target: Mapping[str, float], rng: np.random.Generator
) -> tuple[dict[str, float], str | None]:
    """What the subject sets on the generator for a target walk.

    ``target`` (from ``Word.params``) + personal bias + Gaussian noise (``subject.noise``),
    in units of each range, clipped and rounded. With probability ``subject.misdial_rate``
    the trial is a mis-dial: either ``"reversed"`` — the :data:`MISDIAL_PARAMS` parameters
    that the target moves most from neutral are turned the other way, 1.5× as far — or
    ``"slip"`` — that many random parameters take uniformly random values.

    Returns
    -------
    params, misdial
        The rounded parameters and the kind of mis-dial (``None`` for an earnest dial).
    """
    units = to_unit(target) + subject.bias + rng.normal(0.0, subject.noise, len(PARAM_NAMES))
    misdial: str | None = None
    if rng.random() < subject.misdial_rate:
        if rng.random() < 0.5:
            misdial = "reversed"
            offset = to_unit(target) - _DEFAULT_U
            spoiled = np.argsort(-np.abs(offset), kind="stable")[:MISDIAL_PARAMS]
            units[spoiled] = _DEFAULT_U[spoiled] - 1.5 * offset[spoiled]
        else:
            misdial = "slip"
            spoiled = rng.choice(len(PARAM_NAMES), size=MISDIAL_PARAMS, replace=False)
            units[spoiled] = rng.random(MISDIAL_PARAMS)
    return from_unit(units), misdial


# ---------------------------------------------------------------------------------------
# The drop rule


def consistency_scores(trials: Sequence[Trial]) -> np.ndarray:
    """How far each walk lies from what its subject dialed for the same basic emotion.

    For walk *i* of subject *s* labelled *e*: the reference is the per-parameter median of
    *s*'s other physically valid walks labelled *e* (all subjects' if *s* has fewer than 3);
    the scale per parameter is 1.4826 × MAD of all valid walks labelled *e* (at least
    :data:`SCALE_FLOOR` of the range). The score is the mean of the :data:`SCORE_TOP` largest
    absolute standardised deviations — a mis-dial spoils a few parameters, so a mean over
    all 19 would hide it. Higher = less consistent. Physical failures score NaN.

    Returns
    -------
    np.ndarray
        Shape ``(len(trials),)``.
    """
    units = np.array([to_unit(trial.params) for trial in trials]).reshape(len(trials), len(PARAM_NAMES))
    valid = np.array([trial.check.ok for trial in trials], dtype=bool)
    subjects = np.array([trial.subject for trial in trials])
    basics = np.array([trial.basic for trial in trials])
    scores = np.full(len(trials), np.nan)
    for basic in BASIC_EMOTIONS:
        group = valid & (basics == basic)
        if not group.any():
            continue
        centre = np.median(units[group], axis=0)
        scale = np.maximum(1.4826 * np.median(np.abs(units[group] - centre), axis=0), SCALE_FLOOR)
        for i in np.flatnonzero(group):
            peers = group & (subjects == subjects[i])
            peers[i] = False
            if np.count_nonzero(peers) < 3:
                peers = group.copy()
                peers[i] = False
            reference = np.median(units[peers], axis=0) if peers.any() else centre
            deviation = np.sort(np.abs(units[i] - reference) / scale)[::-1]
            scores[i] = float(deviation[:SCORE_TOP].mean())
    return scores


def choose_drops(trials: Sequence[Trial], scores: np.ndarray, n_drop: int = DROPPED) -> dict[int, str]:
    """The trials dropped as obvious failures (paper §2.1: 明らかに失敗しているデータ).

    1. Every physical failure (:class:`PhysicalCheck` not ok) is dropped.
    2. The remaining ``n_drop − failures`` drops go to the highest consistency scores, in
       descending order (ties by trial index), skipping a walk whose word would be left with
       no kept walk — so the dropped set never loses a word.

    With more than ``n_drop`` physical failures all of them are dropped (fewer than 450
    remain; the default seed has far fewer, see ``docs/corpus.md``).

    Returns
    -------
    dict
        Trial index → ``"physical"`` or ``"inconsistent"``.
    """
    dropped = {trial.index: "physical" for trial in trials if not trial.check.ok}
    kept_per_word: dict[str, int] = {}
    for trial in trials:
        if trial.index not in dropped:
            kept_per_word[trial.word] = kept_per_word.get(trial.word, 0) + 1
    ranking = sorted((i for i in range(len(trials)) if i not in dropped), key=lambda i: (-scores[i], i))
    for i in ranking:
        if len(dropped) >= n_drop:
            break
        word = trials[i].word
        if kept_per_word[word] > 1:
            dropped[i] = "inconsistent"
            kept_per_word[word] -= 1
    return dropped


# ---------------------------------------------------------------------------------------
# The whole protocol


def run_protocol(seed: int = 0, lexicon: Lexicon | None = None) -> Collection:
    """Run the virtual-subject protocol: 8 subjects × 60 situations, drop 30 → the corpus.

    Trials run round-robin (every subject's first situation, then every subject's second …)
    so that word coverage is shared fairly. Per-walk generator seeds are drawn from the
    subject's stream. Walk ids ``m0001…`` follow subject, then situation id order.

    Parameters
    ----------
    seed
        The one seed everything follows from.
    lexicon
        Default: the shipped lexicon.
    """
    lex = lexicon if lexicon is not None else load_lexicon()
    root = np.random.SeedSequence(seed)
    profile_seq, trial_seq = root.spawn(2)
    subjects = make_subjects(lex, profile_seq)
    streams = [np.random.default_rng(s) for s in trial_seq.spawn(len(subjects))]
    situations: dict[str, Situation] = {s.id: s for s in lex.situations}
    covered: dict[str, int] = {}
    trials: list[Trial] = []
    for step in range(len(lex.situations)):
        for subject, rng in zip(subjects, streams):
            situation = situations[subject.order[step]]
            basic = choose_basic(situation.basic, rng)
            word = choose_word(subject, basic, covered, rng)
            acted = min(MAX_INTENSITY, situation.intensity * subject.gain)
            params, misdial = dial(subject, lex.word(word).params(acted), rng)
            walk_seed = int(rng.integers(0, 2**31 - 1))
            motion = gait.generate(params, cycles=CHECK_CYCLES, fps=CHECK_FPS, seed=walk_seed)
            check = physical_check(motion)
            if check.ok and misdial is None:
                covered[word] = covered.get(word, 0) + 1
            trials.append(Trial(len(trials), subject.name, situation.id, situation.basic, basic, word,
                                situation.intensity, walk_seed, params, misdial, check))
    scores = consistency_scores(trials)
    dropped = choose_drops(trials, scores)
    kept = sorted((t for t in trials if t.index not in dropped), key=lambda t: (int(t.subject[1:]), t.situation))
    walks = tuple(
        CorpusWalk(f"m{n:04d}", t.subject, t.situation, t.basic, t.word, t.intensity, t.seed, t.params)
        for n, t in enumerate(kept, start=1)
    )
    comments = (
        "actorsh corpus: walks of the virtual-subject protocol (paper §2.1), one per row.",
        f"Built by `actorsh corpus build --seed {seed}`; schema: actorsh/data/README.md; see docs/corpus.md.",
    )
    return Collection(seed, subjects, tuple(trials), scores, dropped, Corpus(walks, comments))


def build_corpus(seed: int = 0, lexicon: Lexicon | None = None) -> Corpus:
    """The corpus of :func:`run_protocol` (the shipped one for ``seed=0``)."""
    return run_protocol(seed, lexicon).corpus
