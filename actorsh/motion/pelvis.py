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

from actorsh.motion import fourier
from actorsh.motion.curves import channels_from_anatomical, heel_impacts
from actorsh.motion.leg_ik import leg_length
from actorsh.motion.leg_stance import ankle_about_ball, heel_for_dorsiflexion
from actorsh.motion.leg_targets import path_offset

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming, Timeline
    from actorsh.motion.leg_targets import LegTargets
    from actorsh.motion.variation import WalkVariation

SPRING_TOP = 0.27
"""Phase of the bob's highs (mid-stance, gait-facts.md §1.4); a springy walk dips half a step
away from them, just after each landing."""
JOLT_CM, JOLT_PEAK = 1.6, 0.03
"""Depth (cm, at heaviness 1) and timing (cycles after contact) of a heavy footfall's dip."""
PELVIS_CURVES = (fourier.PELVIS_TILT, fourier.PELVIS_OBLIQUITY, fourier.PELVIS_ROTATION)
TIPTOE_HEEL_UP = 55.0
"""Heel-up pitch (°) with which a late-stance leg is assumed to reach when bounding the root
height: well short of the foot's range, so the toe rocker always has room."""
HARD_KNEE = 2.5
"""The root never sits higher than every stance leg reaches with this knee flexion (°)."""
HARD_KNEE_REACH = float(leg_length(np.array(HARD_KNEE)))
"""Hip-to-ankle distance (cm) at :data:`HARD_KNEE`."""
MAX_BOB_CM = 10.0
"""Largest vertical bob (cm) a walk may have: a bouncing, not a squatting walk."""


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
    tilt_wave, obliquity_wave, rotation_wave = fourier.oscillations(PELVIS_CURVES, fourier.HarmonicBasis(phase))
    tilt = tilt_wave * pelvis_scale + 1.2 * values["heaviness"] * heel_impacts(phase)
    obliquity = obliquity_wave * pelvis_scale * (0.75 + 0.25 * values["lateral_sway"])
    rotation = rotation_wave * pelvis_scale * values["pelvis_rotation"] * amplitude_noise
    return PelvisAngles(tilt=tilt, obliquity=obliquity, rotation=rotation)


def root_position(
    values: Mapping[str, float],
    timing: GaitTiming,
    timeline: Timeline,
    targets: LegTargets,
    hip_offsets: np.ndarray,
    variation: WalkVariation,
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
    variation : WalkVariation
        The walk's path wander (the pelvis follows the footprints' wandering line).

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
    root_x = sway_cm * np.cos(2.0 * np.pi * (phase - 0.3)) + path_offset(values, variation, phase)
    root_y = _root_height(values, targets, hip_offsets, root_x, root_z, phase) - heel_jolt(values, phase)
    bob = float(np.ptp(root_y))
    if bob > MAX_BOB_CM:  # lowering the highs keeps every foot within reach
        root_y = root_y.min() + (root_y - root_y.min()) * (MAX_BOB_CM / bob)
    return np.stack([root_x, root_y, root_z], axis=1)


def heel_jolt(values: Mapping[str, float], phase: np.ndarray) -> np.ndarray:
    """How far (cm) a heavy footfall drops the pelvis just after each heel strike, shape ``(F,)``.

    ``heaviness``² × :data:`JOLT_CM` (less when ``vertical_bounce`` < 1), a quick dip peaking
    3 % of a cycle after contact (zero,
    with zero slope, at contact): the body is caught hard, the stomp of anger (gait-facts.md
    §3: "strong, sudden, high peak acceleration, stomping"). Lowering the pelvis never costs
    a foot its reach; the landing knee bends a little more.
    """
    since = np.mod(phase, 0.5) / JOLT_PEAK
    depth = JOLT_CM * values["heaviness"] ** 2 * min(1.0, values["vertical_bounce"])  # a flat walk stays flat
    return depth * since**2 * np.exp(2.0 * (1.0 - since))


def _bridge_landings(height: np.ndarray) -> np.ndarray:
    """``height`` (shape ``(F,)``, periodic over the loop; ∞ where no leg carries the body)
    with each heel strike bridged by a cubic.

    The frames where no leg sets the height (late stance, until the other foot lands) are
    replaced by the Hermite cubic that joins the last frame before with the first one after
    (the landing foot's first stance frame), with their values and one-sided slopes.
    """
    frames = height.shape[0]
    inside = ~np.isfinite(height)
    if not inside.any() or inside.all():
        return height
    tiled = np.concatenate([height, height, height])
    window = np.concatenate([inside, inside, inside])
    index = np.arange(3 * frames)
    before = np.maximum.accumulate(np.where(window, -1, index))
    after = np.minimum.accumulate(np.where(window, 3 * frames, index)[::-1])[::-1]
    rows = window[frames : 2 * frames].nonzero()[0] + frames
    a, b = before[rows], after[rows]
    span = (b - a).astype(float)
    t = (rows - a) / span
    slope_a = (tiled[a] - tiled[a - 1]) * span
    # Arriving no faster than level: the pelvis is lowest at the landing, not just before it.
    slope_b = np.minimum((tiled[b + 1] - tiled[b]) * span, 0.0)
    t2, t3 = t * t, t * t * t
    bridged = height.copy()
    bridged[rows - frames] = ((2 * t3 - 3 * t2 + 1) * tiled[a] + (t3 - 2 * t2 + t) * slope_a
                              + (3 * t2 - 2 * t3) * tiled[b] + (t3 - t2) * slope_b)
    return bridged


def _root_height(
    values: Mapping[str, float],
    targets: LegTargets,
    hip_offsets: np.ndarray,
    root_x: np.ndarray,
    root_z: np.ndarray,
    phase: np.ndarray,
) -> np.ndarray:
    """Hips height (cm) per frame, shape ``(F,)``: where the supporting knees are at their natural flexion.

    Each leg that carries the body (:attr:`LegTargets.proposes`: from contact to
    mid-stance) proposes the root height at which its knee is at its natural flexion, with its
    heel raised first where the ankle would over-dorsiflex
    (:func:`actorsh.motion.leg_stance.heel_for_dorsiflexion`); the lowest proposal is the
    height, bridged by a cubic from mid-stance to the next landing. It never exceeds what every
    stance leg reaches with its knee at :data:`HARD_KNEE` (a late-stance leg with its heel up
    :data:`TIPTOE_HEEL_UP`). ``vertical_bounce`` then flattens the bob by lowering its highs
    or deepens it with a smooth dip around each landing. Rows of ``targets`` and ``hip_offsets`` are both
    legs stacked (left, then right); ``root_x``, ``root_z`` and ``phase`` have shape ``(F,)``.
    """
    frames = root_x.shape[0]
    hip_x = np.concatenate([root_x, root_x]) + hip_offsets[:, 0]
    hip_z = np.concatenate([root_z, root_z]) + hip_offsets[:, 2]

    def height_for(rows: np.ndarray | slice, ankle: np.ndarray, reach: np.ndarray | float) -> np.ndarray:
        horizontal2 = (ankle[:, 0] - hip_x[rows]) ** 2 + (ankle[:, 2] - hip_z[rows]) ** 2
        return ankle[:, 1] + np.sqrt(np.maximum(reach**2 - horizontal2, 1.0)) - hip_offsets[rows, 1]

    every = slice(None)
    ankle = targets.ankle
    knee = np.where(targets.stance, targets.knee_target, 0.0)
    height = height_for(every, ankle, leg_length(knee))
    free = (targets.proposes & targets.heel_free).nonzero()[0]
    if free.size:
        hip = np.stack([hip_x[free], height[free] + hip_offsets[free, 1], hip_z[free]], axis=1)
        design = -targets.stance_pitch[free]
        raised = heel_for_dorsiflexion(hip, targets.ball_point[free], targets.forward[free], design)
        if (raised > design + 1e-9).any():
            ankle = ankle.copy()
            ankle[free] = ankle_about_ball(targets.ball_point[free], targets.forward[free], raised)
            height[free] = height_for(free, ankle[free], leg_length(knee[free]))
    straight = height_for(every, ankle, HARD_KNEE_REACH)
    trailing = (targets.stance & ~targets.proposes).nonzero()[0]
    if trailing.size:
        tiptoe = ankle_about_ball(targets.ball_point[trailing], targets.forward[trailing], np.full(trailing.size, TIPTOE_HEEL_UP))
        straight[trailing] = height_for(trailing, tiptoe, HARD_KNEE_REACH)
    natural = np.where(targets.proposes, height, np.inf).reshape(2, frames).min(axis=0)
    reach = np.where(targets.stance, straight, np.inf).reshape(2, frames).min(axis=0)
    natural = np.where(np.isfinite(natural), np.minimum(natural, reach), natural)
    # From mid-stance to the other foot's landing no knee sets the height: the root descends
    # on the cubic from the stance leg's natural height (and slope) to the landing leg's just
    # at contact (near full extension a millimetre of height is a degree of knee), and the
    # stance leg follows through its heel. It never goes above what every stance leg reaches
    # with its knee at HARD_KNEE.
    root_y = np.minimum(_bridge_landings(natural), reach)
    # vertical_bounce < 1 flattens the bob by lowering its highs; > 1 adds a smooth second
    # harmonic that lowers the pelvis around each landing (springy, not jolting), up to
    # MAX_BOB_CM. Lowering never costs reach.
    natural_bob = max(float(np.ptp(root_y)), 1e-9)
    bounce = values["vertical_bounce"]
    if bounce <= 1.0:
        return root_y.min() + bounce * (root_y - root_y.min())
    extra = min((bounce - 1.0) * natural_bob, MAX_BOB_CM - natural_bob)
    return root_y - max(extra, 0.0) * 0.5 * (1.0 - np.cos(4.0 * np.pi * (phase - SPRING_TOP)))
