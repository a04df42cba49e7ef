"""Rotation helpers and forward kinematics over joint hierarchies.

Conventions: right-handed, column vectors, angles in degrees at the edges and radians
inside. An Euler order string such as ``"ZXY"`` means intrinsic rotations applied in that
order, R = Rz · Rx · Ry, exactly as BVH ``CHANNELS … Zrotation Xrotation Yrotation``.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from actorsh.motion.curves import clamp


def row_dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Dot products of 3-vectors along the last axis, shape ``(...)`` from ``(..., 3)``.

    The same values as ``np.add.reduce(a * b, axis=-1)`` (the components summed in order) at
    a third of its cost on the generator's arrays of a few hundred rows.
    """
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def axis_rotation(axis: str, angle_rad: np.ndarray) -> np.ndarray:
    """Rotation matrices about one principal axis.

    Parameters
    ----------
    axis
        ``"X"``, ``"Y"`` or ``"Z"``.
    angle_rad
        Angles, shape ``(...)``.

    Returns
    -------
    np.ndarray
        Shape ``(..., 3, 3)``.
    """
    angle_rad = np.asarray(angle_rad, dtype=float)
    cos, sin = np.cos(angle_rad), np.sin(angle_rad)
    # Index pairs (row, col) of the cos and ±sin entries for each axis.
    first, second = _AXIS_PLANES.get(axis, (None, None))
    if first is None:
        raise ValueError(f"axis must be X, Y or Z, not {axis!r}")
    result = np.zeros(angle_rad.shape + (3, 3))
    keep = 3 - first - second
    result[..., keep, keep] = 1.0
    result[..., first, first] = cos
    result[..., second, second] = cos
    result[..., first, second] = -sin
    result[..., second, first] = sin
    return result


# For a right-handed rotation about an axis, the plane it turns: (first, second) with
# first → second positive (X: Y→Z, Y: Z→X, Z: X→Y).
_AXIS_PLANES: dict[str, tuple[int, int]] = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}


def euler_to_matrix(angles_deg: np.ndarray, order: str = "ZXY") -> np.ndarray:
    """Intrinsic Euler angles to rotation matrices.

    Parameters
    ----------
    angles_deg
        Shape ``(..., 3)``; column ``i`` is the angle about axis ``order[i]``.
    order
        Axis order as the BVH channels list them.

    Returns
    -------
    np.ndarray
        Shape ``(..., 3, 3)``: ``R = R[order[0]] @ R[order[1]] @ R[order[2]]``.
    """
    radians = np.deg2rad(np.asarray(angles_deg, dtype=float))
    result = axis_rotation(order[0], radians[..., 0])
    for index in (1, 2):
        result = result @ axis_rotation(order[index], radians[..., index])
    return result


def euler_zxy_to_matrix(angles_deg: np.ndarray) -> np.ndarray:
    """``euler_to_matrix(angles_deg, "ZXY")`` written out, the same matrices up to rounding.

    Rz · Rx · Ry from one cosine and one sine call over all three channels: two batched 3 × 3
    products (a BLAS call per row each) cost the generator several times as much.

    Parameters
    ----------
    angles_deg
        Shape ``(..., 3)``: the (Z, X, Y) channels in degrees.

    Returns
    -------
    np.ndarray
        Shape ``(..., 3, 3)``.
    """
    radians = np.deg2rad(np.asarray(angles_deg, dtype=float))
    cos, sin = np.cos(radians), np.sin(radians)
    cz, cx, cy = cos[..., 0], cos[..., 1], cos[..., 2]
    sz, sx, sy = sin[..., 0], sin[..., 1], sin[..., 2]
    sz_sx, cz_sx = sz * sx, cz * sx
    result = np.empty(radians.shape[:-1] + (3, 3))
    result[..., 0, 0], result[..., 0, 1], result[..., 0, 2] = cz * cy - sz_sx * sy, -sz * cx, cz * sy + sz_sx * cy
    result[..., 1, 0], result[..., 1, 1], result[..., 1, 2] = sz * cy + cz_sx * sy, cz * cx, sz * sy - cz_sx * cy
    result[..., 2, 0], result[..., 2, 1], result[..., 2, 2] = -cx * sy, sx, cx * cy
    return result


def matrix_to_euler_zxy(matrix: np.ndarray) -> np.ndarray:
    """Rotation matrices to ZXY Euler angles (inverse of ``euler_to_matrix(·, "ZXY")``).

    Parameters
    ----------
    matrix
        Shape ``(..., 3, 3)``.

    Returns
    -------
    np.ndarray
        Shape ``(..., 3)`` in degrees, columns (Z, X, Y); X in [-90, 90].
    """
    # R = Rz Rx Ry: R[2,1] = sin x, R[0,1] = -sin z cos x, R[1,1] = cos z cos x,
    # R[2,0] = -cos x sin y, R[2,2] = cos x cos y.
    angles = np.empty(matrix.shape[:-2] + (3,))
    angles[..., 0] = np.arctan2(-matrix[..., 0, 1], matrix[..., 1, 1])  # z
    angles[..., 1] = np.arcsin(clamp(matrix[..., 2, 1], -1.0, 1.0))  # x
    angles[..., 2] = np.arctan2(-matrix[..., 2, 0], matrix[..., 2, 2])  # y
    return np.rad2deg(angles, out=angles)


def matrix_to_euler_zxy_near_rest(matrix: np.ndarray) -> np.ndarray:
    """ZXY Euler angles (degrees, ``(..., 3)``) of the two that make each rotation, the nearer the rest pose.

    Every rotation has two ZXY triples, ``(z, x, y)`` and ``(z + 180°, 180° − x, y + 180°)``;
    :func:`matrix_to_euler_zxy` always returns the one with X in [−90°, 90°]. A knee bent past
    90° (a high step) is then written as X = 180° − flexion with Z and Y near ±180°, their signs
    set by rounding noise, and an unwrap turns those into whole extra turns (and every reader
    of X sees the wrong flexion). Here the triple with the smaller |Z| + |Y| is kept: a hinge
    about X reads as its own angle, X beyond 90° where it bends that far; where |X| < 90° and
    the twist is small the two agree with :func:`matrix_to_euler_zxy`.
    """
    return _near_rest(matrix_to_euler_zxy(matrix))


def relative_euler_zxy_near_rest(parent: np.ndarray, child: np.ndarray) -> np.ndarray:
    """:func:`matrix_to_euler_zxy_near_rest` of ``parentᵀ · child`` from the five entries it reads.

    The local rotation of a joint under its parent; entry (i, j) of ``parentᵀ · child`` is
    column i of ``parent`` · column j of ``child``, so the four entries the angles never read
    are not computed and no batched 3 × 3 product is made (each costs a BLAS call per row).
    The same angles up to rounding.

    Parameters
    ----------
    parent, child
        World rotations, shape ``(..., 3, 3)``.

    Returns
    -------
    np.ndarray
        Shape ``(..., 3)`` in degrees, columns (Z, X, Y).
    """
    def entry(i: int, j: int) -> np.ndarray:
        return row_dot(parent[..., :, i], child[..., :, j])

    angles = np.empty(parent.shape[:-2] + (3,))
    angles[..., 0] = np.arctan2(-entry(0, 1), entry(1, 1))  # z
    angles[..., 1] = np.arcsin(clamp(entry(2, 1), -1.0, 1.0))  # x
    angles[..., 2] = np.arctan2(-entry(2, 0), entry(2, 2))  # y
    return _near_rest(np.rad2deg(angles, out=angles))


def _near_rest(angles: np.ndarray) -> np.ndarray:
    """Of each ZXY triple ``(..., 3)`` (X in [−90°, 90°]) and its twin, the one nearer the rest pose (in place)."""
    z, x, y = angles[..., 0], angles[..., 1], angles[..., 2]
    flip_z = np.where(z > 0.0, z - 180.0, z + 180.0)
    flip_y = np.where(y > 0.0, y - 180.0, y + 180.0)
    flip = np.abs(flip_z) + np.abs(flip_y) < np.abs(z) + np.abs(y)
    if flip.any():
        angles[..., 0] = np.where(flip, flip_z, z)
        angles[..., 1] = np.where(flip, 180.0 - x, x)
        angles[..., 2] = np.where(flip, flip_y, y)
    return angles


def unwrap_degrees(angles_deg: np.ndarray, axis: int = 0) -> np.ndarray:
    """Remove ±360° jumps along ``axis`` so channel curves stay continuous."""
    return np.rad2deg(np.unwrap(np.deg2rad(angles_deg), axis=axis))


def forward_kinematics(
    parents: Sequence[int],
    offsets: np.ndarray,
    local_rotations: np.ndarray,
    root_positions: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """World positions and orientations of every joint over time.

    Parameters
    ----------
    parents
        Parent index per joint (``-1`` for the root); parents come before children.
    offsets
        Rest offsets from the parent, shape ``(J, 3)``.
    local_rotations
        Local rotation matrices, shape ``(F, J, 3, 3)``.
    root_positions
        Root translation per frame, shape ``(F, 3)`` (added to the root's offset).

    Returns
    -------
    positions : np.ndarray
        Shape ``(F, J, 3)``.
    rotations : np.ndarray
        World rotation matrices, shape ``(F, J, 3, 3)``.
    """
    frames, joints = local_rotations.shape[:2]
    positions = np.empty((frames, joints, 3))
    rotations = np.empty((frames, joints, 3, 3))
    for joint, parent in enumerate(parents):
        if parent < 0:
            rotations[:, joint] = local_rotations[:, joint]
            positions[:, joint] = root_positions + offsets[joint]
        else:
            rotations[:, joint] = rotations[:, parent] @ local_rotations[:, joint]
            positions[:, joint] = positions[:, parent] + rotations[:, parent] @ offsets[joint]
    return positions, rotations


def rotation_between(source: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vectors ``source`` onto ``target``.

    Parameters
    ----------
    source, target
        Shape ``(..., 3)``, need not be normalised; not anti-parallel.

    Returns
    -------
    np.ndarray
        Shape ``(..., 3, 3)``.
    """
    a = source / np.linalg.norm(source, axis=-1, keepdims=True)
    b = target / np.linalg.norm(target, axis=-1, keepdims=True)
    axis = np.cross(a, b)
    cos = np.sum(a * b, axis=-1)
    skew = np.zeros(axis.shape[:-1] + (3, 3))
    skew[..., 0, 1], skew[..., 0, 2] = -axis[..., 2], axis[..., 1]
    skew[..., 1, 0], skew[..., 1, 2] = axis[..., 2], -axis[..., 0]
    skew[..., 2, 0], skew[..., 2, 1] = -axis[..., 1], axis[..., 0]
    factor = (1.0 / (1.0 + cos))[..., None, None]
    return np.eye(3) + skew + skew @ skew * factor
