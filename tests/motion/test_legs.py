"""The legs: planted stance foot, natural knee, smooth foot pitch, swing clearance."""

from __future__ import annotations

import numpy as np

from actorsh.motion import gait, legs, skeleton
from actorsh.motion import gait_analysis as ga
from actorsh.motion.fourier import KNEE_FLEXION
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL
from tests.motion.helpers import positions

J = skeleton.JOINT_INDEX
DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def test_stance_ball_does_not_move_while_the_foot_is_flat_or_rolling_over_it() -> None:
    motion = gait.generate(cycles=2, fps=120)
    ball = positions(motion)[:, J["LeftToeBase"]]
    low = ball[:, 1] < 2.55  # the ToeBase joint sits 2.5 cm up when it carries weight
    runs = np.split(np.flatnonzero(low), np.flatnonzero(np.diff(np.flatnonzero(low)) > 1) + 1)
    assert len(runs) >= 2
    for run in runs:
        if run.size > 5:
            drift = np.ptp(ball[run][:, [0, 2]], axis=0).max()
            assert drift < 0.05  # cm


def test_knee_never_locks_and_follows_the_normative_shape() -> None:
    motion = gait.generate(cycles=1, fps=100)
    knee = motion.dof_angles()[:, DOF["LeftLeg.X"]]
    assert knee.min() >= 2.4  # never near the IK's 1° limit
    assert 55.0 < knee.max() < 75.0  # swing peak ≈60–65°
    normative = KNEE_FLEXION(motion.phase % 1.0)
    assert np.corrcoef(knee, normative)[0, 1] > 0.93
    assert np.sqrt(np.mean((knee - normative) ** 2)) < 7.0


def test_swing_pitch_leaves_from_the_stance_pose_and_lands_at_the_strike_pitch() -> None:
    motion = gait.generate(cycles=2, fps=240)
    world = quality_rotations(motion)
    foot = world[:, J["LeftFoot"]]
    pitch = np.rad2deg(np.arctan2(foot[:, 1, 2], foot[:, 2, 2]))  # toe up +
    step = np.abs(np.diff(pitch)).max()
    assert step < 3.0  # no jump anywhere, toe-off and heel strike included (240 fps)
    strike = np.flatnonzero(np.diff(motion.stance[:, 0].astype(int)) == 1) + 1
    assert strike.size >= 1 and np.all(pitch[strike] > 5.0)  # toe up at heel strike


def quality_rotations(motion: gait.Motion) -> np.ndarray:
    from actorsh.motion.quality import world_positions

    return world_positions(motion.euler, motion.root_positions)[1]


def test_clearance_lifts_a_dragging_swing_foot_and_leaves_a_high_one_alone() -> None:
    frames = 120
    rows = 2 * frames
    forward = np.linspace(0.0, 150.0, frames)  # 1.5 m in a second at 120 fps
    ankle = np.column_stack([np.zeros(rows), np.full(rows, 3.0), np.tile(forward, 2)])
    rotation = np.broadcast_to(np.eye(3), (rows, 3, 3))
    toe, in_stance, swing = np.zeros(rows), np.zeros(rows, dtype=bool), np.full(rows, 0.5)
    raised = ankle + legs.clearance_lift(ankle, rotation, toe, in_stance, swing, 120.0)[:, None] * [0.0, 1.0, 0.0]
    heel = raised + ANKLE_TO_HEEL
    ball = raised + ANKLE_TO_BALL
    assert heel[:, 1].min() >= 0.5 and ball[:, 1].min() >= legs.BALL_CLEARANCE
    high = ankle + [0.0, 30.0, 0.0]
    assert not np.any(legs.clearance_lift(high, rotation, toe, in_stance, swing, 120.0))
    assert not np.any(legs.clearance_lift(ankle, rotation, toe, ~in_stance, swing, 120.0))  # stance is never lifted


def test_high_steps_write_the_knee_as_one_hinge_angle() -> None:
    """A march (foot_lift 2) bends the swing knee past 90°: its channel is that flexion about X,
    with no twist, and no unwrap turns (the old conversion wrote Z and Y at ±180°, up to 1440°)."""
    motion = gait.generate({"foot_lift": 2.0, "speed": 1.3}, cycles=2, fps=60.0, seed=1)
    knee = motion.euler[:, skeleton.JOINT_INDEX["LeftLeg"]]
    assert knee[:, 1].max() > 90.0
    assert np.abs(knee[:, [0, 2]]).max() < 1.0
    walk = ga.from_motion(motion)
    np.testing.assert_allclose(knee[:, 1], ga.knee_flexion(walk, "Left"), atol=0.5)
