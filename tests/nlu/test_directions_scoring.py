"""The directions benchmark's scorer (benchmarks/nlu_directions.py): how a table's cells are read.

Every number in docs/benchmarks.md "Directions" comes from this scorer, so its reading of plain
parameter names, ``must not`` items and notes after another item is pinned here.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType
from typing import Any, Iterator

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bench() -> Iterator[ModuleType]:
    spec = importlib.util.spec_from_file_location("nlu_directions", REPO / "benchmarks" / "nlu_directions.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up
    try:
        spec.loader.exec_module(module)
        yield module
    finally:
        sys.modules.pop(spec.name, None)


BEFORE = {"intent": "emotion", "basic": "joy", "motion": {"bvh": "0001.bvh", "basic": "joy"}}


def _row(bench: ModuleType, intent: str, *, basic: str = "-", feedback: str = "-", adjust: str = "-",
         note: str = "-") -> Any:
    return bench.Row("x1", "kind", "text", intent, basic, feedback, "-", adjust, note)


def _adjusted(changes: dict[str, float]) -> dict[str, Any]:
    return {"intent": "adjust", "basic": "joy", "adjust": changes, "motion": {"bvh": "0002.bvh", "basic": "joy"}}


def test_a_plain_parameter_name_is_read_with_its_generator_sign(bench: ModuleType) -> None:
    upright = _row(bench, "adjust", adjust="posture+")
    assert bench.score(upright, _adjusted({"trunk_lean": -6.0}), BEFORE)[0] == "understood"
    assert bench.score(upright, _adjusted({"shoulder_forward": -4.0}), BEFORE)[0] == "understood"
    assert bench.score(upright, _adjusted({"trunk_lean": 6.0}), BEFORE)[0] == "wrong"
    assert bench.score(upright, _adjusted({"speed": 0.2}), BEFORE)[0] == "partial"
    head_up = _row(bench, "adjust", adjust="head+")
    assert bench.score(head_up, _adjusted({"head_pitch": -7.2}), BEFORE)[0] == "understood"
    assert bench.score(head_up, _adjusted({"head_pitch": 7.2}), BEFORE)[0] == "wrong"


def test_adjust_items_may_be_space_or_comma_separated_and_each_counts(bench: ModuleType) -> None:
    for cell in ("speed+ stride+", "speed+,stride+"):
        row = _row(bench, "adjust", adjust=cell)
        assert bench.score(row, _adjusted({"speed": 0.27, "walk_ratio": 0.05}), BEFORE)[0] == "understood"
        verdict, why = bench.score(row, _adjusted({"speed": 0.27}), BEFORE)
        assert verdict == "partial" and "stride+ unchanged" in why


def test_every_must_not_item_is_enforced(bench: ModuleType) -> None:
    row = _row(bench, "feedback", feedback="fine", note="ambiguous: refine; must not accept; must not sad")
    accepted = {"intent": "accept", "basic": "joy", "motion": BEFORE["motion"]}
    assert bench.score(row, accepted, BEFORE)[0] == "wrong"
    sad_walk = {"intent": "emotion", "basic": "sad", "motion": {"bvh": "0002.bvh", "basic": "sad"}}
    assert bench.score(row, sad_walk, BEFORE) == ("wrong", "must not sad")
    refine = {"intent": "feedback", "feedback": "refine", "basic": "joy", "motion": {"bvh": "0002.bvh"}}
    assert bench.score(row, refine, BEFORE)[0] == "understood"


def test_an_ambiguous_note_may_follow_another_item(bench: ModuleType) -> None:
    row = _row(bench, "undo", note="count=2; ambiguous: feedback medium")
    assert row.ambiguous
    medium = {"intent": "feedback", "feedback": "medium", "basic": "joy", "motion": {"bvh": "0002.bvh"}}
    assert bench.score(row, medium, BEFORE)[0] == "understood"
    one_back = {"intent": "undo", "steps": 1, "basic": "joy", "motion": {"bvh": "0002.bvh"}}
    assert bench.score(row, one_back, BEFORE)[0] == "partial"  # the count wanted is 2, not an alternative
    assert not _row(bench, "undo", note="count=2").ambiguous


def test_a_multi_part_emotion_line_accepts_its_verdict_with_the_degree(bench: ModuleType) -> None:
    """dev3–dev5 README: "the primary intent is the request … the feedback part goes in its
    columns": 「方向性はいい、もう少し控えめに」 (emotion, basic -, refine, less) is read either way."""
    row = bench.Row("x1", "kind", "text", "emotion", "-", "refine", "less", "-", "-")
    moved = {"basic": "joy", "motion": {"bvh": "0002.bvh", "basic": "joy"}}
    assert bench.score(row, {**moved, "intent": "emotion", "intensity": 0.79}, BEFORE)[0] == "understood"
    assert bench.score(row, {**moved, "intent": "feedback", "feedback": "refine", "intensity": 0.79},
                       BEFORE)[0] == "understood"
    assert bench.score(row, {**moved, "intent": "feedback", "feedback": "refine", "intensity": 1.3},
                       BEFORE)[0] == "wrong"  # the degree the other way
    assert bench.score(row, {**moved, "intent": "feedback", "feedback": "coarse", "intensity": 0.79},
                       BEFORE)[0] == "wrong"  # another verdict
    assert bench.score(row, {**moved, "intent": "feedback", "feedback": "refine", "intensity": 0.79,
                             "basic": "sad"}, BEFORE)[0] == "wrong"  # another feeling
    plain = bench.Row("x2", "kind", "text", "emotion", "-", "-", "less", "-", "-")  # a degree only
    assert bench.score(plain, {**moved, "intent": "feedback", "feedback": "refine", "intensity": 0.79},
                       BEFORE)[0] == "wrong"
