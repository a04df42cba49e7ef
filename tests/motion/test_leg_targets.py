"""Leg targets: footprints, stance roll-over pivots, swing path ends, stance knee curve."""

from __future__ import annotations

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL, foot_rotation
from actorsh.motion.leg_targets import LegTargets, leg_targets
from tests.motion.helpers import Inputs, inputs


def _targets(setup: Inputs) -> LegTargets:
    return leg_targets(setup.values, setup.timing, setup.timeline, setup.noise)


def _first_left_stance(setup: Inputs) -> np.ndarray:
    """Rows of the left leg's first stance phase (it starts at φ = 0)."""
    return np.flatnonzero(setup.phase < setup.timing.stance)


def test_rows_are_both_legs_stacked_with_the_right_half_a_cycle_later() -> None:
    setup = inputs()
    targets = _targets(setup)
    frames = setup.phase.shape[0]
    assert targets.ankle.shape == (2 * frames, 3) and targets.knee_target.shape == (2 * frames,)
    left, right = targets.stance[:frames], targets.stance[frames:]
    assert left[0] and np.array_equal(np.roll(left, frames // 4), right)  # 2 cycles: half a cycle = F/4


def test_footprints_lie_step_width_apart_with_toes_out() -> None:
    setup = inputs({"step_width": 14.0})
    targets = _targets(setup)
    frames = setup.phase.shape[0]
    flat = targets.stance & (targets.stance_pitch == 0.0)
    left, right = flat[:frames], flat[frames:]
    assert np.allclose(targets.ankle[:frames][left, 0], 7.0) and np.allclose(targets.ankle[frames:][right, 0], -7.0)
    assert np.allclose(targets.ankle[flat, 1], skeleton.ANKLE_HEIGHT)
    assert np.allclose(targets.yaw[:frames], 7.0) and np.allclose(targets.yaw[frames:], -7.0)


def test_each_stance_rocker_keeps_its_pivot_fixed() -> None:
    setup = inputs({"speed": 1.6})
    targets = _targets(setup)
    rows = _first_left_stance(setup)
    pitch = targets.stance_pitch[rows]
    rotation = foot_rotation(targets.yaw[rows], pitch)
    ankle = targets.ankle[rows]
    heel = ankle + np.einsum("fij,j->fi", rotation, ANKLE_TO_HEEL)
    ball = ankle + np.einsum("fij,j->fi", rotation, ANKLE_TO_BALL)
    heel_rocker, flat, forefoot = pitch > 0.0, pitch == 0.0, pitch < 0.0
    assert heel_rocker.sum() > 3 and flat.sum() > 3 and forefoot.sum() > 3
    assert np.ptp(heel[heel_rocker], axis=0).max() < 1e-9
    assert np.ptp(ankle[flat], axis=0).max() < 1e-9
    assert np.ptp(ball[forefoot], axis=0).max() < 1e-9
    assert np.allclose(ball[forefoot], targets.ball_point[rows][forefoot])
    # Heel rocker → flat → forefoot, in that order; the toes bend only on the forefoot.
    assert np.all(np.diff(np.select([heel_rocker, flat], [0, 1], 2)) >= 0)
    assert np.all(targets.toe_extension[rows][~forefoot] == 0.0) and np.all(targets.toe_extension[rows][forefoot] >= 0.0)


def test_swing_leaves_from_toe_off_and_arrives_at_heel_strike_lifted_between() -> None:
    setup = inputs(frames_per_cycle=400)
    targets = _targets(setup)
    frames = setup.phase.shape[0]
    left = slice(0, frames)
    swing = np.flatnonzero(~targets.stance[left] & (setup.phase < 1.0))
    ankle = targets.ankle[left]
    before, first, last, after = swing[0] - 1, swing[0], swing[-1], swing[-1] + 1
    step = np.linalg.norm(np.diff(ankle, axis=0), axis=1).mean()
    assert np.linalg.norm(ankle[first] - ankle[before]) < 2.0 * step
    assert np.linalg.norm(ankle[after] - ankle[last]) < 2.0 * step
    assert ankle[swing, 1].max() > ankle[[before, after], 1].max() + 2.0
    toe_off, strike = targets.boundary_pitch
    assert toe_off < 0.0 < strike
    assert np.isclose(targets.stance_pitch[after], strike)


def test_stance_knee_target_follows_crouch_and_loading() -> None:
    base = _targets(inputs())
    crouched = _targets(inputs({"knee_crouch": 12.0}))
    heavy = _targets(inputs({"heaviness": 1.0}))
    stance = base.stance
    assert np.allclose(crouched.knee_target[stance] - base.knee_target[stance], 12.0)
    assert np.all(base.knee_target[~stance] == 1.5)
    assert heavy.knee_target[stance].max() > base.knee_target[stance].max() + 5.0
    assert base.knee_target[stance].min() >= 3.0
