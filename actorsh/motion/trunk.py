"""The trunk sub-motion: lumbar spine and thorax (the ``Spine`` and ``Chest`` joints).

The thorax counter-rotates against the pelvis (harmonics 1–3 of the normative thorax
rotation, gait-facts.md §2), the spine cancels pelvic tilt and obliquity so the chest stays
nearly upright (§5.6–5.8), and the trunk pitches twice per stride with a jolt after each
heel strike. The lumbar spine takes 40 % of every trunk angle, the thorax 60 %.

Steered by ``trunk_lean`` (forward flexion + / extension −), ``shoulder_forward`` (a rounded
upper back), ``lateral_sway`` (side bend),
``arm_swing`` (thorax counter-rotation, which the arm swing drives), ``heaviness`` (the jolt),
``energy`` (phase sharpening), ``speed`` and, through the walk's drifts, ``regularity``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion import fourier
from actorsh.motion.curves import channels_of_joints, energy_sharpness, heel_impacts, sharpen

from actorsh.motion.variation import TRUNK_PITCH, TRUNK_ROLL

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming
    from actorsh.motion.pelvis import PelvisAngles

POSTURE_DRIFT_DEG = 1.2
"""Standard deviation (°) of the trunk's slow posture drift at regularity 0.5 (×(1.5 − regularity))."""
ROUNDING = 0.3
"""Thoracic flexion per degree of ``shoulder_forward`` (rounded shoulders round the upper back)."""


@dataclass(frozen=True)
class TrunkMotion:
    """The trunk's channels and the trunk motion the head and arms compensate or follow.

    Attributes
    ----------
    channels : dict[str, np.ndarray]
        ``Spine`` and ``Chest`` ZXY channels, shape ``(F, 3)`` each.
    thorax_yaw : np.ndarray
        ``(F,)`` thorax rotation in the world, degrees (left forward +).
    bob : np.ndarray
        ``(F,)`` oscillating trunk pitch (forward +), degrees, on top of ``trunk_lean``.
    """

    channels: dict[str, np.ndarray]
    thorax_yaw: np.ndarray
    bob: np.ndarray


def trunk_motion(
    values: Mapping[str, float], timing: GaitTiming, phase: np.ndarray, pelvis: PelvisAngles,
    drifts: np.ndarray | None = None,
) -> TrunkMotion:
    """Spine and chest rotations over the frames.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``trunk_lean``, ``lateral_sway``, ``arm_swing``,
        ``heaviness``, ``energy``).
    timing : GaitTiming
        The walk's timing (its ``speed_factor`` scales the oscillations).
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``.
    pelvis : PelvisAngles
        The pelvis angles the spine compensates.
    drifts : np.ndarray, optional
        The walk's drifts at the frames, shape ``(7, F)`` (:class:`~actorsh.motion.variation.WalkVariation`):
        the trunk's pitch and sideways lean wander by a degree or so (more when irregular), so
        no two cycles hold the same posture.

    Returns
    -------
    TrunkMotion
    """
    frames = phase.shape[0]
    sf = timing.speed_factor
    warped = sharpen(phase, energy_sharpness(values["energy"]))
    arm_drive = 0.35 + 0.65 * values["arm_swing"]
    thorax_yaw = fourier.THORAX_ROTATION_LAB.oscillation(warped) * sf * arm_drive
    spine_yaw = thorax_yaw - pelvis.rotation
    lean_sway = 1.6 * values["lateral_sway"] * np.sin(2.0 * np.pi * phase)
    spine_bend = pelvis.obliquity + lean_sway
    trunk_bob = 0.8 * sf * np.cos(4.0 * np.pi * (warped - 0.05)) + 1.5 * values["heaviness"] * heel_impacts(phase)
    if drifts is not None:
        wander = POSTURE_DRIFT_DEG * (1.5 - values["regularity"])
        trunk_bob = trunk_bob + wander * drifts[TRUNK_PITCH]
        spine_bend = spine_bend + wander * drifts[TRUNK_ROLL]
    lean = values["trunk_lean"] + ROUNDING * values["shoulder_forward"]
    spine = {"X": 0.4 * lean + 0.4 * trunk_bob - pelvis.tilt, "Z": 0.4 * spine_bend, "Y": 0.4 * spine_yaw}
    chest = {"X": 0.6 * lean + 0.6 * trunk_bob, "Z": 0.6 * spine_bend, "Y": 0.6 * spine_yaw}
    channels = channels_of_joints({"Spine": spine, "Chest": chest}, frames)
    return TrunkMotion(channels=channels, thorax_yaw=thorax_yaw, bob=trunk_bob)
