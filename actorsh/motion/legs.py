"""The legs sub-motion's solver: hip, knee, ankle and toe rotations that reach the targets.

Both legs are computed at once: every per-sample array has ``2N`` rows, the left leg's N
samples and then the right leg's. The composer passes the loop's frames with one sample
added before and after (so every swing has a stance pose on both sides) and keeps the
inner frames. :func:`leg_channels` takes the :class:`~actorsh.motion.leg_targets.LegTargets`
and the root (:func:`actorsh.motion.pelvis.root_position`) and runs: the heel rise for the
trailing knee and the ankle's range (:func:`actorsh.motion.leg_stance.raise_heels`) → the
swing planned in joint space between the stance poses
(:func:`actorsh.motion.leg_swing.swing_ankles`) → :func:`foot_pitch` (the swing foot's pitch
follows the shank with the normative ankle curve, :mod:`actorsh.motion.leg_ankle`, plus the
late-swing dorsiflexion of :func:`clearance_toe_up`) → :func:`clearance_lift` (the moving
swing foot is lifted clear of the floor and of the skating measure's contact height) →
two-bone IK (:mod:`actorsh.motion.leg_ik`) → channels.

No control parameter is read here: the parameters steer the legs through their targets
(:mod:`actorsh.motion.leg_targets`) and the root.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import smoothstep
from actorsh.motion.filters import gaussian_smooth, row_gradient, running_maximum
from actorsh.motion.kinematics import relative_euler_zxy_near_rest
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL, foot_rotation, two_bone_ik
from actorsh.motion.leg_stance import raise_heels
from actorsh.motion.leg_swing import SwingPlan, swing_ankles
from actorsh.motion.leg_targets import LegTargets

BALL_CLEARANCE = 5.2
"""Minimum height (cm) of the ToeBase joint while the swing foot moves fast, so that the
skating measure (contact = height < 5 cm) never counts the swinging targets."""
LEG_JOINTS = ("UpLeg", "Leg", "Foot", "ToeBase")
"""The joints, after ``Left`` / ``Right``, whose channels :func:`leg_channels` writes."""


def hip_offsets(pelvis_rot: np.ndarray) -> np.ndarray:
    """Hip joints relative to the root in the world, shape ``(2N, 3)`` (left, then right).

    ``pelvis_rot`` is the Hips joint's world rotation, shape ``(N, 3, 3)``.
    """
    return np.concatenate([_rotated(pelvis_rot, offset) for offset in _HIP_JOINTS])


_HIP_JOINTS = tuple(np.array(skeleton.JOINTS[skeleton.JOINT_INDEX[f"{side}UpLeg"]].offset) for side in ("Left", "Right"))
"""The hip joints' rest offsets from the Hips joint, left and right."""


def leg_channels(
    targets: LegTargets, root: np.ndarray, pelvis_rot: np.ndarray, hips: np.ndarray, fps: float,
    knee_peak: float, retraction: float,
) -> dict[str, np.ndarray]:
    """Hip, knee, ankle and toe channels of both legs under the given root.

    Parameters
    ----------
    targets : LegTargets
        From :func:`actorsh.motion.leg_targets.leg_targets`, rows ``2N``.
    root : np.ndarray
        World Hips position, shape ``(N, 3)``.
    pelvis_rot : np.ndarray
        World Hips rotation, shape ``(N, 3, 3)``.
    hips : np.ndarray
        :func:`hip_offsets` of ``pelvis_rot``, shape ``(2N, 3)``.
    fps : float
        Frame rate (the clearance pass measures the foot's speed).
    knee_peak, retraction : float
        The swing's peak knee flexion and thigh retraction (degrees).

    Returns
    -------
    dict[str, np.ndarray]
        ZXY channels, shape ``(N, 3)``, keyed by joint (``LeftUpLeg`` … ``RightToeBase``).
    """
    samples = root.shape[0]
    hip = np.concatenate([root, root]) + hips
    targets = raise_heels(targets, hip, fps)
    plan = swing_ankles(targets.stance, hip, targets.ankle, targets.stance_pitch, targets.toe_extension,
                        knee_peak, retraction)
    eases = swing_eases(plan.progress)
    toe = np.where(plan.planned, plan.start_toe * (1.0 - eases["toe"]), targets.toe_extension)
    toe_up = clearance_toe_up(targets, plan, toe, fps, eases)
    rotation = foot_rotation(targets.yaw, foot_pitch(targets, plan, toe_up, eases))
    ankle = plan.ankle.copy()
    ankle[:, 1] += clearance_lift(plan.ankle, rotation, toe, ~plan.planned, plan.progress, fps, eases)
    leg = two_bone_ik(hip, ankle, targets.forward)
    # Hip, knee and ankle: each bone's rotation under its parent's, the three joints in one
    # pass (parents and children stacked, shape (3, 2N, 3, 3)). Of a rotation's two ZXY
    # triples, the one near the rest pose: a knee bent past 90° is X = its flexion, not
    # 180° − flexion with Z and Y at ±180° by rounding noise.
    parents = np.stack([np.concatenate([pelvis_rot, pelvis_rot]), leg["thigh_rot"], leg["shank_rot"]])
    children = np.stack([leg["thigh_rot"], leg["shank_rot"], rotation])
    hip_knee_ankle = relative_euler_zxy_near_rest(parents, children)  # (3, 2N, 3)
    toe_channels = np.zeros((2 * samples, 3))
    toe_channels[:, 1] = -toe  # toes up is −X (skeleton sign)
    per_joint = dict(zip(LEG_JOINTS, (*hip_knee_ankle, toe_channels)))
    channels: dict[str, np.ndarray] = {}
    for index, side in enumerate(("Left", "Right")):
        for joint in LEG_JOINTS:
            channels[f"{side}{joint}"] = per_joint[joint][index * samples : (index + 1) * samples]
    return channels


_EASES = {  # name: (start, width) of smoothstep((σ − start) / width) over the swing's progress σ
    "toe": (0.0, 0.35),  # the toes flatten after toe-off
    "ankle": (0.0, 0.25),  # the ankle takes over its normative curve
    "landing": (0.8, 0.2),  # the foot turns to its heel-strike pitch
    "toe_up": (0.3, 0.2),  # the late-swing clearance becomes dorsiflexion
    "heel_margin": (0.5, 0.4),  # the heel's clearance margin shrinks: it is landing
    "ball_fade": (1.0, -0.06),  # the ball's deficit fades over the last frames
    "sole_fade": (1.0, -0.25),  # the sole margins fade over the last quarter
    "lift_in": (0.0, 0.06),  # the lift fades in after toe-off
}
_EASE_START = np.array([start for start, _ in _EASES.values()])[:, None]
_EASE_WIDTH = np.array([width for _, width in _EASES.values()])[:, None]


def swing_eases(progress: np.ndarray) -> dict[str, np.ndarray]:
    """Every ease over the swing's progress (:data:`_EASES`), each of shape ``(2N,)``, in one pass.

    The foot's pitch, the toes and both clearance passes ease by the same progress σ: one
    smoothstep over the stacked ``(E, 2N)`` arguments instead of one per ease and pass. A
    negative width eases 1 → 0 toward ``start`` (``(σ − 1) / −w`` is ``(1 − σ) / w`` exactly).
    """
    return dict(zip(_EASES, smoothstep((progress - _EASE_START) / _EASE_WIDTH)))


def foot_pitch(targets: LegTargets, plan: SwingPlan, toe_up: np.ndarray | float = 0.0,
               eases: Mapping[str, np.ndarray] | None = None) -> np.ndarray:
    """World foot pitch (degrees, toe up +, shape ``(2N,)``): roll-over in stance, shank-led in swing.

    In swing the ankle follows its normative curve relative to the shank
    (:attr:`LegTargets.ankle_goal`: the push-off plantar flexion just after toe-off, back to
    a few degrees of dorsiflexion by mid-swing), taking over from the ankle angle the foot
    left with over the first quarter of swing, plus ``toe_up`` degrees of dorsiflexion
    (:func:`clearance_toe_up`), and ending exactly at the heel-strike pitch. ``eases``:
    :func:`swing_eases` of ``plan.progress`` when the caller has them.
    """
    eases = swing_eases(plan.progress) if eases is None else eases
    start = plan.start_pitch - plan.start_shank
    ankle = start + (targets.ankle_goal - start) * eases["ankle"] + toe_up
    landing = eases["landing"]
    swing = (1.0 - landing) * (plan.shank_pitch + ankle) + landing * targets.strike_pitch
    return np.where(plan.planned, swing, targets.stance_pitch)


def clearance_toe_up(targets: LegTargets, plan: SwingPlan, toe: np.ndarray, fps: float,
                     eases: Mapping[str, np.ndarray] | None = None) -> np.ndarray:
    """Dorsiflexion (°, ``(2N,)``) that clears the floor in the second half of swing.

    From mid-swing on the shank leads the foot forward and the leg reaches for the floor, so
    lifting the ankle there would flex the thigh and pull it back again before contact (the
    IK's answer: the foot paws back). People dorsiflex the ankle instead (gait-facts.md §1.2:
    ≈5° at 85 %). So from σ ≈ 0.4 most (:data:`TOE_UP_SHARE`) of the lift
    :func:`clearance_lift` asks for with the normative ankle becomes toe-up pitch about the
    ankle — that lift over how far a degree of pitch raises the ball — at most
    :data:`MAX_TOE_UP`; whatever remains is lifted. ``eases``: :func:`swing_eases` of
    ``plan.progress`` when the caller has them.
    """
    eases = swing_eases(plan.progress) if eases is None else eases
    pitch = foot_pitch(targets, plan, 0.0, eases)
    lift = clearance_lift(plan.ankle, foot_rotation(targets.yaw, pitch), toe, ~plan.planned, plan.progress, fps, eases)
    p = np.deg2rad(pitch)
    per_degree = np.deg2rad(-ANKLE_TO_BALL[1] * np.sin(p) + ANKLE_TO_BALL[2] * np.cos(p))  # ∂ ball height / ∂ pitch
    late = TOE_UP_SHARE * eases["toe_up"]
    return np.where(plan.planned, np.minimum(late * lift / np.maximum(per_degree, 0.1), MAX_TOE_UP), 0.0)


TOE_UP_SHARE = 0.5
"""Share of the late-swing lift that becomes dorsiflexion; the rest still lifts the ankle (a
thigh retraction of ≲ 2°, like people's: CGM2.3's thigh peaks 2.5° above its contact angle)."""
MAX_TOE_UP = 15.0
"""Most dorsiflexion (°) the late-swing clearance adds to the ankle's normative curve."""


def _spread(deficit: np.ndarray, fps: float) -> np.ndarray:
    """A deficit ``(2N,)`` spread in time per leg (max filter, then Gaussian, circular), with a
    small margin that fades out for tiny lifts; never below the deficit itself."""
    if not (deficit > 0.0).any():
        return deficit
    width = max(3, int(round(0.08 * fps)))
    spread = running_maximum(deficit.reshape(2, -1), width)
    spread = gaussian_smooth(spread, max(1.0, 0.02 * fps)).reshape(-1)
    return np.maximum(1.15 * spread + 0.05 * smoothstep(spread / 0.2), deficit)


def _rotated(rotation: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """``rotation @ vector`` for one constant 3-vector, shape ``(R, K)`` from ``rotation`` ``(R, K, 3)``,
    written out: an einsum or a batched product costs several times as much on a few hundred rows."""
    return rotation[..., 0] * vector[0] + rotation[..., 1] * vector[1] + rotation[..., 2] * vector[2]


def clearance_lift(
    ankle: np.ndarray,
    rotation: np.ndarray,
    toe_extension: np.ndarray,
    in_stance: np.ndarray,
    swing_progress: np.ndarray,
    fps: float,
    eases: Mapping[str, np.ndarray] | None = None,
) -> np.ndarray:
    """How far (cm) to raise the swing ankle so the moving foot clears the floor and the contact threshold.

    The ToeBase joint must stay above :data:`BALL_CLEARANCE` whenever it moves faster than
    0.3 m/s, and no sole point may go below 0.5 cm during swing (the heel's margin shrinks
    to 0 from half-way through swing: it is landing). The deficits, faded out before heel
    strike (the sole margins over the last quarter of swing), are spread in time
    (:func:`_spread`) and faded in after toe-off, except that no sole point is ever left
    below the floor.

    Parameters
    ----------
    ankle : np.ndarray
        ``(2N, 3)`` ankle targets, cm.
    rotation : np.ndarray
        ``(2N, 3, 3)`` world foot rotations.
    toe_extension : np.ndarray
        ``(2N,)`` degrees.
    in_stance : np.ndarray
        ``(2N,)`` bool (rows that are not lifted).
    swing_progress : np.ndarray
        ``(2N,)`` 0…1 through swing.
    fps : float
        Frame rate.
    eases : Mapping[str, np.ndarray], optional
        :func:`swing_eases` of ``swing_progress`` when the caller has them.

    Returns
    -------
    np.ndarray
        ``(2N,)`` lift, ≥ 0 (0 in stance and wherever the foot is high enough).
    """
    ball = ankle + _rotated(rotation, ANKLE_TO_BALL)
    # Only the heights of the heel and the toe tip matter: the rotations' up row (index 1).
    up_row = rotation[:, 1]
    heel_y = ankle[:, 1] + _rotated(up_row[:, None], ANKLE_TO_HEEL)[:, 0]
    # The toe tip: the toe's offset turned by the toe joint (X, −extension), then by the foot.
    toe = np.deg2rad(-toe_extension)
    cos_toe, sin_toe = np.cos(toe), np.sin(toe)
    tip = skeleton.TOE_OFFSET
    toe_y = ball[:, 1] + (up_row[:, 0] * tip[0] + up_row[:, 1] * (cos_toe * tip[1] - sin_toe * tip[2])
                          + up_row[:, 2] * (sin_toe * tip[1] + cos_toe * tip[2]))
    per_leg = ball[:, [0, 2]].reshape(2, -1, 2)
    velocity = row_gradient(per_leg)
    step_x, step_z = velocity[..., 0], velocity[..., 1]
    speed = np.sqrt(step_x * step_x + step_z * step_z).reshape(-1) * fps / 100.0  # m/s
    swinging = ~in_stance
    low_ball = np.where(swinging & (speed > 0.3), np.maximum(BALL_CLEARANCE - ball[:, 1], 0.0), 0.0)
    # The heel is landing in the second half of swing: its margin shrinks from 0.5 cm to 0.
    eases = swing_eases(swing_progress) if eases is None else eases
    landing = 1.0 - eases["heel_margin"]
    low_sole = np.where(swinging, np.maximum(np.maximum(0.5 * landing - heel_y, 0.5 - toe_y), 0.0), 0.0)
    below = np.where(swinging, np.maximum(-np.minimum(heel_y, toe_y), 0.0), 0.0)  # never under the floor
    if not ((low_ball > 0.0).any() or (low_sole > 0.0).any() or (below > 0.0).any()):
        return np.zeros(ankle.shape[0])
    # The ball must stay clear while it moves, up to the last frames; the sole margins fade
    # over the last quarter of swing (the foot is landing).
    deficit = np.maximum(low_ball * eases["ball_fade"], low_sole * eases["sole_fade"])
    lift = _spread(deficit, fps) * eases["lift_in"]
    return np.where(in_stance, 0.0, np.maximum(lift, below))
