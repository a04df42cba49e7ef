"""Leg geometry: leg length, foot orientation, two-bone IK."""

from __future__ import annotations

import numpy as np

from actorsh.motion import leg_ik
from actorsh.motion.kinematics import axis_rotation

THIGH, SHANK = leg_ik.THIGH, leg_ik.SHANK


def _bones(hip: np.ndarray, solved: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Knee and ankle positions of an IK solution (local −Y is each bone's direction)."""
    knee = hip - THIGH * solved["thigh_rot"][:, :, 1]
    return knee, knee - SHANK * solved["shank_rot"][:, :, 1]


def _problem(rng: np.random.Generator, frames: int, distance: np.ndarray) -> tuple[np.ndarray, ...]:
    hip = rng.uniform(-50.0, 50.0, size=(frames, 3)) + [0.0, 90.0, 0.0]
    direction = np.column_stack([rng.uniform(-0.3, 0.3, frames), -np.ones(frames), rng.uniform(-0.5, 0.5, frames)])
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    yaw = rng.uniform(-0.3, 0.3, frames)
    forward = np.column_stack([np.sin(yaw), np.zeros(frames), np.cos(yaw)])
    return hip, hip + distance[:, None] * direction, forward


def test_leg_length_is_the_law_of_cosines() -> None:
    assert leg_ik.leg_length(np.array(0.0)) == THIGH + SHANK
    assert np.isclose(leg_ik.leg_length(np.array(90.0)), np.hypot(THIGH, SHANK))
    assert np.all(np.diff(leg_ik.leg_length(np.linspace(0.0, 150.0, 151))) < 0.0)


def test_foot_rotation_is_yaw_then_pitch_toe_up() -> None:
    yaw, pitch = np.array([7.0, -7.0, 30.0]), np.array([20.0, -40.0, 0.0])
    expected = axis_rotation("Y", np.deg2rad(yaw)) @ axis_rotation("X", np.deg2rad(-pitch))
    assert np.allclose(leg_ik.foot_rotation(yaw, pitch), expected)
    toe_up = leg_ik.foot_rotation(np.array([0.0]), np.array([10.0]))[0] @ [0.0, 0.0, 1.0]
    assert toe_up[1] > 0.0


def test_two_bone_ik_reaches_reachable_targets_with_rigid_bones() -> None:
    rng = np.random.default_rng(3)
    distance = rng.uniform(abs(THIGH - SHANK) + 2.0, leg_ik.leg_length(np.array(2.0)), 200)
    hip, target, forward = _problem(rng, 200, distance)
    solved = leg_ik.two_bone_ik(hip, target, forward)
    for rotation in solved.values():
        assert np.allclose(np.swapaxes(rotation, 1, 2) @ rotation, np.eye(3), atol=1e-9)
        assert np.allclose(np.linalg.det(rotation), 1.0)
    knee, ankle = _bones(hip, solved)
    assert np.abs(ankle - target).max() < 1e-9
    # The knee bends toward the foot's heading.
    midpoint = 0.5 * (hip + ankle)
    assert np.all(np.sum((knee - midpoint) * forward, axis=1) > 0.0)
    # Both bones turn about the same hinge (local X).
    assert np.allclose(solved["thigh_rot"][:, :, 0], solved["shank_rot"][:, :, 0])


def test_two_bone_ik_never_locks_the_knee() -> None:
    rng = np.random.default_rng(4)
    hip, target, forward = _problem(rng, 50, np.full(50, THIGH + SHANK + 10.0))
    knee, ankle = _bones(hip, leg_ik.two_bone_ik(hip, target, forward))
    reach = np.linalg.norm(ankle - hip, axis=1)
    assert np.allclose(reach, leg_ik.leg_length(np.array(1.0)))
    direction = (target - hip) / np.linalg.norm(target - hip, axis=1, keepdims=True)
    assert np.allclose((ankle - hip) / reach[:, None], direction)
