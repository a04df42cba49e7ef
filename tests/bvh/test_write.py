"""The BVH writer (actorsh.bvh.write): exact bytes, refusals, round trips, the fast formatter."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Callable

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from actorsh.bvh import (
    CHANNEL_NAMES,
    BvhDocument,
    BvhJoint,
    BvhWriteError,
    document_from_arrays,
    format_bvh,
    forward_kinematics_doc,
    parse_bvh,
    read_bvh,
    validate_bvh_text,
    write_bvh,
)
from actorsh.bvh.write import _fmt_row, _motion_text
from actorsh.errors import OutputError
from actorsh.motion import skeleton
from tests.bvh.helpers import CHAIN


def small_doc(frames: int = 2) -> BvhDocument:
    """Hips → Spine (End Site), hand-built."""
    rotations = np.zeros((frames, 2, 3))
    rotations[:, 1, 1] = np.linspace(0.0, 10.0, frames)
    positions = np.tile([0.0, 90.0, 0.0], (frames, 1))
    return document_from_arrays(
        ["Hips", "Spine"], [-1, 0], np.array([[0, 0, 0], [0, 10, 0]]), rotations, positions,
        1 / 30, end_sites=[None, [0, 5, 0]],
    )


def test_writer_exact_bytes() -> None:
    text = format_bvh(small_doc())
    assert text == (
        "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0.000000 0.000000 0.000000\n"
        "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "\tJOINT Spine\n\t{\n\t\tOFFSET 0.000000 10.000000 0.000000\n"
        "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
        "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0.000000 5.000000 0.000000\n\t\t}\n\t}\n}\n"
        "MOTION\nFrames: 2\nFrame Time: 0.0333333\n"
        "0.000000 90.000000 0.000000 0.000000 0.000000 0.000000 0.000000 0.000000 0.000000\n"
        "0.000000 90.000000 0.000000 0.000000 0.000000 0.000000 0.000000 10.000000 0.000000\n"
    )
    assert validate_bvh_text(text) == []


def test_fixture_is_a_fixed_point_of_read_and_write() -> None:
    assert validate_bvh_text(CHAIN) == []
    assert format_bvh(parse_bvh(CHAIN)) == CHAIN


def test_writer_normalises_negative_zero() -> None:
    doc = small_doc()
    doc.motion[0, 0] = -1e-9
    doc.motion[1, 3] = -0.0
    text = format_bvh(doc)
    assert "-0.000000" not in text
    assert validate_bvh_text(text) == []


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_writer_rejects_non_finite(bad: float) -> None:
    doc = small_doc()
    doc.motion[1, 7] = bad
    with pytest.raises(BvhWriteError, match=r"frame 1, Spine\.Xrotation"):
        format_bvh(doc)


def test_writer_rejects_non_finite_offset() -> None:
    doc = small_doc()
    doc.joints[1].end_site = np.array([0.0, math.nan, 0.0])
    with pytest.raises(BvhWriteError, match="End Site"):
        format_bvh(doc)


def test_writer_rejects_zero_frames_and_bad_frame_time() -> None:
    with pytest.raises(BvhWriteError, match="0 frames"):
        format_bvh(small_doc(frames=0))
    for frame_time in (0.0, -0.1, 1e-9, math.nan):
        doc = small_doc()
        doc.frame_time = frame_time
        with pytest.raises(BvhWriteError, match="Frame Time"):
            format_bvh(doc)


def test_write_error_is_bilingual_output_error() -> None:
    doc = small_doc()
    doc.motion[0, 0] = math.nan
    with pytest.raises(OutputError) as info:
        format_bvh(doc)
    assert "有限" in info.value.ja and "finite" in info.value.en


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda d: setattr(d.joints[0], "offset", np.array([0.0, 95.0, 0.0])), "OFFSET 0 0 0"),
        (lambda d: setattr(d.joints[1], "name", "Spine 2"), "cannot be written"),
        (lambda d: setattr(d.joints[1], "name", "Hips"), "used twice"),
        (lambda d: setattr(d.joints[1], "name", "背骨"), "does not match"),
        (lambda d: setattr(d.joints[1], "end_site", None), "no End Site"),
    ],
)
def test_strict_writer_enforces_layout(mutate: Callable[[BvhDocument], None], message: str) -> None:
    doc = small_doc()
    mutate(doc)
    with pytest.raises(BvhWriteError, match=message):
        format_bvh(doc)


def test_strict_writer_rejects_other_channel_layouts_but_loose_writer_accepts() -> None:
    doc = small_doc()
    doc.joints[1].channels = ("Xrotation", "Yrotation", "Zrotation")
    with pytest.raises(BvhWriteError, match="channels must be"):
        format_bvh(doc)
    text = format_bvh(doc, strict=False)
    assert "CHANNELS 3 Xrotation Yrotation Zrotation" in text
    assert format_bvh(parse_bvh(text), strict=False) == text


def test_zyx_option() -> None:
    doc = small_doc()
    for joint in doc.joints:
        joint.channels = joint.channels[:-3] + ("Zrotation", "Yrotation", "Xrotation")
    text = format_bvh(doc, rotation_order="ZYX")
    assert validate_bvh_text(text, rotation_order="ZYX") == []
    assert "rotation-order" in {issue.code for issue in validate_bvh_text(text)}


def test_writer_rejects_non_depth_first_order() -> None:
    joints = [
        BvhJoint("Hips", -1, np.zeros(3), ("Xposition",)),
        BvhJoint("A", 0, np.ones(3), ()),
        BvhJoint("B", 0, np.ones(3), ()),
        BvhJoint("C", 1, np.ones(3), ()),  # child of A after A's subtree was closed
    ]
    with pytest.raises(BvhWriteError, match="depth-first"):
        format_bvh(BvhDocument(joints, 0.1, np.zeros((1, 1))), strict=False)


def test_write_bvh_is_atomic_lf_without_bom(tmp_path: Path) -> None:
    target = tmp_path / "sub" / "walk.bvh"
    assert write_bvh(small_doc(), target) == target
    data = target.read_bytes()
    assert not data.startswith(b"\xef\xbb\xbf") and b"\r" not in data and data.endswith(b"\n")
    assert [p.name for p in target.parent.iterdir()] == ["walk.bvh"]  # no temporary left
    assert format_bvh(read_bvh(target)) == data.decode()


NAME_CHARS = st.sampled_from("abcXYZ019_-.頭")


@st.composite
def any_document(draw: st.DrawFn) -> BvhDocument:
    """Random layout: DFS tree (sometimes several roots), any channels, any values."""
    count = draw(st.integers(1, 7))
    parents, stack = [-1], [0]
    for j in range(1, count):
        depth = draw(st.integers(0, len(stack)))  # 0 → a new root
        stack = stack[:depth]
        parents.append(stack[-1] if stack else -1)
        stack.append(j)
    names = draw(st.lists(st.text(NAME_CHARS, min_size=1, max_size=6), min_size=count, max_size=count, unique=True))
    finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
    joints = []
    for j in range(count):
        channels = draw(st.permutations(CHANNEL_NAMES).flatmap(lambda p: st.integers(1 if j == 0 else 0, 6).map(lambda k: tuple(p[:k]))))
        offset = np.array(draw(st.lists(finite, min_size=3, max_size=3)))
        site = draw(st.none() | st.lists(finite, min_size=3, max_size=3))
        joints.append(BvhJoint(names[j], parents[j], offset, channels, None if site is None else np.array(site)))
    n_channels = sum(len(joint.channels) for joint in joints)
    frames = draw(st.integers(1, 4))
    values = draw(st.lists(finite, min_size=frames * n_channels, max_size=frames * n_channels))
    frame_time = draw(st.floats(1e-4, 10.0))
    return BvhDocument(joints, frame_time, np.array(values).reshape(frames, n_channels))


def rounded(values: np.ndarray) -> np.ndarray:
    return np.vectorize(lambda v: float(f"{v:.6f}"))(values)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(any_document())
def test_property_any_layout_round_trips_byte_identical(doc: BvhDocument) -> None:
    text = format_bvh(doc, strict=False)
    back = parse_bvh(text)
    assert format_bvh(back, strict=False) == text
    assert back.names == doc.names and back.parents == doc.parents
    assert [j.channels for j in back.joints] == [j.channels for j in doc.joints]
    np.testing.assert_array_equal(back.motion, rounded(doc.motion))
    np.testing.assert_array_equal(back.offsets, rounded(doc.offsets))
    assert back.frame_time == float(f"{doc.frame_time:.7f}")
    assert "-0.000000" not in text and "\r" not in text and text.endswith("\n")


@settings(max_examples=200, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False))
def test_property_number_format_is_a_fixed_point(value: float) -> None:
    doc = BvhDocument([BvhJoint("Hips", -1, np.zeros(3), ("Xposition",), np.ones(3))], 0.1, np.array([[value]]))
    text = format_bvh(doc, strict=False)
    line = text.splitlines()[-1]
    assert re.fullmatch(r"-?\d+\.\d{6}", line) and line != "-0.000000"
    assert parse_bvh(text).motion[0, 0] == float(f"{value:.6f}")
    assert format_bvh(parse_bvh(text), strict=False) == text


def test_actorsh_skeleton_writes_cleanly() -> None:
    frames = 10
    rng = np.random.default_rng(0)
    rotations = rng.uniform(-40, 40, (frames, len(skeleton.JOINTS), 3))
    positions = np.column_stack([np.zeros(frames), np.full(frames, skeleton.ROOT_HEIGHT), np.linspace(0, 40, frames)])
    doc = document_from_arrays(skeleton.JOINT_NAMES, skeleton.PARENTS, skeleton.OFFSETS, rotations, positions, 1 / 30,
                               end_sites=[j.end_site for j in skeleton.JOINTS])
    text = format_bvh(doc)
    assert validate_bvh_text(text) == []
    back = parse_bvh(text)
    np.testing.assert_allclose(forward_kinematics_doc(back)[0], forward_kinematics_doc(doc)[0], atol=1e-4)


# --- the fast frame-line formatter ----------------------------------------------------------

_EDGE_VALUES = [0.0, -0.0, 5e-7, -5e-7, 4.9999999e-7, 0.0000005, 1.0000005, -2.4999995, 0.1234565,
                999_999_999.0, 1e9, -1e9, 1e12, 123456.7890125, 179.9999995, -180.0]


@settings(max_examples=300, deadline=None)
@given(hnp.arrays(np.float64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=1, max_side=12),
                  elements=st.one_of(st.floats(-1e10, 1e10, allow_nan=False), st.sampled_from(_EDGE_VALUES))))
def test_fast_frame_lines_equal_plain_formatting(values: np.ndarray) -> None:
    expected = "".join(_fmt_row(row) + "\n" for row in values)
    assert _motion_text(values) == expected
