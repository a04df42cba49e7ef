"""Retargeting a captured walk onto actorsh's 21 joints and 40 DOFs.

Another rig's rest pose differs from ours (bones along ±X, other twists, extra joints), so its
Euler values cannot be copied. Instead (``docs/library.md`` has the derivation):

1. **World motion.** Forward kinematics of the source file gives every joint's world
   rotation ``V_j(t)`` and position ``p_j(t)``; the rig mapping picks the 21 joints that
   stand for ours (:class:`SourcePose`).
2. **Anatomical frames.** For each of our joints a frame ``F_j(t)`` is built from positions
   only: a *primary* direction (the bone to the next joint: spine → chest, elbow → wrist, …;
   for the pelvis the hip-to-hip lateral axis) and a *secondary* one (pelvis: up along the
   spine; spine/chest/neck/head: the shoulder or hip lateral axis; clavicle: chest up;
   upper arm/forearm/hand: the elbow hinge axis ``û_upper × û_fore``; thigh/shank: the knee
   hinge axis; foot/toe: the ankle hinge axis), Gram–Schmidt orthonormalised, then expressed
   relative to the same construction on *our* skeleton in a reference pose (T-pose with
   elbows and knees flexed 30° so the hinge axes exist): ``F_j = G(t) · G_refᵀ · W_ref,j``.
   On our own skeleton ``F_j(t)`` equals its world rotation whenever both directions are
   fixed in that joint's frame.
3. **Alignment.** One constant rotation per joint and *library* (all clips of one rig
   pooled): ``A_j = polar(Σ_t w_t V_j(t)ᵀ F_j(t))``, ``w_t`` the sine between the primary and
   secondary directions (a straight elbow gives no hinge axis and no weight). The walk on
   our axes is ``W_j(t) = V_j(t) · A_j``: it keeps the source's own twist, only the rest
   frame changes. Joints whose tip is unknown (a head, hand or toe whose End Site is at the
   joint and which has no single child) align with their parent on average:
   ``A_j = polar(Σ_t V_jᵀ W_parent)``. Pooling makes the alignment a property of the rig, so
   a style that always looks down keeps its head flexion relative to the others.
4. **Heading.** Every world rotation and the root path are turned about Y so the walk's
   travel over its whole cycles points to +Z, and the root starts above the origin.
5. **Local angles.** ``R_j = W_parent(j)ᵀ W_j`` → ZXY Euler (unwrapped over time, each
   channel's mean brought into (−180°, 180°]) → :func:`actorsh.motion.skeleton.dof_angles`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from actorsh.bvh import BvhDocument, forward_kinematics_doc
from actorsh.errors import DataError
from actorsh.library.rigs import Resolution
from actorsh.motion import skeleton
from actorsh.motion.kinematics import axis_rotation, euler_to_matrix, forward_kinematics, matrix_to_euler_zxy

J = skeleton.JOINT_INDEX
N_JOINTS = len(skeleton.JOINT_NAMES)
TIP_JOINTS: tuple[str, ...] = ("Head", "LeftHand", "RightHand", "LeftToeBase", "RightToeBase")
"""Joints whose primary direction needs a tip beyond the joint (an End Site or single child)."""
REFERENCE_FLEXION_DEG = 30.0
"""Elbow and knee flexion of the reference pose (any clearly bent value works)."""


@dataclass(frozen=True)
class SourcePose:
    """World motion of one source clip on our joints.

    Attributes
    ----------
    rotations
        Shape ``(F, 21, 3, 3)``: world rotation of the source joint mapped to each of ours.
    positions
        Shape ``(F, 21, 3)``: world positions of those joints.
    tips
        Shape ``(F, 21, 3)``: world position of the tip of each :data:`TIP_JOINTS` joint
        (NaN where the source has none, and for every other joint).
    """

    rotations: np.ndarray
    positions: np.ndarray
    tips: np.ndarray

    @property
    def n_frames(self) -> int:
        """``F``."""
        return int(self.rotations.shape[0])

    def has_tip(self, joint: str) -> bool:
        """Whether the source defines a tip direction for ``joint``."""
        return bool(np.all(np.isfinite(self.tips[:, J[joint]])))


def source_pose(doc: BvhDocument, resolution: Resolution) -> SourcePose:
    """Forward kinematics of ``doc`` restricted to the mapped joints.

    Parameters
    ----------
    doc
        The source file.
    resolution
        The rig applied to ``doc``'s names (complete).
    """
    positions, rotations = forward_kinematics_doc(doc)
    index = np.array([doc.joint_index(resolution.joints[name]) for name in skeleton.JOINT_NAMES])
    tips = np.full((doc.n_frames, N_JOINTS, 3), np.nan)
    parents = doc.parents
    for name in TIP_JOINTS:
        source = int(index[J[name]])
        children = [k for k, parent in enumerate(parents) if parent == source]
        site = doc.joints[source].end_site
        if len(children) == 1:
            tips[:, J[name]] = positions[:, children[0]]
        elif not children and site is not None and np.linalg.norm(site) > 1e-6:
            tips[:, J[name]] = positions[:, source] + rotations[:, source] @ site
    return SourcePose(rotations[:, index], positions[:, index], tips)


# ------------------------------------------------------------------ anatomical directions


def _unit(v: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norm > 1e-12, norm, 1.0)


def _directions(positions: np.ndarray, tips: np.ndarray, joint: str) -> tuple[np.ndarray, np.ndarray] | None:
    """Primary and secondary direction of one of our joints.

    Parameters
    ----------
    positions, tips
        Shape ``(..., 21, 3)``.
    joint
        One of our joint names.

    Returns
    -------
    tuple or None
        ``(primary, secondary)``, each ``(..., 3)``: the secondary is a unit vector for
        positional axes and ``û₁ × û₂`` (length = sine of the hinge angle) for hinge axes.
        ``None`` for a tip joint without a tip.
    """
    p = positions

    def bone(a: str, b: str) -> np.ndarray:
        return p[..., J[b], :] - p[..., J[a], :]

    side = "Left" if joint.startswith("Left") else "Right"
    lat_pelvis = _unit(bone("RightUpLeg", "LeftUpLeg"))
    lat_chest = _unit(bone("RightShoulder", "LeftShoulder"))
    if joint == "Hips":
        mid = 0.5 * (p[..., J["LeftUpLeg"], :] + p[..., J["RightUpLeg"], :])
        return lat_pelvis, _unit(p[..., J["Spine"], :] - mid)
    if joint == "Spine":
        return bone("Spine", "Chest"), _unit(lat_pelvis + lat_chest)
    if joint == "Chest":
        return bone("Chest", "Neck"), lat_chest
    if joint == "Neck":
        return bone("Neck", "Head"), lat_chest
    if joint in TIP_JOINTS:
        tip = tips[..., J[joint], :] - p[..., J[joint], :]
        if not np.all(np.isfinite(tip)):
            return None
        if joint == "Head":
            return tip, lat_chest
        if joint.endswith("Hand"):
            return tip, _elbow(p, side)
        return tip, _ankle(p, side)
    if joint.endswith("Shoulder"):
        return bone(joint, f"{side}Arm"), _unit(bone("Chest", "Neck"))
    if joint.endswith("ForeArm"):
        return bone(joint, f"{side}Hand"), _elbow(p, side)
    if joint.endswith("Arm"):
        return bone(joint, f"{side}ForeArm"), _elbow(p, side)
    if joint.endswith("UpLeg"):
        return bone(joint, f"{side}Leg"), _knee(p, side)
    if joint.endswith("Leg"):
        return bone(joint, f"{side}Foot"), _knee(p, side)
    if joint.endswith("Foot"):
        return bone(joint, f"{side}ToeBase"), _ankle(p, side)
    raise KeyError(joint)


def _hinge(p: np.ndarray, a: str, b: str, c: str) -> np.ndarray:
    """``û(a→b) × û(b→c)``: the hinge axis at ``b`` scaled by the sine of its angle."""
    first = _unit(p[..., J[b], :] - p[..., J[a], :])
    second = _unit(p[..., J[c], :] - p[..., J[b], :])
    return np.cross(first, second)


def _elbow(p: np.ndarray, side: str) -> np.ndarray:
    return _hinge(p, f"{side}Arm", f"{side}ForeArm", f"{side}Hand")


def _knee(p: np.ndarray, side: str) -> np.ndarray:
    return _hinge(p, f"{side}UpLeg", f"{side}Leg", f"{side}Foot")


def _ankle(p: np.ndarray, side: str) -> np.ndarray:
    return _hinge(p, f"{side}Leg", f"{side}Foot", f"{side}ToeBase")


def frame_from(primary: np.ndarray, secondary: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gram–Schmidt frame of two directions and its reliability.

    Parameters
    ----------
    primary, secondary
        Shape ``(..., 3)``.

    Returns
    -------
    frame : np.ndarray
        Shape ``(..., 3, 3)``, columns ``(û, v̂, û × v̂)`` with ``v`` the part of
        ``secondary`` orthogonal to ``primary``.
    weight : np.ndarray
        Shape ``(...)``: ``|û × secondary|`` (0 when the directions are parallel).
    """
    u = _unit(primary)
    v = secondary - np.sum(secondary * u, axis=-1, keepdims=True) * u
    weight = np.linalg.norm(np.cross(u, secondary), axis=-1)
    v = _unit(v)
    return np.stack([u, v, np.cross(u, v)], axis=-1), weight


def polar_rotation(matrix: np.ndarray) -> np.ndarray:
    """The rotation nearest to ``matrix`` (orthogonal polar factor, det +1), shape ``(3, 3)``."""
    u, _, vt = np.linalg.svd(matrix)
    fix = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt)) or 1.0])
    return u @ fix @ vt


# ------------------------------------------------------------------ our reference pose


@dataclass(frozen=True)
class _Reference:
    rotations: np.ndarray  # (21, 3, 3) world rotations
    positions: np.ndarray  # (21, 3)
    tips: np.ndarray  # (21, 3)


def reference_pose() -> _Reference:
    """Our skeleton in the T-pose with elbows and knees flexed :data:`REFERENCE_FLEXION_DEG`."""
    euler = np.zeros((1, N_JOINTS, 3))
    joints, axes = skeleton.dof_channel_indices()
    flex = {"LeftForeArm.Y", "RightForeArm.Y", "LeftLeg.X", "RightLeg.X"}
    for k, dof in enumerate(skeleton.DOFS):
        if dof.name in flex:
            euler[0, joints[k], axes[k]] = REFERENCE_FLEXION_DEG / dof.sign
    local = euler_to_matrix(euler, "ZXY")
    positions, rotations = forward_kinematics(skeleton.PARENTS, skeleton.OFFSETS, local, np.zeros((1, 3)))
    tips = np.full((N_JOINTS, 3), np.nan)
    for spec in skeleton.JOINTS:
        if spec.end_site is not None:
            j = J[spec.name]
            tips[j] = positions[0, j] + rotations[0, j] @ np.asarray(spec.end_site)
    return _Reference(rotations[0], positions[0], tips)


def anatomical_frames(pose: SourcePose, joint: str, reference: _Reference) -> tuple[np.ndarray, np.ndarray] | None:
    """``F_j(t)`` of one joint and its per-frame weight, or ``None`` without directions.

    Returns
    -------
    tuple or None
        ``(frames (F, 3, 3), weights (F,))``.
    """
    directions = _directions(pose.positions, pose.tips, joint)
    reference_dirs = _directions(reference.positions, reference.tips, joint)
    if directions is None or reference_dirs is None:
        return None
    frames, weight = frame_from(*directions)
    ref_frame, _ = frame_from(*reference_dirs)
    return frames @ (ref_frame.T @ reference.rotations[J[joint]]), weight


# ------------------------------------------------------------------ alignment and angles


def calibrate(poses: Sequence[SourcePose]) -> np.ndarray:
    """The per-joint alignment ``A_j`` of one rig, pooled over its clips.

    Parameters
    ----------
    poses
        Clips of one rig (a joint uses its tip only when every clip has one).

    Returns
    -------
    np.ndarray
        Shape ``(21, 3, 3)``: ``W_ours,j(t) = V_j(t) · A_j``.
    """
    if not poses:
        raise DataError("位置合わせする動作がありません", "no clip to calibrate the rig on")
    reference = reference_pose()
    alignment = np.empty((N_JOINTS, 3, 3))
    for j, name in enumerate(skeleton.JOINT_NAMES):
        total = np.zeros((3, 3))
        usable = name not in TIP_JOINTS or all(pose.has_tip(name) for pose in poses)
        for pose in poses:
            frames = anatomical_frames(pose, name, reference) if usable else None
            v = pose.rotations[:, j]
            if frames is None:
                parent = skeleton.PARENTS[j]
                target = pose.rotations[:, parent] @ alignment[parent]
                total += np.einsum("fji,fjk->ik", v, target)
            else:
                f, weight = frames
                total += np.einsum("f,fji,fjk->ik", weight, v, f)
        alignment[j] = polar_rotation(total)
    return alignment


def heading_rotation(root_path: np.ndarray, first: int, end: int, pelvis: np.ndarray) -> np.ndarray:
    """Rotation about Y that turns the walk's travel toward +Z.

    Parameters
    ----------
    root_path
        Shape ``(F, 3)`` root positions.
    first, end
        The frames whose displacement defines the travel (whole cycles).
    pelvis
        Shape ``(F, 3, 3)`` pelvis world rotations on our axes: their mean forward (+Z)
        axis is used when the clip barely travels (walking on the spot).

    Returns
    -------
    np.ndarray
        Shape ``(3, 3)``.
    """
    travel = root_path[end, [0, 2]] - root_path[first, [0, 2]]
    if np.linalg.norm(travel) < 1e-6 * (1.0 + np.abs(root_path).max()) or end <= first:
        forward = pelvis[first:max(end, first + 1), :, 2].mean(axis=0)
        travel = forward[[0, 2]]
    angle = np.arctan2(travel[0], travel[1])
    return axis_rotation("Y", np.array(-angle))


def local_euler(world: np.ndarray) -> np.ndarray:
    """ZXY channels of our hierarchy from world rotations.

    Parameters
    ----------
    world
        Shape ``(F, 21, 3, 3)``.

    Returns
    -------
    np.ndarray
        Shape ``(F, 21, 3)`` degrees, continuous over time, each channel's mean in
        (−180, 180].
    """
    local = world.copy()
    for j, parent in enumerate(skeleton.PARENTS):
        if parent >= 0:
            local[:, j] = np.swapaxes(world[:, parent], -1, -2) @ world[:, j]
    return continuous_degrees(matrix_to_euler_zxy(local))


def continuous_degrees(angles: np.ndarray) -> np.ndarray:
    """Unwrap ``(F, ...)`` angles over time and bring each series' mean into (−180, 180]."""
    unwrapped = np.rad2deg(np.unwrap(np.deg2rad(angles), axis=0))
    shift = np.round(unwrapped.mean(axis=0) / 360.0) * 360.0
    return unwrapped - shift


@dataclass(frozen=True)
class Retargeted:
    """A clip on our skeleton.

    Attributes
    ----------
    euler
        Shape ``(F, 21, 3)``: ZXY channels per joint (degrees).
    root_positions
        Shape ``(F, 3)``: the source pelvis path in the source's units, heading removed,
        starting above the origin at frame ``first``.
    heading
        Shape ``(3, 3)``: the rotation applied (source world → ours).
    """

    euler: np.ndarray
    root_positions: np.ndarray
    heading: np.ndarray

    def dof_curves(self) -> np.ndarray:
        """The 40 DOF angles, shape ``(F, 40)`` degrees."""
        return skeleton.dof_angles(self.euler)


def retarget(pose: SourcePose, alignment: np.ndarray, first: int, end: int) -> Retargeted:
    """A clip's motion on our axes (steps 3–5 of the module docstring).

    Parameters
    ----------
    pose
        The source clip.
    alignment
        Shape ``(21, 3, 3)`` from :func:`calibrate`.
    first, end
        Frames bounding the whole cycles (heading and origin are taken from them).
    """
    world = pose.rotations @ alignment  # (F, 21, 3, 3)
    path = pose.positions[:, J["Hips"]]
    heading = heading_rotation(path, first, end, world[:, J["Hips"]])
    world = heading @ world
    origin = path[first] * np.array([1.0, 0.0, 1.0])
    root = (path - origin) @ heading.T
    return Retargeted(local_euler(world), root, heading)
