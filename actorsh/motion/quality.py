"""Physical quality measures of a walk: foot skating, floor penetration, joint limits.

Definitions follow DESIGN.md §4. The foot joints measured for skating are each side's
``Foot`` (ankle) and ``ToeBase`` (ball) joints, as in the motion-generation literature's
SMPL-based metric (ankle and toe joints); real motion capture scores about 0.05.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.kinematics import euler_to_matrix, forward_kinematics

CONTACT_HEIGHT_CM = 5.0
SKATE_SPEED_MS = 0.5


@dataclass(frozen=True)
class Quality:
    """Summary numbers of one walk."""

    skating_ratio: float
    penetration_cm: float  # how far the lowest sole point goes below the floor (≥ 0)
    limit_violation_deg: float  # worst excess beyond a documented DOF limit (≥ 0)
    worst_dof: str


def skating_ratio(foot_positions: np.ndarray, fps: float) -> float:
    """Fraction of frame transitions in which some contact foot joint slides.

    Parameters
    ----------
    foot_positions
        World positions of the measured foot joints, shape ``(F, P, 3)`` in cm, Y up.
    fps
        Frame rate.

    Returns
    -------
    float
        A frame t skates when a joint is below 5 cm in frames t and t+1 and its horizontal
        speed between them exceeds 0.5 m/s, and so does its 5-frame mean speed;
        ratio = skating frames / (F − 1).
    """
    frames = foot_positions.shape[0]
    if frames < 2:
        return 0.0
    height = foot_positions[:, :, 1]
    contact = (height[:-1] < CONTACT_HEIGHT_CM) & (height[1:] < CONTACT_HEIGHT_CM)
    step = np.linalg.norm(np.diff(foot_positions[:, :, [0, 2]], axis=0), axis=2)
    speed = step * fps / 100.0  # m/s, shape (F-1, P)
    kernel = np.ones(5) / 5.0
    mean_speed = np.stack(
        [np.convolve(np.pad(speed[:, p], 2, mode="edge"), kernel, mode="valid") for p in range(speed.shape[1])], axis=1
    )
    skating = contact & (speed > SKATE_SPEED_MS) & (mean_speed > SKATE_SPEED_MS)
    return float(np.count_nonzero(np.any(skating, axis=1)) / (frames - 1))


def world_positions(euler: np.ndarray, root_positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics of our skeleton: positions ``(F, J, 3)`` and rotations ``(F, J, 3, 3)``."""
    local = euler_to_matrix(euler, "ZXY")
    return forward_kinematics(skeleton.PARENTS, skeleton.OFFSETS, local, root_positions)


def sole_points(positions: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    """Heel, ball and toe-tip sole points of both feet, shape ``(F, 6, 3)``."""
    points = []
    for side in ("Left", "Right"):
        foot, toe = skeleton.JOINT_INDEX[f"{side}Foot"], skeleton.JOINT_INDEX[f"{side}ToeBase"]
        points.append(positions[:, foot] + rotations[:, foot] @ skeleton.HEEL_OFFSET)
        points.append(positions[:, toe] + rotations[:, toe] @ skeleton.BALL_OFFSET)
        points.append(positions[:, toe] + rotations[:, toe] @ skeleton.TOE_OFFSET)
    return np.stack(points, axis=1)


def measure(euler: np.ndarray, root_positions: np.ndarray, fps: float) -> Quality:
    """Skating ratio, penetration and joint-limit excess of a walk on our skeleton.

    Parameters
    ----------
    euler
        ZXY channel angles, shape ``(F, J, 3)``.
    root_positions
        Shape ``(F, 3)``.
    fps
        Frame rate.
    """
    positions, rotations = world_positions(euler, root_positions)
    foot_joints = [skeleton.JOINT_INDEX[name] for name in ("LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase")]
    ratio = skating_ratio(positions[:, foot_joints], fps)
    lowest = float(sole_points(positions, rotations)[:, :, 1].min())
    angles = skeleton.dof_angles(euler)
    lows = np.array([dof.low for dof in skeleton.DOFS])
    highs = np.array([dof.high for dof in skeleton.DOFS])
    excess = np.maximum(lows - angles, angles - highs).max(axis=0)
    worst = int(np.argmax(excess))
    return Quality(
        skating_ratio=ratio,
        penetration_cm=max(0.0, -lowest),
        limit_violation_deg=max(0.0, float(excess[worst])),
        worst_dof=skeleton.DOF_NAMES[worst],
    )
