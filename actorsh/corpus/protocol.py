"""The collection protocol of paper §2.1 with virtual subjects: 8 × 60 trials → 450 walks.

The subjects themselves — vocabulary, style bias, noise, gain, mis-dials — are
:mod:`actorsh.corpus.subjects`.

A trial (one subject, one situation) follows the paper's steps: the situation is presented;
the subject picks a basic emotion (:data:`~actorsh.corpus.subjects.CONFUSION`: mostly the one the situation was written
for), picks a word of that emotion from their vocabulary, and dials the generator to
``word.params(intensity × gain)`` + bias + the imagined character's style + noise, clipped into
range and rounded as the corpus
file stores it. The walk is generated (2 cycles at 30 fps) and checked by
:func:`physical_check`. Of the 480 trials, exactly :data:`DROPPED` = 30 are dropped by
:func:`choose_drops` (physical failures first, then the least consistent walks), leaving 450.

Everything is a pure function of one seed (``numpy.random.SeedSequence`` children); no I/O.
The documented choices and the numbers they give are in ``docs/corpus.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from actorsh.corpus.lexicon import BASIC_EMOTIONS, MAX_INTENSITY, Lexicon, Situation, load_lexicon
from actorsh.corpus.subjects import (VirtualSubject, choose_basic, choose_word, dial, imagined_styles, make_subjects,
                                     to_unit)
from actorsh.corpus.walks import Corpus, CorpusWalk
from actorsh.motion import gait, skeleton
from actorsh.motion.params import PARAM_NAMES
from actorsh.motion.quality import Quality, measure, world_positions

TARGET_WALKS = 450
DROPPED = 30
"""Trials dropped from 8 × 60 = 480 so that 450 remain (paper §2.1)."""
CHECK_CYCLES = 2
CHECK_FPS = 30.0

# Safety limits of the self-intersection check (cm), radii of the capsules around bone axes.
TRUNK_RADIUS_CM = 10.0
"""Hand points closer than this to the Hips→Neck axis are inside the trunk (depth ≈ 20 cm)."""
THIGH_RADIUS_CM = 5.0
"""Hand points closer than this to a hip→knee axis pass through the thigh (≈ 6–8 cm real)."""
MAX_SKATING = 0.02
MAX_PENETRATION_CM = 0.5

SCORE_TOP = 3
"""The consistency score averages this many largest standardised deviations."""
SCALE_FLOOR = 0.02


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


def run_protocol(seed: int = 0, lexicon: Lexicon | None = None,
                 progress: Callable[[int, int], None] | None = None) -> Collection:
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
    progress
        Called as ``progress(trials done, trials in all)`` after every trial.
    """
    lex = lexicon if lexicon is not None else load_lexicon()
    root = np.random.SeedSequence(seed)
    profile_seq, trial_seq, style_seq = root.spawn(3)
    subjects = make_subjects(lex, profile_seq)
    streams = [np.random.default_rng(s) for s in trial_seq.spawn(len(subjects))]
    styles = [imagined_styles(np.random.default_rng(s), len(lex.situations)) for s in style_seq.spawn(len(subjects))]
    situations: dict[str, Situation] = {s.id: s for s in lex.situations}
    covered: dict[str, int] = {}
    trials: list[Trial] = []
    for step in range(len(lex.situations)):
        for subject, rng, imagined in zip(subjects, streams, styles):
            situation = situations[subject.order[step]]
            basic = choose_basic(situation.basic, rng)
            word = choose_word(subject, basic, covered, rng)
            acted = min(MAX_INTENSITY, situation.intensity * subject.gain)
            params, misdial = dial(subject, lex.word(word).params(acted), rng, imagined[step])
            walk_seed = int(rng.integers(0, 2**31 - 1))
            motion = gait.generate(params, cycles=CHECK_CYCLES, fps=CHECK_FPS, seed=walk_seed)
            check = physical_check(motion)
            if check.ok and misdial is None:
                covered[word] = covered.get(word, 0) + 1
            trials.append(Trial(len(trials), subject.name, situation.id, situation.basic, basic, word,
                                situation.intensity, walk_seed, params, misdial, check))
            if progress is not None:
                progress(len(trials), len(subjects) * len(lex.situations))
    scores = consistency_scores(trials)
    dropped = choose_drops(trials, scores)
    kept = sorted((t for t in trials if t.index not in dropped), key=lambda t: (int(t.subject[1:]), t.situation))
    walks = tuple(
        CorpusWalk(f"m{n:04d}", t.subject, t.situation, t.basic, t.word, t.intensity, t.seed, t.params)
        for n, t in enumerate(kept, start=1)
    )
    comments = (
        "actorsh corpus: walks of the virtual-subject protocol (paper §2.1), one per row.",
        f"Built by `actorsh corpus build --seed {seed}`; schema: data/README.md; see docs/corpus.md.",
    )
    return Collection(seed, subjects, tuple(trials), scores, dropped, Corpus(walks, comments))


def build_corpus(seed: int = 0, lexicon: Lexicon | None = None) -> Corpus:
    """The corpus of :func:`run_protocol` (the shipped one for ``seed=0``)."""
    return run_protocol(seed, lexicon).corpus
