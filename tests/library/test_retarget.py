"""Retargeting: our own walks on foreign rigs come back as our DOF curves."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.library.retarget import (calibrate, frame_from, heading_rotation, polar_rotation,
                                      reference_pose, retarget, source_pose)
from actorsh.library.rigs import load_rig, resolve
from actorsh.motion import skeleton
from actorsh.motion.kinematics import euler_to_matrix
from tests.library.synthetic import foreign_document, generated_walks, matrix_to_euler, random_rotations

MAIN_DOFS = [d.name for d in skeleton.DOFS if not d.joint.endswith(("Hand", "ToeBase"))]


def retargeted_errors(seed: int, order: str, tips: bool) -> list[np.ndarray]:
    """Per walk, retargeted minus true DOF curves over the walk's whole cycles, ``(F, 40)``."""
    rig = load_rig("bandai")
    poses, truths, ranges = [], [], []
    for i, motion in enumerate(generated_walks()):
        doc = foreign_document(motion.euler, motion.root_positions, 1.0 / motion.fps, seed=seed,
                               order=order, yaw_deg=130.0 + 40.0 * i)
        if not tips:
            for joint in doc.joints:
                if joint.end_site is not None:
                    joint.end_site = np.zeros(3)
        poses.append(source_pose(doc, resolve(rig, doc.names)))
        truths.append(motion.dof_angles())
        ranges.append((int(motion.cycle_starts[0]), int(motion.cycle_starts[-1])))
    alignment = calibrate(poses)
    errors = []
    for pose, truth, (first, end) in zip(poses, truths, ranges):
        moved = retarget(pose, alignment, first, end)
        errors.append((moved.dof_curves() - truth)[first:end])
    return errors


def rms(errors: list[np.ndarray]) -> np.ndarray:
    stacked = np.concatenate(errors)
    return np.sqrt(np.mean(stacked ** 2, axis=0))


def test_matrix_to_euler_helper_round_trips() -> None:
    matrices = random_rotations(40, seed=3)
    for order in ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"):
        assert np.allclose(euler_to_matrix(matrix_to_euler(matrices, order), order), matrices)


@pytest.mark.parametrize(("seed", "order"), [(1, "XYZ"), (7, "YZX")])
def test_foreign_rest_frames_recover_our_dofs(seed: int, order: str) -> None:
    # Every joint's rest frame turned at random, renamed, static root above, 6 channels
    # everywhere, another Euler order and heading: the 40 DOF curves come back within 2° RMS.
    per_dof = rms(retargeted_errors(seed, order, tips=True))
    assert per_dof.max() < 2.0, dict(zip(skeleton.DOF_NAMES, per_dof.round(2)))
    main = [skeleton.DOF_NAMES.index(name) for name in MAIN_DOFS]
    assert np.median(per_dof[main]) < 0.2


def test_joints_without_tips_follow_their_parent_up_to_a_common_offset() -> None:
    # Head, hand and toe End Sites at the joint (as in the Bandai files): those joints align
    # with their parent on average over the library, so each of their DOFs may be off by one
    # constant common to all clips — which standardised features do not see.
    errors = retargeted_errors(1, "XYZ", tips=False)
    per_dof = rms(errors)
    tip = [k for k, d in enumerate(skeleton.DOFS) if d.joint in ("Head", "LeftHand", "RightHand", "LeftToeBase", "RightToeBase")]
    others = [k for k in range(40) if k not in tip]
    assert per_dof[others].max() < 2.0
    common = np.concatenate(errors).mean(axis=0)
    centred = rms([e - common for e in errors])
    assert centred[tip].max() < 2.0, dict(zip(np.array(skeleton.DOF_NAMES)[tip], centred[tip].round(2)))


def test_reference_frames_are_identity_on_our_skeleton() -> None:
    ref = reference_pose()
    # T-pose except elbows and knees: the pelvis and the arm's upper segment are unrotated
    assert np.allclose(ref.rotations[skeleton.JOINT_INDEX["Hips"]], np.eye(3))
    assert np.allclose(ref.rotations[skeleton.JOINT_INDEX["LeftArm"]], np.eye(3))


def test_frame_from_and_polar() -> None:
    frame, weight = frame_from(np.array([2.0, 0.0, 0.0]), np.array([0.3, 1.0, 0.0]))
    assert np.allclose(frame, np.eye(3)) and weight == pytest.approx(1.0)
    _, parallel = frame_from(np.array([1.0, 0.0, 0.0]), np.array([2.0, 0.0, 0.0]))
    assert parallel == pytest.approx(0.0)
    rotation = random_rotations(1, seed=5)[0]
    assert np.allclose(polar_rotation(3.0 * rotation + 1e-9), rotation)


def test_heading_turns_the_travel_to_plus_z() -> None:
    path = np.column_stack([np.linspace(0, -100, 11), np.full(11, 90.0), np.linspace(0, 100, 11)])
    heading = heading_rotation(path, 0, 10, np.broadcast_to(np.eye(3), (11, 3, 3)))
    turned = (path[10] - path[0]) @ heading.T
    assert turned[0] == pytest.approx(0.0, abs=1e-9) and turned[2] > 0
