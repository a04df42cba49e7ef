"""Forward kinematics of BVH documents (actorsh.bvh.kinematics)."""

from __future__ import annotations

import math

import numpy as np

from actorsh.bvh import BvhDocument, BvhJoint, document_from_arrays, end_site_positions, forward_kinematics_doc, parse_bvh, read_bvh
from tests.bvh.helpers import CHAIN, FIXTURES


def test_fk_of_a_hand_built_chain() -> None:
    """Hips at (1,2,3) yawed +90° about Y; Arm rolled +90° about Z; Hand straight.

    Ry(90) maps (x, y, z) → (z, y, −x); Rz(90) maps (x, y, z) → (−y, x, z).
    """
    rotations = np.zeros((1, 3, 3))
    rotations[0, 0] = [0.0, 0.0, 90.0]  # Z X Y
    rotations[0, 1] = [90.0, 0.0, 0.0]
    doc = document_from_arrays(
        ["Hips", "Arm", "Hand"], [-1, 0, 1], np.array([[0, 0, 0], [10, 0, 0], [5, 0, 0]]),
        rotations, np.array([[1.0, 2.0, 3.0]]), 0.1, end_sites=[None, None, [0, 0, 2]],
    )
    positions, world = forward_kinematics_doc(doc)
    np.testing.assert_allclose(positions[0], [[1, 2, 3], [1, 2, -7], [1, 7, -7]], atol=1e-12)
    np.testing.assert_allclose(end_site_positions(doc)[0], [[3, 7, -7]], atol=1e-12)
    np.testing.assert_allclose(world[0, 2] @ [1, 0, 0], [0, 1, 0], atol=1e-12)


def test_fk_of_the_fixture_knee() -> None:
    """Frame 1: hips yawed 90°, hip flexed X = −30°: knee at hips + Ry90·(5,0,0) + Ry90·Rx(−30)·(0,−40,0)."""
    positions, _ = forward_kinematics_doc(parse_bvh(CHAIN))
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    np.testing.assert_allclose(positions[1, 3], [1.0, 90.0, -2.5], atol=1e-12)
    np.testing.assert_allclose(positions[1, 4], [1.0 + 40 * s, 90.0 - 40 * c, -2.5], atol=1e-12)


def test_fk_position_channels_replace_offsets() -> None:
    """A file with 6 channels on every joint (values = the bone vectors) has the same FK."""
    doc = parse_bvh(CHAIN)
    joints, columns = [], []
    for joint, cols in zip(doc.joints, doc.channel_slices()):
        rot = doc.motion[:, cols][:, -3:]
        joints.append(BvhJoint(joint.name, joint.parent, np.full(3, 99.0) if joint.parent >= 0 else np.zeros(3),
                               ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"), joint.end_site))
        translation = doc.motion[:, cols][:, :3] if joint.parent < 0 else np.tile(joint.offset, (doc.n_frames, 1))
        columns += [translation, rot]
    six = BvhDocument(joints, doc.frame_time, np.concatenate(columns, axis=1))
    for ours, theirs in zip(forward_kinematics_doc(six), forward_kinematics_doc(doc)):
        np.testing.assert_allclose(ours, theirs, atol=1e-9)
    np.testing.assert_allclose(end_site_positions(six), end_site_positions(doc), atol=1e-9)


def test_fk_respects_each_joints_rotation_order() -> None:
    doc = read_bvh(FIXTURES / "realworld_style.bvh")
    positions, _ = forward_kinematics_doc(doc)
    # Frame 0: Hips (translation 0 95 1e-5) yawed 90° about Y; Left_Arm offset (10,0,0) → (0,0,−10).
    np.testing.assert_allclose(positions[0, 2], [0.0, 95.0, 1e-5 - 10.0], atol=1e-9)
    # Frame 1: root at (1.5, 0, −2) rolled Z 10°; Hips Xrot −10; arm XYZ X=45 moves only the end site.
    tip = end_site_positions(doc)[1, 0]
    np.testing.assert_allclose(np.linalg.norm(tip - positions[1, 2]), 5.0)
