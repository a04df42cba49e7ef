"""The mechanisms on phrasings in neither direction set (tests/nlu/cases_unseen.py)."""

from __future__ import annotations

import pytest

from actorsh.nlu.instruction import parse_instruction
from tests.nlu.cases_unseen import UNSEEN


@pytest.mark.parametrize(("text", "expected"), UNSEEN, ids=[f"{i:03d}-{t[:12]!r}" for i, (t, _) in enumerate(UNSEEN)])
def test_unseen(text: str, expected: dict[str, object], lexicon) -> None:  # type: ignore[no-untyped-def]
    body = parse_instruction(text, lexicon).to_json()
    assert {k: body[k] for k in expected} == expected
    if body["intent"] == "unknown":
        assert body["question"]
