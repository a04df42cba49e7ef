"""Virtual subjects of the collection protocol: vocabulary, style, noise, how they dial.

Each virtual subject is a small model of a person at the walking generator (paper §2.1):

* a **personal vocabulary** — a subset of the 220 lexicon words, overlapping with the other
  subjects' (every word belongs to at least two vocabularies), with favourite words weighted up;
* a **style bias** — a personal offset in (normalised) parameter space: a habitual speed and
  stride, posture, arm swing, knee bend, bob, sway, looking about (:data:`HABITS`, drawn from
  the population of :mod:`actorsh.corpus.habits`, fitted to real walks) that colours every
  walk they dial — and, trial by trial, the manner of the character they imagine for the
  situation (:func:`imagined_styles`): half of the population's variance of style is the
  person's, half the situation's (:data:`TRIAL_STYLE_SHARE`);
* a **noise level** — how precisely they dial; an **expressiveness** gain on the intensity;
* a **mis-dial rate** — how often a trial is an obvious failure (a parameter turned the wrong
  way or knocked to a random value).

:mod:`actorsh.corpus.protocol` runs the trials with them; the evaluation's targets
(:mod:`actorsh.evaluate.targets`) are fresh subjects of the same kind.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from statistics import NormalDist
from typing import Mapping

import numpy as np

from actorsh.corpus.habits import HABIT_AXES, HABIT_CENTRE, HABIT_RESIDUAL
from actorsh.corpus.lexicon import BASIC_EMOTIONS, Lexicon
from actorsh.corpus.walks import round_params
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, PARAM_SPECS

N_SUBJECTS = 8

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

MISDIAL_PARAMS = 3
"""How many parameters one mis-dial spoils."""
HABITS: tuple[str, ...] = tuple(HABIT_RESIDUAL)
"""The parameters a subject's habitual style moves: their habitual speed and stride, how much
they swing their arms and how bent their elbows, how upright they hold trunk, head and
shoulders, how bent their knees, how high they lift their feet, how much they bob, sway,
wander and look about. How much people differ in them, and in which directions together, is
the population of :mod:`actorsh.corpus.habits`, fitted to real walks (docs/corpus.md,
"Habitual styles")."""
TRIAL_STYLE_SHARE = 0.5
"""Share of the habit population's variance of style that changes from trial to trial.

The population (:mod:`actorsh.corpus.habits`) is fitted to walks that professional actors
performed in seven styles — one person can walk elderly, youthful or exhausted — so a style
is not only a trait. In the paper's protocol the subject imagines a walk for each situation
(§2.1, step 2) and dials it; the person imagined brings a manner of their own. Half of the
variance is the subject's habit (the same in all their walks), half the imagined character's
(drawn afresh for every trial): an intraclass correlation of 0.5, a round value, not fitted.
With the whole variance personal (0.0) a corpus of 8 subjects is 8 clumps: its coverage of
real walks swings with the protocol's seed and its top clusters mix habits with emotions
(docs/corpus.md, "Habitual styles")."""
_PERSON_SHARE = float(np.sqrt(1.0 - TRIAL_STYLE_SHARE))
_TRIAL_SHARE = float(np.sqrt(TRIAL_STYLE_SHARE))
BIAS_STD = 0.015
"""Standard deviation of the personal bias of the other parameters, in units of their range."""
NOISE_RANGE = (0.015, 0.05)
GAIN_RANGE = (0.85, 1.15)
MISDIAL_RANGE = (0.03, 0.07)
VOCAB_EXTRA_RANGE = (0.15, 0.35)
"""Probability range of a word (beyond the two guaranteed owners) joining a vocabulary."""
POPULARITY_STD = 0.8
FAVOURITE_STD = 0.8
FAVOURITE_POWER = 1.0

_LOW = np.array([spec.low for spec in PARAM_SPECS])
_SPAN = np.array([spec.high - spec.low for spec in PARAM_SPECS])
_DEFAULT_U = (np.array([DEFAULTS[name] for name in PARAM_NAMES]) - _LOW) / _SPAN
_HABIT_INDEX = np.array([PARAM_NAMES.index(name) for name in HABITS])
_HABIT_RESIDUAL = np.array([HABIT_RESIDUAL[name] for name in HABITS]) / _SPAN[_HABIT_INDEX]
_HABIT_CENTRE = np.array([HABIT_CENTRE.get(name, 0.0) for name in HABITS]) / _SPAN[_HABIT_INDEX]
_HABIT_AXES = np.array([[sd * direction.get(name, 0.0) for name in HABITS] for sd, direction in HABIT_AXES]
                       ).reshape(-1, len(HABITS))
"""Shape ``(K, H)``: each principal axis times its standard deviation, fractions of ranges."""
_STANDARD_NORMAL = NormalDist()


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


# ---------------------------------------------------------------------------------------
# Parameters in normalised units


def to_unit(params: Mapping[str, float]) -> np.ndarray:
    """Parameters as fractions of their ranges, shape ``(P,)``."""
    return (np.array([params[name] for name in PARAM_NAMES]) - _LOW) / _SPAN


def habitual_neutral() -> dict[str, float]:
    """The average person's neutral walk: the generator's defaults moved by :data:`HABIT_CENTRE`."""
    return from_unit(_DEFAULT_U + np.bincount(_HABIT_INDEX, _HABIT_CENTRE, len(PARAM_NAMES)))


def from_unit(units: np.ndarray) -> dict[str, float]:
    """Fractions of ranges (clipped to [0, 1]) → parameter values rounded as in the file."""
    values = _LOW + np.clip(units, 0.0, 1.0) * _SPAN
    return round_params(dict(zip(PARAM_NAMES, values.tolist())))


# ---------------------------------------------------------------------------------------
# Subjects


def habit_scores(rng: np.random.Generator, people: int) -> np.ndarray:
    """How far each of ``people`` lies along every habit axis: a Latin hypercube of normals.

    Each axis's ``people`` scores fall one in each of ``people`` equally likely slices of the
    standard normal (in a random order per axis), so that a handful of subjects spreads over
    the population instead of clustering by chance (with 8 people, independent draws made the
    corpus's coverage of real walks swing widely between protocol seeds: docs/corpus.md).

    Returns
    -------
    np.ndarray
        Shape ``(people, K)``, ``K`` = the number of :data:`~actorsh.corpus.habits.HABIT_AXES`.
    """
    axes = _HABIT_AXES.shape[0]
    slices = np.array([rng.permutation(people) for _ in range(axes)]).T
    quantiles = (slices + rng.random((people, axes))) / people
    return np.vectorize(_STANDARD_NORMAL.inv_cdf)(quantiles).reshape(people, axes)


def draw_habit(scores: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """One person's habitual style: offsets of the :data:`HABITS` parameters, fractions of ranges.

    :data:`~actorsh.corpus.habits.HABIT_CENTRE` plus ``scores`` (shape ``(K,)``, from
    :func:`habit_scores`) times every principal axis of :data:`~actorsh.corpus.habits.HABIT_AXES`
    — people differ in whole styles (a long slow stride comes with a forward lean and large
    arms), not parameter by parameter — scaled to the person's share of the variance
    (:data:`TRIAL_STYLE_SHARE`), plus a small independent part
    (:data:`~actorsh.corpus.habits.HABIT_RESIDUAL`).

    Returns
    -------
    np.ndarray
        Shape ``(len(HABITS),)``, in :data:`HABITS` order.
    """
    return _HABIT_CENTRE + _PERSON_SHARE * scores @ _HABIT_AXES + rng.normal(0.0, 1.0, len(HABITS)) * _HABIT_RESIDUAL


def imagined_styles(rng: np.random.Generator, trials: int) -> np.ndarray:
    """The manner of the character a subject imagines in each of ``trials`` trials.

    Whole styles along the population's axes, the trials' share of its variance
    (:data:`TRIAL_STYLE_SHARE`), around nothing (the person's habit is the centre); the
    scores are a Latin hypercube over the trials (:func:`habit_scores`), so that one subject's
    60 walks spread over the styles instead of clustering by chance. Added to the dial by
    :func:`dial`.

    Returns
    -------
    np.ndarray
        Shape ``(trials, P)``, fractions of ranges in :data:`PARAM_NAMES` order (zero outside
        :data:`HABITS`).
    """
    styles = np.zeros((trials, len(PARAM_NAMES)))
    styles[:, _HABIT_INDEX] = _TRIAL_SHARE * habit_scores(rng, trials) @ _HABIT_AXES
    return styles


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
    scores = habit_scores(shared, N_SUBJECTS)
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
        bias[_HABIT_INDEX] = draw_habit(scores[number - 1], rng)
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
    subject: VirtualSubject, target: Mapping[str, float], rng: np.random.Generator,
    style: np.ndarray | None = None,
) -> tuple[dict[str, float], str | None]:
    """What the subject sets on the generator for a target walk.

    ``target`` (from ``Word.params``) + personal bias + the imagined character's ``style``
    (shape ``(P,)``, a row of :func:`imagined_styles`; none by default) + Gaussian noise
    (``subject.noise``), in units of each range, clipped and rounded. With probability
    ``subject.misdial_rate`` the trial is a mis-dial: either ``"reversed"`` — the :data:`MISDIAL_PARAMS` parameters
    that the target moves most from neutral are turned the other way, 1.5× as far — or
    ``"slip"`` — that many random parameters take uniformly random values.

    Returns
    -------
    params, misdial
        The rounded parameters and the kind of mis-dial (``None`` for an earnest dial).
    """
    units = to_unit(target) + subject.bias + rng.normal(0.0, subject.noise, len(PARAM_NAMES))
    if style is not None:
        units = units + style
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
