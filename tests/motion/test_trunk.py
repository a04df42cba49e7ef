"""The trunk: counter-rotation against the pelvis, an upright chest, heel-strike jolts."""

from __future__ import annotations

import numpy as np

from actorsh.motion import gait, pelvis, skeleton, trunk
from tests.motion.helpers import inputs

DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def test_thorax_counter_rotates_against_the_pelvis() -> None:
    motion = gait.generate(cycles=2, fps=60)
    angles = motion.dof_angles()
    hips, spine = angles[:, DOF["Hips.Y"]], angles[:, DOF["Spine.Y"]] + angles[:, DOF["Chest.Y"]]
    assert np.corrcoef(hips, spine)[0, 1] < -0.8


def test_heavy_footfalls_jolt_the_body_at_heel_strike() -> None:
    def jolt(heaviness: float) -> float:
        motion = gait.generate({"heaviness": heaviness}, cycles=2, fps=120)
        pitch = motion.dof_angles()[:, DOF["Chest.X"]]
        return float(np.abs(np.diff(pitch, n=2)).max())

    assert jolt(1.0) > 1.5 * jolt(0.0)


def test_chest_pitch_is_the_lean_plus_the_bob_whatever_the_pelvis_tilt() -> None:
    setup = inputs({"trunk_lean": 8.0, "heaviness": 0.9})
    pose = pelvis.pelvis_angles(setup.values, setup.timing, setup.phase, np.ones_like(setup.phase))
    motion = trunk.trunk_motion(setup.values, setup.timing, setup.phase, pose)
    x = skeleton.CHANNEL_AXES.index("X")
    world_pitch = pose.tilt + motion.channels["Spine"][:, x] + motion.channels["Chest"][:, x]
    assert np.allclose(world_pitch, 8.0 + motion.bob)
    assert motion.thorax_yaw.shape == motion.bob.shape == setup.phase.shape
