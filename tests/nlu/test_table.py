"""The parametrised NLU table (tests/nlu/cases.py) against the shipped lexicon."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from actorsh.nlu.instruction import FEEDBACK_LEVELS, INTENTS, parse_instruction
from tests.nlu.cases import CASES

MATCHES = {"exact", "lemma", "reading", "variant", "lexicon", "learned", "idiom", "situation", "kaomoji", "typo", None}


def test_tagger_is_unidic_lite() -> None:
    """The table is pinned to unidic-lite; another dictionary would change tokens."""
    from actorsh.nlu.tokenize import tagger

    (info,) = tagger().dictionary_info
    assert "unidic_lite" in Path(info["filename"]).parts


def test_table_is_large_enough() -> None:
    assert len(CASES) >= 200
    assert {e["intent"] for _, e in CASES} == set(INTENTS)


@pytest.mark.parametrize(("text", "expected"), CASES, ids=[f"{i:03d}-{t[:12]!r}" for i, (t, _) in enumerate(CASES)])
def test_case(text: str, expected: dict[str, object], lexicon) -> None:  # type: ignore[no-untyped-def]
    instruction = parse_instruction(text, lexicon)
    body = instruction.to_json()
    assert {k: body[k] for k in expected} == expected
    assert body["intent"] in INTENTS
    assert body["feedback"] in (*FEEDBACK_LEVELS, None)
    assert body["match"] in MATCHES
    assert 0.5 <= body["intensity"] <= 1.5
    if body["intent"] == "unknown":
        assert body["question"], "an unknown input always gets a helpful question"
    if body["intent"] == "emotion" and body["basic"] is not None:
        assert body["basic"] in ("joy", "sad", "angry", "fear") and body["match"]
    if body["intent"] == "emotion" and body["basic"] is None:  # a degree alone or a pure negation
        assert body["negated"] or body["intensity"] != 1.0
    if body["negated"]:
        assert body["basic"] is None
    assert body["choices"] == [b for b in ("joy", "sad", "angry", "fear") if b in body["choices"]], "number order"
    if body["question"] and len(body["choices"]) == 2:
        assert "どれ" not in body["question"], "two choices: どちら"
    json.dumps(instruction.to_json(steps=True), ensure_ascii=False)
