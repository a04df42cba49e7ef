"""Small curve helpers shared by the gait sub-motions.

Eases (:func:`smoothstep`, :func:`smootherstep`), the ``energy`` phase warp
(:func:`energy_sharpness`, :func:`sharpen`), the heel-strike jolt (:func:`heel_impacts`), and
the step from anatomical DOF angles to BVH channel values with the documented ranges as soft
limits (:func:`soft_clip`, :func:`channels_from_anatomical`). None of them knows which
sub-motion calls it; the sub-motions are :mod:`~actorsh.motion.pelvis`,
:mod:`~actorsh.motion.trunk`, :mod:`~actorsh.motion.head`, :mod:`~actorsh.motion.arms` and
:mod:`~actorsh.motion.legs`, composed by :mod:`~actorsh.motion.gait`.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Mapping

import numpy as np

from actorsh.motion import skeleton


def clamp(x: np.ndarray | float, low: np.ndarray | float, high: np.ndarray | float) -> np.ndarray:
    """``np.clip(x, low, high)`` as ``minimum(maximum(x, low), high)``: the same values (NaN
    included), at half the call overhead — the generator clips hundreds of small arrays a walk."""
    return np.minimum(np.maximum(x, low), high)


def smoothstep(x: np.ndarray) -> np.ndarray:
    """Cubic ease 0→1 with zero slope at both ends; ``x`` of any shape is clipped to [0, 1]."""
    x = clamp(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def smootherstep(x: np.ndarray) -> np.ndarray:
    """Quintic ease 0→1, zero slope and curvature at both ends (minimum jerk); same shape as ``x``."""
    x = clamp(x, 0.0, 1.0)
    return x * x * x * (x * (6.0 * x - 15.0) + 10.0)


def energy_sharpness(energy: float) -> float:
    """Phase-warp strength κ of :func:`sharpen` for the ``energy`` parameter (0 below 0.3)."""
    return 0.9 * max(0.0, energy - 0.3)


def sharpen(phase: np.ndarray, sharpness: float) -> np.ndarray:
    """Warp gait phase so oscillations dwell at their extremes and rush between them.

    θ' = θ − κ sin(2θ)/2 keeps the extremes (θ = 0, π) and the zero crossings in place but
    makes the motion between them quicker: higher acceleration and jerk for κ > 0, the
    "strong, sudden" Effort quality of anger and joy (gait-facts.md §3).

    Parameters
    ----------
    phase : np.ndarray
        Gait phase in cycles, any shape.
    sharpness : float
        κ, from :func:`energy_sharpness`.

    Returns
    -------
    np.ndarray
        Warped phase in cycles, same shape as ``phase``.
    """
    angle = 2.0 * np.pi * phase
    return (angle - sharpness * np.sin(2.0 * angle) / 2.0) / (2.0 * np.pi)


def heel_impacts(phase: np.ndarray) -> np.ndarray:
    """A short jolt after each heel strike (φ = 0 and 0.5), peak 1.

    Parameters
    ----------
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``.

    Returns
    -------
    np.ndarray
        Shape ``(F,)``, in (0, 1].
    """
    since_strike = np.mod(phase, 0.5)
    return np.exp(-(((since_strike - 0.04) / 0.035) ** 2))


def soft_clip(values: np.ndarray, low: float, high: float, knee: float = 4.0) -> np.ndarray:
    """Clip into [low, high] with smooth (tanh) shoulders ``knee`` degrees wide.

    Parameters
    ----------
    values : np.ndarray
        Angles in degrees, any shape.
    low, high : float
        The range.
    knee : float
        Width of each shoulder (at most a quarter of the range).

    Returns
    -------
    np.ndarray
        Same shape; ``values`` itself when every value lies inside the shoulders.
    """
    margin = min(knee, (high - low) / 4.0)
    inner_low, inner_high = low + margin, high - margin
    if values.min() >= inner_low and values.max() <= inner_high:
        return values
    above = values - inner_high
    below = inner_low - values
    result = np.where(above > 0, inner_high + margin * np.tanh(above / margin), values)
    return np.where(below > 0, inner_low - margin * np.tanh(below / margin), result)


_AXIS_COLUMN: dict[str, int] = {axis: skeleton.CHANNEL_AXES.index(axis) for axis in skeleton.CHANNEL_AXES}
_DOFS_OF_JOINT: dict[str, list[skeleton.Dof]] = {
    joint.name: [dof for dof in skeleton.DOFS if dof.joint == joint.name] for joint in skeleton.JOINTS
}
_DOF_BY_AXIS: dict[tuple[str, str], skeleton.Dof] = {(dof.joint, dof.axis): dof for dof in skeleton.DOFS}


def channels_from_anatomical(joint: str, angles: Mapping[str, np.ndarray | float], frames: int) -> np.ndarray:
    """ZXY channel values of ``joint`` from anatomical DOF angles keyed by axis.

    Each angle is softly clipped into its documented range (:data:`skeleton.DOFS`), so extreme
    parameter combinations saturate like a real joint instead of breaking it. Axes that are
    not walking-control DOFs of ``joint`` are ignored; missing ones stay 0.

    Parameters
    ----------
    joint : str
        Joint name, e.g. ``"Spine"``.
    angles : Mapping[str, np.ndarray | float]
        Anatomical angles in degrees keyed by axis (``"X"``, ``"Y"``, ``"Z"``), each of shape
        ``(F,)`` or a scalar.
    frames : int
        F.

    Returns
    -------
    np.ndarray
        Shape ``(F, 3)``: channels in :data:`skeleton.CHANNEL_AXES` order (Z, X, Y), degrees.
    """
    return channels_of_joints({joint: angles}, frames)[joint]


def channels_of_joints(angles: Mapping[str, Mapping[str, np.ndarray | float]], frames: int) -> dict[str, np.ndarray]:
    """:func:`channels_from_anatomical` of several joints at once (one soft clip for all their DOFs).

    Parameters
    ----------
    angles : Mapping[str, Mapping[str, np.ndarray | float]]
        Per joint name, its anatomical angles keyed by axis, each of shape ``(F,)`` or a scalar.
    frames : int
        F.

    Returns
    -------
    dict[str, np.ndarray]
        Per joint, shape ``(F, 3)``: channels in :data:`skeleton.CHANNEL_AXES` order (Z, X, Y).
    """
    rows = [(joint, dof) for joint, joint_angles in angles.items()
            for dof in _DOFS_OF_JOINT[joint] if dof.axis in joint_angles]
    matrix = np.empty((len(rows), frames))
    for row, (joint, dof) in enumerate(rows):
        matrix[row] = angles[joint][dof.axis]  # a scalar fills its row
    low, high, sign = _dof_bounds(tuple((joint, dof.axis) for joint, dof in rows))
    clipped = _soft_clip_rows(matrix, low, high) * sign
    result = {joint: np.zeros((frames, 3)) for joint in angles}
    for row, (joint, dof) in enumerate(rows):
        result[joint][:, _AXIS_COLUMN[dof.axis]] = clipped[row]
    return result


@lru_cache(maxsize=64)
def _dof_bounds(keys: tuple[tuple[str, str], ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ranges and signs of the DOFs ``(joint, axis)``: ``low``, ``high`` of shape ``(D,)`` and ``sign``
    ``(D, 1)`` (made once per set; keyed by names, which hash faster than the DOFs)."""
    dofs = [_DOF_BY_AXIS[key] for key in keys]
    low = np.array([dof.low for dof in dofs], dtype=float)
    high = np.array([dof.high for dof in dofs], dtype=float)
    sign = np.array([[dof.sign] for dof in dofs], dtype=float)
    for array in (low, high, sign):
        array.flags.writeable = False
    return low, high, sign


def _soft_clip_rows(values: np.ndarray, low: np.ndarray, high: np.ndarray, knee: float = 4.0) -> np.ndarray:
    """:func:`soft_clip` of each row of ``values`` ``(D, F)`` into its range ``low[d]…high[d]``, the same values.

    Only the rows that reach into their shoulders are computed; ``values`` itself when none does.
    """
    margin = np.minimum(knee, (high - low) / 4.0)
    inner_low, inner_high = low + margin, high - margin
    outside = ((values.min(axis=1) < inner_low) | (values.max(axis=1) > inner_high)).nonzero()[0]
    if outside.size == 0:
        return values
    result = values.copy()
    for row in outside:
        result[row] = soft_clip(values[row], float(low[row]), float(high[row]), knee)
    return result
