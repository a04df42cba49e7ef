"""The arms: swing against the legs, an elbow that never straightens, one random draw."""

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


def test_arms_write_eight_joints_and_draw_one_random_number() -> None:
    setup = inputs()
    ones = np.ones_like(setup.phase)
    pose = pelvis.pelvis_angles(setup.values, setup.timing, setup.phase, ones)
    motion = trunk.trunk_motion(setup.values, setup.timing, setup.phase, pose)
    rng, reference = np.random.default_rng(5), np.random.default_rng(5)
    channels = arms.arm_channels(setup.values, setup.timing, setup.phase, motion, ones, rng)
    joints = ("Shoulder", "Arm", "ForeArm", "Hand")
    assert sorted(channels) == sorted(f"{side}{joint}" for side in ("Left", "Right") for joint in joints)
    assert all(value.shape == (setup.phase.shape[0], 3) for value in channels.values())
    reference.uniform()
    assert rng.uniform() == reference.uniform()  # the composer's later draws depend on this
