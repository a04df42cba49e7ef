"""Position-only gait analysis: angles from segments, Zeni events, cycles — and what it reports
about the default walk (the issue's measured goals, on positions as a user's tool sees them)."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.bvh import parse_bvh, format_bvh
from actorsh.motion import gait, gait_measures, skeleton
from actorsh.motion import gait_analysis as ga
from actorsh.motion.export import motion_to_document

DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


@pytest.fixture(scope="module")
def default_walk() -> tuple[gait.Motion, ga.WalkPositions]:
    motion = gait.generate(cycles=8, fps=60, seed=0)
    return motion, ga.from_motion(motion)


def test_segment_angles_agree_with_the_skeleton_s_joint_angles(default_walk) -> None:
    motion, walk = default_walk
    angles = motion.dof_angles()
    knee = ga.knee_flexion(walk, "Left")
    assert np.abs(knee - angles[:, DOF["LeftLeg.X"]]).max() < 1.0  # a hinge: same angle
    elbow = ga.elbow_flexion(walk, "Right")
    assert np.abs(elbow - angles[:, DOF["RightForeArm.Y"]]).max() < 1.0
    ankle = ga.ankle_dorsiflexion(walk, "Left")
    assert np.corrcoef(ankle, angles[:, DOF["LeftFoot.X"]])[0, 1] > 0.99


def test_reading_the_written_file_gives_the_same_positions(default_walk) -> None:
    motion, walk = default_walk
    again = ga.from_document(parse_bvh(format_bvh(motion_to_document(motion))))
    for name in ("Hips", "LeftFoot", "RightToeBase", "HeadTop"):
        assert np.abs(again.joints[name] - walk.joints[name]).max() < 1e-3


def test_zeni_events_find_every_heel_strike_within_two_frames(default_walk) -> None:
    motion, walk = default_walk
    events = ga.gait_events(walk, "Left")
    true = np.flatnonzero(np.diff(motion.stance[:, 0].astype(int)) == 1) + 1
    assert events.strikes.size >= 6
    for strike in events.strikes:
        assert np.min(np.abs(true - strike)) <= 2
    assert 0.55 < ga.toe_off_fraction(events) < 0.65


def test_default_walk_meets_the_swing_and_contact_goals(default_walk) -> None:
    _, walk = default_walk
    legs = gait_measures.leg_measures(walk)
    assert 3.0 <= legs["knee_at_strike"] <= 7.0
    assert legs["knee_near_extreme_pct"] <= 2.0
    assert legs["knee_speed_peak"] <= 550.0
    assert legs["loading_flexion"] >= 8.0
    assert legs["thigh_retraction"] <= 5.0
    assert legs["second_ankle_bump"] < 0.5
    assert legs["dorsiflexion_peak"] < 21.0


def test_cues_of_the_default_walk_are_its_parameters(default_walk) -> None:
    motion, walk = default_walk
    cues = gait_measures.cue_measures(walk)
    assert cues["speed"] == pytest.approx(1.35, abs=0.03)
    assert cues["cadence"] == pytest.approx(motion.timing.cadence, rel=0.03)
    assert cues["stride"] == pytest.approx(motion.timing.stride_length, rel=0.03)
    assert 2.5 < cues["bounce"] < 6.0
