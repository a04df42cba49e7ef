"""Targets from a changed protocol: walks the corpus was not made from.

The corpus's protocol makes a walk as *the word's lexicon prototype at an intensity* +
*a personal style bias* + *dialing noise*, all additive in parameter units. A policy that
learned that recipe (or reads the prototypes) predicts such walks unrealistically well. The
changed protocol keeps the study's situations, words and virtual subjects
(:func:`~actorsh.evaluate.targets.trial_draws`) but makes each walk differently:

* **Other prototypes.** The word's offset from the neutral walk, ``δ = p − u₀``, gains part
  of another word's own deviation from its emotion's mean offset (``δ + m (δ' − δ̄)``, ``m`` ~ U
  :data:`BLEND_RANGE`, the other word of the same basic emotion at random) and every
  parameter's offset is scaled by ``exp(N(0, PROTOTYPE_SPREAD²))``: this person's うきうき is
  not the lexicon's.
* **Other gains.** The acted intensity is ``gain · k^γ`` with a personal exponent ``γ`` ~ U
  :data:`GAMMA_RANGE` and gain ~ U :data:`GAIN_RANGE` (some people act only strong emotions
  strongly, others everything).
* **Non-linear style.** The subject's style bias grows with the intensity
  (``bias · (STYLE_BASE + k)``) and the total offset saturates, ``S · tanh(offset / S)`` per
  parameter (:data:`SATURATION` ``S``): nobody exaggerates without limit.
* Dialing noise as in the protocol.

The constants were set once by reasoning, never tuned on a result.
"""

from __future__ import annotations

import numpy as np

from actorsh.corpus.lexicon import MAX_INTENSITY, Lexicon
from actorsh.corpus.subjects import from_unit, to_unit
from actorsh.evaluate.targets import Target, measured_target, trial_draws

BLEND_RANGE = (0.3, 0.7)
PROTOTYPE_SPREAD = 0.35
GAMMA_RANGE = (0.6, 1.6)
GAIN_RANGE = (0.75, 1.35)
STYLE_BASE = 0.5
SATURATION = 0.5


def changed_units(lexicon: Lexicon, word: str, acted: float, bias: np.ndarray, noise: float,
                  personal: tuple[float, float], rng: np.random.Generator) -> np.ndarray:
    """Parameter units ``(P,)`` of one walk of the changed protocol (module docstring).

    Parameters
    ----------
    acted
        The protocol's acted intensity (situation × subject gain).
    bias, noise
        The virtual subject's style bias ``(P,)`` and dialing noise.
    personal
        The subject's ``(γ, gain)`` of the changed protocol.
    """
    entry = lexicon.word(word)
    neutral = to_unit(entry.params(0.0))
    delta = to_unit(entry.params(1.0)) - neutral
    words = lexicon.words_of(entry.basic)
    offsets = np.array([to_unit(w.params(1.0)) - neutral for w in words])
    other = offsets[int(rng.integers(len(words)))]
    # another word's own deviation from its emotion's mean offset: a different idiosyncrasy,
    # without averaging this word's away (a blend would pull every walk toward the mean)
    delta = delta + rng.uniform(*BLEND_RANGE) * (other - offsets.mean(axis=0))
    delta = delta * np.exp(rng.normal(0.0, PROTOTYPE_SPREAD, delta.size))
    gamma, gain = personal
    k = float(min(MAX_INTENSITY, gain * acted ** gamma))
    offset = k * delta + bias * (STYLE_BASE + k)
    offset = SATURATION * np.tanh(offset / SATURATION)
    return np.clip(neutral + offset + rng.normal(0.0, noise, delta.size), 0.0, 1.0)


def make_changed_targets(lexicon: Lexicon, n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence,
                         tag: str = "") -> list[list[Target]]:
    """``n_targets`` changed-protocol walks for each of ``n_users`` new virtual subjects.

    Returns
    -------
    list of list of Target
        ``[user][target]``, ids ``changed:{tag}u{user}:{index}``; kind ``changed``.
    """
    trials_seq, personal_seq = seed_sequence.spawn(2)
    personal_rng = np.random.default_rng(personal_seq)
    personal = [(float(personal_rng.uniform(*GAMMA_RANGE)), float(personal_rng.uniform(*GAIN_RANGE)))
                for _ in range(n_users)]
    out: list[list[Target]] = [[] for _ in range(n_users)]
    for user, index, subject, situation, basic, word, acted, style, rng in trial_draws(
            lexicon, n_users, n_targets, trials_seq):
        units = changed_units(lexicon, word, acted, subject.bias + style, subject.noise, personal[user], rng)
        seed = int(rng.integers(0, 2**31 - 1))
        out[user].append(measured_target(
            "changed", f"changed:{tag}u{user + 1}:{index + 1}", from_unit(units), seed, basic=basic, word=word,
            situation=situation.id, intensity=float(situation.intensity)))
    return out
