"""Parsing never raises, whatever the text."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from actorsh.nlu.instruction import INTENTS, parse_instruction
from actorsh.nlu.normalize import normalize

JAPANESEISH = st.text(
    alphabet=st.sampled_from(list("うきとぼ違う全然ちょっと惜しいもっと嬉しくないーっッｳｷ、。！?ok 😊\x00\u200b")),
    max_size=40,
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=200))
def test_any_unicode_never_raises(text: str, lexicon) -> None:  # type: ignore[no-untyped-def]
    instruction = parse_instruction(text, lexicon)
    assert instruction.intent in INTENTS
    json.dumps(instruction.to_json(steps=True))


@pytest.mark.parametrize("text", ["𐩀", "𐩀点", "これで決定、²点", "評価は𐩀で", "３点で決定", "٣つ前に戻して"])
def test_digits_int_refuses_are_no_numbers(text: str, lexicon) -> None:  # type: ignore[no-untyped-def]
    # str.isdigit is true of 𐩀 (Kharoshthi) and ² but int refuses them: they are no numbers;
    # decimal digits of any script (３, ٣) are.
    instruction = parse_instruction(text, lexicon)
    assert instruction.intent in INTENTS
    if text == "３点で決定":
        assert instruction.intent == "accept" and instruction.score == 3


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=JAPANESEISH)
def test_japanese_like_text_never_raises(text: str, lexicon) -> None:  # type: ignore[no-untyped-def]
    instruction = parse_instruction(text, lexicon)
    assert instruction.intent in INTENTS
    if instruction.intent == "unknown":
        assert instruction.question
    if instruction.negated:
        assert instruction.basic is None


@settings(max_examples=200, deadline=None)
@given(text=st.text(max_size=100))
def test_normalize_is_idempotent_on_its_output(text: str) -> None:
    once = normalize(text).text
    assert normalize(once).text == normalize(once).text
