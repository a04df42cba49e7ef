"""What one line did (:class:`Turn`), and its DESIGN §3 ``--json`` object (:func:`turn_json`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from actorsh.shell.search import SearchSpace


@dataclass(frozen=True)
class Turn:
    """What one input line did.

    Attributes
    ----------
    line
        1-based input line number (every line, empty ones included).
    text
        The input as typed.
    intent, feedback, word, basic, match
        DESIGN §3 fields (``word``/``basic``/``match`` of a feedback, accept, undo, replay or
        adjust line are those of the running search; of an explain line, the word explained).
    walk
        The walk presented after this line (index), ``None`` if none yet.
    presented
        A walk was (re)presented by this line: it must be written and sent to the sinks.
    message
        For people, in the current language ("" when there is nothing to say).
    level, exhausted
        From the policy's :class:`~actorsh.shell.search.Step` (``None`` / ``()`` otherwise).
    satisfaction
        1–5 when this line gave one.
    learned
        The word learned from this line's answer (saved in the person's lexicon).
    command
        ``help`` or ``quit`` for those commands.
    search
        Number of the search this line belongs to (1 for the first word, 0 before it).
    question
        The line leaves a question waiting for its answer.
    counted
        The line counts as a turn of the conversation (an empty line does not).
    intensity
        The degree this line asked for (1.0: none).
    negated
        Basic emotions this line ruled out.
    choices
        Basic emotions the question of this line offers.
    adjust
        Generator parameters this line changed → the change applied (parameter units).
    steps
        Undo: the number of walks asked to go back (or ``"first"``).
    """

    line: int
    text: str
    intent: str
    feedback: str | None = None
    word: str | None = None
    basic: str | None = None
    match: str | None = None
    walk: int | None = None
    presented: bool = False
    message: str = ""
    level: str | None = None
    exhausted: tuple[str, ...] = ()
    satisfaction: int | None = None
    learned: str | None = None
    command: str | None = None
    search: int = 0
    question: bool = False
    counted: bool = True
    intensity: float = 1.0
    negated: tuple[str, ...] = ()
    choices: tuple[str, ...] = ()
    adjust: dict[str, float] = field(default_factory=dict)
    steps: int | str | None = None


def motion_info(space: SearchSpace, walk: int, describer: Any = None) -> dict[str, Any]:
    """Labels of a walk: ``id word basic cluster18 cluster72 leaf`` (leaf = rank in leaf order).

    A walk index ≥ ``space.n_walks`` was synthesised (by a policy, or by an adjustment): its
    labels come from ``describer.describe(walk)`` — the session or the policy — (id ``sNNNN``,
    the word and basic emotion it stands for, the clusters and leaf of the nearest corpus walk,
    ``synthesised: True``).
    """
    if walk >= space.n_walks:
        describe = getattr(describer, "describe", None)
        if callable(describe):
            return dict(describe(walk))
        return {"id": f"s{walk - space.n_walks + 1:04d}", "word": None, "basic": None, "cluster18": None,
                "cluster72": None, "leaf": None, "synthesised": True}
    return {
        "id": str(space.model.ids[walk]),  # type: ignore[attr-defined]
        "word": space.words[walk],
        "basic": space.basics[walk],
        "cluster18": space.cluster18[walk],
        "cluster72": space.cluster72[walk],
        "leaf": space.rank[walk] + 1,
    }


def turn_json(turn: Turn, space: SearchSpace, bvh_path: str | None, describer: Any = None) -> dict[str, Any]:
    """The DESIGN §3 ``--json`` object of a turn (``bvh_path``: where its walk was written).

    ``describer`` (the session) describes synthesised walks (:func:`motion_info`); their
    ``motion`` also carries ``"synthesised": true``. Keys added when they apply (README
    changelog): ``level`` ``exhausted`` ``satisfaction`` ``learned`` ``command`` ``intensity``
    ``negated`` ``choices`` ``adjust`` ``steps``.
    """
    motion = None
    if turn.walk is not None:
        info = motion_info(space, turn.walk, describer)
        motion = {"id": info["id"], "word": info["word"], "basic": info["basic"],
                  "cluster18": info["cluster18"], "cluster72": info["cluster72"], "bvh": bvh_path}
        if info.get("synthesised"):
            motion["synthesised"] = True
    body: dict[str, Any] = {
        "line": turn.line, "input": turn.text, "intent": turn.intent, "feedback": turn.feedback,
        "word": turn.word, "basic": turn.basic, "match": turn.match, "motion": motion, "message": turn.message,
    }
    if turn.level is not None:
        body["level"] = turn.level
    if turn.exhausted:
        body["exhausted"] = list(turn.exhausted)
    if turn.satisfaction is not None:
        body["satisfaction"] = turn.satisfaction
    if turn.learned is not None:
        body["learned"] = turn.learned
    if turn.command is not None:
        body["command"] = turn.command
    if turn.intensity != 1.0:
        body["intensity"] = turn.intensity
    if turn.negated:
        body["negated"] = list(turn.negated)
    if turn.choices:
        body["choices"] = list(turn.choices)
    if turn.adjust:
        body["adjust"] = dict(turn.adjust)
    if turn.steps is not None:
        body["steps"] = turn.steps
    return body
