"""The legs sub-motion's solver: hip, knee, ankle and toe rotations that reach the targets.

Both legs are computed at once: every per-sample array has ``2N`` rows, the left leg's N
samples and then the right leg's. The composer passes the loop's frames with one sample
added before and after (so every swing has a stance pose on both sides) and keeps the
inner frames. :func:`leg_channels` takes the :class:`~actorsh.motion.leg_targets.LegTargets`
and the root (:func:`actorsh.motion.pelvis.root_position`) and runs: the heel rise for the
trailing knee and the ankle's range (:func:`actorsh.motion.leg_stance.raise_heels`) → the
swing planned in joint space between the stance poses
(:func:`actorsh.motion.leg_swing.swing_ankles`) → :func:`foot_pitch` (the swing foot's pitch
follows the shank with the normative ankle curve) → :func:`ensure_clearance` (the moving
swing foot is lifted clear of the floor and of the skating measure's contact height) →
two-bone IK (:mod:`actorsh.motion.leg_ik`) → channels.

No control parameter is read here: the parameters steer the legs through their targets
(:mod:`actorsh.motion.leg_targets`) and the root.
"""

from __future__ import annotations

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import smoothstep
from actorsh.motion.filters import wrapped_gaussian, wrapped_maximum
from actorsh.motion.kinematics import axis_rotation, matrix_to_euler_zxy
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
    return np.concatenate(
        [pelvis_rot @ np.array(skeleton.JOINTS[skeleton.JOINT_INDEX[f"{side}UpLeg"]].offset) for side in ("Left", "Right")]
    )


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
    hip = np.tile(root, (2, 1)) + hips
    targets = raise_heels(targets, hip)
    plan = swing_ankles(targets.stance, hip, targets.ankle, targets.stance_pitch, targets.toe_extension,
                        knee_peak, retraction)
    pitch = foot_pitch(targets, plan)
    toe = np.where(plan.planned, plan.start_toe * (1.0 - smoothstep(plan.progress / 0.35)), targets.toe_extension)
    rotation = foot_rotation(targets.yaw, pitch)
    ankle = ensure_clearance(plan.ankle, rotation, toe, ~plan.planned, plan.progress, fps)
    leg = two_bone_ik(hip, ankle, targets.forward)
    pelvis_both = np.concatenate([pelvis_rot, pelvis_rot])
    per_joint = {
        "UpLeg": matrix_to_euler_zxy(np.swapaxes(pelvis_both, 1, 2) @ leg["thigh_rot"]),
        "Leg": matrix_to_euler_zxy(np.swapaxes(leg["thigh_rot"], 1, 2) @ leg["shank_rot"]),
        "Foot": matrix_to_euler_zxy(np.swapaxes(leg["shank_rot"], 1, 2) @ rotation),
        "ToeBase": np.zeros((2 * samples, 3)),
    }
    per_joint["ToeBase"][:, 1] = -toe  # toes up is −X (skeleton sign)
    channels: dict[str, np.ndarray] = {}
    for index, side in enumerate(("Left", "Right")):
        for joint in LEG_JOINTS:
            channels[f"{side}{joint}"] = per_joint[joint][index * samples : (index + 1) * samples]
    return channels


def foot_pitch(targets: LegTargets, plan: SwingPlan) -> np.ndarray:
    """World foot pitch (degrees, toe up +, shape ``(2N,)``): roll-over in stance, shank-led in swing.

    In swing the ankle follows the normative curve relative to the shank (gait-facts.md
    §1.2: plantar flexion after toe-off — ``swing_plantarflexion``, −13° at free speed — →
    +4° dorsiflexion by half-way → 0° at heel strike), starting from the ankle angle the foot
    left with and ending exactly at the heel-strike pitch.
    """
    s = plan.progress
    start = plan.start_pitch - plan.start_shank
    # Push-off plantar flexion continues into swing (less when slow, Schwartz 2008), never
    # more than 10° past the ankle the foot left with; then +4° of dorsiflexion by mid-swing.
    push = np.maximum(targets.swing_plantarflexion, start - 20.0)
    normative = push + (4.0 - push) * smoothstep(s / 0.5) - 4.0 * smoothstep((s - 0.65) / 0.35)
    ankle = start + (normative - start) * smoothstep(s / 0.25)
    landing = smoothstep((s - 0.8) / 0.2)
    swing = (1.0 - landing) * (plan.shank_pitch + ankle) + landing * targets.strike_pitch
    return np.where(plan.planned, swing, targets.stance_pitch)


def _spread(deficit: np.ndarray, fps: float) -> np.ndarray:
    """A deficit ``(2N,)`` spread in time per leg (max filter, then Gaussian, circular), with a
    small margin that fades out for tiny lifts; never below the deficit itself."""
    if not np.any(deficit > 0.0):
        return deficit
    width = max(3, int(round(0.08 * fps)))
    spread = wrapped_maximum(deficit.reshape(2, -1), width)
    spread = wrapped_gaussian(spread, max(1.0, 0.02 * fps)).reshape(-1)
    return np.maximum(1.15 * spread + 0.05 * smoothstep(spread / 0.2), deficit)


def ensure_clearance(
    ankle: np.ndarray,
    rotation: np.ndarray,
    toe_extension: np.ndarray,
    in_stance: np.ndarray,
    swing_progress: np.ndarray,
    fps: float,
) -> np.ndarray:
    """Raise the swing ankle so the moving foot clears the floor and the contact threshold.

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

    Returns
    -------
    np.ndarray
        ``(2N, 3)``: ``ankle`` itself when nothing is too low, else a raised copy.
    """
    ball = ankle + np.einsum("fij,j->fi", rotation, ANKLE_TO_BALL)
    heel = ankle + np.einsum("fij,j->fi", rotation, ANKLE_TO_HEEL)
    toe_rot = rotation @ axis_rotation("X", np.deg2rad(-toe_extension))
    toe = ball + np.einsum("fij,j->fi", toe_rot, skeleton.TOE_OFFSET)
    per_leg = ball[:, [0, 2]].reshape(2, -1, 2)
    speed = np.linalg.norm(np.gradient(per_leg, axis=1), axis=2).reshape(-1) * fps / 100.0  # m/s
    swinging = ~in_stance
    low_ball = np.where(swinging & (speed > 0.3), np.maximum(BALL_CLEARANCE - ball[:, 1], 0.0), 0.0)
    # The heel is landing in the second half of swing: its margin shrinks from 0.5 cm to 0.
    landing = 1.0 - smoothstep((swing_progress - 0.5) / 0.4)
    low_sole = np.where(swinging, np.maximum(np.maximum(0.5 * landing - heel[:, 1], 0.5 - toe[:, 1]), 0.0), 0.0)
    below = np.where(swinging, np.maximum(-np.minimum(heel[:, 1], toe[:, 1]), 0.0), 0.0)  # never under the floor
    if not (np.any(low_ball > 0.0) or np.any(low_sole > 0.0) or np.any(below > 0.0)):
        return ankle
    # The ball must stay clear while it moves, up to the last frames; the sole margins fade
    # over the last quarter of swing (the foot is landing).
    deficit = np.maximum(low_ball * smoothstep((1.0 - swing_progress) / 0.06),
                         low_sole * smoothstep((1.0 - swing_progress) / 0.25))
    lift = _spread(deficit, fps) * smoothstep(swing_progress / 0.06)
    raised = ankle.copy()
    raised[:, 1] += np.where(in_stance, 0.0, np.maximum(lift, below))
    return raised
