"""The arms sub-motion: clavicles, shoulders, elbows and wrists of both arms.

Harmonics 1–3 of the normative shoulder flexion/abduction and elbow curves (gait-facts.md §2)
swing the arms against the legs: the left arm peaks forward at ≈48 % of the left cycle, the
right arm half a cycle later, with the walker's left/right asymmetry (up to ±8 %), a balance
and a timing that wander from cycle to cycle, and the walk's per-cycle amplitude fluctuation.
Amplitudes grow with speed.

Steered by ``arm_swing`` (shoulder swing), ``forearm_swing`` (elbow swing), ``elbow_flexion``
(mean elbow angle), ``arm_out`` (mean abduction), ``shoulder_raise`` (clavicle elevation and
protraction), ``shoulder_forward`` (clavicle protraction alone: rounded shoulders), ``trunk_lean`` (the arms hang with the chest), ``energy`` (phase sharpening),
``speed`` and ``regularity`` (through the amplitude fluctuation).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion import fourier
from actorsh.motion.curves import channels_of_joints, clamp, energy_sharpness, sharpen

from actorsh.motion.variation import ARM_PHASE, ARM_SIDE

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming
    from actorsh.motion.trunk import TrunkMotion

ARM_CURVES = (fourier.SHOULDER_FLEXION, fourier.SHOULDER_ABDUCTION, fourier.ELBOW_FLEXION)
ARM_CLEARANCE_DEG = 6.0
"""Least mean abduction (°) of an upright walker's arms: the swinging hands clear the thighs."""
ARM_SWING_CLEARANCE_DEG = 3.0
"""More abduction (°) per unit of ``arm_swing`` above 1: a wide swing carries the hand past the thigh."""
ARM_BALANCE = 0.07
"""Standard deviation of the cycle-to-cycle wander of the left/right arm-swing balance."""
ARM_TIMING = 0.018
"""Standard deviation (cycles) of the arms' timing wander against the legs."""


def arm_channels(
    values: Mapping[str, float],
    timing: GaitTiming,
    phase: np.ndarray,
    trunk: TrunkMotion,
    amplitude_noise: np.ndarray,
    drifts: np.ndarray,
    arm_ratio: float = 1.0,
) -> dict[str, np.ndarray]:
    """Rotations of both arms over the frames.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (the arm parameters, ``trunk_lean`` and ``energy``).
    timing : GaitTiming
        The walk's timing: swing amplitudes grow with its ``speed``.
    phase : np.ndarray
        Gait phase of the left leg in cycles, shape ``(F,)``; the right arm runs half a
        cycle later.
    trunk : TrunkMotion
        The trunk motion (the arms hang with the chest's pitch).
    amplitude_noise : np.ndarray
        Per-cycle amplitude factor ≈ 1, shape ``(F,)`` (shared with the pelvis).
    drifts : np.ndarray
        The walk's drifts at the frames, shape ``(7, F)``: the arms' balance and timing wander.
    arm_ratio : float
        The walker's left/right arm-swing ratio.

    Returns
    -------
    dict[str, np.ndarray]
        ZXY channels, shape ``(F, 3)``, of ``{Left,Right}{Shoulder,Arm,ForeArm,Hand}``.
    """
    frames = phase.shape[0]
    sf = timing.speed_factor
    sharp = energy_sharpness(values["energy"])
    # A walker's arms are not twins: a fixed left/right ratio, a balance that wanders from
    # cycle to cycle, and a timing that is not locked to the legs (gait-facts.md §5.11).
    balance = arm_ratio * (1.0 + ARM_BALANCE * drifts[ARM_SIDE])
    lag = ARM_TIMING * drifts[ARM_PHASE]
    arm_speed = float(clamp(timing.speed / 1.35, 0.35, 1.5))
    lean = values["trunk_lean"]
    chest_pitch = lean + trunk.bob
    raise_ = values["shoulder_raise"]
    # Arms held close still clear the thighs: rounded shoulders, a forward lean and a wide
    # swing bring the hands in, so the abduction has a soft floor that grows with each.
    floor = (ARM_CLEARANCE_DEG + 0.5 * max(values["shoulder_forward"], 0.0) + 0.2 * max(lean, 0.0)
             + ARM_SWING_CLEARANCE_DEG * max(values["arm_swing"] - 1.0, 0.0))
    gap = values["arm_out"] - floor
    held_out = floor + (gap if gap >= 2.0 else (gap + 2.0) ** 2 / 8.0 if gap > -2.0 else 0.0)
    # Both arms at once: rows left, right (the right arm half a cycle later, its scale the inverse).
    side_scale = np.stack([balance, 1.0 / balance])  # (2, F)
    side_phase = fourier.HarmonicBasis(sharpen(phase + np.array([[0.0], [0.5]]) + lag, sharp))
    flex_wave, abduction_wave, elbow_wave = fourier.oscillations(ARM_CURVES, side_phase)  # (2, F) each
    swing = values["arm_swing"] * arm_speed * side_scale * amplitude_noise
    flexion = -5.0 + 0.8 * chest_pitch + flex_wave * swing
    abduction = held_out + 0.3 * abduction_wave * swing
    elbow = values["elbow_flexion"] + elbow_wave * (values["forearm_swing"] * arm_speed * side_scale)
    elbow = 4.0 + np.logaddexp(0.0, elbow - 4.0)  # soft floor: the elbow is never straight
    hand = 8.0 + 3.0 * flex_wave / 14.4
    shrug = {"Z": 0.9 * raise_ + 0.6 * sf * np.cos(4.0 * np.pi * (phase - 0.2)),
             "Y": 0.6 * raise_ + 0.15 * lean + values["shoulder_forward"]}
    angles: dict[str, dict[str, np.ndarray | float]] = {}
    for index, side in enumerate(("Left", "Right")):
        angles[f"{side}Shoulder"] = shrug
        angles[f"{side}Arm"] = {"Y": flexion[index], "Z": 90.0 - abduction[index], "X": 5.0}
        angles[f"{side}ForeArm"] = {"Y": elbow[index]}
        angles[f"{side}Hand"] = {"Z": hand[index]}
    return channels_of_joints(angles, frames)
