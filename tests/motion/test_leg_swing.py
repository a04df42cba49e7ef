"""The swing leg, planned in joint space between two stance poses."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.motion import gait, skeleton
from actorsh.motion.leg_ik import leg_length
from actorsh.motion.leg_swing import KNEE_FLOOR, KNEE_PEAK_AT, hip_angle, knee_from_length, swing_ankles

DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def test_knee_from_length_inverts_leg_length() -> None:
    knee = np.linspace(1.0, 120.0, 60)
    assert np.allclose(knee_from_length(leg_length(knee)), knee)
    assert np.all(hip_angle(knee) >= 0.0) and hip_angle(np.array([1.0]))[0] < 0.02


def _two_stances(frames: int = 40) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One leg: stance for 10 frames, swing, stance again; a hip walking forward."""
    n = frames
    stance = np.zeros(2 * n, dtype=bool)
    stance[:10] = stance[30:n] = True
    stance[n:] = True  # the other leg stands still: nothing to plan
    hip = np.zeros((2 * n, 3))
    hip[:, 1] = 88.0
    hip[:n, 2] = np.linspace(0.0, 60.0, n)
    ankle = np.zeros((2 * n, 3))
    ankle[:10] = [4.0, 8.0, -25.0]
    ankle[:10, 2] += np.linspace(0.0, 3.0, 10)
    ankle[30:n] = [4.0, 8.0, 72.0]
    ankle[n:] = [-4.0, 7.0, 0.0]
    return stance, hip, ankle


def test_swing_meets_both_stance_poses_and_flexes_between() -> None:
    stance, hip, ankle = _two_stances()
    plan = swing_ankles(stance, hip, ankle, np.zeros(80), np.zeros(80), knee_peak=64.0, retraction=1.5)
    swing = np.arange(10, 30)
    assert np.all(plan.planned[swing]) and not np.any(plan.planned[stance])
    assert np.array_equal(plan.ankle[stance], ankle[stance])
    knee = knee_from_length(np.linalg.norm(hip - plan.ankle, axis=1))
    step = np.abs(np.diff(plan.ankle[9:31], axis=0)).max()
    assert np.linalg.norm(plan.ankle[10] - ankle[9]) < 2.0 * step and np.linalg.norm(plan.ankle[29] - ankle[30]) < 2.0 * step
    peak_at = swing[np.argmax(knee[swing])]
    assert abs(plan.progress[peak_at] - KNEE_PEAK_AT) < 0.08 and knee[peak_at] == pytest.approx(64.0, abs=1.0)
    assert knee[swing].min() >= KNEE_FLOOR - 1e-6
    assert np.all(np.diff(plan.progress[swing]) > 0.0) and plan.progress[swing][0] > 0.0 and plan.progress[swing][-1] < 1.0


def test_generated_swing_knee_is_smooth_and_never_parked() -> None:
    for speed in (0.7, 1.35, 1.9):
        motion = gait.generate({"speed": speed}, cycles=3, fps=120, seed=1)
        knee = motion.dof_angles()[:, DOF["LeftLeg.X"]]
        speed_deg = np.abs(np.gradient(knee)) * motion.fps
        assert speed_deg.max() < 550.0, speed  # people: 390–490 °/s (Bandai sample), the issue's ≤ 550
        assert np.mean(knee < 2.0) == 0.0  # never within 1° of the IK's 1° limit
        assert knee.min() > 2.4
