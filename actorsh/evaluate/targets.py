"""Target walks: what each simulated user has in mind, drawn fresh from the collection protocol.

A target is a new trial of the protocol of :mod:`actorsh.corpus.protocol` — a **new virtual subject**
(:func:`~actorsh.corpus.subjects.make_subjects` with a study seed, not the corpus's) facing a presented
situation, picking a basic emotion (:func:`~actorsh.corpus.subjects.choose_basic`) and a word of their
vocabulary (:func:`~actorsh.corpus.subjects.choose_word`), and dialing the generator
(:func:`~actorsh.corpus.subjects.dial`, without mis-dials: an imagined walk is never a failed one).
The walk is generated once (2 cycles at 30 fps) and its visible properties measured. It is
never a corpus walk: new subject biases, new dial noise, a new generator seed.

:func:`typed_word` is how the user types the word: the headword, an alias of it from the
lexicon (another spelling or inflection), its katakana spelling (often unseen by the
lexicon), or only the basic emotion's name.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Iterator

import numpy as np

from actorsh.corpus.subjects import choose_basic, choose_word, dial, make_subjects
from actorsh.evaluate.percept import visible_properties, walk_seconds
from actorsh.motion import gait
from actorsh.corpus.lexicon import BASIC_JA, MAX_INTENSITY, Lexicon

TARGET_CYCLES = 2
TARGET_FPS = 30.0


@dataclass(frozen=True)
class Target:
    """One imagined walk.

    Attributes
    ----------
    situation, basic, word, intensity
        The trial: situation id, the basic emotion and word the subject chose, acted intensity.
    params, seed
        The dialed generator parameters and the walk's generator seed.
    properties
        Shape ``(P,)``: its visible properties (:func:`~actorsh.evaluate.percept.visible_properties`).
    cycle_seconds
        Duration of one gait cycle.
    """

    situation: str
    basic: str
    word: str
    intensity: float
    params: dict[str, float] = field(compare=False)
    seed: int
    properties: np.ndarray = field(compare=False)
    cycle_seconds: float


@dataclass(frozen=True)
class Trial:
    """What made one target: the protocol's draws for one situation of one subject."""

    user: int
    index: int
    subject: Any
    situation: Any
    basic: str
    word: str
    acted: float  # intensity the subject acted at (situation intensity × personal gain)
    params: dict[str, float]
    seed: int


def protocol_trials(lexicon: Lexicon, n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence
                    ) -> Iterator[Trial]:
    """The protocol's trials behind :func:`make_targets`, in ``[user][target]`` order.

    User ``u`` is subject ``u mod 8`` of a fresh :func:`~actorsh.corpus.subjects.make_subjects` draw
    (one draw per 8 users), without mis-dials; situations are the subject's own order.
    """
    profile_seq, trial_seq = seed_sequence.spawn(2)
    draws = (n_users + 7) // 8
    subjects = [s for d in profile_seq.spawn(draws) for s in make_subjects(lexicon, d)]
    situations = {s.id: s for s in lexicon.situations}
    for user, stream_seq in zip(range(n_users), trial_seq.spawn(n_users)):
        subject = dataclasses.replace(subjects[user], misdial_rate=0.0)
        rng = np.random.default_rng(stream_seq)
        for index in range(n_targets):
            situation = situations[subject.order[index % len(subject.order)]]
            basic = choose_basic(situation.basic, rng)
            word = choose_word(subject, basic, {}, rng)
            acted = min(MAX_INTENSITY, situation.intensity * subject.gain)
            params, _ = dial(subject, lexicon.word(word).params(acted), rng)
            seed = int(rng.integers(0, 2**31 - 1))
            yield Trial(user, index, subject, situation, basic, word, acted, params, seed)


def make_targets(lexicon: Lexicon, n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence
                 ) -> list[list[Target]]:
    """``n_targets`` fresh protocol trials for each of ``n_users`` new virtual subjects.

    Returns
    -------
    list of list of Target
        ``[user][target]`` (see :func:`protocol_trials`).
    """
    out: list[list[Target]] = [[] for _ in range(n_users)]
    for trial in protocol_trials(lexicon, n_users, n_targets, seed_sequence):
        motion = gait.generate(trial.params, cycles=TARGET_CYCLES, fps=TARGET_FPS, seed=trial.seed)
        out[trial.user].append(Target(trial.situation.id, trial.basic, trial.word, float(trial.situation.intensity),
                                      trial.params, trial.seed, visible_properties(motion), walk_seconds(motion)))
    return out


def _katakana(text: str) -> str:
    return "".join(chr(ord(ch) + 0x60) if "\u3041" <= ch <= "\u3096" else ch for ch in text)


def _is_hiragana(text: str) -> bool:
    return all("\u3041" <= ch <= "\u309f" or ch == "ー" for ch in text)


def typed_word(lexicon: Lexicon, target: Target, habits: dict[str, float], rng: np.random.Generator
               ) -> tuple[str, str]:
    """The text a user types for a target's word, and how it was formed.

    Habits (drawn with ``habits`` probabilities): ``headword`` (as in the lexicon), ``alias``
    (one of the lexicon's variants of it), ``katakana`` (hiragana headword in katakana),
    ``basic`` (only the basic emotion's Japanese name, e.g. 喜び). A habit that does not
    apply to the word (no alias, not hiragana) falls back to the headword.

    Returns
    -------
    text, habit
    """
    names = list(habits)
    probs = np.array([habits[n] for n in names], dtype=float)
    habit = names[int(rng.choice(len(names), p=probs / probs.sum()))]
    if habit == "alias":
        variants = sorted(v for v, h in lexicon.aliases.items() if h == target.word)
        if variants:
            return variants[int(rng.integers(len(variants)))], "alias"
    if habit == "katakana" and _is_hiragana(target.word):
        return _katakana(target.word), "katakana"
    if habit == "basic":
        return BASIC_JA[target.basic], "basic"
    return target.word, "headword"
