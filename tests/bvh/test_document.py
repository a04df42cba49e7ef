"""The BVH data model (actorsh.bvh.document): joints, documents and their helpers."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.bvh import BvhDocument, BvhJoint, parse_bvh, root_channels, rotation_channels
from tests.bvh.helpers import CHAIN


def test_reader_model_and_helpers() -> None:
    doc = parse_bvh(CHAIN)
    assert doc.names == ["Hips", "Spine", "Head", "LeftUpLeg", "LeftLeg"]
    assert doc.parents == [-1, 0, 1, 0, 3]
    assert doc.n_frames == 3 and doc.n_channels == 18
    assert doc.frame_time == 0.0333333 and doc.fps == pytest.approx(30.0, rel=1e-5)
    assert doc.channel_slices()[1] == slice(6, 9)
    assert doc.rotation_orders() == ["ZXY"] * 5
    assert doc.end_site_joints() == [2, 4]
    np.testing.assert_array_equal(doc.root_positions()[1], [1.0, 90.0, 2.5])
    np.testing.assert_array_equal(doc.rotations_deg()[1, 0], [0.0, 0.0, 90.0])  # Z X Y
    np.testing.assert_array_equal(doc.rotations_deg()[1, 3], [0.0, -30.0, 0.0])


def test_channel_names_of_an_order() -> None:
    assert rotation_channels("ZYX") == ("Zrotation", "Yrotation", "Xrotation")
    assert root_channels() == ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")


def test_joint_rotation_order_completes_missing_axes() -> None:
    assert BvhJoint("A", -1, np.zeros(3), ("Yrotation", "Xposition")).rotation_order == "YXZ"
    assert BvhJoint("B", 0, np.zeros(3), ()).rotation_order == "XYZ"
    assert BvhJoint("C", 0, np.zeros(3), ("Xposition",)).has_positions


def test_document_checks_the_motion_shape() -> None:
    joints = [BvhJoint("Hips", -1, np.zeros(3), ("Xposition", "Yposition"), np.ones(3))]
    assert BvhDocument(joints, 0.1, np.array([1.0, 2.0])).motion.shape == (1, 2)  # one frame
    with pytest.raises(ValueError, match=r"shape \(frames, 2\)"):
        BvhDocument(joints, 0.1, np.zeros((3, 3)))
    with pytest.raises(KeyError):
        BvhDocument(joints, 0.1, np.zeros((1, 2))).joint_index("Spine")
