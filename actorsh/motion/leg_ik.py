"""Leg geometry for the legs sub-motion: sole points, foot orientation, two-bone IK.

Pure geometry of the skeleton's legs (:mod:`actorsh.motion.skeleton`: thigh 43 cm, shank
42 cm, foot 25 cm); no control parameter reaches this module. :mod:`actorsh.motion.legs`
decides where the ankles and feet go; this module turns hip and ankle positions into
thigh and shank rotations, with the knee hinge perpendicular to the leg plane, pointing
along the foot's heading, and never straighter than 1°.
"""

from __future__ import annotations

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import clamp
from actorsh.motion.kinematics import row_dot

THIGH = skeleton.THIGH_LENGTH
SHANK = skeleton.SHANK_LENGTH

# Sole geometry relative to the ankle (Foot joint), foot frame, foot flat.
ANKLE_TO_BALL = np.array(skeleton.JOINTS[skeleton.JOINT_INDEX["LeftToeBase"]].offset)  # ToeBase joint
ANKLE_TO_HEEL = skeleton.HEEL_OFFSET


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of ``(F, 3)`` arrays (np.cross has a large fixed overhead)."""
    result = np.empty(a.shape)
    result[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    result[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    result[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return result


def leg_length(knee_deg: np.ndarray) -> np.ndarray:
    """Hip-to-ankle distance (cm) for a knee flexion (law of cosines).

    Parameters
    ----------
    knee_deg : np.ndarray
        Knee flexion in degrees, any shape.

    Returns
    -------
    np.ndarray
        Same shape as ``knee_deg``.
    """
    knee = np.deg2rad(knee_deg)
    return np.sqrt(THIGH**2 + SHANK**2 + 2.0 * THIGH * SHANK * np.cos(knee))


def foot_rotation(yaw_deg: np.ndarray, pitch_deg: np.ndarray) -> np.ndarray:
    """World foot orientation: heading ``yaw`` then ``pitch`` (toe up +).

    Parameters
    ----------
    yaw_deg : np.ndarray
        Heading in degrees (toe-out), broadcastable to ``pitch_deg``.
    pitch_deg : np.ndarray
        Pitch in degrees, shape ``(F,)``.

    Returns
    -------
    np.ndarray
        Shape ``(F, 3, 3)``: Ry(yaw) · Rx(−pitch).
    """
    # Ry(yaw) · Rx(−pitch), written out: this runs several times per walk.
    pitch = np.deg2rad(np.asarray(pitch_deg, dtype=float))
    yaw = np.deg2rad(yaw_deg)
    cos_yaw, sin_yaw = np.cos(yaw), np.sin(yaw)
    cos_p, sin_p = np.cos(pitch), -np.sin(pitch)
    result = np.empty(pitch.shape + (3, 3))
    result[..., 0, 0], result[..., 0, 1], result[..., 0, 2] = cos_yaw, sin_yaw * sin_p, sin_yaw * cos_p
    result[..., 1, 0], result[..., 1, 1], result[..., 1, 2] = 0.0, cos_p, -sin_p
    result[..., 2, 0], result[..., 2, 1], result[..., 2, 2] = -sin_yaw, cos_yaw * sin_p, cos_yaw * cos_p
    return result


LONGEST = float(leg_length(np.array([1.0]))[0])
"""Hip-to-ankle distance (cm) at 1° knee flexion: the IK's reach (the knee never fully locks)."""


def two_bone_ik(hip: np.ndarray, ankle_target: np.ndarray, forward: np.ndarray) -> dict[str, np.ndarray]:
    """Analytic hip–knee–ankle IK in world space.

    A target beyond reach is clamped to the leg length at 1° knee flexion (the knee never
    locks); one closer than the bones allow, to their difference plus 1 cm.

    Parameters
    ----------
    hip, ankle_target : np.ndarray
        World positions in cm, shape ``(F, 3)``.
    forward : np.ndarray
        Direction the knee points (the foot's heading), shape ``(F, 3)``.

    Returns
    -------
    dict[str, np.ndarray]
        ``thigh_rot`` and ``shank_rot``: world rotations, shape ``(F, 3, 3)``, whose local
        X axis is the knee hinge and local −Y the bone direction (the rest pose's frame).
    """
    reach = ankle_target - hip
    distance = np.sqrt(row_dot(reach, reach))
    clamped = clamp(distance, abs(THIGH - SHANK) + 1.0, LONGEST)
    along = reach / distance[:, None]
    knee_dir = forward - row_dot(forward, along)[:, None] * along
    knee_dir /= np.sqrt(row_dot(knee_dir, knee_dir))[:, None]
    cos_hip = (THIGH**2 + clamped**2 - SHANK**2) / (2.0 * THIGH * clamped)
    sin_hip = np.sqrt(clamp(1.0 - cos_hip**2, 0.0, 1.0))
    knee = hip + THIGH * (cos_hip[:, None] * along + sin_hip[:, None] * knee_dir)
    ankle = hip + clamped[:, None] * along
    hinge = _cross(knee_dir, along)
    hinge /= np.sqrt(row_dot(hinge, hinge))[:, None]

    def bone_frame(down: np.ndarray) -> np.ndarray:
        up = -down / np.sqrt(row_dot(down, down))[:, None]
        frame = np.empty(down.shape + (3,))  # columns: hinge, up, hinge × up
        frame[:, :, 0], frame[:, :, 1], frame[:, :, 2] = hinge, up, _cross(hinge, up)
        return frame

    return {"thigh_rot": bone_frame(knee - hip), "shank_rot": bone_frame(ankle - knee)}
