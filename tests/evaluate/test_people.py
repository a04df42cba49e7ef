"""Kinds of people: their decision rules and the words they give a clip."""

from __future__ import annotations

import numpy as np

from actorsh.evaluate.people import KINDS, REFINE_GAIN, word_for_clip
from actorsh.evaluate.percept import PROPERTIES
from actorsh.evaluate.users import SimulatedUser


def _user() -> SimulatedUser:
    p = len(PROPERTIES)
    return SimulatedUser("t", np.full(p, 1.0 / p), noise=0.0, accept=0.4, fine=0.8, medium=1.2, patience=0.0)


def test_first_sight_accepts_the_first_good_walk() -> None:
    kind, user = KINDS["first-sight"], _user()
    assert kind.decide(user, [1.5], False).say == "coarse"
    assert kind.decide(user, [1.5, 1.0], False).say == "medium"
    assert kind.decide(user, [1.5, 1.0, 0.6], False).say == "fine"
    assert kind.decide(user, [1.5, 1.0, 0.6, 0.39], False).say == "accept"


def test_strict_wants_closer_and_says_fine_between_the_thresholds() -> None:
    kind, user = KINDS["strict"], _user()
    assert kind.decide(user, [0.35], False).say == "fine"  # the first-sight person would accept
    assert kind.decide(user, [0.27], False).say == "accept"


def test_refining_goes_on_while_it_improves_then_goes_back_to_the_best() -> None:
    kind, user = KINDS["refining"], _user()
    assert kind.decide(user, [0.9, 0.38], False).say == "refine"
    assert kind.decide(user, [0.9, 0.38, 0.30], True).say == "refine"  # better by more than REFINE_GAIN
    almost = 0.30 * (1.0 - REFINE_GAIN / 2)
    assert kind.decide(user, [0.9, 0.38, 0.30, almost], True).say == "accept"  # not enough gain: keep this
    assert kind.decide(user, [0.9, 0.38, 0.30, 0.5], True).say == "back"  # worse: back to 0.30


def test_drifting_moves_toward_what_was_seen_except_after_coarse() -> None:
    kind = KINDS["drifting"]
    imagined, shown = np.zeros(3), np.ones(3)
    assert np.allclose(kind.drifted(imagined, shown, "medium"), kind.drift)
    assert np.array_equal(kind.drifted(imagined, shown, "coarse"), imagined)
    assert np.array_equal(KINDS["first-sight"].drifted(imagined, shown, "fine"), imagined)


def test_a_clip_is_named_with_a_word_that_looks_like_it() -> None:
    user = _user()
    looks = {"a": np.zeros(len(PROPERTIES)), "b": np.full(len(PROPERTIES), 5.0), "c": np.full(len(PROPERTIES), 9.0)}
    basics = {"a": "joy", "b": "joy", "c": "sad"}
    scale = np.ones(len(PROPERTIES))
    picks = {word_for_clip(user, np.full(len(PROPERTIES), 4.5), "joy", looks, basics, scale, np.random.default_rng(i), 1)
             for i in range(10)}
    assert picks == {"b"}
    picks = {word_for_clip(user, np.full(len(PROPERTIES), 9.0), None, looks, basics, scale, np.random.default_rng(i), 1)
             for i in range(10)}
    assert picks == {"c"}
