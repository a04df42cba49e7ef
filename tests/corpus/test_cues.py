"""Emotion cues measured on the shipped corpus's walks (actorsh.corpus.cues)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from actorsh.corpus.walks import (
    Corpus,
)
from actorsh.corpus.cues import (
    CUES,
    EXPECTED_DIRECTIONS,
    corpus_cues,
    cue_table,
    format_cue_table,
    kinematic_cues,
)
from actorsh.motion import gait
from actorsh.corpus.lexicon import BASIC_EMOTIONS

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)



@pytest.fixture(scope="module")
def cues(shipped: Corpus) -> np.ndarray:
    return corpus_cues(shipped)


# --- kinematic cues ----------------------------------------------------------------------


def test_cues_of_the_neutral_walk_are_plausible() -> None:
    cue = kinematic_cues(gait.generate({}, cycles=2, fps=30))
    assert cue["speed"] == pytest.approx(1.35, abs=0.05)
    assert 1.2 < cue["stride"] < 1.6
    assert abs(cue["head_pitch"]) < 3 and abs(cue["trunk_flexion"]) < 3
    assert 15 < cue["arm_swing"] < 50 and 25 < cue["elbow_flexion"] < 50
    assert 2 < cue["bounce"] < 7


def test_cues_follow_the_parameters_they_should() -> None:
    slow = kinematic_cues(gait.generate({"speed": 0.8}, cycles=2, fps=30))
    down = kinematic_cues(gait.generate({"head_pitch": 25, "trunk_lean": 12}, cycles=2, fps=30))
    assert slow["speed"] == pytest.approx(0.8, abs=0.05)
    assert down["head_pitch"] > 20 and down["trunk_flexion"] > 8


def test_each_emotion_moves_its_cues_the_way_gait_facts_says(shipped: Corpus, cues: np.ndarray) -> None:
    table = cue_table(shipped, cues)
    wrong = [(basic, cue, round(table.delta(basic, cue), 3))
             for basic in BASIC_EMOTIONS for cue in CUES if table.agrees(basic, cue) is False]
    assert not wrong, wrong
    asserted = sum(1 for b in BASIC_EMOTIONS for c in CUES if EXPECTED_DIRECTIONS[b][c] != 0)
    assert asserted >= 22


def test_directions_also_hold_against_the_neutral_walk(shipped: Corpus, cues: np.ndarray) -> None:
    table = cue_table(shipped, cues)
    for basic in BASIC_EMOTIONS:
        for cue in CUES:
            expected = EXPECTED_DIRECTIONS[basic][cue]
            if expected:
                assert np.sign(table.means[basic][cue] - table.neutral[cue]) == expected, (basic, cue)


def test_cue_table_in_docs_is_current(shipped: Corpus, cues: np.ndarray) -> None:
    docs = Path(__file__).resolve().parents[2] / "docs" / "corpus.md"
    assert format_cue_table(cue_table(shipped, cues)) in docs.read_text(encoding="utf-8"), (
        "docs/corpus.md §4 cue table is stale: paste the output of `actorsh corpus info --cues --markdown`")
