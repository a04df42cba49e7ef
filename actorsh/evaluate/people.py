"""Kinds of people: what a person does with what they see — accept, go on, refine, drift.

Every simulated person (:class:`~actorsh.evaluate.users.SimulatedUser`: eyes, noise,
thresholds) is run as each kind, so kinds are compared on the same people and targets:

================  ==========================================================================
``first-sight``   accepts the first walk within their threshold (the paper's subjects, as
                  modelled so far)
``strict``        the same, with a threshold :data:`STRICT_ACCEPT` × theirs that hardly grows
                  (:data:`STRICT_PATIENCE` × their patience): keeps searching
``refining``      a walk within their threshold is not the end: they say 「いい感じ、もう少し」
                  (``refine``) and go on while the walks improve (each at least
                  :data:`REFINE_GAIN` closer than the best so far); when one does not, they
                  go back to the best and accept it
``drifting``      accepts like ``first-sight``, but what they imagine drifts toward what they
                  see: after each walk not judged 全然違う the imagined walk moves
                  :data:`DRIFT` of the way to it (its visible properties)
================  ==========================================================================

A kind is a pure decision rule: :meth:`Kind.decide` gets the perceived distance of the
walk shown, the walks seen so far and the person, and returns what to say.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actorsh.evaluate.defaults import PEOPLE_KINDS  # noqa: F401 — the kinds' names
from actorsh.evaluate.users import SimulatedUser, phrase_for

STRICT_ACCEPT = 0.7
STRICT_PATIENCE = 0.3
REFINE_GAIN = 0.05
DRIFT = 0.12


@dataclass(frozen=True)
class Decision:
    """What a person does about the walk shown.

    Attributes
    ----------
    say
        ``accept`` (this walk), ``back`` (return to the best walk seen and accept it), or a
        feedback kind ``coarse`` ``medium`` ``fine`` ``refine``.
    """

    say: str


@dataclass(frozen=True)
class Kind:
    """A kind of person (module docstring)."""

    name: str
    accept_factor: float = 1.0
    patience_factor: float = 1.0
    refines: bool = False
    drift: float = 0.0

    def threshold(self, user: SimulatedUser, seen: int) -> float:
        """Acceptance threshold after ``seen`` walks."""
        return self.accept_factor * user.accept * (1.0 + self.patience_factor * user.patience * max(0, seen - 1))

    def band(self, user: SimulatedUser, distance: float, seen: int) -> str | None:
        """``None`` (acceptable) or the feedback band of a perceived distance."""
        if distance <= self.threshold(user, seen):
            return None
        kind = phrase_for(user, distance, seen)
        return kind or "fine"  # above this kind's threshold but within the user's own: close

    def decide(self, user: SimulatedUser, perceived: list[float], refining: bool) -> Decision:
        """What to say about the last of ``perceived`` (the perceived distances of the walks seen).

        Parameters
        ----------
        refining
            The person has already said ``refine`` in this search.
        """
        seen = len(perceived)
        d = perceived[-1]
        band = self.band(user, d, seen)
        if not self.refines:
            return Decision("accept" if band is None else band)
        best_before = min(perceived[:-1], default=float("inf"))
        if refining and d > best_before * (1.0 - REFINE_GAIN):
            return Decision("back" if best_before < d else "accept")  # no longer improving
        if band is None:
            return Decision("refine")
        return Decision(band)

    def drifted(self, imagined: np.ndarray, shown: np.ndarray, said: str) -> np.ndarray:
        """What the person imagines after seeing ``shown`` and saying ``said``."""
        if self.drift <= 0.0 or said == "coarse":
            return imagined
        return imagined + self.drift * (shown - imagined)


KINDS: dict[str, Kind] = {
    "first-sight": Kind("first-sight"),
    "strict": Kind("strict", accept_factor=STRICT_ACCEPT, patience_factor=STRICT_PATIENCE),
    "refining": Kind("refining", refines=True),
    "drifting": Kind("drifting", drift=DRIFT),
}
"""The kinds by name."""


def word_for_clip(user: SimulatedUser, properties: np.ndarray, basic: str | None, word_looks: dict[str, np.ndarray],
                  word_basics: dict[str, str], scale: np.ndarray, rng: np.random.Generator, choices: int = 3) -> str:
    """The word a person gives a walk they are shown (a motion-capture clip).

    They name what they see: among the words of the clip's basic emotion (any word when it
    has none), one of the ``choices`` whose typical rendition — the mean visible properties
    of the corpus walks of the word, ``word_looks`` — looks nearest to the clip to *them*
    (their own weights, no noise), uniformly. This favours a search that starts from the
    corpus walks of the word (the paper's), so it is conservative for any other policy.
    """
    from actorsh.evaluate.users import true_distance

    names = sorted(w for w in word_looks if basic is None or word_basics[w] == basic)
    looks = np.array([word_looks[w] for w in names])
    d = true_distance(user.weights, properties, looks, scale)
    nearest = np.argsort(d, kind="stable")[:choices]
    return names[int(nearest[int(rng.integers(len(nearest)))])]
