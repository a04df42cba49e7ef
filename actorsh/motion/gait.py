"""The walking generator: control parameters → a looping, foot-planted walk.

The walk is composed of hierarchical, independent sub-motions over gait phase φ (0 at left
initial contact; the right side runs half a cycle later), one module each:

* :mod:`~actorsh.motion.pelvis` — pelvis tilt, obliquity and rotation (Fourier series), and
  the root's path: forward along the stride with the inverted-pendulum speed change, lateral
  sway toward the stance leg, and a height chosen so the stance knees follow a natural
  flexion curve (the vertical bob emerges from the legs rather than being painted on);
* :mod:`~actorsh.motion.trunk` — lumbar spine and thorax, counter-rotating against the pelvis;
* :mod:`~actorsh.motion.arms` — shoulders, elbows and wrists swinging against the legs;
* :mod:`~actorsh.motion.head` — neck and head, stabilised in the world, with a glance;
* legs — :mod:`~actorsh.motion.leg_targets` lays footprints by stride length and step
  width, rolls the stance foot over fixed pivots (heel rocker → foot flat → forefoot rocker),
  plans the swing path and the stance knee curve; :mod:`~actorsh.motion.legs` solves the legs
  with two-bone IK (:mod:`~actorsh.motion.leg_ik`), an early heel rise where the ankle would
  over-dorsiflex, and a clearance guarantee for the swing foot.

This module derives the walk's timing (:func:`gait_timing`), its phase per frame with the
seeded per-cycle fluctuations (:class:`Timeline`), and composes the sub-motions into a
:class:`Motion` (:func:`generate`). Everything is a function of phase, and the fluctuations
are periodic over the loop, so the last frame flows into the first. See
``docs/generator.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Mapping

import numpy as np

from actorsh.errors import UsageError
from actorsh.motion import arms, head, leg_targets, legs, pelvis, skeleton, trunk
from actorsh.motion.curves import smoothstep
from actorsh.motion.kinematics import euler_zxy_to_matrix, unwrap_degrees
from actorsh.motion.params import make_params
from actorsh.motion.variation import AMPLITUDE, LENGTH, TIME, WalkVariation, draw_variation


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
    cadence = math.sqrt(60.0 * speed / ratio_m)
    stance = float(np.interp(speed, _STANCE_SPEEDS, _STANCE_FRACTIONS))
    return GaitTiming(
        speed=speed,
        cadence=cadence,
        step_length=ratio_m * cadence,
        stride_time=120.0 / cadence,
        stance=stance,
        speed_factor=min(max(speed / 1.35, 0.3), 1.5),
    )


_STANCE_SPEEDS = np.array([0.3, 0.8, 1.35, 2.0])
_STANCE_FRACTIONS = np.array([0.68, 0.63, 0.60, 0.56])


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


@dataclass(frozen=True)
class Timeline:
    """Gait phase per frame and the stride integral D(φ), shared by the sub-motions.

    Attributes
    ----------
    phase : np.ndarray
        Shape ``(F,)``: gait phase in cycles per frame (stride-time fluctuations included).
    cycles : int
        Loop length in gait cycles.
    stride_cm : float
        Mean stride length in cm.
    grid : np.ndarray
        Shape ``(G,)``: phases 0…``cycles`` at which ``length_noise`` is sampled.
    length_noise : np.ndarray
        Shape ``(G,)``: ∫ stride-length fluctuation, periodic (zero at both ends).
    """

    phase: np.ndarray
    cycles: int
    stride_cm: float
    grid: np.ndarray
    length_noise: np.ndarray

    def distance(self, phase: np.ndarray) -> np.ndarray:
        """Cumulative forward progression D(φ) in cm (periodic increments over the loop), same shape as ``phase``."""
        wrapped = np.mod(phase, self.cycles)
        return self.stride_cm * (phase + np.interp(wrapped, self.grid, self.length_noise))


PAUSE_CYCLES = 0.07
"""How long (in gait phase) a hesitation's slow-down is spread over, centred in double support."""


@lru_cache(maxsize=16)
def _phase_grid(cycles: int) -> np.ndarray:
    """Phases 0…``cycles``, 64 per cycle, shape ``(64 · cycles + 1,)`` (read-only: made once per length)."""
    grid = np.linspace(0.0, cycles, 64 * cycles + 1)
    grid.flags.writeable = False
    return grid


def make_timeline(values: Mapping[str, float], timing: GaitTiming, cycles: int, fps: float,
                  variation: WalkVariation, rng: np.random.Generator) -> Timeline:
    """Gait phase per frame and the stride integral of a loop of ``cycles``.

    time(φ) = T·(φ + ∫ stride-time noise + pauses) is monotone and periodic in its increments,
    so the loop stays seamless. ``hesitation`` > 0 adds pauses (drawn from ``rng``): about one
    every 2 / hesitation cycles, at a random cycle, in the double support after the left or the
    right heel strike, lasting up to 0.6 s × hesitation, during which the walker all but stops
    (feet planted, arms and trunk held).
    """
    grid = _phase_grid(cycles)
    time_noise = variation.cycle.integral(grid, TIME)
    time_grid = grid + time_noise
    time_grid *= cycles / time_grid[-1]
    hesitation = values["hesitation"]
    if hesitation > 0.0:
        count = int(rng.binomial(cycles, min(1.0, 0.5 * hesitation)))
        starts = rng.choice(cycles, size=count, replace=False) if count else np.zeros(0, dtype=int)
        sides = rng.integers(0, 2, size=count) * 0.5
        lengths = rng.uniform(0.25, 0.6, size=count) * hesitation / timing.stride_time  # in cycles
        for centre, extra in zip(starts + sides + 0.05, lengths):
            time_grid = time_grid + extra * smoothstep((grid - centre) / PAUSE_CYCLES + 0.5)
    total = float(time_grid[-1])
    n_frames = max(4, int(round(total * timing.stride_time * fps)))
    phase = np.interp(np.arange(n_frames) * total / n_frames, time_grid, grid)
    # Stride length fluctuates with stride time (correlated) plus a part of its own.
    length_noise = 0.6 * time_noise + 1.1 * variation.cycle.integral(grid, LENGTH)
    return Timeline(phase, cycles, timing.stride_length * 100.0, grid, length_noise)


_FIRST_LEG = skeleton.JOINT_INDEX["LeftUpLeg"]
"""The legs' eight joints follow each other in the skeleton from here, in the order
:func:`actorsh.motion.legs.leg_channels` returns them (``tests/motion/test_gait.py`` checks it),
so their channels are written as one block."""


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
    # The walk's random draws, in this order: its variation (cycle noise, drifts, asymmetries),
    # the hesitation pauses (only when hesitation > 0), the glances (only when glance > 0).
    rng = np.random.default_rng(seed)
    variation = draw_variation(rng, cycles, values["regularity"])
    timeline = make_timeline(values, timing, cycles, fps, variation, rng)
    phase = timeline.phase
    n_frames = phase.shape[0]

    # Upper body.
    amplitude_noise = 1.0 + variation.cycle(phase, AMPLITUDE)
    drifts = variation.drift.all(phase)
    pelvis_pose = pelvis.pelvis_angles(values, timing, phase, amplitude_noise)
    hips_channels = pelvis_pose.channels()
    trunk_motion = trunk.trunk_motion(values, timing, phase, pelvis_pose, drifts)
    upper = {
        **trunk_motion.channels,
        **arms.arm_channels(values, timing, phase, trunk_motion, amplitude_noise, drifts, variation.arm_ratio),
        **head.head_channels(values, phase, trunk_motion, drifts, rng),
    }

    # Legs and root. Order matters: stance targets → root (height from the stance knees) →
    # heel rise, swing plan and leg IK. The legs see one extra sample before and after the
    # loop (the loop continues there), so every swing lies between two stance poses.
    pelvis_rot = euler_zxy_to_matrix(hips_channels)  # (F, 3, 3)
    rot_ext = np.concatenate([pelvis_rot[-1:], pelvis_rot, pelvis_rot[:1]])
    hips_ext = legs.hip_offsets(rot_ext)  # (2(F + 2), 3): each leg's loop frames are its rows 1…F
    extended = np.concatenate([[phase[-1] - cycles], phase, [float(cycles)]])
    all_targets = leg_targets.leg_targets(values, timing, timeline, variation, extended)
    targets = all_targets.inner(1, n_frames + 1)
    hips = hips_ext.reshape(2, n_frames + 2, 3)[:, 1 : n_frames + 1].reshape(-1, 3)
    root = pelvis.root_position(values, timing, timeline, targets, hips, variation)
    loop = np.array([0.0, 0.0, timeline.stride_cm * cycles])
    root_ext = np.concatenate([root[-1:] - loop, root, root[:1] + loop])
    knee_peak, retraction = leg_targets.swing_shape(values, timing)
    leg_ext = legs.leg_channels(all_targets, root_ext, rot_ext, hips_ext, fps, knee_peak, retraction)
    leg_channels = {name: channels[1 : n_frames + 1] for name, channels in leg_ext.items()}
    root[:, 2] -= root[0, 2]  # start at the origin; angles are unaffected

    # Every joint's channels written into one array (joints without a sub-motion stay 0).
    euler = np.zeros((n_frames, len(skeleton.JOINTS), 3))
    for name, channels in {"Hips": hips_channels, **upper, **leg_channels}.items():
        euler[:, skeleton.JOINT_INDEX[name]] = channels
    # IK-derived channels can cross ±180° between frames; keep them continuous. The leg
    # joints are consecutive in the skeleton, in the order the legs return them.
    leg_block = euler[:, _FIRST_LEG : _FIRST_LEG + len(leg_channels)]  # (F, 8, 3), a view
    if (np.abs(leg_block[1:] - leg_block[:-1]) > 180.0).any():
        leg_block[:] = unwrap_degrees(leg_block, axis=0)

    stance = targets.stance.reshape(2, n_frames).T
    cycle = np.floor(phase)
    left_contact = np.concatenate([cycle[:1] > -1.0, cycle[1:] > cycle[:-1]]).nonzero()[0]
    return Motion(
        euler=euler,
        root_positions=root,
        fps=float(fps),
        phase=phase,
        stance=stance,
        cycle_starts=left_contact,
        params=values,
        timing=timing,
    )
