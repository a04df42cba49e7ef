"""Leg targets of the legs sub-motion: where the feet go and how bent the stance knees are.

Both legs are computed at once: every per-frame array has ``2F`` rows, the left leg's F
frames and then the right leg's (whose cycle starts half a cycle later).

* **Footprints** along the stride integral D(φ) at ±``step_width``/2 with 7° toe-out; the
  flat ankle lies under the hip at ≈45 % of stance.
* **Stance roll-over** over three fixed pivots — the heel sole point (heel rocker, toe up at
  strike), the whole sole (foot flat), the ToeBase joint with the toes flat (forefoot rocker,
  the heel rising slowly, then fast) — so the supporting point never moves.
* **Swing path** of the ankle from the toe-off pose to the next heel-strike pose:
  minimum-jerk, slightly front-loaded, lifted early.
* **Stance knee curve** that the pelvis height is chosen from
  (:func:`actorsh.motion.pelvis.root_position`).

Steered by ``speed`` (through the walk's speed factor and stance fraction), ``walk_ratio``
(stride length, through the timeline), ``step_width``, ``foot_lift`` (swing lift, strike
pitch), ``heaviness`` (flatter strike, deeper loading knee), ``knee_crouch`` (extra stance
knee flexion) and the per-cycle stride-length and step-width fluctuations (``regularity``).
:mod:`actorsh.motion.legs` then solves the legs to reach these targets.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import smootherstep, smoothstep
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL, foot_rotation
from actorsh.motion.variation import PeriodicNoise

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming, Timeline

SWING_FRONT_LOAD = 0.85
SWING_LIFT_BASE, SWING_LIFT_SPEED = 2.0, 5.0  # cm of extra ankle lift, and per unit speed factor
SWING_LIFT_RISE, SWING_LIFT_FALL = 0.7, 2.2  # shape of the lift: peaks at ≈24 % of swing


@dataclass(frozen=True)
class LegTargets:
    """Both feet's targets over the frames; rows are ``2F`` (left leg, then right leg).

    Attributes
    ----------
    ankle : np.ndarray
        ``(2F, 3)`` world ankle (Foot joint) targets, cm.
    stance_pitch : np.ndarray
        ``(2F,)`` world foot pitch (toe up +, degrees) of the stance roll-over; swing rows
        are meaningless until :func:`actorsh.motion.legs.foot_pitch`.
    after_heel_rocker : np.ndarray
        ``(2F,)`` bool: the stance foot is flat or rolling over the ball.
    ball_point : np.ndarray
        ``(2F, 3)`` world ToeBase joint of the current footprint (the forefoot pivot).
    boundary_pitch : tuple[float, float]
        Foot pitch at toe-off (negative, heel up) and at heel strike (toe up), degrees.
    toe_extension : np.ndarray
        ``(2F,)`` toe extension (toes up +), degrees.
    stance : np.ndarray
        ``(2F,)`` bool: the foot is in stance.
    swing : np.ndarray
        ``(2F,)`` progress through swing, 0…1 (0 in stance).
    knee_target : np.ndarray
        ``(2F,)`` knee flexion (degrees) the root height is chosen for: the natural stance
        curve, and 1.5° (reach only) in swing.
    forward : np.ndarray
        ``(2F, 3)`` unit heading of the foot; the knee points along it.
    yaw : np.ndarray
        ``(2F,)`` heading in degrees: 7° toe-out, +7 for the left foot, −7 for the right.
    """

    ankle: np.ndarray
    stance_pitch: np.ndarray
    after_heel_rocker: np.ndarray
    ball_point: np.ndarray
    boundary_pitch: tuple[float, float]
    toe_extension: np.ndarray
    stance: np.ndarray
    swing: np.ndarray
    knee_target: np.ndarray
    forward: np.ndarray
    yaw: np.ndarray


def leg_targets(values: Mapping[str, float], timing: GaitTiming, timeline: Timeline, noise: PeriodicNoise) -> LegTargets:
    """World ankle targets, stance foot pitch, toe angle and knee targets of both feet.

    Stance (``u < stance``): heel rocker about the heel sole point, foot flat, then forefoot
    rocker about the ToeBase joint with the toes flat — the pivot never moves. Swing: from
    the toe-off pose to the next heel-strike pose along a smooth lifted path; its foot pitch
    is set later from the shank (:func:`actorsh.motion.legs.foot_pitch`).

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``step_width``, ``foot_lift``, ``heaviness``,
        ``knee_crouch``).
    timing : GaitTiming
        The walk's timing (speed factor, stance fraction).
    timeline : Timeline
        Phase per frame, shape ``(F,)``, and the stride integral D(φ).
    noise : PeriodicNoise
        The walk's per-cycle fluctuations (channel 3: step width).

    Returns
    -------
    LegTargets
        Rows ``(2F, …)``: left leg, then right leg.
    """
    frames = timeline.phase.shape[0]
    side_sign = np.repeat([1.0, -1.0], frames)  # +1 left, −1 right
    offset = np.repeat([0.0, 0.5], frames)  # the right leg's cycle starts half a cycle later
    phase = np.tile(timeline.phase, 2)
    sf = timing.speed_factor
    stance = timing.stance
    leg_phase = phase - offset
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
        width = values["step_width"] * (1.0 + 0.5 * noise(k + offset, 3))
        return np.stack([side_sign * width / 2.0, np.full_like(z, skeleton.ANKLE_HEIGHT), z], axis=-1)

    rest_rot = foot_rotation(yaw, np.zeros_like(yaw))
    heel_rel = rest_rot @ ANKLE_TO_HEEL
    ball_rel = rest_rot @ ANKLE_TO_BALL
    current = flat_ankle(cycle)
    following = flat_ankle(cycle + 1.0)

    # Stance roll-over.
    q = np.clip(u / stance, 0.0, 1.0)
    q_flat, q_off = 0.15, 0.68
    push = smoothstep((q - q_off) / (1.0 - q_off)) ** 2  # the heel rises slowly, then fast
    pitch_stance = np.where(
        q < q_flat, strike_pitch * (1.0 - smoothstep(q / q_flat)), np.where(q < q_off, 0.0, -toeoff_pitch * push)
    )
    rot_stance = foot_rotation(yaw, pitch_stance)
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
    start_rot = foot_rotation(yaw, np.full_like(yaw, -toeoff_pitch))
    end_rot = foot_rotation(yaw, np.full_like(yaw, strike_pitch))
    swing_start = ball_point + start_rot @ -ANKLE_TO_BALL
    swing_end = following + heel_rel + end_rot @ -ANKLE_TO_HEEL
    # Minimum-jerk transport, slightly front-loaded: the foot is near its landing spot well
    # before heel strike, as in real terminal swing.
    progress = smootherstep(s**SWING_FRONT_LOAD)
    lift = (SWING_LIFT_BASE + SWING_LIFT_SPEED * sf) * foot_lift
    peak = SWING_LIFT_RISE / (SWING_LIFT_RISE + SWING_LIFT_FALL)
    bump = s**SWING_LIFT_RISE * (1.0 - s) ** SWING_LIFT_FALL / (peak**SWING_LIFT_RISE * (1.0 - peak) ** SWING_LIFT_FALL)
    ankle_swing = swing_start + (swing_end - swing_start) * progress[:, None]
    ankle_swing[:, 1] += lift * bump
    toe_swing = toeoff_pitch * (1.0 - smoothstep(s / 0.35))

    forward = np.stack([np.sin(np.deg2rad(yaw)), np.zeros_like(yaw), np.cos(np.deg2rad(yaw))], axis=1)
    return LegTargets(
        ankle=np.where(in_stance[:, None], ankle_stance, ankle_swing),
        stance_pitch=pitch_stance,
        after_heel_rocker=q >= q_flat,
        ball_point=ball_point,
        boundary_pitch=(-toeoff_pitch, strike_pitch),
        toe_extension=np.where(in_stance, toe_stance, toe_swing),
        stance=in_stance,
        swing=np.where(in_stance, 0.0, s),
        knee_target=_knee_target(values, sf, q, in_stance),
        forward=forward,
        yaw=yaw,
    )


def _knee_target(values: Mapping[str, float], sf: float, q: np.ndarray, in_stance: np.ndarray) -> np.ndarray:
    """Knee flexion (degrees) the root height is chosen for, shape ``(2F,)``.

    In stance the natural curve (§1.2, §5.9): ≈3° at strike, a loading peak of
    4 + 12·sf + 10·heaviness degrees at ≈12 % of the cycle, +12° toward toe-off, plus
    ``knee_crouch``; ``q`` is the progress through stance (0…1). A swing leg only has to
    reach its target (the IK keeps ≥ 1° flexion).
    """
    loading = 4.0 + 12.0 * sf + 10.0 * values["heaviness"]
    crouch = values["knee_crouch"]
    knee_stance = 3.0 + crouch + loading * np.sin(np.pi * np.clip(q / 0.45, 0.0, 1.0)) ** 2 + 12.0 * smoothstep((q - 0.6) / 0.4)
    return np.where(in_stance, knee_stance, 1.5)
