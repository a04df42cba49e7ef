"""Foreign rigs built from actorsh's own generated walks, for retargeting tests.

:func:`foreign_document` re-expresses a walk on a rig whose every joint has another rest
frame: joint ``j``'s frame is ours turned by a constant rotation ``B_j``, so its offsets,
End Sites and channels change while every world position stays the same
(``V_j = W_j · B_j``). It also renames the joints (to the Bandai names), puts a static
``joint_Root`` above the pelvis, gives every joint 6 channels (constant positions, as the
Bandai files do), uses another rotation order and turns the whole walk about Y.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from actorsh.bvh import POSITION_CHANNELS, BvhDocument, BvhJoint, format_bvh, rotation_channels
from actorsh.motion import skeleton
from actorsh.motion.gait import Motion, generate
from actorsh.motion.kinematics import axis_rotation, euler_to_matrix

BANDAI_NAMES = {
    "Hips": "Hips", "Spine": "Spine", "Chest": "Chest", "Neck": "Neck", "Head": "Head",
    "LeftShoulder": "Shoulder_L", "LeftArm": "UpperArm_L", "LeftForeArm": "LowerArm_L", "LeftHand": "Hand_L",
    "RightShoulder": "Shoulder_R", "RightArm": "UpperArm_R", "RightForeArm": "LowerArm_R", "RightHand": "Hand_R",
    "LeftUpLeg": "UpperLeg_L", "LeftLeg": "LowerLeg_L", "LeftFoot": "Foot_L", "LeftToeBase": "Toes_L",
    "RightUpLeg": "UpperLeg_R", "RightLeg": "LowerLeg_R", "RightFoot": "Foot_R", "RightToeBase": "Toes_R",
}


def random_rotations(n: int, seed: int) -> np.ndarray:
    """``n`` rotation matrices, uniformly random, shape ``(n, 3, 3)``."""
    rng = np.random.default_rng(seed)
    q, r = np.linalg.qr(rng.normal(size=(n, 3, 3)))
    q = q * np.sign(np.diagonal(r, axis1=1, axis2=2))[:, None, :]
    q[np.linalg.det(q) < 0, :, 0] *= -1.0
    return q


def matrix_to_euler(matrix: np.ndarray, order: str) -> np.ndarray:
    """Intrinsic Euler angles (degrees) of ``matrix`` for any of the six orders.

    Closed forms: for order ``abc`` with ``R = R_a R_b R_c`` the middle angle comes from one
    matrix entry, the outer ones from atan2 of two others.
    """
    axes = ["XYZ".index(a) for a in order]
    i, j, k = axes
    sign = 1.0 if (j - i) % 3 == 1 else -1.0  # even permutation?
    m = matrix
    mid = np.arcsin(np.clip(sign * m[..., i, k], -1.0, 1.0))
    first = np.arctan2(-sign * m[..., j, k], m[..., k, k])
    last = np.arctan2(-sign * m[..., i, j], m[..., i, i])
    return np.rad2deg(np.stack([first, mid, last], axis=-1))


def foreign_document(euler: np.ndarray, root: np.ndarray, frame_time: float, seed: int = 1,
                     order: str = "XYZ", yaw_deg: float = 130.0) -> BvhDocument:
    """A generated walk on a foreign rig (see the module docstring).

    Parameters
    ----------
    euler
        Shape ``(F, 21, 3)``: our ZXY channels.
    root
        Shape ``(F, 3)``: our root path.
    frame_time
        Seconds per frame.
    seed
        Seeds the rest-frame rotations ``B_j``.
    order
        Rotation order of the foreign channels.
    yaw_deg
        Heading turn of the whole walk about Y.
    """
    n_joints = len(skeleton.JOINT_NAMES)
    b = random_rotations(n_joints, seed)
    local = euler_to_matrix(euler, "ZXY")  # (F, J, 3, 3)
    yaw = axis_rotation("Y", np.deg2rad(np.array(yaw_deg)))
    frames = euler.shape[0]
    joints = [BvhJoint("joint_Root", -1, np.zeros(3), POSITION_CHANNELS + rotation_channels("ZXY"))]
    columns = [np.zeros((frames, 6))]
    for j, spec in enumerate(skeleton.JOINTS):
        parent = skeleton.PARENTS[j]
        if parent < 0:
            foreign = yaw @ local[:, j] @ b[j]
            translation = root @ yaw.T
            parent_index = 0
        else:
            foreign = b[parent].T @ local[:, j] @ b[j]
            translation = np.broadcast_to(b[parent].T @ skeleton.OFFSETS[j], (frames, 3))
            parent_index = parent + 1
        site = None if spec.end_site is None else b[j].T @ np.asarray(spec.end_site)
        offset = translation[0] + np.array([3.0, -2.0, 1.0])  # an OFFSET the channels override
        joints.append(BvhJoint(BANDAI_NAMES[spec.name], parent_index, offset,
                               POSITION_CHANNELS + rotation_channels(order), site))
        columns.append(np.concatenate([translation, matrix_to_euler(foreign, order)], axis=1))
    return BvhDocument(joints, frame_time, np.concatenate(columns, axis=1))


WALK_PARAMS: tuple[dict[str, float], ...] = (
    {},
    {"speed": 0.8, "trunk_lean": 15.0, "head_pitch": 20.0, "arm_swing": 0.3},
    {"speed": 1.7, "arm_swing": 2.0, "elbow_flexion": 70.0},
    {"knee_crouch": 20.0, "step_width": 20.0},
)


@lru_cache(maxsize=None)
def generated_walks(cycles: int = 4, fps: float = 30.0) -> tuple[Motion, ...]:
    """Four different generated walks (cached: generating is the slow part of these tests)."""
    return tuple(generate(params, cycles=cycles, fps=fps, seed=i) for i, params in enumerate(WALK_PARAMS))


def write_foreign_library(folder: Path, *, seed: int = 1, tips: bool = True) -> dict[str, np.ndarray]:
    """Write the generated walks as foreign-rig BVH files; return the true DOF curves by clip id."""
    folder.mkdir(parents=True, exist_ok=True)
    truth = {}
    for i, motion in enumerate(generated_walks()):
        doc = foreign_document(motion.euler, motion.root_positions, 1.0 / motion.fps, seed=seed, yaw_deg=130.0 + 40.0 * i)
        if not tips:
            for joint in doc.joints:
                if joint.end_site is not None:
                    joint.end_site = np.zeros(3)
        name = f"walk_style{i % 2}_{i:03d}"
        (folder / f"{name}.bvh").write_text(format_bvh(doc, strict=False), encoding="utf-8")
        truth[name] = motion.dof_angles()
    return truth
