"""Leg targets of the legs sub-motion: footprints, stance roll-over, stance knee curve.

Both legs are computed at once: every per-frame array has ``2F`` rows, the left leg's F
samples and then the right leg's (whose cycle starts half a cycle later). ``F`` is whatever
phase array the caller passes (the composer adds one sample before and after the loop so
that every swing has a stance frame on both sides).

* **Footprints** along the stride integral D(φ) at ±``step_width``/2 with 7° toe-out; the
  flat ankle lies under the hip at ≈45 % of stance.
* **Stance roll-over** over three fixed pivots — the heel sole point (heel rocker, toe up at
  strike, flat by ≈9 % of the cycle), the whole sole (foot flat), the ToeBase joint with the
  toes flat (forefoot rocker: the heel rises from ≈39 % of the cycle, slowly, then faster,
  still rotating at toe-off), and in pre-swing the foot rolls about the toe tips — so the
  supporting point never moves (gait-facts.md §5.1).
  The heel-rise pitch here is the *design*; :mod:`actorsh.motion.leg_stance` raises it
  where the trailing knee or the ankle's range needs more.
* **Stance knee curve** (§1.2, §1.5, §5.9): ≈4° at contact, the loading-response flexion at
  ≈12 % of the cycle (speed-dependent as in Schwartz 2008), ≈3° more by mid-stance, and the
  pre-swing flexion toward toe-off. The root height is chosen from it
  (:func:`actorsh.motion.pelvis.root_position`) by the legs that carry the body
  (:attr:`LegTargets.proposes`: from contact to mid-stance); in late stance the knee keeps
  following it while the heel rises where that puts the ankle.

Steered by ``speed`` (speed factor and stance fraction), ``walk_ratio`` (stride length,
through the timeline), ``step_width``, ``path_wander`` (a path that is not a ruled line), ``foot_lift`` (strike pitch), ``heaviness`` (flatter,
quicker heel rocker, deeper loading knee), ``knee_crouch`` (extra stance knee flexion) and
the per-cycle step-width fluctuation (``regularity``); the walker's step asymmetry shifts
the left footprints a little.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import clamp, smoothstep
from actorsh.motion.leg_ankle import ankle_goal
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL
from actorsh.motion.variation import WIDTH, WalkVariation

if TYPE_CHECKING:
    from actorsh.motion.gait import GaitTiming, Timeline

FOOT_UNDER_HIP = 0.41
"""Fraction of stance at which the flat ankle is under the hip: 24.6 % of a free-speed cycle
(CGM2.3's thigh inclination and shank tilt cancel their horizontal reaches at 23–24 %; at 0.43
the stance thigh leaned ≈2.5° too far forward and the ankle read too plantar-flexed)."""
CARRY_UNTIL = 0.35
"""Leg phase until which a stance leg's knee curve sets the root height (≈ mid-stance, the bob's
high point); from there to the other foot's landing the root descends on a smooth curve and
the stance leg follows it through its heel (:mod:`actorsh.motion.leg_stance`)."""
FOOT_FLAT_Q = 0.13
"""Stance progress at which the heel rocker ends (foot flat) at heaviness 0 (7.8 % of a
free-speed cycle; CGM2.3's ankle leaves its loading plantar flexion at ≈6–8 %)."""
HEEL_RISE_Q = 0.63
"""Fraction of stance at which the design's heel starts to rise (38 % of a free-speed cycle;
:mod:`actorsh.motion.leg_stance` takes over from mid-stance)."""
TOE_ROCKER_S = 0.085
"""For the last TOE_ROCKER_S seconds of stance the foot and the toes, locked at their
extension, roll about the toe tips (the toe rocker, :mod:`actorsh.motion.leg_stance`), so the
ball leaves the floor slowly before the foot swings: it never slides near the floor (the
skating measure counts a joint below 5 cm moving faster than 0.5 m/s)."""
CONTACT_KNEE = 4.0
"""Knee flexion (°) the root height is chosen for at heel strike (3–7° in people)."""
SPEED_FACTORS = (0.3, 0.55, 0.8, 1.0, 1.25, 1.5)
"""Speed factors (speed / 1.35 m/s) of the tables below, from very slow to very fast."""
LOADING_FLEXION = (2.0, 4.0, 10.0, 17.0, 17.0, 17.0)
"""Loading-response knee flexion above the contact angle (°), Schwartz 2008 five speeds
(8 → 23° peaks, contact 5–9°) and CGM2.3 (22° at 7.5°: 14.5° above contact), gait-facts.md
§1.2, §1.5; at free speed a little above CGM2.3's, since the contact angle is lower."""
LOADING_PEAK_Q = 0.14
"""Stance progress of the loading-response knee's peak (8.4 % of a free-speed cycle; with the
root's bob the knee peaks at ≈11 %, CGM2.3's 12 %)."""
HEAVY_PEAK_DELAY = -0.05
"""How much sooner (stance progress per unit ``heaviness`` above 0.3, negative) a heavy walker's
loading knee peaks: のしのし's (heaviness 1) at 10.5 % of stance — the body stopped harder, the
pelvis's upward jolt after contact (the impact cue, heavy footfalls: gait-facts.md §4) larger."""
TOE_OFF_KNEE = (24.0, 29.0, 36.0, 44.0, 44.0, 46.0)
"""Knee flexion (°) at toe-off (CGM2.3 41°, Schwartz free 34°; less when slow): the stance
knee's design, which the late-stance heel (:mod:`actorsh.motion.leg_stance`) follows as far
as the ankle's push-off lets it; the measured knee at toe-off is a few degrees higher."""


@dataclass(frozen=True)
class LegTargets:
    """Both feet's targets over the samples; rows are ``2F`` (left leg, then right leg).

    Attributes
    ----------
    ankle : np.ndarray
        ``(2F, 3)`` world ankle (Foot joint) targets of the stance roll-over, cm (swing rows:
        the footprint's toe-off pose, replaced by :mod:`actorsh.motion.leg_swing`).
    stance_pitch : np.ndarray
        ``(2F,)`` world foot pitch (toe up +, degrees) of the roll-over; 0 in swing.
    heel_free : np.ndarray
        ``(2F,)`` bool: stance past the foot-flat phase, where the heel may rise about the ball.
    ball_point : np.ndarray
        ``(2F, 3)`` world ToeBase joint of the current footprint, toes flat (the forefoot pivot).
    toe_tip : np.ndarray
        ``(2F, 3)`` world toe tip of the current footprint (the pre-swing pivot).
    rocker : np.ndarray
        ``(2F,)`` progress 0…1 through pre-swing, the foot rolling about the toe tips
        (:data:`TOE_ROCKER_S`); 0 elsewhere.
    strike_pitch : float
        Foot pitch at heel strike (toe up), degrees.
    toe_extension : np.ndarray
        ``(2F,)`` toe extension (toes up +), degrees; the heel-up pitch while the toes lie flat.
    stance : np.ndarray
        ``(2F,)`` bool: the foot is in stance.
    leg_phase : np.ndarray
        ``(2F,)`` the leg's phase within its cycle, 0…1 (0 at its heel strike).
    swing : np.ndarray
        ``(2F,)`` progress through swing, 0…1 (0 in stance).
    knee_target : np.ndarray
        ``(2F,)`` stance knee flexion (degrees) of the natural curve; NaN in swing.
    proposes : np.ndarray
        ``(2F,)`` bool: stance rows whose knee target sets the root height (leg phase below
        :data:`CARRY_UNTIL`); later in stance the leg follows the root through its heel.
    forward : np.ndarray
        ``(2F, 3)`` unit heading of the foot; the knee points along it.
    yaw : np.ndarray
        ``(2F,)`` heading in degrees: 7° toe-out, +7 for the left foot, −7 for the right.
    toe_off_pitch : float
        Largest heel-up pitch of the design (reached at toe-off), degrees (positive).
    ankle_goal : np.ndarray
        ``(2F,)`` the normative ankle dorsiflexion (°) at the row's progress through stance
        or swing, at the walk's speed (:func:`actorsh.motion.leg_ankle.ankle_goal`).
    """

    ankle: np.ndarray
    stance_pitch: np.ndarray
    heel_free: np.ndarray
    ball_point: np.ndarray
    strike_pitch: float
    toe_extension: np.ndarray
    toe_tip: np.ndarray
    rocker: np.ndarray
    stance: np.ndarray
    leg_phase: np.ndarray
    swing: np.ndarray
    knee_target: np.ndarray
    proposes: np.ndarray
    forward: np.ndarray
    yaw: np.ndarray
    toe_off_pitch: float
    ankle_goal: np.ndarray

    def inner(self, start: int, stop: int) -> "LegTargets":
        """The targets of samples ``start:stop`` of each leg (rows stay left, then right)."""
        n = self.stance.shape[0] // 2

        def cut(array: np.ndarray) -> np.ndarray:
            rest = array.shape[1:]
            return array.reshape((2, n) + rest)[:, start:stop].reshape((-1,) + rest)  # each leg's rows

        return replace(self, **{name: cut(getattr(self, name)) for name in _ROW_FIELDS})


_ROW_FIELDS = ("ankle", "stance_pitch", "heel_free", "ball_point", "toe_extension", "toe_tip", "rocker", "stance", "leg_phase", "swing",
               "knee_target", "proposes", "forward", "yaw", "ankle_goal")

SWING_KNEE_PEAK = (0.70, 0.76, 0.93, 1.0, 1.03, 1.05)
"""Swing peak knee flexion relative to free speed (Schwartz 2008: 44.7 → 61.9°), at
:data:`SPEED_FACTORS`."""


def swing_shape(values: Mapping[str, float], timing: GaitTiming) -> tuple[float, float]:
    """The swing's peak knee flexion and thigh retraction (degrees).

    Peak 66° at free speed (CGM2.3 65 ± 4.7°, Schwartz 59°, the Bandai Namco sample 72°), lower
    when slow (:data:`SWING_KNEE_PEAK`);
    ``foot_lift`` scales it (0.4 → 73 %, a shuffle; 2 → 145 %, a high-stepping march). The
    thigh flexes 1.5° past its contact angle (CGM2.3 peaks 2.5° above its contact value).
    """
    peak = 66.0 * speed_table(timing, SWING_KNEE_PEAK) * (0.55 + 0.45 * values["foot_lift"])
    return peak, 0.0


def path_offset(values: Mapping[str, float], variation: WalkVariation, phase: np.ndarray) -> np.ndarray:
    """Sideways offset (cm) of the walking path at gait ``phase`` (any shape): ``path_wander``
    times the walk's slow path drift, so footprints and pelvis follow a gently wandering line."""
    return values["path_wander"] * variation.path(phase, 0)


_UP = np.array([0.0, 1.0, 0.0])
_HEEL_LEVER = float(np.hypot(ANKLE_TO_HEEL[1], ANKLE_TO_HEEL[2]))
_HEEL_ANGLE = float(np.arctan2(-ANKLE_TO_HEEL[1], -ANKLE_TO_HEEL[2]))
_BALL_LEVER = float(np.hypot(ANKLE_TO_BALL[1], ANKLE_TO_BALL[2]))
_BALL_ANGLE = float(np.arctan2(-ANKLE_TO_BALL[1], -ANKLE_TO_BALL[2]))
"""Heel→ankle and ball→ankle in the foot's (forward, up) plane, foot flat: length and angle."""


def speed_table(timing: GaitTiming, table: tuple[float, ...]) -> float:
    """A :data:`SPEED_FACTORS` table interpolated at the walk's speed factor."""
    return float(np.interp(timing.speed_factor, SPEED_FACTORS, table))


def leg_targets(
    values: Mapping[str, float], timing: GaitTiming, timeline: Timeline, variation: WalkVariation, phase: np.ndarray
) -> LegTargets:
    """World ankle targets, stance foot pitch, toe angle and knee targets of both feet.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``step_width``, ``foot_lift``, ``heaviness``,
        ``knee_crouch``).
    timing : GaitTiming
        The walk's timing (speed factor, stance fraction).
    timeline : Timeline
        The stride integral D(φ).
    variation : WalkVariation
        The walk's per-cycle step-width fluctuation, its step asymmetry and its path's wander.
    phase : np.ndarray
        Gait phase of the samples, shape ``(F,)`` (may extend past the loop).

    Returns
    -------
    LegTargets
        Rows ``(2F, …)``: left leg, then right leg.
    """
    frames = phase.shape[0]
    sf = timing.speed_factor
    stance = timing.stance
    leg_phase = np.concatenate([phase, phase - 0.5])  # the right leg's cycle starts half a cycle later
    cycle = np.floor(leg_phase)
    u = leg_phase - cycle
    in_stance = u < stance
    heaviness = values["heaviness"]

    # Foot pitch at heel strike (toe up) and the design's heel-up pitch at toe-off (§5.1).
    strike_pitch = float(clamp(6.0 + 14.0 * sf, 6.0, 24.0) * (1.0 - 0.4 * heaviness) * (0.7 + 0.3 * values["foot_lift"]))
    toe_off_pitch = float(clamp(40.0 + 24.0 * sf, 40.0, 72.0))
    yaw = np.repeat([7.0, -7.0], frames)  # toe-out (foot progression angle, §1.2), left then right

    def flat_ankle(k: np.ndarray, offset: np.ndarray, side_sign: np.ndarray) -> np.ndarray:
        # Footprint: the flat ankle lies under the hip at FOOT_UNDER_HIP of stance, the left
        # ones a little ahead or behind (the walker's step asymmetry), along the wandering path.
        under = k + offset + FOOT_UNDER_HIP * stance
        z = timeline.distance(under) + side_sign * variation.step_shift * 0.5 * timeline.stride_cm
        width = values["step_width"] * (1.0 + 0.5 * variation.cycle(k + offset, WIDTH))
        x = side_sign * width / 2.0 + path_offset(values, variation, under)
        return np.stack([x, np.full_like(z, skeleton.ANKLE_HEIGHT), z], axis=-1)

    # Each leg sets a footprint per cycle: the few footprints are laid once (flat ankle, the
    # foot's toe-out heading on the floor, sole points in its (forward, up) plane), then
    # looked up by every row.
    print_cycle, print_side, print_of_row = _footprints(cycle.reshape(2, frames))
    print_sign = np.array([1.0, -1.0])[print_side]
    print_yaw = print_sign * 7.0
    yaw_rad = np.deg2rad(print_yaw)
    print_forward = np.stack([np.sin(yaw_rad), np.zeros_like(yaw_rad), np.cos(yaw_rad)], axis=1)
    print_ankle = flat_ankle(print_cycle, np.array([0.0, 0.5])[print_side], print_sign)
    print_heel = print_ankle + print_forward * ANKLE_TO_HEEL[2] + _UP * ANKLE_TO_HEEL[1]
    print_ball = print_ankle + print_forward * ANKLE_TO_BALL[2] + _UP * ANKLE_TO_BALL[1]
    print_toe = print_ball + print_forward * skeleton.TOE_OFFSET[2] + _UP * skeleton.TOE_OFFSET[1]
    forward, current, heel_point, ball_point, toe_tip = (
        points[print_of_row] for points in (print_forward, print_ankle, print_heel, print_ball, print_toe)
    )

    # Roll-over: heel rocker (shorter when heavy: the foot slaps down), flat, forefoot.
    q = np.where(in_stance, u / stance, 1.0)
    q_flat = FOOT_FLAT_Q * (1.0 - 0.4 * heaviness)
    rise = clamp((q - HEEL_RISE_Q) / (1.0 - HEEL_RISE_Q), 0.0, 1.0)
    heel_up = toe_off_pitch * rise**2  # slowly, then faster; still rotating at toe-off
    # Pre-swing (the last TOE_ROCKER_S): the foot and the locked toes roll about the toe tips.
    rocker_span = min(0.4, TOE_ROCKER_S / (stance * timing.stride_time))  # fraction of stance
    rocker = np.where(in_stance, clamp((q - 1.0 + rocker_span) / rocker_span, 0.0, 1.0), 0.0)
    on_heel = q < q_flat  # the heel rocker
    pitch = np.where(on_heel, strike_pitch * (1.0 - smoothstep(q / q_flat)), -heel_up)
    # Pitch (toe up +) turns the foot about the pivot in its (forward, up) plane.
    turn = np.deg2rad(pitch)
    heel_pivot = np.where(on_heel[:, None], heel_point, ball_point)
    lever = np.where(on_heel, _HEEL_LEVER, _BALL_LEVER)
    angle = np.where(on_heel, _HEEL_ANGLE, _BALL_ANGLE) + turn
    rolled = heel_pivot + lever[:, None] * (np.cos(angle)[:, None] * forward + np.sin(angle)[:, None] * _UP)
    ankle = np.where((on_heel | (heel_up > 0.0))[:, None], rolled, current)
    swing_progress = (u - stance) / (1.0 - stance)  # meaningful in swing rows only
    return LegTargets(
        ankle=ankle,
        stance_pitch=np.where(in_stance, pitch, 0.0),
        heel_free=in_stance & ~on_heel,
        ball_point=ball_point,
        strike_pitch=strike_pitch,
        toe_extension=np.where(in_stance, heel_up, 0.0),
        toe_tip=toe_tip,
        rocker=rocker,
        stance=in_stance,
        leg_phase=u,
        swing=np.where(in_stance, 0.0, swing_progress),
        knee_target=np.where(in_stance, stance_knee(values, timing, q), np.nan),
        proposes=in_stance & (u < CARRY_UNTIL),
        forward=forward,
        yaw=yaw,
        toe_off_pitch=toe_off_pitch,
        ankle_goal=ankle_goal(sf, in_stance, np.where(in_stance, q, swing_progress)),
    )


def _footprints(cycle: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The footprints of both legs and the footprint of every row.

    Parameters
    ----------
    cycle : np.ndarray
        Shape ``(2, F)``: each row's cycle index (whole numbers as floats), left leg then right.

    Returns
    -------
    print_cycle, print_side : np.ndarray
        Shape ``(P,)``: the cycle index and the leg (0 left, 1 right) of every footprint, each
        leg's cycles from its first to its last.
    print_of_row : np.ndarray
        Shape ``(2F,)``: the footprint of each row (left rows, then right rows).
    """
    first, last = cycle.min(axis=1), cycle.max(axis=1)
    counts = (last - first).astype(int) + 1
    print_cycle = np.concatenate([np.arange(first[0], last[0] + 0.5), np.arange(first[1], last[1] + 0.5)])
    print_side = np.repeat([0, 1], counts)
    print_of_row = ((cycle - first[:, None]).astype(int) + np.array([[0], [counts[0]]])).reshape(-1)
    return print_cycle, print_side, print_of_row


def stance_knee(values: Mapping[str, float], timing: GaitTiming, q: np.ndarray) -> np.ndarray:
    """The natural stance knee flexion (degrees) at stance progress ``q`` (0…1), same shape.

    :data:`CONTACT_KNEE` + ``knee_crouch`` at strike; the loading response
    (:data:`LOADING_FLEXION`, +12° per unit ``heaviness`` above 0.3) peaking at :data:`LOADING_PEAK_Q` of stance
    (sooner when heavy: :data:`HEAVY_PEAK_DELAY`)
    and gone by 60 %; +3° by mid-stance; then the
    pre-swing flexion rising as the square of progress from 62 % of stance to the toe-off
    angle (:data:`TOE_OFF_KNEE`), so the knee still flexes at toe-off as the swing continues.
    """
    contact = CONTACT_KNEE + values["knee_crouch"]
    loading = max(0.0, speed_table(timing, LOADING_FLEXION) + 12.0 * (values["heaviness"] - 0.3))
    # A heavy walker's knee gives deeper and sooner: the body is stopped harder (its footfall).
    peak, end = LOADING_PEAK_Q + HEAVY_PEAK_DELAY * max(0.0, values["heaviness"] - 0.3), 0.6
    rising = np.sin(0.5 * np.pi * clamp(q / peak, 0.0, 1.0))  # flexing already at contact
    falling = np.cos(0.5 * np.pi * clamp((q - peak) / (end - peak), 0.0, 1.0)) ** 2
    bump = np.where(q < peak, rising, falling)
    mid = 3.0 * smoothstep(q / 0.5)
    late = clamp((q - 0.62) / 0.38, 0.0, 1.0) ** 2
    to_toe_off = max(0.0, speed_table(timing, TOE_OFF_KNEE) - CONTACT_KNEE - 3.0)
    return contact + loading * bump + mid + to_toe_off * late
