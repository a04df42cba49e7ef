"""The legs: planted stance foot, natural knee, early heel rise, swing clearance."""

from __future__ import annotations

import numpy as np

from actorsh.motion import gait, legs, skeleton
from actorsh.motion.fourier import KNEE_FLEXION
from actorsh.motion.kinematics import axis_rotation
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL, foot_rotation
from actorsh.motion.leg_targets import leg_targets
from tests.motion.helpers import inputs, positions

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
    assert knee.min() >= 0.9
    assert 50.0 < knee.max() < 80.0  # swing peak ≈60–65°
    normative = KNEE_FLEXION(motion.phase % 1.0)
    assert np.corrcoef(knee, normative)[0, 1] > 0.85
    assert np.sqrt(np.mean((knee - normative) ** 2)) < 12.0


def _shank(pitch_deg: float, rows: int) -> np.ndarray:
    """Shank rotations whose foot-forward axis (local Z) is pitched by ``pitch_deg`` (toe up +)."""
    return np.broadcast_to(axis_rotation("X", np.deg2rad(-pitch_deg)), (rows, 3, 3))


def test_heel_rises_about_the_planted_ball_only_when_the_ankle_would_over_dorsiflex() -> None:
    setup = inputs()
    targets = leg_targets(setup.values, setup.timing, setup.timeline, setup.noise)
    rows = targets.ankle.shape[0]
    assert legs.limit_dorsiflexion(targets, _shank(0.0, rows)) is targets  # upright shank: nothing to do
    leaning = legs.limit_dorsiflexion(targets, _shank(-50.0, rows))  # shank 50° forward of vertical
    lifted = leaning.stance_pitch < targets.stance_pitch
    assert lifted.any() and np.all(targets.stance[lifted] & targets.after_heel_rocker[lifted])
    dorsiflexion = leaning.stance_pitch[lifted] + 50.0  # foot pitch − shank pitch
    assert np.all(dorsiflexion <= legs.DORSIFLEXION_COMFORT + 1e-9)
    ball = leaning.ankle + np.einsum("fij,j->fi", foot_rotation(leaning.yaw, leaning.stance_pitch), ANKLE_TO_BALL)
    assert np.allclose(ball[lifted], targets.ball_point[lifted])
    excess = targets.stance_pitch - leaning.stance_pitch
    assert np.allclose(leaning.toe_extension - targets.toe_extension, excess)
    assert np.array_equal(leaning.ankle[~lifted], targets.ankle[~lifted])


def test_swing_pitch_meets_the_stance_poses_at_toe_off_and_heel_strike() -> None:
    setup = inputs(frames_per_cycle=600)
    targets = leg_targets(setup.values, setup.timing, setup.timeline, setup.noise)
    pitch = legs.foot_pitch(targets, _shank(-20.0, targets.ankle.shape[0]))
    stance = targets.stance
    assert np.array_equal(pitch[stance], targets.stance_pitch[stance])
    toe_off, strike = targets.boundary_pitch
    swing = targets.swing
    assert np.allclose(pitch[~stance & (swing < 0.002)], toe_off, atol=0.05)
    assert np.allclose(pitch[~stance & (swing > 0.998)], strike, atol=0.05)


def test_clearance_lifts_a_dragging_swing_foot_and_leaves_a_high_one_alone() -> None:
    frames = 120
    rows = 2 * frames
    forward = np.linspace(0.0, 150.0, frames)  # 1.5 m in a second at 120 fps
    ankle = np.column_stack([np.zeros(rows), np.full(rows, 3.0), np.tile(forward, 2)])
    rotation = np.broadcast_to(np.eye(3), (rows, 3, 3))
    toe, in_stance, swing = np.zeros(rows), np.zeros(rows, dtype=bool), np.full(rows, 0.5)
    raised = legs.ensure_clearance(ankle, rotation, toe, in_stance, swing, 120.0)
    heel = raised + ANKLE_TO_HEEL
    ball = raised + ANKLE_TO_BALL
    assert heel[:, 1].min() >= 0.5 and ball[:, 1].min() >= legs.BALL_CLEARANCE
    high = ankle + [0.0, 30.0, 0.0]
    assert legs.ensure_clearance(high, rotation, toe, in_stance, swing, 120.0) is high
    assert legs.ensure_clearance(ankle, rotation, toe, ~in_stance, swing, 120.0) is ankle  # stance is never lifted
