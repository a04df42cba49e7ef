"""The stance foot's heel rise: how high the heel must be for the knee and the ankle.

The roll-over design (:mod:`actorsh.motion.leg_targets`) starts the heel rise at ≈33 % of the
cycle. One mechanism moves it, about the planted ball (so the ball never moves), wherever the
leg needs it:

* **Reach** — from mid-stance on, the stance leg no longer sets the body's height (the root
  descends smoothly to the other foot's landing); its heel goes where its knee and its ankle
  are nearest their normative curves (:func:`heel_for_knee_and_ankle`: the knee's natural
  late-stance flexion, the ankle's push-off from :mod:`actorsh.motion.leg_ankle`), so knee
  flexion, heel rise, push-off and toe-off come out together.
* **Ankle range** — where the shank leans further over the foot than
  :data:`DORSIFLEXION_COMFORT` (a deep crouch, a long stride), the heel rises early
  (:func:`heel_for_dorsiflexion`).

* **Toe rocker** — in pre-swing the toes roll up about their tips at a steady rate, lifting
  the ball the heel turns about, still so that the knee follows its curve.

:func:`raise_heels` applies them to the rows that need them; the root height
(:func:`actorsh.motion.pelvis.root_position`) calls :func:`heel_for_dorsiflexion` on the legs it
is chosen from, so the pelvis already sits where the raised heel puts it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import clamp, smoothstep
from actorsh.motion.filters import gaussian_smooth
from actorsh.motion.kinematics import row_dot
from actorsh.motion.leg_ik import ANKLE_TO_BALL, leg_length
from actorsh.motion.leg_swing import knee_from_length
from actorsh.motion.leg_targets import CARRY_UNTIL, LegTargets

DORSIFLEXION_COMFORT = 24.0
"""Stance dorsiflexion (°) beyond which the heel rises early (normative peak ≈13°, captured
walks 20–30°, the joint's range 45°)."""
REACH_BLEND = 0.05
"""Cycles after mid-stance over which the heel passes from the design to the reach."""
SMOOTH_S = 0.03
"""Time (s, a Gaussian's σ) over which the ankle's pull on the late-stance heel is smoothed: the
heel then rises without the knee catching up in a jerk."""
KNEE_SD, ANKLE_SD = 7.0, 4.0
"""Spreads (°) in which the heel rise weighs the knee's and the ankle's misses over push-off
(CGM2.3 Spont SDs over 50–64 % of the cycle: knee 3.9–6.0°, ankle 4.0–6.2°); the knee's is
wider, so that where both cannot be met the ankle's push-off leads (its band is narrower)."""
ROCKER_TOE_LIFT = 28.0
"""Roll (°) of the toes about their tips over the toe rocker, at a steady rate: with the heel's
rise the ball is clear of the skating measure's contact height when the foot swings away, and
has moved slower than 0.4 m/s; more roll lifts the ball, shortens the leg and bends the knee
past its push-off curve."""
TOE_FLEXION_FLOOR = -8.0
"""Least toe extension (°) in the toe rocker (toes curled a little, within their −10° range)."""
MAX_HEEL_UP = 75.0
"""Highest heel-up pitch (°) of a stance foot (the toe joint's range)."""
BALL_TO_ANKLE = -ANKLE_TO_BALL
BALL_LEVER = float(np.linalg.norm(BALL_TO_ANKLE))
FLAT_ANGLE = float(np.arctan2(BALL_TO_ANKLE[1], BALL_TO_ANKLE[2]))
"""Angle (rad) of ball→ankle in the foot's (forward, up) plane with the foot flat."""
TIP_TO_BALL = -skeleton.TOE_OFFSET
TOE_LEVER = float(np.linalg.norm(TIP_TO_BALL))
TOE_ANGLE = float(np.arctan2(TIP_TO_BALL[1], TIP_TO_BALL[2]))
"""Length (cm) and flat angle (rad) of toe tip→ball."""
UP = np.array([0.0, 1.0, 0.0])


def _in_plane(pivot: np.ndarray, forward: np.ndarray, length: np.ndarray | float, angle: np.ndarray) -> np.ndarray:
    """``pivot`` + a vector of ``length`` at ``angle`` (rad) in the (forward, up) plane, ``(..., N, 3)``.

    ``pivot`` and ``forward`` have shape ``(N, 3)``; ``angle`` ``(..., N)`` (leading axes
    broadcast, so several pitches per row cost one pass).
    """
    return pivot + np.asarray(length)[..., None] * (np.cos(angle)[..., None] * forward + np.sin(angle)[..., None] * UP)


def ankle_about_ball(ball: np.ndarray, forward: np.ndarray, heel_up: np.ndarray) -> np.ndarray:
    """Ankle position with the heel raised ``heel_up`` degrees about the ball, shape ``(N, 3)``.

    ``ball`` and ``forward`` (the foot's unit heading) have shape ``(N, 3)``, ``heel_up`` ``(N,)``.
    """
    return _in_plane(ball, forward, BALL_LEVER, FLAT_ANGLE - np.deg2rad(heel_up))


def _lever(heel_up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The ball→ankle lever's parts along the foot and up (cm) at heel-up pitches ``heel_up`` (°), same shape."""
    angle = FLAT_ANGLE - np.deg2rad(heel_up)
    return BALL_LEVER * np.cos(angle), BALL_LEVER * np.sin(angle)


class _HipInFootPlane:
    """A hip seen from a stance foot's pivot, for poses that only turn the foot about the pivot.

    The ankle moves in the foot's (forward, up) plane (``forward`` is level), so the ankle→hip
    line is hip − pivot less the ankle's lever in that plane: its parts along the foot and up,
    and its sideways part (which the heel never changes), are all a pose needs — no 3-vectors
    per pitch. ``hip``, ``pivot`` and ``forward`` have shape ``(N, 3)``.
    """

    def __init__(self, hip: np.ndarray, pivot: np.ndarray, forward: np.ndarray) -> None:
        offset = hip - pivot
        self.along, self.up = row_dot(offset, forward), offset[:, 1]
        self.squared = row_dot(offset, offset)  # |hip − pivot|²
        self.side_squared = self.squared - self.along * self.along - self.up * self.up

    def line(self, lever_along: np.ndarray, lever_up: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ankle→hip line along the foot, up, and its length, for levers of shape ``(..., N)``."""
        along, up = self.along - lever_along, self.up - lever_up
        return along, up, np.sqrt(along * along + up * up + self.side_squared)


def heel_for_reach(hip: np.ndarray, pivot: np.ndarray, forward: np.ndarray, knee_deg: np.ndarray,
                   length: np.ndarray | float = BALL_LEVER, angle: np.ndarray | float = FLAT_ANGLE) -> np.ndarray:
    """Heel-up pitch (°) that puts the ankle ``leg_length(knee_deg)`` from the hip, shape ``(N,)``.

    The ankle turns on a circle about the pivot (the ball by default); its distance to the hip is
    ``|D|² + l² − 2 l ρ cos(ψ − ψ_D)`` with ``D`` = hip − pivot, so the angle has a closed
    form. Out-of-reach targets give the nearest pitch (the cosine is clipped). ``knee_deg`` may
    have leading axes (several knees per row: shape ``(..., N)``).
    """
    return _heel_for_reach(_HipInFootPlane(hip, pivot, forward), knee_deg, length, angle)


def _heel_for_reach(plane: _HipInFootPlane, knee_deg: np.ndarray, length: np.ndarray | float = BALL_LEVER,
                    angle: np.ndarray | float = FLAT_ANGLE) -> np.ndarray:
    """:func:`heel_for_reach` of a hip already seen from the pivot (shared with the heel solve)."""
    along, up = plane.along, plane.up
    rho = np.maximum(np.hypot(along, up), 1e-9)
    reach = leg_length(knee_deg)
    cosine = (plane.squared + np.square(length) - reach**2) / (2.0 * np.asarray(length) * rho)
    direction = np.arctan2(up, along) + np.arccos(clamp(cosine, -1.0, 1.0))
    return np.rad2deg(angle - direction)


def stance_dorsiflexion(hip: np.ndarray, ankle: np.ndarray, forward: np.ndarray, heel_up: np.ndarray) -> np.ndarray:
    """Ankle dorsiflexion (°) of a stance leg from its geometry, shape ``(N,)``.

    In the foot's sagittal plane: the shank leans forward of the ankle→hip line by the
    ankle's angle in the leg triangle (the knee bends forward); that lean minus the heel-up
    pitch is the dorsiflexion. Sideways offsets of the hip change it by well under a degree.
    """
    line = hip - ankle
    return _dorsiflexion(row_dot(line, forward), line[:, 1], np.sqrt(row_dot(line, line)), heel_up)


def _dorsiflexion(along: np.ndarray, up: np.ndarray, distance: np.ndarray, heel_up: np.ndarray) -> np.ndarray:
    """:func:`stance_dorsiflexion` from the ankle→hip line's components along the foot and up and
    its length (all of shape ``(..., N)``)."""
    thigh, shank = skeleton.THIGH_LENGTH, skeleton.SHANK_LENGTH
    cos_angle = clamp((shank**2 + distance**2 - thigh**2) / (2.0 * shank * distance), -1.0, 1.0)
    lean = np.arctan2(along, up) + np.arccos(cos_angle)
    return np.rad2deg(lean) - heel_up


def heel_for_knee_and_ankle(hip: np.ndarray, pivot: np.ndarray, forward: np.ndarray, knee_goal: np.ndarray,
                            ankle_goal: np.ndarray, start: np.ndarray) -> np.ndarray:
    """Heel-up pitch (°) about ``pivot`` that puts the knee and the ankle nearest their curves, ``(N,)``.

    With the hip and the pivot fixed, the heel's pitch is the stance leg's one freedom: raising
    it brings the ankle toward the hip, so the knee bends and the ankle plantar-flexes. The
    pitch minimises ``((knee − knee_goal) / KNEE_SD)² + ((ankle − ankle_goal) / ANKLE_SD)²`` —
    each joint in units of its normative spread — from the best of ``start`` and
    :data:`HEEL_GRID`, by :data:`GAUSS_NEWTON_STEPS` Gauss–Newton steps.
    The sensitivities weigh the two by themselves: near mid-stance the leg is almost straight
    and the knee bends fast as the heel rises, so the knee's curve holds the heel down; toward
    toe-off the knee is bent and the ankle's push-off leads.

    ``hip``, ``pivot`` and ``forward`` have shape ``(N, 3)``; the others ``(N,)``.
    """
    return _heel_for_knee_and_ankle(_HipInFootPlane(hip, pivot, forward), knee_goal, ankle_goal, start)


def _heel_for_knee_and_ankle(plane: _HipInFootPlane, knee_goal: np.ndarray, ankle_goal: np.ndarray,
                             start: np.ndarray) -> np.ndarray:
    """:func:`heel_for_knee_and_ankle` of a hip already seen from the pivot (shared with the reach)."""
    def pose_at(lever_along: np.ndarray, lever_up: np.ndarray, heel_up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # Knee and ankle with the pivot→ankle lever's parts (..., N): one pass for every leading axis.
        along, up, distance = plane.line(lever_along, lever_up)
        return knee_from_length(distance), _dorsiflexion(along, up, distance, heel_up)

    def pose(heel_up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return pose_at(*_lever(heel_up), heel_up)

    def cost(knee: np.ndarray, ankle: np.ndarray) -> np.ndarray:
        return ((knee - knee_goal) / KNEE_SD) ** 2 + ((ankle - ankle_goal) / ANKLE_SD) ** 2

    # The cost can be flat and have two dips where the goals cannot both be met: start each
    # row from the best of a coarse grid of pitches (and ``start``), then refine.
    count = start.shape[0]
    candidates = np.empty((3, 1 + HEEL_GRID.size, count))  # pitch, lever along, lever up
    start_angle = FLAT_ANGLE - np.deg2rad(start)
    candidates[:, 0] = start, BALL_LEVER * np.cos(start_angle), BALL_LEVER * np.sin(start_angle)
    candidates[:, 1:] = _GRID_LEVERS[:, :, None]  # the grid's levers are constants
    knees, ankles = pose_at(candidates[1], candidates[2], candidates[0])
    candidates = candidates[0]
    costs = cost(knees, ankles)
    best = np.argmin(costs, axis=0)
    columns = np.arange(count)
    heel_up, least = candidates[best, columns], costs[best, columns]
    knee, ankle = knees[best, columns], ankles[best, columns]  # the pose at ``heel_up``, kept up to date
    for _ in range(GAUSS_NEWTON_STEPS):
        knee_step, ankle_step = pose(heel_up + 1.0)
        dk, da = (knee_step - knee) / KNEE_SD, (ankle_step - ankle) / ANKLE_SD
        rk, ra = (knee - knee_goal) / KNEE_SD, (ankle - ankle_goal) / ANKLE_SD
        step = clamp(heel_up - (dk * rk + da * ra) / np.maximum(dk * dk + da * da, 1e-6), 0.0, MAX_HEEL_UP)
        knee_new, ankle_new = pose(step)
        lower = cost(knee_new, ankle_new)
        better = lower < least  # a Gauss–Newton step may overshoot where the cost bends
        heel_up, least = np.where(better, step, heel_up), np.where(better, lower, least)
        knee, ankle = np.where(better, knee_new, knee), np.where(better, ankle_new, ankle)
    return heel_up


GAUSS_NEWTON_STEPS = 2
LEAST_STANCE_KNEE = 7.0
"""Least late-stance knee flexion (°) the ankle's pull may straighten the knee to (CGM2.3's
stance minimum is 10 ± 4.6° at 37 %), well clear of the IK's 1° lock."""
HEEL_GRID = np.linspace(0.0, 70.0, 8)
"""Heel-up pitches (°) the search starts from."""
_GRID_LEVERS = np.stack([HEEL_GRID, BALL_LEVER * np.cos(FLAT_ANGLE - np.deg2rad(HEEL_GRID)),
                         BALL_LEVER * np.sin(FLAT_ANGLE - np.deg2rad(HEEL_GRID))])
"""Shape ``(3, 8)``: :data:`HEEL_GRID` and the pivot→ankle lever's parts along the foot and up at each."""


HINGE_WIDTH = 3.0


def soft_hinge(excess: np.ndarray, width: float = HINGE_WIDTH) -> np.ndarray:
    """A smooth max(0, excess): 0 below −width, quadratic within ±width, then excess; any shape."""
    return np.where(excess <= -width, 0.0, np.where(excess >= width, excess, (excess + width) ** 2 / (4.0 * width)))


def heel_for_dorsiflexion(hip: np.ndarray, ball: np.ndarray, forward: np.ndarray, heel_up: np.ndarray) -> np.ndarray:
    """The heel-up pitch (°, ≥ ``heel_up``) that keeps stance dorsiflexion near the comfort limit.

    Two fixed-point steps on the rows near the limit: raising the heel also stands the shank
    up, so each step asks for the remaining excess. All arrays have ``N`` rows.
    """
    def excess(plane: _HipInFootPlane, pitch: np.ndarray) -> np.ndarray:
        return _dorsiflexion(*plane.line(*_lever(pitch)), pitch) - DORSIFLEXION_COMFORT

    first = excess(_HipInFootPlane(hip, ball, forward), heel_up)
    near = np.flatnonzero(first > -HINGE_WIDTH)
    if near.size == 0:
        return heel_up
    raised = heel_up.copy()
    near_raised = heel_up[near] + soft_hinge(first[near])
    near_raised += soft_hinge(excess(_HipInFootPlane(hip[near], ball[near], forward[near]), near_raised))
    raised[near] = near_raised
    return np.minimum(raised, MAX_HEEL_UP)


def _smooth_rows(values: np.ndarray, rows: np.ndarray, total: int, sigma: float) -> np.ndarray:
    """``values`` on ``rows`` (of ``total``, two legs stacked) smoothed in time within each leg,
    ``(len(rows),)``: a Gaussian of ``sigma`` samples normalised over the rows present."""
    both = np.zeros((2, total))  # the values and the mask, smoothed in one pass
    both[0, rows], both[1, rows] = values, 1.0
    smooth, weight = gaussian_smooth(both.reshape(4, -1), sigma, edges="nearest").reshape(2, -1)
    return smooth[rows] / np.maximum(weight[rows], 1e-9)


def raise_heels(targets: LegTargets, hip: np.ndarray, fps: float) -> LegTargets:
    """Heel rise for the late-stance knee, the ankle's range and the toe rocker, under the final hips.

    Parameters
    ----------
    targets : LegTargets
        The roll-over design, rows ``2F``.
    hip : np.ndarray
        World hip joints, shape ``(2F, 3)``.

    Returns
    -------
    LegTargets
        ``targets`` with ``ankle``, ``stance_pitch``, ``toe_extension`` and (pre-swing)
        ``ball_point`` moved where needed.
    """
    rows = np.flatnonzero(targets.heel_free)
    if rows.size == 0:
        return targets
    design = -targets.stance_pitch[rows]
    ball, forward = targets.ball_point[rows].copy(), targets.forward[rows]
    late = ~targets.proposes[rows]
    heel_up = design.copy()
    if late.any():
        # In late stance the knee follows its curve: the heel goes where that puts the ankle,
        # taking over from the design over REACH_BLEND of a cycle. In the toe rocker the
        # ball rises on its arc about the toe tip at a steady rate while it does.
        t = rows[late]
        pivot = targets.ball_point[t].copy()
        roll = ROCKER_TOE_LIFT * targets.rocker[t]
        rocking = roll > 0.0
        if rocking.any():
            r = t[rocking]
            pivot[rocking] = _in_plane(targets.toe_tip[r], targets.forward[r], TOE_LEVER,
                                       TOE_ANGLE - np.deg2rad(roll[rocking]))
        plane, knee_t = _HipInFootPlane(hip[t], pivot, targets.forward[t]), targets.knee_target[t]
        # The heel for the knee's curve, and for the least knee the ankle may straighten it to
        # (never toward its lock), in one pass.
        reach, floor = _heel_for_reach(plane, np.stack([knee_t, np.minimum(knee_t, LEAST_STANCE_KNEE)]))
        goal = _heel_for_knee_and_ankle(plane, knee_t, targets.ankle_goal[t], clamp(reach, 0.0, MAX_HEEL_UP))
        goal = reach + _smooth_rows(goal - reach, t, targets.stance.shape[0], SMOOTH_S * fps)
        goal = np.maximum(goal, floor)
        blend = smoothstep((targets.leg_phase[t] - CARRY_UNTIL) / REACH_BLEND)
        heel_up[late] = clamp(design[late] + blend * (goal - design[late]),
                              np.maximum(roll + TOE_FLEXION_FLOOR, 0.0), MAX_HEEL_UP)
        ball[late] = pivot
        toe_roll = np.zeros(rows.size)
        toe_roll[late] = roll
    else:
        toe_roll = np.zeros(rows.size)
    # Only a foot still near flat can over-dorsiflex (a raised heel has already taken the lean).
    flat = heel_up < DORSIFLEXION_COMFORT
    if flat.any():
        heel_up[flat] = heel_for_dorsiflexion(hip[rows[flat]], ball[flat], forward[flat], heel_up[flat])
    ankle, pitch, toe = targets.ankle.copy(), targets.stance_pitch.copy(), targets.toe_extension.copy()
    ball_point = targets.ball_point.copy()
    ankle[rows] = ankle_about_ball(ball, forward, heel_up)
    ball_point[rows] = ball
    pitch[rows], toe[rows] = -heel_up, heel_up - toe_roll
    return replace(targets, ankle=ankle, stance_pitch=pitch, toe_extension=toe, ball_point=ball_point)
