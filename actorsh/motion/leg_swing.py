"""The swing leg, planned in joint space: thigh and knee curves between two stance poses.

A swing runs from the last stance sample before toe-off (``a``) to the first one after heel
strike (``b``), both exact stance poses under the final hips. Between them the leg follows
two curves over the swing's progress σ (0 at ``a``, 1 at ``b``), as the knee and hip of people
do (gait-facts.md §1.2, §5.9):

* **knee** — keeps flexing at its toe-off rate (cubic Hermite) to the swing peak at σ ≈ 0.3
  (≈72 % of the cycle), then extends to its least flexion at σ ≈ 0.9 (never below 2.5°) and
  flexes into contact, arriving at the stance knee's loading rate, as people's knees do: never
  parked at a limit, no snap;
* **thigh** — flexes from its toe-off inclination and rate to ``retraction`` degrees above its
  contact inclination at σ ≈ 0.65 (≈86 %), then eases back by that much: no pawing back.

The ankle is where those angles put it (:func:`swing_ankles`): hip + the hip→ankle vector of
the knee's leg length, inclined by thigh minus the hip's angle in the leg triangle, with the
sideways offset eased from one footprint to the next. The two-bone IK then reproduces these
angles, so the swing knee is controlled rather than a by-product of an ankle path.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import clamp, smoothstep
from actorsh.motion.kinematics import row_dot
from actorsh.motion.leg_ik import leg_length

THIGH, SHANK = skeleton.THIGH_LENGTH, skeleton.SHANK_LENGTH
KNEE_PEAK_AT = 0.3
"""Swing progress of the knee's peak flexion (72 % of a cycle with toe-off at 60 %)."""
KNEE_FLOOR = 2.5
KNEE_DIP = 1.5
KNEE_LEAST_AT = 0.90
"""Least knee flexion (°) of a swing, how far (°) below its contact angle it dips, and the swing
progress at which it does: the knee reaches forward to its least flexion just before contact
(CGM2.3: 2.3° at 96 % of the cycle, 7° at contact), then flexes into the loading response."""
THIGH_PEAK_AT = 0.65
"""Swing progress of the thigh's peak flexion (86 %)."""
THIGH_EARLY = 1.7
"""Least initial slope of the thigh's cubic relative to its mean slope (CGM2.3's swing hip
covers 56 % of its flexion in the first 38 % of the time to its peak)."""


@dataclass(frozen=True)
class SwingPlan:
    """The planned swing, rows ``2N`` like the targets.

    Attributes
    ----------
    ankle : np.ndarray
        ``(2N, 3)`` ankle positions: the planned swing path on swing rows, the given stance
        ankles elsewhere.
    progress : np.ndarray
        ``(2N,)`` swing progress σ (0 in stance).
    shank_pitch : np.ndarray
        ``(2N,)`` pitch (°, toe up +) the foot would have at 0° ankle: thigh − knee inclination.
    start_pitch, start_toe, start_shank : np.ndarray
        ``(2N,)`` foot pitch, toe extension and shank pitch of the stance pose the swing
        leaves from.
    planned : np.ndarray
        ``(2N,)`` bool: swing rows with a stance pose on both sides (the others keep the
        stance targets; they lie outside the loop).
    """

    ankle: np.ndarray
    progress: np.ndarray
    shank_pitch: np.ndarray
    start_pitch: np.ndarray
    start_toe: np.ndarray
    start_shank: np.ndarray
    planned: np.ndarray


def knee_from_length(distance: np.ndarray) -> np.ndarray:
    """Knee flexion (°) for a hip–ankle distance (inverse of :func:`leg_length`), same shape."""
    cosine = (distance**2 - THIGH**2 - SHANK**2) / (2.0 * THIGH * SHANK)
    return np.rad2deg(np.arccos(clamp(cosine, -1.0, _COS_1_DEG)))


_COS_1_DEG = float(np.cos(np.deg2rad(1.0)))
"""Cosine of the knee's least flexion (1°, the IK's lock)."""
_LONGEST = float(np.sqrt(THIGH**2 + SHANK**2 + 2.0 * THIGH * SHANK * _COS_1_DEG))
"""Hip–ankle distance (cm) at the knee's least flexion."""


def hip_angle(knee_deg: np.ndarray) -> np.ndarray:
    """Angle (rad) at the hip between the thigh and the hip→ankle line, same shape."""
    return _hip_angle_at(leg_length(knee_deg))


def _hip_angle_at(distance: np.ndarray) -> np.ndarray:
    """:func:`hip_angle` from the hip–ankle distance the knee gives (its :func:`leg_length`), same shape."""
    return np.arccos(clamp((THIGH**2 + distance**2 - SHANK**2) / (2.0 * THIGH * distance), -1.0, 1.0))


def _hermite(t: np.ndarray, p0: np.ndarray, m0: np.ndarray, p1: np.ndarray, m1: np.ndarray | float = 0.0) -> np.ndarray:
    """Cubic from ``p0`` with slope ``m0`` to ``p1`` with slope ``m1`` (slopes per unit t), t in [0, 1]."""
    t = clamp(t, 0.0, 1.0)
    t2, t3 = t * t, t * t * t
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (3 * t2 - 2 * t3) * p1 + (t3 - t2) * m1


def _anchors(stance: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For every sample of each leg (``stance`` of shape ``(L, N)``), the previous and next
    stance samples (−1 / N where none), shape ``(L, N)`` each."""
    n = stance.shape[-1]
    index = np.arange(n)
    before = np.maximum.accumulate(np.where(stance, index, -1), axis=-1)
    after = np.minimum.accumulate(np.where(stance, index, n)[..., ::-1], axis=-1)[..., ::-1]
    return before, after


def swing_ankles(
    stance: np.ndarray,
    hip: np.ndarray,
    ankle: np.ndarray,
    stance_pitch: np.ndarray,
    toe_extension: np.ndarray,
    knee_peak: float,
    retraction: float,
) -> SwingPlan:
    """Plan every swing from the stance poses around it.

    Parameters
    ----------
    stance : np.ndarray
        ``(2N,)`` bool, both legs stacked (left, then right).
    hip, ankle : np.ndarray
        ``(2N, 3)`` world hip joints and stance ankle targets (final, after the heel rise).
    stance_pitch, toe_extension : np.ndarray
        ``(2N,)`` of the stance poses.
    knee_peak : float
        Swing peak knee flexion (°); raised to at least 8° above both ends.
    retraction : float
        How far (°) the thigh flexes beyond its contact inclination before easing back.

    Returns
    -------
    SwingPlan
    """
    rows = stance.shape[0]
    n = rows // 2
    offset = hip - ankle  # hip relative to the ankle; its reverse is the leg's vector
    distance = np.sqrt(row_dot(offset, offset))
    knee = knee_from_length(distance)
    incline = np.arctan2(-offset[:, 2], offset[:, 1])  # hip→ankle from straight down, forward +
    # The knee's leg length is the distance, held within the bones' reach as knee_from_length holds the knee.
    thigh = incline + _hip_angle_at(clamp(distance, abs(THIGH - SHANK), _LONGEST))
    side = -offset[:, 0]

    b, a = _anchors(stance.reshape(2, n))  # both legs at once, then as rows of the stacked arrays
    valid = (b >= 1) & (a < n)
    leg_start = np.array([[0], [n]])
    before = np.where(valid, b + leg_start, -1).reshape(-1)
    after = np.where(valid, a + leg_start, -1).reshape(-1)
    planned = ~stance & (before >= 0)
    result_ankle = ankle.copy()
    progress = np.zeros(rows)
    shank_pitch = np.zeros(rows)
    start_pitch = np.zeros(rows)
    start_toe = np.zeros(rows)
    start_shank = np.zeros(rows)
    if not planned.any():
        return SwingPlan(result_ankle, progress, shank_pitch, start_pitch, start_toe, start_shank, planned)

    i = np.flatnonzero(planned)
    a, b = before[i], after[i]
    span = (b - a).astype(float)
    sigma = (i - a) / span
    # Rates (per unit σ) at toe-off and just after contact, from the stance samples beside them.
    knee_rate = (knee[a] - knee[a - 1]) * span
    thigh_rate = (thigh[a] - thigh[a - 1]) * span
    loading_rate = (knee[np.minimum(b + 1, rows - 1)] - knee[b]) * span
    peak = np.maximum(knee_peak, np.maximum(knee[a], knee[b]) + 8.0)

    rise = _hermite(sigma / KNEE_PEAK_AT, knee[a], clamp(knee_rate * KNEE_PEAK_AT, 0.0, 3.0 * (peak - knee[a])), peak)
    # Extension: a smooth ease from the peak to the swing's least flexion at KNEE_LEAST_AT
    # (people's knee is nearly straight over the last few per cent of swing), then a rise to
    # the contact angle that arrives flexing at the stance's loading rate (capped so the rise
    # stays monotonic).
    least = np.maximum(knee[b] - KNEE_DIP, KNEE_FLOOR)
    t = clamp((sigma - KNEE_PEAK_AT) / (KNEE_LEAST_AT - KNEE_PEAK_AT), 0.0, 1.0)
    extend = least + (peak - least) * (1.0 - t) ** 2 * (1.0 + 2.0 * t)
    u = (sigma - KNEE_LEAST_AT) / (1.0 - KNEE_LEAST_AT)
    gap = np.maximum(knee[b] - least, 0.0)
    arrive = clamp(loading_rate * (1.0 - KNEE_LEAST_AT), 0.0, 2.0 * gap)
    extend = np.where(sigma > KNEE_LEAST_AT, _hermite(u, least, 0.0, knee[b], arrive), extend)
    swing_knee = np.where(sigma < KNEE_PEAK_AT, rise, extend)

    top = thigh[b] + np.deg2rad(retraction)
    t = clamp(sigma / THIGH_PEAK_AT, 0.0, 1.0)
    # The thigh leaves at least as fast as its toe-off rate, and fast enough for the
    # normative swing's shape (most of the flexion early, then a plateau).
    gain = np.maximum(top - thigh[a], 0.0)
    slope = clamp(np.maximum(thigh_rate * THIGH_PEAK_AT, THIGH_EARLY * gain), 0.0, 3.0 * gain)
    forward = _hermite(t, thigh[a], slope, top)
    settle = top + (thigh[b] - top) * smoothstep((sigma - THIGH_PEAK_AT) / (1.0 - THIGH_PEAK_AT))
    swing_thigh = np.where(sigma < THIGH_PEAK_AT, forward, settle)

    reach = leg_length(swing_knee)
    lateral = side[a] + (side[b] - side[a]) * smoothstep(sigma)
    sagittal = np.sqrt(np.maximum(reach**2 - lateral**2, 1.0))
    angle = swing_thigh - _hip_angle_at(reach)
    result_ankle[i] = hip[i] + np.stack([lateral, -sagittal * np.cos(angle), sagittal * np.sin(angle)], axis=1)
    progress[i] = sigma
    shank_pitch[i] = np.rad2deg(swing_thigh) - swing_knee
    start_pitch[i] = stance_pitch[a]
    start_toe[i] = toe_extension[a]
    start_shank[i] = np.rad2deg(thigh[a]) - knee[a]
    return SwingPlan(result_ankle, progress, shank_pitch, start_pitch, start_toe, start_shank, planned)
