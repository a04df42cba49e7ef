"""The arms: swing against the legs, an elbow that never straightens, a walker's asymmetry."""

from __future__ import annotations

import numpy as np

from actorsh.motion import arms, gait, pelvis, skeleton, trunk
from tests.motion.helpers import inputs

DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def test_arms_swing_against_the_legs() -> None:
    motion = gait.generate(cycles=2, fps=60)
    angles = motion.dof_angles()
    left_hip, left_shoulder = angles[:, DOF["LeftUpLeg.X"]], angles[:, DOF["LeftArm.Y"]]
    assert np.corrcoef(left_hip, left_shoulder)[0, 1] < -0.7
    right_shoulder = angles[:, DOF["RightArm.Y"]]
    assert np.corrcoef(left_hip, right_shoulder)[0, 1] > 0.7


def test_the_elbow_never_straightens() -> None:
    motion = gait.generate({"elbow_flexion": 10.0, "forearm_swing": 2.5, "speed": 2.0}, cycles=2, fps=60)
    angles = motion.dof_angles()
    for side in ("Left", "Right"):
        assert angles[:, DOF[f"{side}ForeArm.Y"]].min() >= 4.0


def test_arms_write_eight_joints_and_follow_the_walker_s_asymmetry() -> None:
    setup = inputs()
    ones = np.ones_like(setup.phase)
    pose = pelvis.pelvis_angles(setup.values, setup.timing, setup.phase, ones)
    motion = trunk.trunk_motion(setup.values, setup.timing, setup.phase, pose)
    channels = arms.arm_channels(setup.values, setup.timing, setup.phase, motion, ones, setup.drifts)
    joints = ("Shoulder", "Arm", "ForeArm", "Hand")
    assert sorted(channels) == sorted(f"{side}{joint}" for side in ("Left", "Right") for joint in joints)
    assert all(value.shape == (setup.phase.shape[0], 3) for value in channels.values())
    y = skeleton.CHANNEL_AXES.index("Y")
    even = np.ptp(channels["LeftArm"][:, y]) / np.ptp(channels["RightArm"][:, y])
    skewed = arms.arm_channels(setup.values, setup.timing, setup.phase, motion, ones, setup.drifts, arm_ratio=1.08)
    ratio = np.ptp(skewed["LeftArm"][:, y]) / np.ptp(skewed["RightArm"][:, y])
    assert abs(even - 1.0) < 0.02 and ratio > even * 1.1  # left swings more, right less


def test_real_walks_arm_asymmetry_and_timing_vary_from_seed_to_seed() -> None:
    ratios = []
    for seed in range(6):
        motion = gait.generate(cycles=4, fps=60, seed=seed)
        angles = motion.dof_angles()
        ratios.append(np.ptp(angles[:, DOF["LeftArm.Y"]]) / np.ptp(angles[:, DOF["RightArm.Y"]]))
    assert np.ptp(ratios) > 0.05 and all(0.8 < r < 1.25 for r in ratios)
