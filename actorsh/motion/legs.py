"""The legs sub-motion's solver: hip, knee, ankle and toe rotations that reach the targets.

Both legs are computed at once: every per-frame array has ``2F`` rows, the left leg's F
frames and then the right leg's. :func:`leg_channels` takes the
:class:`~actorsh.motion.leg_targets.LegTargets` and the root
(:func:`actorsh.motion.pelvis.root_position`) and runs: two-bone IK pass 1
(:mod:`actorsh.motion.leg_ik`) → :func:`limit_dorsiflexion` (where a crouch or a long stride
would over-dorsiflex the ankle beyond :data:`DORSIFLEXION_COMFORT`, the heel rises early
about the planted ball) → :func:`foot_pitch` (the swing foot's pitch follows the shank with
the normative ankle curve) → :func:`ensure_clearance` (the moving swing foot is lifted clear
of the floor and of the skating measure's contact height) → IK pass 2 → channels.

No control parameter is read here: the parameters steer the legs through their targets
(:mod:`actorsh.motion.leg_targets`) and the root.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.ndimage import gaussian_filter1d, maximum_filter1d

from actorsh.motion import skeleton
from actorsh.motion.curves import smoothstep
from actorsh.motion.kinematics import axis_rotation, matrix_to_euler_zxy
from actorsh.motion.leg_ik import ANKLE_TO_BALL, ANKLE_TO_HEEL, foot_rotation, two_bone_ik
from actorsh.motion.leg_targets import LegTargets

DORSIFLEXION_COMFORT = 36.0
"""Stance dorsiflexion (degrees) above which the heel starts to rise."""
BALL_CLEARANCE = 5.4
"""Minimum height (cm) of the ToeBase joint while the swing foot moves fast, so that the
skating measure (contact = height < 5 cm) never counts the swinging targets."""
LEG_JOINTS = ("UpLeg", "Leg", "Foot", "ToeBase")
"""The joints, after ``Left`` / ``Right``, whose channels :func:`leg_channels` writes."""


def hip_offsets(pelvis_rot: np.ndarray) -> np.ndarray:
    """Hip joints relative to the root in the world, shape ``(2F, 3)`` (left, then right).

    ``pelvis_rot`` is the Hips joint's world rotation, shape ``(F, 3, 3)``.
    """
    return np.concatenate(
        [pelvis_rot @ np.array(skeleton.JOINTS[skeleton.JOINT_INDEX[f"{side}UpLeg"]].offset) for side in ("Left", "Right")]
    )


def leg_channels(
    targets: LegTargets, root: np.ndarray, pelvis_rot: np.ndarray, hips: np.ndarray, fps: float
) -> dict[str, np.ndarray]:
    """Hip, knee, ankle and toe channels of both legs under the given root.

    IK pass 1 → early heel rise where the ankle would over-dorsiflex → swing foot pitch
    from the shank → clearance lift → IK pass 2.

    Parameters
    ----------
    targets : LegTargets
        From :func:`actorsh.motion.leg_targets.leg_targets`.
    root : np.ndarray
        World Hips position, shape ``(F, 3)``.
    pelvis_rot : np.ndarray
        World Hips rotation, shape ``(F, 3, 3)``.
    hips : np.ndarray
        :func:`hip_offsets` of ``pelvis_rot``, shape ``(2F, 3)``.
    fps : float
        Frame rate (the clearance pass measures the foot's speed).

    Returns
    -------
    dict[str, np.ndarray]
        ZXY channels, shape ``(F, 3)``, keyed by joint (``LeftUpLeg`` … ``RightToeBase``).
    """
    frames = root.shape[0]
    hip = np.tile(root, (2, 1)) + hips
    first = two_bone_ik(hip, targets.ankle, targets.forward)
    targets = limit_dorsiflexion(targets, first["shank_rot"])
    rotation = foot_rotation(targets.yaw, foot_pitch(targets, first["shank_rot"]))
    ankle = ensure_clearance(targets.ankle, rotation, targets.toe_extension, targets.stance, targets.swing, fps)
    leg = two_bone_ik(hip, ankle, targets.forward)
    pelvis_both = np.concatenate([pelvis_rot, pelvis_rot])
    per_joint = {
        "UpLeg": matrix_to_euler_zxy(np.swapaxes(pelvis_both, 1, 2) @ leg["thigh_rot"]),
        "Leg": matrix_to_euler_zxy(np.swapaxes(leg["thigh_rot"], 1, 2) @ leg["shank_rot"]),
        "Foot": matrix_to_euler_zxy(np.swapaxes(leg["shank_rot"], 1, 2) @ rotation),
        "ToeBase": np.zeros((2 * frames, 3)),
    }
    per_joint["ToeBase"][:, 1] = -targets.toe_extension  # toes up is −X (skeleton sign)
    channels: dict[str, np.ndarray] = {}
    for index, side in enumerate(("Left", "Right")):
        for joint in LEG_JOINTS:
            channels[f"{side}{joint}"] = per_joint[joint][index * frames : (index + 1) * frames]
    return channels


def _shank_pitch(shank_rot: np.ndarray) -> np.ndarray:
    """Pitch (degrees, toe up +) of the foot's forward axis at 0° ankle, shape ``(2F,)``."""
    forward_axis = shank_rot[:, :, 2]
    return np.rad2deg(np.arctan2(forward_axis[:, 1], np.linalg.norm(forward_axis[:, [0, 2]], axis=1)))


def limit_dorsiflexion(targets: LegTargets, shank_rot: np.ndarray) -> LegTargets:
    """Lift the heel (about the fixed ball) where a flat stance foot would over-dorsiflex.

    A deep crouch or a long fast stride inclines the shank beyond the ankle's range
    (:data:`DORSIFLEXION_COMFORT`); people then rise onto the forefoot early. Rotating about
    the ToeBase joint keeps it planted. ``shank_rot`` has shape ``(2F, 3, 3)``.

    Returns
    -------
    LegTargets
        ``targets`` with ``stance_pitch``, ``ankle`` and ``toe_extension`` updated (``targets``
        itself when no frame needs it).
    """
    dorsiflexion = targets.stance_pitch - _shank_pitch(shank_rot)
    flat_or_later = targets.stance & targets.after_heel_rocker
    excess = np.where(flat_or_later, np.logaddexp(0.0, (dorsiflexion - DORSIFLEXION_COMFORT) / 2.0) * 2.0, 0.0)
    excess = np.where(excess > 0.05, excess, 0.0)
    if not np.any(excess):
        return targets
    pitch = targets.stance_pitch - excess
    lifted = targets.ball_point + np.einsum("fij,j->fi", foot_rotation(targets.yaw, pitch), -ANKLE_TO_BALL)
    return replace(
        targets,
        ankle=np.where((excess > 0)[:, None], lifted, targets.ankle),
        stance_pitch=pitch,
        toe_extension=np.where(excess > 0, targets.toe_extension + excess, targets.toe_extension),
    )


def foot_pitch(targets: LegTargets, shank_rot: np.ndarray) -> np.ndarray:
    """World foot pitch (degrees, toe up +, shape ``(2F,)``): roll-over in stance, shank-led in swing.

    In swing the ankle follows the normative curve relative to the shank (−13° plantar
    flexion after push-off → ≈+4° dorsiflexion → 0° at heel strike, gait-facts.md §1.2),
    blended at both ends into the exact toe-off and heel-strike poses of the stance phases.
    ``shank_rot`` has shape ``(2F, 3, 3)``.
    """
    s = targets.swing
    ankle = -13.0 * (1.0 - smoothstep(s / 0.45)) + 4.0 * smoothstep(s / 0.45) * (1.0 - smoothstep((s - 0.7) / 0.3))
    shank_led = _shank_pitch(shank_rot) + ankle
    toe_off, strike = targets.boundary_pitch
    boundary = toe_off + (strike - toe_off) * smoothstep(s)
    weight = smoothstep(s / 0.3) * smoothstep((1.0 - s) / 0.25)
    swing = weight * shank_led + (1.0 - weight) * boundary
    return np.where(targets.stance, targets.stance_pitch, swing)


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
    0.3 m/s, and no sole point may go below 0.5 cm during swing. The deficit is spread in
    time (max filter, then Gaussian, per leg and circular over the loop) and windowed to
    zero at toe-off and heel strike.

    Parameters
    ----------
    ankle : np.ndarray
        ``(2F, 3)`` ankle targets, cm.
    rotation : np.ndarray
        ``(2F, 3, 3)`` world foot rotations.
    toe_extension : np.ndarray
        ``(2F,)`` degrees.
    in_stance : np.ndarray
        ``(2F,)`` bool.
    swing_progress : np.ndarray
        ``(2F,)`` 0…1 through swing.
    fps : float
        Frame rate.

    Returns
    -------
    np.ndarray
        ``(2F, 3)``: ``ankle`` itself when nothing is too low, else a raised copy.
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
    window = smoothstep(swing_progress / 0.06) * smoothstep((1.0 - swing_progress) / 0.06)
    raised = ankle.copy()
    raised[:, 1] += np.where(in_stance, 0.0, np.maximum(spread, deficit) * window)
    return raised
