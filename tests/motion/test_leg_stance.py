"""The stance heel rise: closed-form reach, the ankle's range, the toe rocker, planted pivots."""

from __future__ import annotations

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from actorsh.motion import gait, leg_stance, skeleton
from actorsh.motion import gait_analysis as ga
from actorsh.motion.leg_ik import leg_length
from actorsh.motion.leg_swing import knee_from_length
from actorsh.motion.leg_stance import (
    DORSIFLEXION_COMFORT,
    ankle_about_ball,
    heel_for_dorsiflexion,
    heel_for_knee_and_ankle,
    heel_for_reach,
    stance_dorsiflexion,
)
from tests.motion.helpers import positions

J = skeleton.JOINT_INDEX
FORWARD = np.array([[0.0, 0.0, 1.0]])


@settings(max_examples=60, deadline=None)
@given(st.floats(-40.0, 10.0), st.floats(70.0, 88.0), st.floats(-12.0, 12.0), st.floats(10.0, 60.0))
def test_heel_for_reach_puts_the_ankle_at_the_knee_s_leg_length(behind: float, up: float, side: float, knee: float) -> None:
    ball = np.array([[0.0, 2.5, 0.0]])
    hip = ball + np.array([[side, up, -behind]])
    heel_up = heel_for_reach(hip, ball, FORWARD, np.array([knee]))
    ankle = ankle_about_ball(ball, FORWARD, heel_up)
    # The ankle stays on its circle about the ball whatever the pitch ...
    lever = np.linalg.norm(leg_stance.BALL_TO_ANKLE)
    assert np.isclose(np.linalg.norm(ankle - ball), lever)
    # ... and, where that circle meets the sphere of the leg's length, lies on both.
    offset = (hip - ball)[0]
    rho = np.hypot(offset[2], offset[1])
    wanted = leg_length(np.array([knee]))[0]
    cosine = (offset @ offset + lever**2 - wanted**2) / (2.0 * lever * rho)
    assume(abs(cosine) < 0.999)
    assert abs(np.linalg.norm(hip - ankle) - wanted) < 1e-6


def test_dorsiflexion_limit_raises_only_an_over_bent_ankle() -> None:
    ball = np.array([[0.0, 2.5, 0.0], [0.0, 2.5, 0.0]])
    forward = np.repeat(FORWARD, 2, axis=0)
    flat = np.zeros(2)
    ankle = ankle_about_ball(ball, forward, flat)
    # Hip straight above (no lean) and far ahead with a bent knee (lean ≈ 40°).
    hip = ankle + np.array([[0.0, 84.0, 0.0], [0.0, 62.0, 45.0]])
    lean = stance_dorsiflexion(hip, ankle, forward, flat)
    assert lean[0] < 10.0 < DORSIFLEXION_COMFORT + 5.0 < lean[1]
    raised = heel_for_dorsiflexion(hip, ball, forward, flat)
    assert raised[0] == 0.0 and raised[1] > 10.0
    after = stance_dorsiflexion(hip, ankle_about_ball(ball, forward, raised), forward, raised)
    assert after[1] < DORSIFLEXION_COMFORT + 2.0


def _stance_runs(mask: np.ndarray) -> list[np.ndarray]:
    frames = np.flatnonzero(mask)
    return [run for run in np.split(frames, np.flatnonzero(np.diff(frames) > 1) + 1) if run.size > 3]


def test_planted_pivots_do_not_move_through_stance() -> None:
    """Ball fixed while it carries weight; in the toe rocker the toe tips stay put."""
    motion = gait.generate({"speed": 1.5}, cycles=2, fps=120)
    world = positions(motion)
    rotations = gait_rotations(motion)
    ball = world[:, J["LeftToeBase"]]
    tip = ball + np.einsum("fij,j->fi", rotations[:, J["LeftToeBase"]], skeleton.TOE_OFFSET)
    for run in _stance_runs(motion.stance[:, 0]):
        on_ball = run[ball[run, 1] < 2.5 + 1e-6]
        if on_ball.size > 3:
            assert np.ptp(ball[on_ball][:, [0, 2]], axis=0).max() < 0.05
        rolling = run[run.size // 2 :][ball[run[run.size // 2 :], 1] > 2.6]
        assert rolling.size >= 3  # the toe rocker at the end of stance
        assert np.ptp(tip[rolling], axis=0).max() < 0.05 and np.allclose(tip[rolling, 1], 0.0, atol=0.05)


def gait_rotations(motion: gait.Motion) -> np.ndarray:
    from actorsh.motion.quality import world_positions

    return world_positions(motion.euler, motion.root_positions)[1]


def test_the_ball_leaves_the_floor_slowly_and_high_enough() -> None:
    for speed in (0.6, 1.35, 2.0):
        motion = gait.generate({"speed": speed}, cycles=2, fps=120)
        ball = positions(motion)[:, J["LeftToeBase"]]
        velocity = np.linalg.norm(np.diff(ball[:, [0, 2]], axis=0), axis=1) * motion.fps / 100.0
        low = (ball[:-1, 1] < 5.0) & (ball[1:, 1] < 5.0)
        assert velocity[low].max() < 0.5, speed  # never skates by the quality measure's definition


@settings(max_examples=40, deadline=None)
@given(st.floats(5.0, 30.0), st.floats(3.0, 40.0), st.floats(8.0, 40.0), st.floats(-15.0, 15.0))
def test_late_stance_heel_is_where_knee_and_ankle_miss_their_curves_least(
    ahead: float, flat_knee: float, knee_goal: float, ankle_goal: float
) -> None:
    """The heel-up pitch minimises the knee's and the ankle's misses, each in units of its
    spread: no pitch on a fine grid does noticeably better. The hip is ``ahead`` cm in front
    of the ball, as high as puts the knee at ``flat_knee`` with the foot flat."""
    ball = np.array([[0.0, 2.5, 0.0]])
    flat = ankle_about_ball(ball, FORWARD, np.zeros(1))
    along = ahead - (flat - ball)[0, 2]
    height = np.sqrt(leg_length(np.array([flat_knee]))[0] ** 2 - along**2)
    hip = flat + np.array([[0.0, height, along]])
    knee_only = heel_for_reach(hip, ball, FORWARD, np.array([knee_goal]))
    heel_up = heel_for_knee_and_ankle(hip, ball, FORWARD, np.array([knee_goal]), np.array([ankle_goal]),
                                      np.clip(knee_only, 0.0, leg_stance.MAX_HEEL_UP))

    def cost(pitch: np.ndarray) -> np.ndarray:
        rows = pitch.size
        ankle = ankle_about_ball(np.repeat(ball, rows, 0), np.repeat(FORWARD, rows, 0), pitch)
        knee = knee_from_length(np.linalg.norm(hip - ankle, axis=1))
        dorsi = stance_dorsiflexion(np.repeat(hip, rows, 0), ankle, np.repeat(FORWARD, rows, 0), pitch)
        return ((knee - knee_goal) / leg_stance.KNEE_SD) ** 2 + ((dorsi - ankle_goal) / leg_stance.ANKLE_SD) ** 2

    grid = np.linspace(0.0, leg_stance.MAX_HEEL_UP, 751)
    best = cost(grid).min()
    assert cost(heel_up)[0] <= 1.02 * best + 0.05


def test_default_walk_pushes_off_with_the_ankle() -> None:
    """The ankle plantar-flexes through push-off (CGM2.3: +13° at 45 % → −13° at 62 %) rather
    than staying dorsiflexed until the foot leaves: the late-stance heel follows the ankle's
    normative curve as well as the knee's."""
    motion = gait.generate(cycles=3, fps=120)
    walk = ga.from_motion(motion)
    ankle = ga.mean_cycle(ga.ankle_dorsiflexion(walk, "Left"), ga.gait_events(walk, "Left"))
    assert ankle[:28].max() - ankle[28:36].min() > 15.0  # peak dorsiflexion to push-off (to 70 %)
    assert ankle[29:35].min() < -3.0
