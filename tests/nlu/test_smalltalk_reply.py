"""A person telling their own feeling is answered as heard, with how to ask for that walk."""

from __future__ import annotations

import pytest

from actorsh.nlu.instruction import parse_instruction


@pytest.mark.parametrize(("text", "example"), [
    ("昨日彼女に振られてさ、悲しいわ", "悲しそうに歩いて"),
    ("仕事でムカつくことあってさー", "怒って歩いて"),
])
def test_a_told_feeling_is_heard_not_greeted(text: str, example: str, lexicon) -> None:  # type: ignore[no-untyped-def]
    ins = parse_instruction(text, lexicon)
    assert (ins.intent, ins.reply) == ("unknown", "chitchat")
    assert example in (ins.question or "") and "こんにちは" not in (ins.question or "")


def test_a_greeting_is_still_greeted(lexicon) -> None:  # type: ignore[no-untyped-def]
    ins = parse_instruction("こんにちは", lexicon)
    assert ins.intent == "unknown" and "こんにちは" in (ins.question or "")


def test_praise_of_the_shell_is_thanked(lexicon) -> None:  # type: ignore[no-untyped-def]
    ins = parse_instruction("すごいね、これ", lexicon)
    assert (ins.intent, ins.reply) == ("unknown", "chitchat") and "ありがとう" in (ins.question or "")
