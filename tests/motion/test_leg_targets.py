"""Leg targets: footprints, stance roll-over pivots, the stance knee curve, who sets the height."""

from __future__ import annotations

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL, foot_rotation
from actorsh.motion.leg_targets import CARRY_UNTIL, CONTACT_KNEE, LegTargets, leg_targets, stance_knee, swing_shape
from tests.motion.helpers import Inputs, inputs


def _targets(setup: Inputs) -> LegTargets:
    return leg_targets(setup.values, setup.timing, setup.timeline, setup.variation, setup.phase)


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
    inner = targets.inner(10, 30)
    assert inner.stance.shape == (40,) and np.array_equal(inner.ankle[20:], targets.ankle[frames + 10 : frames + 30])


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
    # Heel rocker → flat → forefoot, in that order; the toes bend only on the forefoot,
    # and the toe rocker comes last, its progress rising to 1 at toe-off.
    assert np.all(np.diff(np.select([heel_rocker, flat], [0, 1], 2)) >= 0)
    assert np.all(targets.toe_extension[rows][~forefoot] == 0.0) and np.all(targets.toe_extension[rows][forefoot] >= 0.0)
    rocker = targets.rocker[rows]
    assert np.all(np.diff(rocker) >= 0.0) and 0.85 < rocker[-1] <= 1.0 and rocker[0] == 0.0
    tip = targets.ball_point[rows] + np.einsum("fij,j->fi", foot_rotation(targets.yaw[rows], 0.0 * pitch), skeleton.TOE_OFFSET)
    assert np.allclose(targets.toe_tip[rows], tip) and np.allclose(tip[:, 1], 0.0)


def test_stance_knee_curve_is_natural_and_follows_crouch_heaviness_and_speed() -> None:
    base = inputs()
    q = np.linspace(0.0, 1.0, 101)
    knee = stance_knee(base.values, base.timing, q)
    assert np.isclose(knee[0], CONTACT_KNEE)
    assert 0.1 < q[np.argmax(knee[:60])] < 0.3  # loading response peak at ≈ 12 % of the cycle
    assert 12.0 < knee[:60].max() - knee[0] < 20.0
    assert knee[-1] > 30.0 and np.all(np.diff(knee[70:]) > 0.0)  # still flexing at toe-off
    crouched = stance_knee(inputs({"knee_crouch": 12.0}).values, base.timing, q)
    assert np.allclose(crouched - knee, 12.0)
    heavy = stance_knee(inputs({"heaviness": 1.0}).values, base.timing, q)
    assert heavy[:60].max() > knee[:60].max() + 5.0
    slow = inputs({"speed": 0.6})
    assert stance_knee(slow.values, slow.timing, q)[:60].max() < knee[:60].max() - 5.0  # Schwartz 2008
    targets = _targets(base)
    assert np.all(np.isnan(targets.knee_target[~targets.stance]))


def test_legs_set_the_height_from_contact_to_mid_stance_only() -> None:
    setup = inputs()
    targets = _targets(setup)
    assert np.array_equal(targets.proposes, targets.stance & (targets.leg_phase < CARRY_UNTIL))
    both = targets.proposes.reshape(2, -1)
    assert not np.any(both[0] & both[1])  # one leg at a time: the other is swinging or in late stance


def test_swing_shape_grows_with_speed_and_foot_lift() -> None:
    setup = inputs()
    peak, retraction = swing_shape(setup.values, setup.timing)
    assert 60.0 < peak < 72.0 and 0.0 <= retraction <= 3.0  # CGM2.3 65 ± 4.7°, Bandai Namco 72°
    slow = inputs({"speed": 0.5})
    high = inputs({"foot_lift": 2.0})
    assert swing_shape(slow.values, slow.timing)[0] < peak - 8.0
    assert swing_shape(high.values, high.timing)[0] > peak + 20.0
