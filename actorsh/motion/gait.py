"""The walking generator: control parameters → a looping, foot-planted walk.

The walk is built from hierarchical, independent sub-motions over gait phase φ (0 at left
initial contact; the right side runs half a cycle later):

* **pelvis, trunk, head, arms** — Fourier series (harmonics 1–3 of the normative curves in
  :mod:`actorsh.motion.fourier`) whose means and amplitudes the parameters steer;
* **legs** — footprints laid by stride length and step width, a foot roll-over (heel rocker →
  foot flat → forefoot rocker) that keeps the stance foot's pivot fixed on the floor, a
  swing path with a clearance guarantee, and two-bone IK from the hip to the ankle;
* **root** — forward position from the stride (with the inverted-pendulum speed change), lateral
  sway toward the stance leg, and a height chosen so the stance knee follows a natural
  flexion curve: the vertical bob (twice per stride, lowest after heel strike) emerges from
  the legs rather than being painted on.

Everything is a function of phase, and the seeded per-cycle fluctuations are periodic over
the loop, so the last frame flows into the first. See ``docs/generator.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np
from scipy.ndimage import gaussian_filter1d, maximum_filter1d, minimum_filter1d

from actorsh.errors import UsageError
from actorsh.motion import fourier, skeleton
from actorsh.motion.kinematics import axis_rotation, euler_to_matrix, matrix_to_euler_zxy, unwrap_degrees
from actorsh.motion.params import make_params
from actorsh.motion.variation import periodic_pink_noise

J = skeleton.JOINT_INDEX
THIGH = skeleton.THIGH_LENGTH
SHANK = skeleton.SHANK_LENGTH

# Sole geometry relative to the ankle (Foot joint), foot frame, foot flat.
ANKLE_TO_BALL = np.array(skeleton.JOINTS[J["LeftToeBase"]].offset)  # ToeBase joint
ANKLE_TO_HEEL = skeleton.HEEL_OFFSET
DORSIFLEXION_COMFORT = 36.0
"""Stance dorsiflexion (degrees) above which the heel starts to rise."""
SWING_FRONT_LOAD = 0.85
SWING_LIFT_BASE, SWING_LIFT_SPEED = 2.0, 5.0  # cm of extra ankle lift, and per unit speed factor
SWING_LIFT_RISE, SWING_LIFT_FALL = 0.7, 2.2  # shape of the lift: peaks at ≈24 % of swing
MAX_BOB_CM = 10.0
"""Largest vertical bob that ``vertical_bounce`` > 1 may produce."""
SWING_REACH_SLACK = 2.0
"""How far (cm) the root may sit above the height at which a swing leg reaches its target
at heel strike; earlier in swing the leg may fall further short (it is in the air)."""
BALL_CLEARANCE = 5.4
"""Minimum height (cm) of the ToeBase joint while the swing foot moves fast, so that the
skating measure (contact = height < 5 cm) never counts the swinging foot."""


@dataclass(frozen=True)
class GaitTiming:
    """Spatio-temporal numbers derived from speed and walk ratio."""

    speed: float  # m/s
    cadence: float  # steps/min
    step_length: float  # m
    stride_time: float  # s
    stance: float  # fraction of the cycle a foot is on the ground
    speed_factor: float  # speed relative to a free walk (1.35 m/s), clipped

    @property
    def stride_length(self) -> float:
        """Stride (two steps) in metres."""
        return 2.0 * self.step_length


def gait_timing(params: Mapping[str, float]) -> GaitTiming:
    """Cadence, step length and stance fraction from ``speed`` and ``walk_ratio``.

    With walk ratio r = step length / cadence (gait-facts.md §1.1, §5.12) and speed
    v = step length · cadence / 60, cadence = √(60 v / r). Stance fraction follows speed as
    in Schwartz 2008 (§1.5): 68 % very slow … 56 % very fast.
    """
    speed = params["speed"]
    ratio_m = params["walk_ratio"] / 100.0
    cadence = float(np.sqrt(60.0 * speed / ratio_m))
    stance = float(np.interp(speed, [0.3, 0.8, 1.35, 2.0], [0.68, 0.63, 0.60, 0.56]))
    return GaitTiming(
        speed=speed,
        cadence=cadence,
        step_length=ratio_m * cadence,
        stride_time=120.0 / cadence,
        stance=stance,
        speed_factor=float(np.clip(speed / 1.35, 0.3, 1.5)),
    )


@dataclass
class Motion:
    """A generated walk: per-joint ZXY channel angles and root positions over frames.

    Attributes
    ----------
    euler : np.ndarray
        Shape ``(F, J, 3)``: rotation channels (Z, X, Y) in degrees per joint.
    root_positions : np.ndarray
        Shape ``(F, 3)``: Hips position in cm.
    fps : float
        Frames per second.
    phase : np.ndarray
        Shape ``(F,)``: gait phase in cycles from the first left initial contact.
    stance : np.ndarray
        Shape ``(F, 2)``: whether the left / right foot is in stance.
    cycle_starts : np.ndarray
        Frames at which left initial contacts begin whole cycles.
    """

    euler: np.ndarray
    root_positions: np.ndarray
    fps: float
    phase: np.ndarray
    stance: np.ndarray
    cycle_starts: np.ndarray
    params: dict[str, float] = field(default_factory=dict)
    timing: GaitTiming | None = None

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.euler.shape[0])

    def dof_angles(self) -> np.ndarray:
        """Anatomical angles of the 40 walking DOFs, shape ``(F, 40)`` in degrees."""
        return skeleton.dof_angles(self.euler)


# ---------------------------------------------------------------- small curve helpers


def _smoothstep(x: np.ndarray) -> np.ndarray:
    """Cubic ease 0→1 with zero slope at both ends (input clipped to [0, 1])."""
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def _smootherstep(x: np.ndarray) -> np.ndarray:
    """Quintic ease 0→1 with zero slope and curvature at both ends (minimum-jerk shape)."""
    x = np.clip(x, 0.0, 1.0)
    return x * x * x * (x * (6.0 * x - 15.0) + 10.0)


def _sharpen(phase: np.ndarray, sharpness: float) -> np.ndarray:
    """Warp gait phase so oscillations dwell at their extremes and rush between them.

    θ' = θ − κ sin(2θ)/2 keeps the extremes (θ = 0, π) and the zero crossings in place but
    makes the motion between them quicker: higher acceleration and jerk for κ > 0, the
    "strong, sudden" Effort quality of anger and joy (gait-facts.md §3).
    """
    angle = 2.0 * np.pi * phase
    return (angle - sharpness * np.sin(2.0 * angle) / 2.0) / (2.0 * np.pi)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of ``(F, 3)`` arrays (np.cross has a large fixed overhead)."""
    return np.stack(
        [a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2], a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]],
        axis=1,
    )


def _leg_length(knee_deg: np.ndarray) -> np.ndarray:
    """Hip-to-ankle distance for a knee flexion (law of cosines), cm."""
    knee = np.deg2rad(knee_deg)
    return np.sqrt(THIGH**2 + SHANK**2 + 2.0 * THIGH * SHANK * np.cos(knee))


def _foot_rotation(yaw_deg: np.ndarray, pitch_deg: np.ndarray) -> np.ndarray:
    """World foot orientation: heading ``yaw`` then ``pitch`` (toe up +), shape ``(F, 3, 3)``."""
    # Ry(yaw) · Rx(−pitch), written out: this runs several times per walk.
    pitch = np.deg2rad(np.asarray(pitch_deg, dtype=float))
    yaw = np.broadcast_to(np.deg2rad(yaw_deg), pitch.shape)
    cos_yaw, sin_yaw = np.cos(yaw), np.sin(yaw)
    cos_p, sin_p = np.cos(pitch), -np.sin(pitch)
    result = np.empty(pitch.shape + (3, 3))
    result[..., 0, 0], result[..., 0, 1], result[..., 0, 2] = cos_yaw, sin_yaw * sin_p, sin_yaw * cos_p
    result[..., 1, 0], result[..., 1, 1], result[..., 1, 2] = 0.0, cos_p, -sin_p
    result[..., 2, 0], result[..., 2, 1], result[..., 2, 2] = -sin_yaw, cos_yaw * sin_p, cos_yaw * cos_p
    return result


# ---------------------------------------------------------------- the generator


@dataclass(frozen=True)
class _Phase:
    """Gait phase per frame and the stride-length integral D(φ) (cm) evaluator."""

    phase: np.ndarray  # (F,)
    cycles: int
    stride_cm: float
    grid: np.ndarray  # (G,) phases 0…cycles
    length_noise: np.ndarray  # (G,) ∫ stride-length fluctuation, periodic (zero at both ends)

    def distance(self, phase: np.ndarray) -> np.ndarray:
        """Cumulative forward progression D(φ) in cm (periodic increments over the loop)."""
        wrapped = np.mod(phase, self.cycles)
        return self.stride_cm * (phase + np.interp(wrapped, self.grid, self.length_noise))


def generate(
    params: Mapping[str, float] | None = None,
    *,
    cycles: int | None = None,
    seconds: float | None = None,
    fps: float = 60.0,
    seed: int = 0,
) -> Motion:
    """Synthesize a walk.

    Parameters
    ----------
    params
        Overrides of the defaults in :mod:`actorsh.motion.params` (checked against ranges).
    cycles, seconds
        Length as whole gait cycles, or as a duration rounded to whole cycles (default 2
        cycles). Whole cycles keep the loop seamless.
    fps
        Frame rate, 10–240.
    seed
        Seed of the per-cycle fluctuations; the same inputs give the same walk.

    Returns
    -------
    Motion
    """
    values = make_params(params)
    if not (10.0 <= fps <= 240.0):
        raise UsageError(f"fps は 10〜240 で指定してください（{fps}）", f"fps must be 10..240, not {fps}")
    timing = gait_timing(values)
    if cycles is None:
        cycles = 2 if seconds is None else max(1, int(round(seconds / timing.stride_time)))
    if not (1 <= cycles <= 1000):
        raise UsageError(f"周期数は 1〜1000 です（{cycles}）", f"cycles must be 1..1000, not {cycles}")
    n_frames = max(4, int(round(cycles * timing.stride_time * fps)))
    rng = np.random.default_rng(seed)
    cv = 0.005 + 0.045 * (1.0 - values["regularity"])
    noise = periodic_pink_noise(rng, cycles, channels=6, std=cv)

    # Phase per frame: time(φ) = T·(φ + ∫noise) is monotone and periodic in its increments.
    grid = np.linspace(0.0, cycles, 64 * cycles + 1)
    time_grid = grid + noise.integral(grid, 0)
    time_grid *= cycles / time_grid[-1]
    phase = np.interp(np.arange(n_frames) * cycles / n_frames, time_grid, grid)
    # Stride length fluctuates with stride time (correlated) plus a part of its own.
    length_noise = 0.6 * noise.integral(grid, 0) + 0.8 * noise.integral(grid, 1)
    timeline = _Phase(phase, cycles, timing.stride_length * 100.0, grid, length_noise)

    upper = _upper_body(values, timing, phase, noise, rng)
    legs = _legs(values, timing, timeline, upper["pelvis"], fps, noise)

    euler = np.zeros((n_frames, len(skeleton.JOINTS), 3))
    euler[:, J["Hips"]] = upper["pelvis"]
    for joint_name, channels in upper["channels"].items():
        euler[:, J[joint_name]] = channels
    for joint_name, channels in legs["channels"].items():
        euler[:, J[joint_name]] = channels
    # IK-derived channels can cross ±180° between frames; keep them continuous.
    legs_idx = [J[name] for name in legs["channels"]]
    if np.any(np.abs(np.diff(euler[:, legs_idx], axis=0)) > 180.0):
        euler[:, legs_idx] = unwrap_degrees(euler[:, legs_idx], axis=0)

    stance = legs["stance"]
    left_contact = np.flatnonzero(np.diff(np.floor(phase), prepend=-1.0) > 0)
    return Motion(
        euler=euler,
        root_positions=legs["root"],
        fps=float(fps),
        phase=phase,
        stance=stance,
        cycle_starts=left_contact,
        params=values,
        timing=timing,
    )


def _soft_clip(values: np.ndarray, low: float, high: float, knee: float = 4.0) -> np.ndarray:
    """Clip into [low, high] with smooth (softplus) shoulders ``knee`` degrees wide."""
    margin = min(knee, (high - low) / 4.0)
    inner_low, inner_high = low + margin, high - margin
    if values.min() >= inner_low and values.max() <= inner_high:
        return values
    above = values - inner_high
    below = inner_low - values
    result = np.where(above > 0, inner_high + margin * np.tanh(above / margin), values)
    return np.where(below > 0, inner_low - margin * np.tanh(below / margin), result)


def _channels_from_anatomical(joint: str, angles: Mapping[str, np.ndarray], frames: int) -> np.ndarray:
    """ZXY channel values of ``joint`` from anatomical DOF angles keyed by axis.

    Each angle is softly clipped into its documented range, so extreme parameter
    combinations saturate like a real joint instead of breaking it.
    """
    result = np.zeros((frames, 3))
    for dof in _DOFS_OF_JOINT[joint]:
        if dof.axis in angles:
            angle = _soft_clip(np.broadcast_to(angles[dof.axis], (frames,)), dof.low, dof.high)
            result[:, skeleton.CHANNEL_AXES.index(dof.axis)] = dof.sign * angle
    return result


_DOFS_OF_JOINT: dict[str, list[skeleton.Dof]] = {
    joint.name: [dof for dof in skeleton.DOFS if dof.joint == joint.name] for joint in skeleton.JOINTS
}


def _upper_body(
    values: Mapping[str, float], timing: GaitTiming, phase: np.ndarray, noise: object, rng: np.random.Generator
) -> dict:
    """Pelvis, trunk, head and arm channels: Fourier sub-motions steered by the parameters."""
    frames = phase.shape[0]
    sf = timing.speed_factor
    sharp = 0.9 * max(0.0, values["energy"] - 0.3)
    warped = _sharpen(phase, sharp)
    amp_noise = 1.0 + noise(phase, 2)  # type: ignore[operator]
    asym = 1.0 + rng.uniform(-0.03, 0.03)  # small left/right asymmetry of arm swing

    # Pelvis (world): amplitudes grow with speed (gait-facts.md §1.5).
    pelvis_scale = 0.45 + 0.55 * sf
    basis = fourier.HarmonicBasis(phase)
    impacts = _impacts(phase)
    tilt = fourier.PELVIS_TILT.oscillation(basis) * pelvis_scale + 1.2 * values["heaviness"] * impacts
    obliquity = fourier.PELVIS_OBLIQUITY.oscillation(basis) * pelvis_scale * (0.75 + 0.25 * values["lateral_sway"])
    rotation = fourier.PELVIS_ROTATION.oscillation(basis) * pelvis_scale * values["pelvis_rotation"] * amp_noise
    pelvis = {"X": tilt, "Z": obliquity, "Y": rotation}

    # Trunk: the thorax counter-rotates against the pelvis and stays nearly upright.
    arm_drive = 0.35 + 0.65 * values["arm_swing"]
    thorax_yaw = fourier.THORAX_ROTATION_LAB.oscillation(warped) * sf * arm_drive
    spine_yaw = thorax_yaw - rotation
    lean_sway = 1.6 * values["lateral_sway"] * np.sin(2.0 * np.pi * phase)
    spine_bend = obliquity + lean_sway
    trunk_bob = 0.8 * sf * np.cos(4.0 * np.pi * (warped - 0.05)) + 1.5 * values["heaviness"] * impacts
    lean = values["trunk_lean"]
    spine = {"X": 0.4 * lean + 0.4 * trunk_bob - tilt, "Z": 0.4 * spine_bend, "Y": 0.4 * spine_yaw}
    chest = {"X": 0.6 * lean + 0.6 * trunk_bob, "Z": 0.6 * spine_bend, "Y": 0.6 * spine_yaw}

    # Head: stabilised in the world (the neck cancels trunk motion), pitched by head_pitch.
    head_pitch = values["head_pitch"]
    neck = {"X": 0.4 * head_pitch - 0.5 * lean - trunk_bob}
    # The glance curve is the last use of rng here, so skipping it at 0 changes nothing else.
    glance = values["glance"] * _glance_curve(phase, rng) if values["glance"] > 0 else 0.0
    head = {"X": 0.6 * head_pitch - 0.2 * lean, "Y": -0.8 * thorax_yaw + glance}

    # Arms: swing against the legs (the left arm peaks forward at ≈48 % of the left cycle).
    arm_speed = float(np.clip(timing.speed / 1.35, 0.35, 1.5))
    chest_pitch = lean + trunk_bob
    arms: dict[str, dict[str, np.ndarray]] = {}
    for side, offset, side_scale in (("Left", 0.0, asym), ("Right", 0.5, 1.0 / asym)):
        side_phase = fourier.HarmonicBasis(_sharpen(phase + offset, sharp))
        swing = values["arm_swing"] * arm_speed * side_scale * amp_noise
        flexion = -5.0 + 0.8 * chest_pitch + fourier.SHOULDER_FLEXION.oscillation(side_phase) * swing
        abduction = values["arm_out"] + 0.3 * fourier.SHOULDER_ABDUCTION.oscillation(side_phase) * swing
        elbow = values["elbow_flexion"] + fourier.ELBOW_FLEXION.oscillation(side_phase) * (
            values["forearm_swing"] * arm_speed * side_scale
        )
        elbow = 4.0 + np.logaddexp(0.0, elbow - 4.0)  # soft floor: the elbow is never straight
        raise_ = values["shoulder_raise"]
        arms[f"{side}Shoulder"] = {
            "Z": 0.9 * raise_ + 0.6 * sf * np.cos(4.0 * np.pi * (phase - 0.2)),
            "Y": 0.6 * raise_ + 0.15 * lean,
        }
        arms[f"{side}Arm"] = {"Y": flexion, "Z": 90.0 - abduction, "X": np.full(frames, 5.0)}
        arms[f"{side}ForeArm"] = {"Y": elbow}
        arms[f"{side}Hand"] = {"Z": 8.0 + 3.0 * fourier.SHOULDER_FLEXION.oscillation(side_phase) / 14.4}

    channels = {
        "Spine": _channels_from_anatomical("Spine", spine, frames),
        "Chest": _channels_from_anatomical("Chest", chest, frames),
        "Neck": _channels_from_anatomical("Neck", neck, frames),
        "Head": _channels_from_anatomical("Head", head, frames),
    }
    for joint_name, angles in arms.items():
        channels[joint_name] = _channels_from_anatomical(joint_name, angles, frames)
    pelvis_channels = _channels_from_anatomical("Hips", pelvis, frames)
    return {"channels": channels, "pelvis": pelvis_channels}


def _impacts(phase: np.ndarray) -> np.ndarray:
    """A short jolt after each heel strike (φ = 0 and 0.5), peak 1."""
    since_strike = np.mod(phase, 0.5)
    return np.exp(-(((since_strike - 0.04) / 0.035) ** 2))


def _glance_curve(phase: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Slow looking-around yaw, periodic over the loop, values in about [-1, 1]."""
    cycles = max(1, int(np.ceil(phase[-1] if phase.size else 1)))
    harmonics = np.arange(1, 4)
    weights = rng.uniform(0.3, 1.0, size=3) / harmonics
    offsets = rng.uniform(0.0, 2.0 * np.pi, size=3)
    # At least one glance per cycle for one-cycle loops; otherwise about one per two cycles.
    base = max(1.0, cycles / 2.0)
    curve = np.sum(weights * np.sin(2.0 * np.pi * phase[:, None] * harmonics * base / cycles + offsets), axis=1)
    return curve / max(1e-9, np.sum(weights))


def _legs(
    values: Mapping[str, float],
    timing: GaitTiming,
    timeline: _Phase,
    pelvis_channels: np.ndarray,
    fps: float,
    noise: object,
) -> dict:
    """Footprints, foot roll-over and swing, root trajectory, and leg IK.

    Order matters: ankle targets → root (height from the stance knees) → IK pass 1 → swing
    foot pitch from the shank → clearance lift → IK pass 2.
    """
    phase = timeline.phase
    frames = phase.shape[0]
    sf = timing.speed_factor
    stride = timeline.stride_cm

    # Root forward progression with the inverted-pendulum speed change: slowest at
    # mid-stance (≈21 % and 71 %), fastest in double support (gait-facts.md §5.2).
    speed_swing = 0.06 + 0.10 * values["energy"]
    root_z = timeline.distance(phase) + stride * speed_swing / (4.0 * np.pi) * np.sin(4.0 * np.pi * phase + 0.50)
    # Lateral sway toward the stance leg, larger when slow (Orendurff 2004).
    sway_cm = (1.6 + 1.6 * (1.5 - sf) / 1.2) * values["lateral_sway"]
    root_x = sway_cm * np.cos(2.0 * np.pi * (phase - 0.3))

    pelvis_rot = euler_to_matrix(pelvis_channels, "ZXY")  # (F, 3, 3)
    # Both legs are computed at once: rows 0…F−1 are the left leg, F…2F−1 the right.
    side_sign = np.repeat([1.0, -1.0], frames)
    side_offset = np.repeat([0.0, 0.5], frames)
    feet = _foot_path(values, timing, timeline, side_sign, side_offset, noise)
    hip_offsets = np.concatenate(
        [pelvis_rot @ np.array(skeleton.JOINTS[J[f"{side}UpLeg"]].offset) for side in ("Left", "Right")]
    )
    root_y = _root_height(values, feet, hip_offsets, root_x, root_z, frames / timeline.cycles)
    root = np.stack([root_x, root_y, root_z], axis=1)

    hip = np.tile(root, (2, 1)) + hip_offsets
    first = _two_bone_ik(hip, feet["ankle"], feet["forward"])
    _limit_dorsiflexion(feet, first["shank_rot"])
    pitch = _swing_pitch(feet, first["shank_rot"])
    rotation = _foot_rotation(feet["yaw"], pitch)
    ankle = _ensure_clearance(feet["ankle"], rotation, feet["toe_extension"], feet["stance"], feet["swing"], fps)
    leg = _two_bone_ik(hip, ankle, feet["forward"])
    pelvis_both = np.concatenate([pelvis_rot, pelvis_rot])
    hip_channels = matrix_to_euler_zxy(np.swapaxes(pelvis_both, 1, 2) @ leg["thigh_rot"])
    knee_channels = matrix_to_euler_zxy(np.swapaxes(leg["thigh_rot"], 1, 2) @ leg["shank_rot"])
    ankle_channels = matrix_to_euler_zxy(np.swapaxes(leg["shank_rot"], 1, 2) @ rotation)
    toe_channels = np.zeros((2 * frames, 3))
    toe_channels[:, 1] = -feet["toe_extension"]  # toes up is −X (skeleton sign)

    channels: dict[str, np.ndarray] = {}
    for index, side in enumerate(("Left", "Right")):
        rows = slice(index * frames, (index + 1) * frames)
        channels[f"{side}UpLeg"] = hip_channels[rows]
        channels[f"{side}Leg"] = knee_channels[rows]
        channels[f"{side}Foot"] = ankle_channels[rows]
        channels[f"{side}ToeBase"] = toe_channels[rows]
    stance_mask = feet["stance"].reshape(2, frames).T
    root[:, 2] -= root[0, 2]  # start at the origin; angles are unaffected
    return {"channels": channels, "root": root, "stance": stance_mask}


def _root_height(
    values: Mapping[str, float],
    feet: Mapping[str, np.ndarray],
    hip_offsets: np.ndarray,
    root_x: np.ndarray,
    root_z: np.ndarray,
    frames_per_cycle: float,
) -> np.ndarray:
    """Hips height (cm) per frame: as high as every supporting knee's natural curve allows.

    Each stance leg proposes the root height at which its knee would be at its target
    flexion, each swing leg the height at which it still reaches its ankle target; the
    lowest proposal keeps every foot within reach. ``vertical_bounce`` then deepens or
    flattens the bob without ever exceeding that reach. Rows of ``feet`` and
    ``hip_offsets`` are both legs stacked (left, then right).
    """
    frames = root_x.shape[0]
    hip_xz = np.stack([np.tile(root_x, 2) + hip_offsets[:, 0], np.tile(root_z, 2) + hip_offsets[:, 2]], axis=1)
    horizontal = np.linalg.norm(feet["ankle"][:, [0, 2]] - hip_xz, axis=1)
    reach = _leg_length(feet["knee_target"])
    rise = np.sqrt(np.maximum(reach**2 - horizontal**2, 1.0))
    height = feet["ankle"][:, 1] + rise - hip_offsets[:, 1]
    # A swing foot may fall a little short of its target near heel strike rather than
    # dragging the whole body down early (the IK then stops at 1° knee flexion).
    slack = SWING_REACH_SLACK + 20.0 * (1.0 - _smoothstep((feet["swing"] - 0.7) / 0.3))
    proposals = np.where(feet["stance"], height, height + slack).reshape(2, frames)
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


def _foot_path(
    values: Mapping[str, float],
    timing: GaitTiming,
    timeline: _Phase,
    side_sign: np.ndarray,
    offset: np.ndarray,
    noise: object,
) -> dict:
    """World ankle targets, stance foot pitch and toe angle of both feet over the frames.

    Rows are (leg, frame) pairs: ``side_sign`` is +1 for the left leg and −1 for the right,
    ``offset`` the phase lag of that leg (0 and 0.5), both of shape ``(2F,)``.

    Stance (``u < stance``): heel rocker about the heel sole point, foot flat, then forefoot
    rocker about the ToeBase joint with the toes flat — the pivot never moves. Swing: from
    the toe-off pose to the next heel-strike pose along a smooth lifted path; its foot pitch
    is set later from the shank (:func:`_swing_pitch`).
    """
    phase = np.tile(timeline.phase, 2)
    sf = timing.speed_factor
    stance = timing.stance
    leg_phase = phase - offset  # the right leg's cycle starts half a cycle later
    cycle = np.floor(leg_phase)
    u = leg_phase - cycle
    in_stance = u < stance
    foot_lift = values["foot_lift"]

    # Foot pitch at heel strike (toe up) and at toe-off (heel up), degrees (gait-facts §5.1).
    strike_pitch = float(np.clip(6.0 + 14.0 * sf, 6.0, 24.0) * (1.0 - 0.4 * values["heaviness"]) * (0.7 + 0.3 * foot_lift))
    toeoff_pitch = float(np.clip(30.0 + 34.0 * sf, 30.0, 68.0))
    yaw = side_sign * 7.0  # toe-out (foot progression angle, §1.2)

    def flat_ankle(k: np.ndarray) -> np.ndarray:
        # Footprint: the flat ankle lies under the hip at ≈45 % of stance.
        z = timeline.distance(k + offset + 0.45 * stance)
        width = values["step_width"] * (1.0 + 0.5 * noise(k + offset, 3))  # type: ignore[operator]
        return np.stack([side_sign * width / 2.0, np.full_like(z, skeleton.ANKLE_HEIGHT), z], axis=-1)

    rest_rot = _foot_rotation(yaw, np.zeros_like(yaw))
    heel_rel = rest_rot @ ANKLE_TO_HEEL
    ball_rel = rest_rot @ ANKLE_TO_BALL
    current = flat_ankle(cycle)
    following = flat_ankle(cycle + 1.0)

    # Stance roll-over.
    q = np.clip(u / stance, 0.0, 1.0)
    q_flat, q_off = 0.15, 0.68
    push = _smoothstep((q - q_off) / (1.0 - q_off)) ** 2  # the heel rises slowly, then fast
    pitch_stance = np.where(
        q < q_flat, strike_pitch * (1.0 - _smoothstep(q / q_flat)), np.where(q < q_off, 0.0, -toeoff_pitch * push)
    )
    rot_stance = _foot_rotation(yaw, pitch_stance)
    heel_point = current + heel_rel
    ball_point = current + ball_rel
    ankle_heel_rocker = heel_point + np.einsum("fij,j->fi", rot_stance, -ANKLE_TO_HEEL)
    ankle_toe_rocker = ball_point + np.einsum("fij,j->fi", rot_stance, -ANKLE_TO_BALL)
    ankle_stance = np.where(
        (q < q_flat)[:, None], ankle_heel_rocker, np.where((q < q_off)[:, None], current, ankle_toe_rocker)
    )
    toe_stance = np.where(q >= q_off, toeoff_pitch * push, 0.0)

    # Swing path of the ankle: zero velocity at both ends, lifted early (heel rise ≈20 cm).
    s = np.clip((u - stance) / (1.0 - stance), 0.0, 1.0)
    start_rot = _foot_rotation(yaw, np.full_like(yaw, -toeoff_pitch))
    end_rot = _foot_rotation(yaw, np.full_like(yaw, strike_pitch))
    swing_start = ball_point + start_rot @ -ANKLE_TO_BALL
    swing_end = following + heel_rel + end_rot @ -ANKLE_TO_HEEL
    # Minimum-jerk transport, slightly front-loaded: the foot is near its landing spot well
    # before heel strike, as in real terminal swing.
    progress = _smootherstep(s**SWING_FRONT_LOAD)
    lift = (SWING_LIFT_BASE + SWING_LIFT_SPEED * sf) * foot_lift
    peak = SWING_LIFT_RISE / (SWING_LIFT_RISE + SWING_LIFT_FALL)
    bump = s**SWING_LIFT_RISE * (1.0 - s) ** SWING_LIFT_FALL / (peak**SWING_LIFT_RISE * (1.0 - peak) ** SWING_LIFT_FALL)
    ankle_swing = swing_start + (swing_end - swing_start) * progress[:, None]
    ankle_swing[:, 1] += lift * bump
    toe_swing = toeoff_pitch * (1.0 - _smoothstep(s / 0.35))

    # Natural stance-knee curve (degrees) that sets the root height (§1.2, §5.9); in late
    # swing the arriving leg aims at the heel-strike flexion.
    loading = 4.0 + 12.0 * sf + 10.0 * values["heaviness"]
    crouch = values["knee_crouch"]
    knee_stance = 3.0 + crouch + loading * np.sin(np.pi * np.clip(q / 0.45, 0.0, 1.0)) ** 2 + 12.0 * _smoothstep((q - 0.6) / 0.4)
    # A swing leg only has to reach its target (the IK keeps ≥ 1° flexion).
    knee_target = np.where(in_stance, knee_stance, 1.5)
    forward = np.stack([np.sin(np.deg2rad(yaw)), np.zeros_like(yaw), np.cos(np.deg2rad(yaw))], axis=1)
    return {
        "ankle": np.where(in_stance[:, None], ankle_stance, ankle_swing),
        "stance_pitch": pitch_stance,
        "after_heel_rocker": q >= q_flat,
        "ball_point": ball_point,
        "boundary_pitch": (-toeoff_pitch, strike_pitch),
        "toe_extension": np.where(in_stance, toe_stance, toe_swing),
        "stance": in_stance,
        "swing": np.where(in_stance, 0.0, s),
        "knee_target": knee_target,
        "forward": forward,
        "yaw": yaw,
    }


def _limit_dorsiflexion(foot: dict, shank_rot: np.ndarray) -> None:
    """Lift the heel (about the fixed ball) where a flat stance foot would over-dorsiflex.

    A deep crouch or a long fast stride inclines the shank beyond the ankle's range; people
    then rise onto the forefoot early. Rotating about the ToeBase joint keeps it planted.
    Updates ``foot["stance_pitch"]``, ``foot["ankle"]`` and ``foot["toe_extension"]``.
    """
    limit = DORSIFLEXION_COMFORT
    forward_axis = shank_rot[:, :, 2]
    shank_pitch = np.rad2deg(np.arctan2(forward_axis[:, 1], np.linalg.norm(forward_axis[:, [0, 2]], axis=1)))
    dorsiflexion = np.asarray(foot["stance_pitch"]) - shank_pitch
    flat_or_later = foot["stance"] & foot["after_heel_rocker"]
    excess = np.where(flat_or_later, np.logaddexp(0.0, (dorsiflexion - limit) / 2.0) * 2.0, 0.0)
    excess = np.where(excess > 0.05, excess, 0.0)
    if not np.any(excess):
        return
    pitch = np.asarray(foot["stance_pitch"]) - excess
    rotation = _foot_rotation(foot["yaw"], pitch)
    ball = foot["ball_point"]
    lifted = ball + np.einsum("fij,j->fi", rotation, -ANKLE_TO_BALL)
    foot["ankle"] = np.where((excess > 0)[:, None], lifted, foot["ankle"])
    foot["stance_pitch"] = pitch
    foot["toe_extension"] = np.where(excess > 0, foot["toe_extension"] + excess, foot["toe_extension"])


def _swing_pitch(foot: Mapping[str, object], shank_rot: np.ndarray) -> np.ndarray:
    """World foot pitch over the frames: roll-over in stance, shank-led in swing.

    In swing the ankle follows the normative curve relative to the shank (−13° plantar
    flexion after push-off → ≈+4° dorsiflexion → 0° at heel strike, gait-facts.md §1.2),
    blended at both ends into the exact toe-off and heel-strike poses of the stance phases.
    """
    s = np.asarray(foot["swing"])
    in_stance = np.asarray(foot["stance"])
    forward_axis = shank_rot[:, :, 2]  # the foot's forward axis when the ankle is at 0°
    shank_pitch = np.rad2deg(np.arctan2(forward_axis[:, 1], np.linalg.norm(forward_axis[:, [0, 2]], axis=1)))
    ankle = -13.0 * (1.0 - _smoothstep(s / 0.45)) + 4.0 * _smoothstep(s / 0.45) * (1.0 - _smoothstep((s - 0.7) / 0.3))
    shank_led = shank_pitch + ankle
    toe_off, strike = foot["boundary_pitch"]  # type: ignore[misc]
    boundary = toe_off + (strike - toe_off) * _smoothstep(s)
    weight = _smoothstep(s / 0.3) * _smoothstep((1.0 - s) / 0.25)
    swing = weight * shank_led + (1.0 - weight) * boundary
    return np.where(in_stance, np.asarray(foot["stance_pitch"]), swing)


def _ensure_clearance(
    ankle: np.ndarray,
    rotation: np.ndarray,
    toe_extension: np.ndarray,
    in_stance: np.ndarray,
    swing_progress: np.ndarray,
    fps: float,
) -> np.ndarray:
    """Raise the swing ankle so the moving foot clears the floor and the contact threshold.

    The ToeBase joint must stay above :data:`BALL_CLEARANCE` whenever it moves faster than
    0.3 m/s, and no sole point may go below 0.5 cm during swing. The deficit is spread in
    time (max filter, then Gaussian, per leg and circular over the loop) and windowed to
    zero at toe-off and heel strike. Rows are both legs stacked, shape ``(2F, …)``.
    """
    ball = ankle + np.einsum("fij,j->fi", rotation, ANKLE_TO_BALL)
    heel = ankle + np.einsum("fij,j->fi", rotation, ANKLE_TO_HEEL)
    toe_rot = rotation @ axis_rotation("X", np.deg2rad(-toe_extension))
    toe = ball + np.einsum("fij,j->fi", toe_rot, skeleton.TOE_OFFSET)
    per_leg = ball[:, [0, 2]].reshape(2, -1, 2)
    speed = np.linalg.norm(np.gradient(per_leg, axis=1), axis=2).reshape(-1) * fps / 100.0  # m/s
    low_ball = np.where(speed > 0.3, BALL_CLEARANCE - ball[:, 1], 0.0)
    low_sole = 0.5 - np.minimum(heel[:, 1], toe[:, 1])
    deficit = np.where(in_stance, 0.0, np.maximum(np.maximum(low_ball, low_sole), 0.0))
    if not np.any(deficit > 0.0):
        return ankle
    width = max(3, int(round(0.08 * fps)))
    spread = maximum_filter1d(deficit.reshape(2, -1), size=width, axis=1, mode="wrap")
    spread = gaussian_filter1d(spread, sigma=max(1.0, 0.02 * fps), axis=1, mode="wrap").reshape(-1) * 1.15 + 0.05
    window = _smoothstep(swing_progress / 0.06) * _smoothstep((1.0 - swing_progress) / 0.06)
    raised = ankle.copy()
    raised[:, 1] += np.where(in_stance, 0.0, np.maximum(spread, deficit) * window)
    return raised


def _two_bone_ik(hip: np.ndarray, ankle_target: np.ndarray, forward: np.ndarray) -> dict[str, np.ndarray]:
    """Analytic hip–knee–ankle IK in world space.

    Parameters
    ----------
    hip, ankle_target
        World positions, shape ``(F, 3)``.
    forward
        Direction the knee points (the foot's heading), shape ``(3,)``.

    Returns
    -------
    dict
        ``thigh_rot`` and ``shank_rot``: world rotations, shape ``(F, 3, 3)``, whose local
        X axis is the knee hinge and local −Y the bone direction (the rest pose's frame).
    """
    reach = ankle_target - hip
    distance = np.linalg.norm(reach, axis=1)
    longest = _leg_length(np.full_like(distance, 1.0))  # the knee never fully locks
    clamped = np.clip(distance, abs(THIGH - SHANK) + 1.0, longest)
    along = reach / distance[:, None]
    knee_dir = forward - np.sum(forward * along, axis=1, keepdims=True) * along
    knee_dir /= np.linalg.norm(knee_dir, axis=1, keepdims=True)
    cos_hip = (THIGH**2 + clamped**2 - SHANK**2) / (2.0 * THIGH * clamped)
    sin_hip = np.sqrt(np.clip(1.0 - cos_hip**2, 0.0, 1.0))
    knee = hip + THIGH * (cos_hip[:, None] * along + sin_hip[:, None] * knee_dir)
    ankle = hip + clamped[:, None] * along
    hinge = _cross(knee_dir, along)
    hinge /= np.linalg.norm(hinge, axis=1, keepdims=True)

    def bone_frame(down: np.ndarray) -> np.ndarray:
        up = -down / np.linalg.norm(down, axis=1, keepdims=True)
        return np.stack([hinge, up, _cross(hinge, up)], axis=2)

    return {"thigh_rot": bone_frame(knee - hip), "shank_rot": bone_frame(ankle - knee)}
