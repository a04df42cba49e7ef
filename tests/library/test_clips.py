"""Normalised clips: actorsh layout (validator clean), static root folded, seamless loops."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.bvh import forward_kinematics_doc, format_bvh, has_errors, parse_bvh, validate_bvh_text
from actorsh.library.clips import close_loop, loop_document, normalise_clip, safe_name
from actorsh.library.retarget import heading_rotation
from actorsh.library.rigs import load_rig, resolve
from tests.library.synthetic import foreign_document, generated_walks


@pytest.fixture(scope="module")
def clip_case():  # type: ignore[no-untyped-def]
    motion = generated_walks()[0]
    doc = foreign_document(motion.euler, motion.root_positions, 1.0 / motion.fps, seed=2, yaw_deg=75.0)
    first, end = int(motion.cycle_starts[0]), int(motion.cycle_starts[-1])
    positions, _ = forward_kinematics_doc(doc)
    hips = doc.joint_index("Hips")
    pelvis = np.broadcast_to(np.eye(3), (doc.n_frames, 3, 3))
    heading = heading_rotation(positions[:, hips], first, end, pelvis)
    return doc, first, end, heading, positions


def test_layout_is_actorsh_and_validator_clean(clip_case) -> None:  # type: ignore[no-untyped-def]
    doc, first, end, heading, _ = clip_case
    clip = normalise_clip(doc, resolve(load_rig("bandai"), doc.names), heading, first, end)
    out = clip.document
    assert out.names[0] == "Hips" and out.joints[0].parent == -1
    assert "joint_Root" not in out.names and "LeftArm" in out.names
    assert np.all(out.joints[0].offset == 0)
    assert all(j.channels == ("Zrotation", "Xrotation", "Yrotation") for j in out.joints[1:])
    assert out.n_frames == end - first
    text = format_bvh(out)
    assert validate_bvh_text(text) == []


def test_positions_survive_normalisation_up_to_heading(clip_case) -> None:  # type: ignore[no-untyped-def]
    doc, first, end, heading, positions = clip_case
    clip = normalise_clip(doc, resolve(load_rig("bandai"), doc.names), heading, first, end, close=False)
    got, _ = forward_kinematics_doc(parse_bvh(format_bvh(clip.document)))
    original = positions[first:end, 1:]  # without joint_Root
    origin = positions[first, doc.joint_index("Hips")] * np.array([1.0, 0.0, 1.0])
    expected = (original - origin) @ heading.T
    assert np.abs(got - expected).max() < 1e-3  # %.6f text round trip
    travel = got[-1, 0] - got[0, 0]
    assert abs(travel[0]) < 0.05 * travel[2]  # walking toward +Z


def test_loop_is_seamless(clip_case) -> None:  # type: ignore[no-untyped-def]
    doc, first, end, heading, _ = clip_case
    clip = normalise_clip(doc, resolve(load_rig("bandai"), doc.names), heading, first, end)
    assert clip.seam_deg < 3.0  # generated walks are periodic: nearly no seam to report
    looped = loop_document(clip.document, clip.displacement, loops=3)
    n = clip.document.n_frames
    assert looped.n_frames == 3 * n
    assert not has_errors(validate_bvh_text(format_bvh(looped)))
    positions, _ = forward_kinematics_doc(looped)
    steps = np.linalg.norm(np.diff(positions, axis=0), axis=2).max(axis=1)  # (3n − 1,)
    typical = np.median(steps)
    assert steps[n - 1] < 3.0 * typical and steps[2 * n - 1] < 3.0 * typical
    assert np.allclose(looped.motion[n:2 * n, 3:], looped.motion[:n, 3:])
    with pytest.raises(ValueError):
        loop_document(clip.document, clip.displacement, loops=0)


def test_close_loop_removes_the_jump() -> None:
    values = np.column_stack([np.arange(11.0), np.sin(np.linspace(0, 2 * np.pi, 11)) + 0.1 * np.arange(11)])
    closed = close_loop(values)
    assert closed.shape == (10, 2)
    assert np.allclose(closed[:, 0], 0.0)
    # the next frame after the last continues smoothly into the first again
    assert abs((closed[-1, 1] - closed[0, 1]) - (values[-2, 1] - values[0, 1] - 0.9 * (values[-1, 1] - values[0, 1]))) < 1e-9


def test_safe_names() -> None:
    taken: set[str] = {"Hips"}
    assert safe_name("mixamorig:LeftHandThumb1", taken) == "mixamorig_LeftHandThumb1"
    assert safe_name("Hips", taken) == "Hips_2"
    assert safe_name("3rd toe", taken) == "J3rd_toe"
