"""The ``--json`` line contract of DESIGN §3 / docs/shell.md §3 as one checking function."""

from __future__ import annotations

import json
from typing import Any

REQUIRED = ("line", "input", "intent", "feedback", "word", "basic", "match", "motion", "message")
"""Keys every JSON object carries."""
OPTIONAL = ("level", "exhausted", "satisfaction", "learned", "command", "intensity", "negated", "choices",
            "adjust", "steps")
"""Keys added when they apply (docs/shell.md §3)."""
INTENTS = frozenset({"emotion", "feedback", "accept", "undo", "replay", "adjust", "explain", "command", "unknown",
                     "empty"})
FEEDBACKS = frozenset({"coarse", "medium", "fine", "refine"})
BASICS = frozenset({"joy", "sad", "angry", "fear"})
MATCHES = frozenset({"exact", "lemma", "reading", "variant", "lexicon", "learned", "answer", "idiom", "situation",
                     "kaomoji", "typo"})
LEVELS = frozenset({"start", "18", "72", "leaf", "degree"})
EXHAUSTED = frozenset({"72", "leaf", "clusters", "walks"})
COMMANDS = frozenset({"help", "quit"})
MOTION_KEYS = frozenset({"id", "word", "basic", "cluster18", "cluster72", "bvh"})


def _optional_str(record: dict[str, Any], key: str) -> None:
    value = record[key]
    assert value is None or (isinstance(value, str) and value), (key, value)


def check_record(record: dict[str, Any], *, line: int | None = None, text: str | None = None) -> None:
    """Assert that ``record`` is a well-formed ``--json`` object.

    Parameters
    ----------
    record
        One decoded JSON object.
    line
        The expected line number (``None``: not checked).
    text
        The input line as given (its trailing CR/LF is not part of ``input``).
    """
    keys = set(record)
    assert set(REQUIRED) <= keys, sorted(set(REQUIRED) - keys)
    assert keys <= set(REQUIRED) | set(OPTIONAL), sorted(keys - set(REQUIRED) - set(OPTIONAL))
    assert type(record["line"]) is int and record["line"] >= 1
    if line is not None:
        assert record["line"] == line, (record["line"], line)
    assert isinstance(record["input"], str)
    if text is not None:
        assert record["input"] == text.rstrip("\r\n")
    assert record["intent"] in INTENTS, record["intent"]
    assert record["feedback"] is None or record["feedback"] in FEEDBACKS, record["feedback"]
    if record["intent"] != "feedback":
        assert record["feedback"] is None, record
    _optional_str(record, "word")
    assert record["basic"] is None or record["basic"] in BASICS, record["basic"]
    assert record["match"] is None or record["match"] in MATCHES, record["match"]
    assert isinstance(record["message"], str)
    motion = record["motion"]
    if motion is not None:
        # A synthesising policy adds "synthesised": true and ids sNNNN (README changelog).
        assert isinstance(motion, dict) and set(motion) - {"synthesised"} == MOTION_KEYS, motion
        if "synthesised" in motion:
            assert motion["synthesised"] is True and motion["id"].startswith("s"), motion
        assert isinstance(motion["id"], str) and motion["id"]
        assert isinstance(motion["word"], str) and motion["word"]
        assert motion["basic"] in BASICS
        assert type(motion["cluster18"]) is int and type(motion["cluster72"]) is int
        assert motion["bvh"] is None or (isinstance(motion["bvh"], str) and motion["bvh"].endswith(".bvh"))
    if "level" in record:
        assert record["level"] in LEVELS, record["level"]
    if "exhausted" in record:
        assert isinstance(record["exhausted"], list) and record["exhausted"]
        assert set(record["exhausted"]) <= EXHAUSTED, record["exhausted"]
    if "satisfaction" in record:
        assert type(record["satisfaction"]) is int and 1 <= record["satisfaction"] <= 5
        assert record["intent"] == "accept"
    if "learned" in record:
        assert isinstance(record["learned"], str) and record["learned"]
        assert record["match"] == "learned"
    if "command" in record:
        assert record["command"] in COMMANDS and record["intent"] == "command"
    if "intensity" in record:
        assert type(record["intensity"]) is float and 0.5 <= record["intensity"] <= 1.5
    for key in ("negated", "choices"):
        if key in record:
            assert record[key] and set(record[key]) <= BASICS, record[key]
            assert record[key] == [b for b in ("joy", "sad", "angry", "fear") if b in record[key]], "number order"
    if "adjust" in record:
        assert record["intent"] in ("adjust", "emotion") and record["adjust"], record
        assert all(isinstance(k, str) and type(v) is float for k, v in record["adjust"].items())
        assert record["motion"] is not None and record["motion"].get("synthesised") is True
    if "steps" in record:
        assert record["intent"] == "undo" and (record["steps"] == "first" or type(record["steps"]) is int)
    if record["intent"] == "explain":
        assert record["feedback"] is None
    # what goes on stdout must survive a JSON round trip unchanged
    assert json.loads(json.dumps(record, ensure_ascii=False)) == record


def check_stream(records: list[dict[str, Any]], lines: list[str]) -> None:
    """Every record well-formed, one per line, numbered 1, 2, … in order."""
    assert len(records) == len(lines), (len(records), len(lines))
    for number, (record, text) in enumerate(zip(records, lines), start=1):
        check_record(record, line=number, text=text)
