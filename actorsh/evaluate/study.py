"""One simulated person searching for one target walk, through the real shell core.

Every line goes through :meth:`actorsh.shell.session.Session.handle` — the same parser, the
same policy and the same conversation state a person at the shell gets. The person starts
with a line of their habit (:func:`~actorsh.evaluate.phrasings.typed_emotion`), then looks at
each walk shown, decides as their kind does (:mod:`actorsh.evaluate.people`) and says it
with a line of the phrasing table. The shell may misread a line; the person reacts as a
person would (:class:`Conversation`):

* an emotion line that shows nothing: answer the shell's question (「1」…「4」) if it asks
  one, else type the basic emotion's name (喜び);
* a feedback line that shows nothing: type the paper's button phrase instead (全然違う /
  ちょっと違う / 惜しい; 惜しい for refine) — a question the shell asked about a word of it
  (「『的外れ』は 1 喜び …？」) is not what they meant, so it lapses;
* an acceptance that moved the walk: 「戻して」, then 「決定」; one that did nothing: 「決定」;
* a satisfaction question: the digit.

Every line, its intended meaning and whether the shell understood it are recorded, so the
study reports how many lines were understood. After ``max_turns`` walks the person goes
back (「戻して」) to the best walk they saw and accepts it, with a satisfaction of at most
:data:`~actorsh.evaluate.users.GIVE_UP_CAP` when none was ever acceptable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from actorsh.corpus.lexicon import BASIC_JA
from actorsh.evaluate import timing
from actorsh.evaluate.bank import WalkBank
from actorsh.evaluate.defaults import DEFAULT_MAX_TURNS
from actorsh.evaluate.people import Kind
from actorsh.evaluate.phrasings import Phrasings, typed_emotion
from actorsh.evaluate.targets import Target
from actorsh.evaluate.users import SimulatedUser, perceived_distance, satisfaction, true_distance
from actorsh.nlu.basics import BASICS

BUTTONS: dict[str, str] = {"coarse": "全然違う", "medium": "ちょっと違う", "fine": "惜しい", "refine": "惜しい"}
"""The paper's button phrases: what a person falls back on when a line is misread."""


@dataclass(frozen=True)
class Line:
    """One line typed: what it meant, whether the shell understood it so, and whether it was the
    person's own phrasing (a habit or a line of the table) or a plain fallback (a button
    phrase, 決定, 戻して, a digit)."""

    text: str
    meant: str  # emotion | answer | coarse | medium | fine | refine | accept | satisfaction | undo
    understood: bool
    intent: str
    own: bool = False


@dataclass(frozen=True)
class SearchRecord:
    """What happened in one search.

    Attributes
    ----------
    word, basic
        What the person had in mind (for a clip: the word they named it with).
    typed, habit
        The first line and the habit that formed it.
    lines
        Every line typed, in order.
    walks
        Walks presented, in order (corpus index; ≥ N for synthesised walks).
    true
        Noise-free distance of each walk to the walk first imagined (the person's weights).
    perceived
        The person's noisy distance of each walk to what they imagined at that moment.
    turns
        Walks judged (1 = the first walk shown was accepted; a person who goes back to an
        earlier walk judged every walk up to the last).
    found
        The accepted walk; ``None`` when no walk was ever shown.
    distance
        The perceived distance of the accepted walk at its last look.
    satisfaction
        1–5, as typed.
    gave_up
        The turn limit was reached without any acceptable walk.
    seconds
        Estimated time to the target (:mod:`actorsh.evaluate.timing`).
    recognised
        The first line was understood as the target's basic emotion.
    imagined
        ``(P,)`` what the person imagined at the end (the target, unless they drift).
    """

    word: str
    basic: str
    typed: str
    habit: str
    lines: tuple[Line, ...]
    walks: tuple[int, ...]
    true: tuple[float, ...]
    perceived: tuple[float, ...]
    turns: int
    found: int | None
    distance: float
    satisfaction: int
    gave_up: bool
    seconds: float
    recognised: bool
    imagined: np.ndarray = field(compare=False, repr=False)

    @property
    def texts(self) -> tuple[str, ...]:
        """The lines as typed."""
        return tuple(line.text for line in self.lines)


def _understood(meant: str, turn: Any) -> bool:
    if meant in ("coarse", "medium", "fine", "refine"):
        return turn.intent == "feedback" and turn.feedback == meant
    if meant == "accept":
        return turn.intent == "accept"
    if meant == "satisfaction":
        return turn.satisfaction is not None
    return turn.intent == {"emotion": "emotion", "answer": "emotion", "undo": "undo"}.get(meant, meant)


class Conversation:
    """The lines of one search: typing them, timing them, recording what was understood."""

    def __init__(self, session: Any) -> None:
        self.session = session
        self.lines: list[Line] = []
        self.seconds = 0.0

    def say(self, text: str, meant: str, first: bool = False, own: bool = False) -> Any:
        """Type one line; returns the :class:`~actorsh.shell.session.Turn`."""
        self.seconds += timing.typing_seconds(text, first)
        turn = self.session.handle(text)
        ok = _understood(meant, turn)
        if meant == "emotion" and first:
            ok = ok and turn.walk is not None
        self.lines.append(Line(text, meant, ok, turn.intent, own))
        return turn

    def answer_question(self, basic: str) -> Any | None:
        """The shell asked which basic emotion: answer with its number (``None`` when it did not ask)."""
        if self.session.prompt_kind != "basic":
            return None
        return self.say(str(BASICS.index(basic) + 1), "answer")

    def back_to(self, walk: int, current: Any) -> Any:
        """「戻して」 until ``walk`` is shown again (or nothing is left to go back to)."""
        turn = current
        for _ in range(len(self.lines) + 1):
            if turn is not None and turn.walk == walk:
                break
            turn = self.say("戻して", "undo")
            if turn.intent != "undo" or not turn.presented:
                break
        return turn

    def accept(self, phrasings: Phrasings, score: int, rng: np.random.Generator, walk: int) -> None:
        """Accept the walk shown with a line of the table; repair a misreading; give the score."""
        turn = self.say(phrasings.pick("accept", rng), "accept", own=True)
        if turn.intent != "accept":
            if turn.walk != walk:
                self.back_to(walk, turn)
            turn = self.say("決定", "accept")
        if turn.satisfaction is None and self.session.prompt_kind == "satisfaction":
            # the digit is no part of the time to the target
            before = self.seconds
            self.say(str(score), "satisfaction")
            self.seconds = before


def run_search(session: Any, user: SimulatedUser, kind: Kind, target: Target, word: str, basic: str,
               bank: WalkBank, lexicon: Any, phrasings: Phrasings, rng: np.random.Generator,
               max_turns: int = DEFAULT_MAX_TURNS,
               synthesised: Callable[[int], tuple[Any, int]] | None = None) -> SearchRecord:
    """Let ``user``, as ``kind``, search for ``target`` through ``session``.

    Parameters
    ----------
    session
        The shell core (a :class:`~actorsh.shell.session.Session`); every line goes through its ``handle``.
    word, basic
        What the person has in mind (a protocol target's own; a clip's as the person named it).
    bank
        Visible properties of the walks the policy may show.
    rng
        The person's judgement noise and choices of lines.
    max_turns
        Walks judged before settling (≥ 1).
    synthesised
        ``index → (params, seed)`` for walks the policy synthesised.
    """
    talk = Conversation(session)
    text, habit = typed_emotion(lexicon, phrasings, word, basic, user.habit, rng)
    turn = talk.say(text, "emotion", first=True, own=True)
    recognised = turn.intent == "emotion" and turn.basic == basic and turn.walk is not None
    if turn.walk is None or not turn.presented:
        turn = talk.answer_question(basic) or talk.say(BASIC_JA[basic], "emotion")
    imagined = np.array(target.properties, dtype=float)
    walks: list[int] = []
    true: list[float] = []
    perceived: list[float] = []
    found, gave_up, refining = None, False, False
    while turn is not None and turn.walk is not None:
        walk = int(turn.walk)
        walks.append(walk)
        props, cycle = bank.of(walk, synthesised)
        talk.seconds += timing.watch_seconds(cycle)
        true.append(float(true_distance(user.weights, target.properties, props, bank.scale)))
        perceived.append(float(perceived_distance(user, imagined, props, bank.scale, rng)))
        decision = kind.decide(user, perceived, refining).say
        if decision not in ("accept", "back") and len(walks) >= max_turns:
            gave_up = not refining
            decision = "back"
        if decision == "accept":
            found = walk
            break
        if decision == "back":
            found = walks[int(np.argmin(perceived))]
            turn = talk.back_to(found, turn)
            break
        refining = refining or decision == "refine"
        imagined = kind.drifted(imagined, props, decision)
        turn = talk.say(phrasings.pick(decision, rng), decision, own=True)
        if not turn.presented:  # misread: say it with the paper's button (a pending question lapses)
            turn = talk.say(BUTTONS[decision], "fine" if decision == "refine" else decision)
        if turn.walk is None or not turn.presented:
            found = walk  # nothing else to show: settle for this one
            break
    if found is not None:
        distance = perceived[walks.index(found)] if found in walks else perceived[-1]
        score = satisfaction(user, distance, gave_up)
        talk.accept(phrasings, score, rng, found)
    else:
        distance, score = float("inf"), 1
    return SearchRecord(word, basic, text, habit, tuple(talk.lines), tuple(walks), tuple(true), tuple(perceived),
                        len(walks), found, distance, score, gave_up, talk.seconds, recognised, imagined)
