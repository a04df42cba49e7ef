"""Target walks: what each simulated person has in mind — and fresh trials of the protocol.

Three kinds of target (``docs/evaluation.md`` §2), all described by one :class:`Target`:

* ``fresh`` — a new trial of the collection protocol (:mod:`actorsh.corpus.protocol`): a
  **new virtual subject** (:func:`~actorsh.corpus.subjects.make_subjects` with a study seed,
  not the corpus's) facing a situation, choosing a basic emotion and a word, dialing the
  generator (without mis-dials: an imagined walk is never a failed one). Made here
  (:func:`make_targets`). The corpus was made the same way, so it predicts these well.
* ``changed`` — walks of a changed protocol (other prototypes, gains, non-linear styles):
  :mod:`actorsh.evaluate.changed`.
* ``mocap`` — real motion capture from a BVH library: :mod:`actorsh.evaluate.mocap`.

Every target is a walk measured once with the people's eyes
(:func:`~actorsh.evaluate.percept.visible_properties`); a search never sees it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Iterator

import numpy as np

from actorsh.corpus.lexicon import MAX_INTENSITY, Lexicon
from actorsh.corpus.subjects import choose_basic, choose_word, dial, imagined_styles, make_subjects
from actorsh.evaluate.defaults import TARGET_KINDS  # noqa: F401 — the kinds' names
from actorsh.evaluate.percept import visible_properties, walk_seconds
from actorsh.motion import gait



@dataclass(frozen=True)
class Target:
    """One walk a person has in mind.

    Attributes
    ----------
    kind
        ``fresh`` | ``changed`` | ``mocap``.
    id
        Unique within a study (``fresh:3:u2:5``, ``mocap:dataset_2_walk_active_001``).
    basic, word
        The basic emotion and word the person has in mind; ``None`` when the person names
        it on seeing it (a motion-capture clip without a basic emotion or word).
    properties
        Shape ``(P,)``: its visible properties.
    cycle_seconds
        Duration of one gait cycle.
    situation, intensity
        The protocol trial's situation id and intensity (protocol targets only).
    params, seed
        What the generator was given (protocol targets only; for the study's records and
        the benchmarks' oracles — never for a policy).
    clip, label
        A motion-capture target's clip id and library label.
    """

    kind: str
    id: str
    basic: str | None
    word: str | None
    properties: np.ndarray = field(compare=False)
    cycle_seconds: float
    situation: str | None = None
    intensity: float | None = None
    params: dict[str, float] | None = field(default=None, compare=False)
    seed: int | None = None
    clip: str | None = None
    label: str | None = None


@dataclass(frozen=True)
class Trial:
    """What made one protocol target: the protocol's draws for one situation of one subject."""

    user: int
    index: int
    subject: Any
    situation: Any
    basic: str
    word: str
    acted: float  # intensity the subject acted at (situation intensity × personal gain)
    style: np.ndarray  # the imagined character's manner, shape (P,) (subjects.imagined_styles)
    params: dict[str, float]
    seed: int


def trial_draws(lexicon: Lexicon, n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence
                ) -> Iterator[tuple[int, int, Any, Any, str, str, float, np.random.Generator]]:
    """The protocol's choices behind every trial, in ``[user][target]`` order.

    User ``u`` is subject ``u mod 8`` of a fresh :func:`~actorsh.corpus.subjects.make_subjects`
    draw (one draw per 8 users), without mis-dials; situations are the subject's own order.

    Yields
    ------
    user, index, subject, situation, basic, word, acted, style, rng
        ``style`` the imagined character's manner (:func:`~actorsh.corpus.subjects.imagined_styles`,
        shape ``(P,)``); ``rng`` is the trial's stream, positioned for the dial.
    """
    profile_seq, trial_seq, style_seq = seed_sequence.spawn(3)
    draws = (n_users + 7) // 8
    subjects = [s for d in profile_seq.spawn(draws) for s in make_subjects(lexicon, d)]
    situations = {s.id: s for s in lexicon.situations}
    for user, stream_seq, styles_seq in zip(range(n_users), trial_seq.spawn(n_users), style_seq.spawn(n_users)):
        subject = dataclasses.replace(subjects[user], misdial_rate=0.0)
        rng = np.random.default_rng(stream_seq)
        styles = imagined_styles(np.random.default_rng(styles_seq), n_targets)
        for index in range(n_targets):
            situation = situations[subject.order[index % len(subject.order)]]
            basic = choose_basic(situation.basic, rng)
            word = choose_word(subject, basic, {}, rng)
            acted = min(MAX_INTENSITY, situation.intensity * subject.gain)
            yield user, index, subject, situation, basic, word, acted, styles[index], rng


def protocol_trials(lexicon: Lexicon, n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence
                    ) -> Iterator[Trial]:
    """The protocol's trials behind :func:`make_targets`, in ``[user][target]`` order."""
    for user, index, subject, situation, basic, word, acted, style, rng in trial_draws(
            lexicon, n_users, n_targets, seed_sequence):
        params, _ = dial(subject, lexicon.word(word).params(acted), rng, style)
        seed = int(rng.integers(0, 2**31 - 1))
        yield Trial(user, index, subject, situation, basic, word, acted, style, params, seed)


def measured_target(kind: str, ident: str, params: dict[str, float], seed: int, **fields: Any) -> Target:
    """Generate a walk and measure it as a target (as every walk of a study is: :mod:`actorsh.evaluate.bank`)."""
    from actorsh.evaluate.bank import MEASURE_CYCLES, MEASURE_FPS

    motion = gait.generate(params, cycles=MEASURE_CYCLES, fps=MEASURE_FPS, seed=seed)
    return Target(kind, ident, properties=visible_properties(motion), cycle_seconds=walk_seconds(motion),
                  params=dict(params), seed=seed, **fields)


def make_targets(lexicon: Lexicon, n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence,
                 tag: str = "") -> list[list[Target]]:
    """``n_targets`` fresh protocol trials for each of ``n_users`` new virtual subjects.

    Returns
    -------
    list of list of Target
        ``[user][target]`` (see :func:`protocol_trials`); ids ``fresh:{tag}u{user}:{index}``.
    """
    out: list[list[Target]] = [[] for _ in range(n_users)]
    for trial in protocol_trials(lexicon, n_users, n_targets, seed_sequence):
        out[trial.user].append(measured_target(
            "fresh", f"fresh:{tag}u{trial.user + 1}:{trial.index + 1}", trial.params, trial.seed,
            basic=trial.basic, word=trial.word, situation=trial.situation.id,
            intensity=float(trial.situation.intensity)))
    return out
