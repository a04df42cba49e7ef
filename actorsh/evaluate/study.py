"""One simulated user searching for one target walk, through the real shell core.

Every input goes through :meth:`actorsh.shell.session.Session.handle` — the same parser, the same
policy and the same conversation state a person at the shell gets. The user types their word
(:func:`~actorsh.evaluate.targets.typed_word`), answers a question about the basic emotion
when the shell asks one (「1」…「4」), then looks at each walk shown and types 「全然違う」,
「ちょっと違う」 or 「惜しい」 (:func:`~actorsh.evaluate.users.phrase_for`) until the walk is
close enough — then 「決定 N」 with their satisfaction N. After ``max_turns`` walks without
one, they go back (「戻して」) to the best walk they saw and accept it with a satisfaction of
at most :data:`~actorsh.evaluate.users.GIVE_UP_CAP`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from actorsh.evaluate import timing
from actorsh.evaluate.bank import WalkBank
from actorsh.evaluate.targets import Target, typed_word
from actorsh.evaluate.users import PHRASES, SimulatedUser, perceived_distance, phrase_for, satisfaction
from actorsh.nlu.basics import BASICS

DEFAULT_MAX_TURNS = 15
"""Walks a user looks at before settling for the best one seen."""


@dataclass(frozen=True)
class SearchRecord:
    """What happened in one search.

    Attributes
    ----------
    typed, habit
        The word as typed and how it was formed (``headword`` ``alias`` ``katakana`` ``basic``).
    lines
        Every line typed, in order (the satisfaction digit included in 「決定 N」).
    walks
        Walks presented, in order (corpus index; ≥ N for synthesised walks).
    turns
        Walks judged until the acceptance (1 = the first walk shown was accepted).
    found
        The accepted walk; ``None`` when no walk was ever shown.
    distance
        The user's perceived distance of the accepted walk at their last look.
    satisfaction
        1–5, as typed in 「決定 N」.
    gave_up
        The turn limit was reached.
    seconds
        Estimated time to the target (:mod:`actorsh.evaluate.timing`).
    recognised
        The word was understood as the target's basic emotion.
    """

    typed: str
    habit: str
    lines: tuple[str, ...]
    walks: tuple[int, ...]
    turns: int
    found: int | None
    distance: float
    satisfaction: int
    gave_up: bool
    seconds: float
    recognised: bool
    intents: tuple[str, ...] = field(default=(), compare=False)


def run_search(session: Any, user: SimulatedUser, target: Target, bank: WalkBank, lexicon: Any,
               rng: np.random.Generator, max_turns: int = DEFAULT_MAX_TURNS,
               synthesised: Callable[[int], tuple[Any, int]] | None = None) -> SearchRecord:
    """Let ``user`` search for ``target`` through ``session`` (a :class:`~actorsh.shell.session.Session`).

    Parameters
    ----------
    session
        The shell core; every line goes through its ``handle``.
    bank
        Visible properties of the walks it may show.
    rng
        The user's judgement noise and word habit.
    max_turns
        Walks judged before giving up (≥ 1).
    synthesised
        ``index → (params, seed)`` for walks the policy synthesised.
    """
    text, habit = typed_word(lexicon, target, user.habit, rng)
    lines: list[str] = []
    intents: list[str] = []
    seconds = 0.0

    def say(line: str, first: bool = False) -> Any:
        nonlocal seconds
        lines.append(line)
        seconds += timing.typing_seconds(line, first)
        turn = session.handle(line)
        intents.append(turn.intent)
        return turn

    turn = say(text, first=True)
    recognised = turn.intent == "emotion" and turn.basic == target.basic
    if turn.walk is None or not turn.presented:
        # not understood: answer the question, or name the basic emotion instead
        if session.prompt_kind == "basic":
            turn = say(str(BASICS.index(target.basic) + 1))
        else:
            from actorsh.corpus.lexicon import BASIC_JA

            turn = say(BASIC_JA[target.basic])
    walks: list[int] = []
    seen: list[float] = []
    found, distance, gave_up = None, float("inf"), False
    while turn.walk is not None:
        walk = int(turn.walk)
        walks.append(walk)
        props, cycle = bank.of(walk, synthesised)
        seconds += timing.watch_seconds(cycle)
        d = float(perceived_distance(user, target.properties, props, bank.scale, rng))
        seen.append(d)
        kind = phrase_for(user, d, len(walks))
        if kind is None:
            found, distance = walk, d
            break
        if len(walks) >= max_turns:
            gave_up = True
            best = int(np.argmin(seen))
            for _ in range(len(walks) - 1 - best):
                turn = say("戻して")
            found, distance = (int(turn.walk), seen[best]) if turn.walk is not None else (walk, d)
            break
        turn = say(PHRASES[kind])
        if turn.walk is None or not turn.presented:
            found, distance = walk, d  # nothing else to show: settle for this one
            break
    score = satisfaction(user, distance, gave_up) if found is not None else 1
    if found is not None:
        say(f"決定 {score}")
    # the satisfaction digit is no part of the time to the target
    seconds -= timing.CHAR_SECONDS * (len(str(score)) + 1) if found is not None else 0.0
    return SearchRecord(text, habit, tuple(lines), tuple(walks), len(walks), found, distance, score, gave_up,
                        seconds, recognised, tuple(intents))
