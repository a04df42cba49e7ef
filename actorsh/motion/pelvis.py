"""The pelvis sub-motion: the Hips joint's rotation and the root's path through space.

* **Rotation** — tilt, obliquity and rotation are harmonics 1–3 of the normative curves
  (:mod:`actorsh.motion.fourier`) whose amplitudes grow with speed (gait-facts.md §1.5).
  Steered by ``speed``, ``pelvis_rotation`` (rotation amplitude), ``lateral_sway``
  (obliquity), ``heaviness`` (a tilt jolt at heel strike) and, through the per-cycle
  amplitude fluctuation, ``regularity``.
* **Position** — forward progression along the stride integral D(φ) with the
  inverted-pendulum speed change (``energy``), lateral sway toward the stance leg
  (``lateral_sway``, larger when slow), and a height that lets every stance knee follow its
  natural flexion curve (the legs' :attr:`~actorsh.motion.leg_targets.LegTargets.knee_target`, steered
  by ``speed``, ``heaviness`` and ``knee_crouch``): the vertical bob emerges from the legs,
  and ``vertical_bounce`` deepens or flattens it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping

import numpy as np
from scipy.ndimage import gaussian_filter1d, minimum_filter1d

from actorsh.motion import fourier
from actorsh.motion.curves import channels_from_anatomical, heel_impacts, smoothstep
from actorsh.motion.leg_ik import leg_length

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming, Timeline
    from actorsh.motion.leg_targets import LegTargets

MAX_BOB_CM = 10.0
"""Largest vertical bob that ``vertical_bounce`` > 1 may produce."""
SWING_REACH_SLACK = 2.0
"""How far (cm) the root may sit above the height at which a swing leg reaches its target
at heel strike; earlier in swing the leg may fall further short (it is in the air)."""


@dataclass(frozen=True)
class PelvisAngles:
    """Anatomical pelvis angles in degrees, each of shape ``(F,)`` (before the soft limits).

    Attributes
    ----------
    tilt : np.ndarray
        Anterior tilt (``Hips.X``).
    obliquity : np.ndarray
        Obliquity, left up + (``Hips.Z``).
    rotation : np.ndarray
        Rotation, left forward + (``Hips.Y``).
    """

    tilt: np.ndarray
    obliquity: np.ndarray
    rotation: np.ndarray

    def channels(self) -> np.ndarray:
        """The Hips rotation channels (Z, X, Y), shape ``(F, 3)``, softly limited to range."""
        angles = {"X": self.tilt, "Z": self.obliquity, "Y": self.rotation}
        return channels_from_anatomical("Hips", angles, self.tilt.shape[0])


def pelvis_angles(
    values: Mapping[str, float], timing: GaitTiming, phase: np.ndarray, amplitude_noise: np.ndarray
) -> PelvisAngles:
    """Pelvis tilt, obliquity and rotation over the frames.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``heaviness``, ``lateral_sway``, ``pelvis_rotation``).
    timing : GaitTiming
        The walk's timing (its ``speed_factor`` scales the amplitudes).
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``.
    amplitude_noise : np.ndarray
        Per-cycle amplitude factor ≈ 1, shape ``(F,)`` (shared with the arms).

    Returns
    -------
    PelvisAngles
    """
    pelvis_scale = 0.45 + 0.55 * timing.speed_factor
    basis = fourier.HarmonicBasis(phase)
    tilt = fourier.PELVIS_TILT.oscillation(basis) * pelvis_scale + 1.2 * values["heaviness"] * heel_impacts(phase)
    obliquity = fourier.PELVIS_OBLIQUITY.oscillation(basis) * pelvis_scale * (0.75 + 0.25 * values["lateral_sway"])
    rotation = fourier.PELVIS_ROTATION.oscillation(basis) * pelvis_scale * values["pelvis_rotation"] * amplitude_noise
    return PelvisAngles(tilt=tilt, obliquity=obliquity, rotation=rotation)


def root_position(
    values: Mapping[str, float],
    timing: GaitTiming,
    timeline: Timeline,
    targets: LegTargets,
    hip_offsets: np.ndarray,
) -> np.ndarray:
    """World position of the Hips joint (cm) over the frames, before the start is moved to 0.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``energy``, ``lateral_sway``, ``vertical_bounce``).
    timing : GaitTiming
        The walk's timing: the sway is larger when its ``speed_factor`` is small.
    timeline : Timeline
        Phase per frame and the stride integral D(φ).
    targets : LegTargets
        Both legs' ankle targets and knee targets, rows ``(2F,)`` (left, then right).
    hip_offsets : np.ndarray
        Hip joints relative to the root in the world, shape ``(2F, 3)`` (left, then right).

    Returns
    -------
    np.ndarray
        Shape ``(F, 3)``: lateral X, height Y, forward Z.
    """
    phase = timeline.phase
    sf = timing.speed_factor
    # Forward progression with the inverted-pendulum speed change: slowest at mid-stance
    # (≈21 % and 71 %), fastest in double support (gait-facts.md §5.2).
    speed_swing = 0.06 + 0.10 * values["energy"]
    root_z = timeline.distance(phase) + timeline.stride_cm * speed_swing / (4.0 * np.pi) * np.sin(
        4.0 * np.pi * phase + 0.50
    )
    # Lateral sway toward the stance leg, larger when slow (Orendurff 2004).
    sway_cm = (1.6 + 1.6 * (1.5 - sf) / 1.2) * values["lateral_sway"]
    root_x = sway_cm * np.cos(2.0 * np.pi * (phase - 0.3))
    frames_per_cycle = phase.shape[0] / timeline.cycles
    root_y = _root_height(values, targets, hip_offsets, root_x, root_z, frames_per_cycle)
    return np.stack([root_x, root_y, root_z], axis=1)


def _root_height(
    values: Mapping[str, float],
    targets: LegTargets,
    hip_offsets: np.ndarray,
    root_x: np.ndarray,
    root_z: np.ndarray,
    frames_per_cycle: float,
) -> np.ndarray:
    """Hips height (cm) per frame, shape ``(F,)``: as high as every supporting knee allows.

    Each stance leg proposes the root height at which its knee would be at its target
    flexion, each swing leg the height at which it still reaches its ankle target; the
    lowest proposal keeps every foot within reach. ``vertical_bounce`` then deepens or
    flattens the bob without ever exceeding that reach. Rows of ``targets`` and
    ``hip_offsets`` are both legs stacked (left, then right); ``root_x`` and ``root_z`` have
    shape ``(F,)``.
    """
    frames = root_x.shape[0]
    hip_xz = np.stack([np.tile(root_x, 2) + hip_offsets[:, 0], np.tile(root_z, 2) + hip_offsets[:, 2]], axis=1)
    horizontal = np.linalg.norm(targets.ankle[:, [0, 2]] - hip_xz, axis=1)
    reach = leg_length(targets.knee_target)
    rise = np.sqrt(np.maximum(reach**2 - horizontal**2, 1.0))
    height = targets.ankle[:, 1] + rise - hip_offsets[:, 1]
    # A swing foot may fall a little short of its target near heel strike rather than
    # dragging the whole body down early (the IK then stops at 1° knee flexion).
    slack = SWING_REACH_SLACK + 20.0 * (1.0 - smoothstep((targets.swing - 0.7) / 0.3))
    proposals = np.where(targets.stance, height, height + slack).reshape(2, frames)
    supported = proposals.min(axis=0)
    # The envelope drops abruptly when a foot lands; a smoothed erosion starts the descent
    # before heel strike, and the final minimum keeps every stance foot within reach.
    window = max(3, int(round(0.08 * frames_per_cycle)))
    eroded = minimum_filter1d(supported, size=window, mode="wrap")
    root_y = np.minimum(gaussian_filter1d(eroded, sigma=window / 4.0, mode="wrap"), supported)
    bounce = values["vertical_bounce"]
    if bounce >= 1.0:
        # Deepen the bob, but never beyond ≈10 cm peak to peak (a bouncing, not a squatting walk).
        natural = max(root_y.max() - root_y.min(), 1e-6)
        bounce = min(bounce, max(1.0, MAX_BOB_CM / natural))
        return root_y.max() - bounce * (root_y.max() - root_y)
    return root_y.min() + bounce * (root_y - root_y.min())
