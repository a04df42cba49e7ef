"""The actor's body: joint hierarchy, adult proportions and the 40 walking-control DOFs.

Units are centimetres; rest pose is a T-pose facing +Z with Y up, so the character's left
is +X. Proportions are those of a ≈172 cm adult (leg 90 cm to the hip joint, arm span
≈178 cm), close to Winter's anthropometric segment ratios.

A DOF is one Euler channel of one joint. Sign conventions (right-handed rotations about the
joint's local axis, rest pose as in the BVH file) are folded into each DOF's ``sign`` so that
``sign * channel`` is the anatomical angle named (flexion, abduction, …) positive.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class JointSpec:
    """A joint of the hierarchy with its rest offset from the parent (cm)."""

    name: str
    parent: str | None
    offset: tuple[float, float, float]
    end_site: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class Dof:
    """One rotational degree of freedom used for walking control.

    ``sign * (channel value)`` is the anatomical angle ``motion`` in degrees, whose
    documented range is ``[low, high]``.
    """

    joint: str
    axis: str  # "X", "Y" or "Z": the BVH channel
    motion: str
    sign: float
    low: float
    high: float

    @property
    def name(self) -> str:
        """A stable identifier such as ``LeftLeg.X``."""
        return f"{self.joint}.{self.axis}"


JOINTS: tuple[JointSpec, ...] = (
    JointSpec("Hips", None, (0.0, 0.0, 0.0)),
    JointSpec("Spine", "Hips", (0.0, 9.0, -1.0)),
    JointSpec("Chest", "Spine", (0.0, 15.0, 0.0)),
    JointSpec("Neck", "Chest", (0.0, 22.0, -1.0)),
    JointSpec("Head", "Neck", (0.0, 10.0, 1.0), end_site=(0.0, 18.0, 1.0)),
    JointSpec("LeftShoulder", "Chest", (3.0, 18.0, -1.0)),
    JointSpec("LeftArm", "LeftShoulder", (15.0, 0.0, 0.0)),
    JointSpec("LeftForeArm", "LeftArm", (28.0, 0.0, 0.0)),
    JointSpec("LeftHand", "LeftForeArm", (25.0, 0.0, 0.0), end_site=(17.0, 0.0, 0.0)),
    JointSpec("RightShoulder", "Chest", (-3.0, 18.0, -1.0)),
    JointSpec("RightArm", "RightShoulder", (-15.0, 0.0, 0.0)),
    JointSpec("RightForeArm", "RightArm", (-28.0, 0.0, 0.0)),
    JointSpec("RightHand", "RightForeArm", (-25.0, 0.0, 0.0), end_site=(-17.0, 0.0, 0.0)),
    JointSpec("LeftUpLeg", "Hips", (9.0, -5.0, 0.0)),
    JointSpec("LeftLeg", "LeftUpLeg", (0.0, -43.0, 0.0)),
    JointSpec("LeftFoot", "LeftLeg", (0.0, -42.0, 0.0)),
    JointSpec("LeftToeBase", "LeftFoot", (0.0, -4.5, 13.0), end_site=(0.0, -2.5, 7.0)),
    JointSpec("RightUpLeg", "Hips", (-9.0, -5.0, 0.0)),
    JointSpec("RightLeg", "RightUpLeg", (0.0, -43.0, 0.0)),
    JointSpec("RightFoot", "RightLeg", (0.0, -42.0, 0.0)),
    JointSpec("RightToeBase", "RightFoot", (0.0, -4.5, 13.0), end_site=(0.0, -2.5, 7.0)),
)

JOINT_NAMES: tuple[str, ...] = tuple(joint.name for joint in JOINTS)
JOINT_INDEX: dict[str, int] = {name: index for index, name in enumerate(JOINT_NAMES)}
PARENTS: tuple[int, ...] = tuple(-1 if j.parent is None else JOINT_INDEX[j.parent] for j in JOINTS)
OFFSETS: np.ndarray = np.array([joint.offset for joint in JOINTS])
"""Rest offsets, shape ``(J, 3)``."""

# Heights in the rest pose, used by the generator's geometry.
THIGH_LENGTH = 43.0
SHANK_LENGTH = 42.0
ANKLE_HEIGHT = 7.0  # ankle joint above the floor, foot flat
HIP_JOINT_HEIGHT = ANKLE_HEIGHT + SHANK_LENGTH + THIGH_LENGTH  # 92 cm
ROOT_HEIGHT = HIP_JOINT_HEIGHT + 5.0  # Hips joint in the rest pose
HEEL_OFFSET = np.array([0.0, -ANKLE_HEIGHT, -5.0])
"""Sole point under the heel, relative to the Foot joint in its local frame."""
BALL_OFFSET = np.array([0.0, -2.5, 0.0])
"""Sole point under the ball of the foot, relative to the ToeBase joint."""
TOE_OFFSET = np.array([0.0, -2.5, 7.0])
"""Toe tip on the sole, relative to the ToeBase joint (the End Site)."""

_DOF_TABLE: tuple[tuple[str, str, str, float, float, float], ...] = (
    # joint, axis, anatomical motion, sign, low, high (degrees)
    ("Hips", "X", "pelvis anterior tilt", 1.0, -10.0, 30.0),
    ("Hips", "Z", "pelvis obliquity (left up +)", 1.0, -20.0, 20.0),
    ("Hips", "Y", "pelvis rotation (left forward +)", -1.0, -30.0, 30.0),
    ("Spine", "X", "lumbar flexion", 1.0, -20.0, 35.0),
    ("Spine", "Z", "lumbar lateral bend (left +)", -1.0, -20.0, 20.0),
    ("Spine", "Y", "lumbar rotation (left forward +)", -1.0, -20.0, 20.0),
    ("Chest", "X", "thoracic flexion", 1.0, -20.0, 40.0),
    ("Chest", "Z", "thoracic lateral bend (left +)", -1.0, -20.0, 20.0),
    ("Chest", "Y", "thoracic rotation (left forward +)", -1.0, -25.0, 25.0),
    ("Neck", "X", "neck flexion", 1.0, -30.0, 45.0),
    ("Head", "X", "head flexion (looking down +)", 1.0, -30.0, 45.0),
    ("Head", "Y", "head rotation (to the left +)", 1.0, -60.0, 60.0),
    ("LeftShoulder", "Z", "left clavicle elevation", 1.0, -15.0, 30.0),
    ("LeftShoulder", "Y", "left clavicle protraction", -1.0, -15.0, 30.0),
    ("LeftArm", "Y", "left shoulder flexion (arm forward +)", -1.0, -60.0, 120.0),
    ("LeftArm", "Z", "left shoulder adduction from T-pose (arm down +)", -1.0, 20.0, 100.0),
    ("LeftArm", "X", "left shoulder internal rotation (twist)", 1.0, -40.0, 60.0),
    ("LeftForeArm", "Y", "left elbow flexion", -1.0, 0.0, 150.0),
    ("LeftHand", "Z", "left wrist flexion", -1.0, -50.0, 70.0),
    ("RightShoulder", "Z", "right clavicle elevation", -1.0, -15.0, 30.0),
    ("RightShoulder", "Y", "right clavicle protraction", 1.0, -15.0, 30.0),
    ("RightArm", "Y", "right shoulder flexion (arm forward +)", 1.0, -60.0, 120.0),
    ("RightArm", "Z", "right shoulder adduction from T-pose (arm down +)", 1.0, 20.0, 100.0),
    ("RightArm", "X", "right shoulder internal rotation (twist)", -1.0, -40.0, 60.0),
    ("RightForeArm", "Y", "right elbow flexion", 1.0, 0.0, 150.0),
    ("RightHand", "Z", "right wrist flexion", 1.0, -50.0, 70.0),
    ("LeftUpLeg", "X", "left hip flexion", -1.0, -30.0, 100.0),
    ("LeftUpLeg", "Z", "left hip adduction", -1.0, -40.0, 30.0),
    ("LeftUpLeg", "Y", "left hip internal rotation", -1.0, -45.0, 40.0),
    ("LeftLeg", "X", "left knee flexion", 1.0, 0.0, 130.0),
    ("LeftFoot", "X", "left ankle dorsiflexion", -1.0, -45.0, 45.0),
    ("LeftFoot", "Z", "left ankle inversion", -1.0, -20.0, 25.0),
    ("LeftToeBase", "X", "left toe extension", -1.0, -10.0, 75.0),
    ("RightUpLeg", "X", "right hip flexion", -1.0, -30.0, 100.0),
    ("RightUpLeg", "Z", "right hip adduction", 1.0, -40.0, 30.0),
    ("RightUpLeg", "Y", "right hip internal rotation", 1.0, -45.0, 40.0),
    ("RightLeg", "X", "right knee flexion", 1.0, 0.0, 130.0),
    ("RightFoot", "X", "right ankle dorsiflexion", -1.0, -45.0, 45.0),
    ("RightFoot", "Z", "right ankle inversion", 1.0, -20.0, 25.0),
    ("RightToeBase", "X", "right toe extension", -1.0, -10.0, 75.0),
)

DOFS: tuple[Dof, ...] = tuple(Dof(*row) for row in _DOF_TABLE)
DOF_NAMES: tuple[str, ...] = tuple(dof.name for dof in DOFS)
N_DOFS = len(DOFS)
assert N_DOFS == 40, N_DOFS

CHANNEL_AXES = ("Z", "X", "Y")
"""Rotation channel order of every joint in files actorsh writes."""


def dof_channel_indices() -> tuple[np.ndarray, np.ndarray]:
    """Where each DOF lives in a ``(J, 3)`` ZXY angle array.

    Returns
    -------
    joints, axes : np.ndarray
        Integer arrays of shape ``(40,)``.
    """
    joints = np.array([JOINT_INDEX[dof.joint] for dof in DOFS])
    axes = np.array([CHANNEL_AXES.index(dof.axis) for dof in DOFS])
    return joints, axes


def dof_angles(euler_zxy: np.ndarray) -> np.ndarray:
    """Anatomical DOF angles from per-joint ZXY channel angles.

    Parameters
    ----------
    euler_zxy
        Shape ``(F, J, 3)`` in degrees.

    Returns
    -------
    np.ndarray
        Shape ``(F, 40)``: ``sign * channel`` per DOF, in degrees.
    """
    joints, axes = dof_channel_indices()
    signs = np.array([dof.sign for dof in DOFS])
    return euler_zxy[:, joints, axes] * signs
