"""The trunk sub-motion: lumbar spine and thorax (the ``Spine`` and ``Chest`` joints).

The thorax counter-rotates against the pelvis (harmonics 1–3 of the normative thorax
rotation, gait-facts.md §2), the spine cancels pelvic tilt and obliquity so the chest stays
nearly upright (§5.6–5.8), and the trunk pitches twice per stride with a jolt after each
heel strike. The lumbar spine takes 40 % of every trunk angle, the thorax 60 %.

Steered by ``trunk_lean`` (forward flexion + / extension −), ``lateral_sway`` (side bend),
``arm_swing`` (thorax counter-rotation, which the arm swing drives), ``heaviness`` (the jolt),
``energy`` (phase sharpening) and ``speed``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion import fourier
from actorsh.motion.curves import channels_from_anatomical, energy_sharpness, heel_impacts, sharpen

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming
    from actorsh.motion.pelvis import PelvisAngles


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
    values: Mapping[str, float], timing: GaitTiming, phase: np.ndarray, pelvis: PelvisAngles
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
    lean = values["trunk_lean"]
    spine = {"X": 0.4 * lean + 0.4 * trunk_bob - pelvis.tilt, "Z": 0.4 * spine_bend, "Y": 0.4 * spine_yaw}
    chest = {"X": 0.6 * lean + 0.6 * trunk_bob, "Z": 0.6 * spine_bend, "Y": 0.6 * spine_yaw}
    channels = {
        "Spine": channels_from_anatomical("Spine", spine, frames),
        "Chest": channels_from_anatomical("Chest", chest, frames),
    }
    return TrunkMotion(channels=channels, thorax_yaw=thorax_yaw, bob=trunk_bob)
