"""One search through the real Session: every line handled, misreadings repaired, refine."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
import pytest

from actorsh.evaluate.people import KINDS
from actorsh.evaluate.percept import PROPERTIES
from actorsh.evaluate.study import BUTTONS, run_search
from actorsh.evaluate.targets import make_targets
from actorsh.evaluate.users import SimulatedUser, make_user
from actorsh.shell.search import make_policy
from actorsh.shell.session import Session


class CountingSession:
    """A real Session whose every handled line is recorded."""

    def __init__(self, session: Session) -> None:
        self.inner, self.lines = session, []

    def handle(self, text: str) -> Any:
        self.lines.append(text)
        return self.inner.handle(text)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)


def _search(inputs: Any, kind: str, parse: Any = None, user: SimulatedUser | None = None, turns: int = 8,
            policy: str = "paper") -> tuple[Any, CountingSession]:
    space = inputs.spaces[True]
    made = make_policy(policy, space, 3)
    session = CountingSession(Session(space, made, inputs.lexicon, None, parse=parse or inputs.parse))
    person = user or make_user("u", np.random.default_rng(2))
    target = make_targets(inputs.lexicon, 1, 1, np.random.SeedSequence([9]))[0][0]
    record = run_search(session, person, KINDS[kind], target, target.word, target.basic, inputs.bank,
                        inputs.lexicon, inputs.phrasings, np.random.default_rng(4), turns,
                        getattr(made, "synthesised_walk", None))
    return record, session


def test_every_line_goes_through_session_handle(inputs: Any) -> None:
    record, session = _search(inputs, "first-sight")
    assert list(record.texts) == session.lines
    assert session.inner.line == len(record.lines)
    assert 1 <= record.turns <= 8 and record.found is not None
    assert len(record.true) == len(record.perceived) == len(record.walks) == record.turns
    assert record.lines[0].own and record.lines[0].meant == "emotion"
    fallbacks = {line.text for line in record.lines if not line.own}
    assert fallbacks <= {*BUTTONS.values(), "決定", "戻して", "1", "2", "3", "4", "5", "喜び", "悲しみ", "怒り", "恐怖"}


def test_a_misread_feedback_line_is_retyped_as_the_button(inputs: Any) -> None:
    """A parser that understands only the paper's buttons: every table line is misread."""
    from actorsh.nlu.instruction import parse_instruction

    allowed = {*BUTTONS.values(), "決定", "戻して", *inputs.lexicon.words_of("sad"), "悲しみ", "喜び", "怒り", "恐怖"}

    def strict_parse(text: str, lexicon: Any, user: Any = None, trace: bool = False) -> Any:
        ins = parse_instruction(text, lexicon, user, trace=False)
        if text in allowed or text.isdigit() or ins.intent == "emotion" and text in {w.headword for w in lexicon.words}:
            return ins
        return replace(ins, intent="unknown", feedback=None, word=None, basic=None, question=None,
                       unknown_word=None, choices=())

    record, _ = _search(inputs, "first-sight", parse=strict_parse)
    own_feedback = [line for line in record.lines if line.own and line.meant in ("coarse", "medium", "fine")]
    assert own_feedback and not any(line.understood for line in own_feedback)
    lines = list(record.lines)
    for i, line in enumerate(lines):
        if line.own and line.meant in ("coarse", "medium", "fine") and line.intent == "unknown":
            # nothing happened: the person says it again with the button ("あと少し…" may instead
            # be read as a degree word and bring a walk, which the person then judges)
            assert lines[i + 1].text == BUTTONS[line.meant] and not lines[i + 1].own
    assert record.found is not None and record.lines[-1].meant in ("satisfaction", "accept")


def test_a_refining_person_says_refine_and_the_policy_gets_it(inputs: Any) -> None:
    """With a parser that knows 「いい感じ、もう少し」 the policy receives feedback ``refine``."""
    from actorsh.nlu.instruction import parse_instruction

    refine_lines = set(inputs.phrasings.lines["refine"])

    def parse(text: str, lexicon: Any, user: Any = None, trace: bool = False) -> Any:
        if text in refine_lines:
            return replace(parse_instruction("惜しい", lexicon, user, trace=False), text=text, feedback="refine")
        return parse_instruction(text, lexicon, user, trace=False)

    p = len(PROPERTIES)
    lenient = SimulatedUser("easy", np.full(p, 1.0 / p), noise=0.0, accept=5.0, fine=6.0, medium=7.0, patience=0.0)
    record, _ = _search(inputs, "refining", parse=parse, user=lenient, turns=10)
    refines = [line for line in record.lines if line.meant == "refine"]
    assert refines and refines[0].understood and refines[0].intent == "feedback"
    assert record.found == record.walks[int(np.argmin(record.perceived))]
    assert not record.gave_up


@pytest.mark.slow
def test_synthesising_policy_in_a_search(inputs: Any) -> None:
    record, _ = _search(inputs, "strict", policy="synth", turns=6)
    assert record.walks and all(np.isfinite(record.true))
