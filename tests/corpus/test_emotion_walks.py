"""Each basic emotion's walks carry the literature's cues (gait-facts.md §3), measured on positions.

The issue's list: anger fast, high cadence, forward lean, bent elbows, heavy footfalls; joy
bouncy, upright, loose large swing; sadness slow, head down 15–25°, small passive arm swing
(10–20 cm); fear short quick steps, hunched, arms close, hesitant. Every number here is
measured from joint positions of walks generated from the shipped lexicon's prototypes.
"""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.corpus.lexicon import load_lexicon
from actorsh.motion import gait, gait_measures
from actorsh.motion import gait_analysis as ga


def _cues(params: dict[str, float]) -> dict[str, float]:
    return gait_measures.cue_measures(ga.from_motion(gait.generate(params, cycles=4, fps=60, seed=0)))


@pytest.fixture(scope="module")
def cues() -> dict[str, dict[str, float]]:
    lexicon = load_lexicon()
    words = {"neutral": None, "joy": "うきうき", "sad": "とぼとぼ", "angry": "ぷんぷん", "fear": "おどおど",
             "sad2": "しょんぼり", "sad3": "悲しい", "angry2": "ずかずか"}
    return {name: _cues(lexicon.word(word).params(1.0) if word else {}) for name, word in words.items()}


def test_anger_is_not_joy(cues) -> None:
    joy, angry = cues["joy"], cues["angry"]
    assert angry["cadence"] > joy["cadence"] + 8.0  # the highest cadence (Halovic & Kroos 2018)
    assert angry["trunk_lean"] > joy["trunk_lean"] + 5.0  # forward lean vs upright
    assert angry["elbow_flexion"] > joy["elbow_flexion"] + 15.0  # bent, tense elbows
    assert angry["head_pitch"] > joy["head_pitch"] + 8.0  # level vs up
    assert angry["speed"] > cues["neutral"]["speed"] * 1.15


def test_joy_is_bouncy_upright_with_a_large_swing(cues) -> None:
    joy, neutral = cues["joy"], cues["neutral"]
    assert joy["bounce"] > 1.5 * neutral["bounce"]
    assert joy["trunk_lean"] < neutral["trunk_lean"] - 1.5 and joy["head_pitch"] < neutral["head_pitch"]
    assert joy["arm_swing_cm"] > 1.4 * neutral["arm_swing_cm"]


@pytest.mark.parametrize("name", ["sad", "sad2", "sad3"])
def test_sadness_is_slow_head_down_with_a_small_arm_swing(cues, name: str) -> None:
    sad, neutral = cues[name], cues["neutral"]
    assert sad["speed"] < 0.7 * neutral["speed"]
    assert 15.0 <= sad["head_pitch"] - neutral["head_pitch"] <= 25.0
    assert 10.0 <= sad["arm_swing_cm"] <= 20.0


def test_fear_takes_short_quick_steps_with_drawn_in_arms(cues) -> None:
    fear, neutral = cues["fear"], cues["neutral"]
    assert fear["stride"] < 0.8 * neutral["stride"]
    assert fear["cadence"] >= neutral["cadence"]
    assert fear["elbow_flexion"] > neutral["elbow_flexion"] + 15.0
    assert fear["arm_swing_cm"] < 0.6 * neutral["arm_swing_cm"]


def test_heavy_footfalls_are_felt_in_anger(cues) -> None:
    assert cues["angry"]["impact"] > 1.8 * cues["neutral"]["impact"]
    assert cues["angry2"]["impact"] > cues["joy"]["impact"]


def test_words_of_one_emotion_differ_beyond_head_turns() -> None:
    lexicon = load_lexicon()
    for words in (("おどおど", "びくびく", "こわごわ"), ("とぼとぼ", "しょんぼり", "悲しい")):
        rows = [np.array(list(_cues(lexicon.word(w).params(1.0)).values())) for w in words]
        for i in range(len(rows)):
            for j in range(i + 1, len(rows)):
                relative = np.abs(rows[i] - rows[j]) / (np.abs(rows[i]) + np.abs(rows[j]) + 1e-9)
                assert relative.max() > 0.08, (words[i], words[j])
