"""BVH writer, reader, validator and FK (actorsh.bvh)."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Callable

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from actorsh.bvh import (
    CHANNEL_NAMES,
    BvhDocument,
    BvhJoint,
    BvhWriteError,
    Issue,
    document_from_arrays,
    end_site_positions,
    format_bvh,
    forward_kinematics_doc,
    has_errors,
    parse_bvh,
    read_bvh,
    validate_bvh_file,
    validate_bvh_text,
    write_bvh,
)
from actorsh.errors import DataError, OutputError
from actorsh.motion import skeleton

FIXTURES = Path(__file__).parent / "fixtures"
CHAIN = (FIXTURES / "chain.bvh").read_text(encoding="utf-8")
SAMPLES = Path("/work/shared/samples/bandai-namco-walk")


def line_of(text: str, needle: str, nth: int = 0) -> int:
    """1-based number of the line holding the ``nth`` occurrence of ``needle``."""
    lines = [n for n, line in enumerate(text.split("\n"), start=1) if needle in line]
    return lines[nth]


def codes(issues: list[Issue]) -> set[tuple[str, int]]:
    return {(issue.code, issue.line) for issue in issues}


# --------------------------------------------------------------------------------------------
# Writer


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


# --------------------------------------------------------------------------------------------
# Reader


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


def test_reader_tolerates_real_world_layout() -> None:
    doc = read_bvh(FIXTURES / "realworld_style.bvh")
    assert doc.names == ["joint_Root", "Hips", "Left_Arm"]  # space joined as Blender does
    assert doc.joints[1].channels[3:] == ("Zrotation", "Yrotation", "Xrotation")
    assert doc.joints[2].channels == ("Xrotation", "Yrotation", "Zrotation")  # lower case read
    assert doc.rotation_orders() == ["ZYX", "ZYX", "XYZ"]
    np.testing.assert_allclose(doc.joints[1].offset, [0.0, 95.0, 1e-5])
    np.testing.assert_array_equal(doc.joints[2].end_site, [5.0, 0.0, 0.0])
    assert doc.frame_time == pytest.approx(1 / 30, rel=1e-6)
    assert doc.motion[1, 11] == -10.0 and doc.motion[0, 8] == 1e-5
    # Hips rotates Y by 90 in frame 0 (ZYX columns: Z, Y, X).
    np.testing.assert_array_equal(doc.rotations_deg()[0, 1], [0.0, 90.0, 0.0])


@pytest.mark.parametrize(
    "transform",
    [
        lambda t: t.replace("\n", "\r\n"),
        lambda t: t.replace("\n", "\r"),
        lambda t: "\ufeff" + t,
        lambda t: t.replace("\t", "    "),
        lambda t: re.sub(r"(JOINT \w+)\n\t*\{", r"\1 {", t),
        lambda t: t.replace(" ", "   "),
        lambda t: t.replace("Zrotation", "zrotation").replace("OFFSET", "Offset"),
        lambda t: t.replace("90.000000", "9.0e+01"),
        lambda t: t.rstrip("\n"),
        lambda t: t.replace("Frames: 3", "Frames:\t3") + "\n\n",
    ],
    ids=["crlf", "cr", "bom", "spaces", "brace-same-line", "multi-space", "case", "exponent", "no-final-newline", "tab-and-blank"],
)
def test_reader_variants_give_the_same_document(transform: Callable[[str], str]) -> None:
    assert format_bvh(parse_bvh(transform(CHAIN))) == CHAIN


def _frame_line(n: int) -> int:
    return line_of(CHAIN, "Frame Time") + n


@pytest.mark.parametrize(
    ("transform", "line", "english"),
    [
        (lambda t: t.rsplit(" ", 3)[0] + "\n", _frame_line(3), "15 values but 18 channels"),
        (lambda t: t.replace("2.500000", "2.5x"), _frame_line(2), "'2.5x' is not a finite number"),
        (lambda t: t.replace("2.500000", "nan"), _frame_line(2), "'nan' is not a finite number"),
        (lambda t: t.replace("2.500000", "2,5"), _frame_line(2), "comma"),
        (lambda t: t.replace("Frames: 3", "Frames: 4"), _frame_line(3) + 1, "'Frames: 4' but there are 3"),
        (lambda t: t.replace("Frames: 3", "Frames: 2"), _frame_line(3), "'Frames: 2' but there are 3"),
        (lambda t: t.replace("Frames: 3", "Frames: three"), line_of(CHAIN, "Frames"), "expected 'Frames: N'"),
        (lambda t: t.replace("0.0333333", "0"), line_of(CHAIN, "Frame Time"), "must be positive"),
        (lambda t: t.replace("0.0333333", "-1"), line_of(CHAIN, "Frame Time"), "must be positive"),
        (lambda t: t.replace("Frame Time: 0.0333333\n", ""), line_of(CHAIN, "Frame Time"), "expected 'Frame Time"),
        (lambda t: t.replace("Zrotation", "Qrotation", 1), line_of(CHAIN, "CHANNELS 6"), "invalid channel name 'Qrotation'"),
        (lambda t: t.replace("CHANNELS 3", "CHANNELS x", 1), line_of(CHAIN, "CHANNELS 3"), "channel count 'x'"),
        (lambda t: t.replace("10.000000 0.000000\n", "ten 0.000000\n", 1), line_of(CHAIN, "OFFSET 0.000000 10"), "'ten'"),
        (lambda t: t.replace("HIERARCHY", "HIERARCH"), 1, "expected 'HIERARCHY'"),
        (lambda t: t.replace("5.000000 0.000000\n", "5.000000 0.000000\nJOINT X\n", 1), line_of(CHAIN, "OFFSET 0.000000 5") + 1, "expected '}' but found 'JOINT'"),
        (lambda t: t.replace("\t\tJOINT Head", "\t\tMUSCLE Head", 1), line_of(CHAIN, "JOINT Head"), "unexpected 'MUSCLE'"),
        (lambda t: t.replace("End Site", "End Sight", 1), line_of(CHAIN, "End Site"), "expected 'Site'"),
    ],
    ids=["truncated", "bad-number", "nan", "comma", "frames-more", "frames-fewer", "frames-word", "time-zero",
         "time-negative", "time-missing", "channel-name", "channel-count", "offset-number", "hierarchy",
         "joint-in-end-site", "unknown-keyword", "end-sight"],
)
def test_reader_errors_name_file_and_line(transform: Callable[[str], str], line: int, english: str) -> None:
    with pytest.raises(DataError) as info:
        parse_bvh(transform(CHAIN), source="walk.bvh")
    assert info.value.en.startswith(f"walk.bvh:{line}: "), info.value.en
    assert english in info.value.en
    assert info.value.ja.startswith(f"walk.bvh:{line}: ") and info.value.ja != info.value.en
    assert info.value.exit_code == 3


def test_reader_missing_motion_and_unclosed_brace() -> None:
    with pytest.raises(DataError, match="no MOTION"):
        parse_bvh(CHAIN.split("MOTION")[0], source="x.bvh")
    with pytest.raises(DataError, match=r"x\.bvh:\d+: file ends before"):
        parse_bvh(CHAIN.replace("}\nMOTION", "MOTION"), source="x.bvh")


def test_reader_accepts_hierarchy_only_file() -> None:
    text = CHAIN.split("Frames:")[0] + "Frames: 0\nFrame Time: 0.0333333\n"
    assert parse_bvh(text).n_frames == 0


def test_read_bvh_missing_file_and_bad_encoding(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="cannot read"):
        read_bvh(tmp_path / "absent.bvh")
    path = tmp_path / "latin1.bvh"
    path.write_bytes(CHAIN.replace("Head", "H\xe9ad").encode("latin-1"))
    with pytest.raises(DataError, match=r"latin1\.bvh:10: not UTF-8"):
        read_bvh(path)


# --------------------------------------------------------------------------------------------
# Forward kinematics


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


# --------------------------------------------------------------------------------------------
# Validator: one negative case per pitfall row and checklist item


def _sub(old: str, new: str, count: int = 1) -> Callable[[str], str]:
    def apply(text: str) -> str:
        assert old in text, old
        return text.replace(old, new, count)
    return apply


def _frames_only(n: int) -> Callable[[str], str]:
    return lambda t: t.split("Frames:")[0] + f"Frames: {n}\nFrame Time: 0.0333333\n"


FIRST_FRAME = line_of(CHAIN, "Frame Time") + 1
PITFALLS: list[tuple[str, Callable[[str], str], str, str, int]] = [
    # id, mutation, code, severity, line
    ("bom", lambda t: "\ufeff" + t, "bom", "error", 1),
    ("crlf", lambda t: t.replace("\n", "\r\n"), "crlf", "error", 1),
    ("cr", lambda t: t.replace("\n", "\r"), "cr", "error", 1),
    ("brace-on-joint-line", _sub("\tJOINT Spine\n\t{\n", "\tJOINT Spine {\n"), "brace-same-line", "error", line_of(CHAIN, "JOINT Spine")),
    ("brace-on-root-line", _sub("ROOT Hips\n{\n", "ROOT Hips {\n"), "brace-same-line", "error", 2),
    ("lower-case-channel", _sub("Zrotation", "zrotation"), "channel-case", "error", line_of(CHAIN, "CHANNELS 6")),
    ("unknown-channel", _sub("Zrotation", "Wrotation"), "channel-name", "error", line_of(CHAIN, "CHANNELS 6")),
    ("channel-count", _sub("CHANNELS 3", "CHANNELS 4"), "channel-count", "error", line_of(CHAIN, "CHANNELS 3")),
    ("lower-case-keyword", _sub("\tOFFSET 0.000000 10", "\tOffset 0.000000 10"), "keyword-case", "error", line_of(CHAIN, "OFFSET 0.000000 10")),
    ("lower-case-end-site", _sub("End Site", "End site"), "keyword-case", "error", line_of(CHAIN, "End Site")),
    ("frames-larger", _sub("Frames: 3", "Frames: 5"), "frames-mismatch", "error", line_of(CHAIN, "Frames")),
    ("frames-smaller", _sub("Frames: 3", "Frames: 2"), "frames-mismatch", "error", line_of(CHAIN, "Frames")),
    ("frames-zero", _frames_only(0), "frames-zero", "error", line_of(CHAIN, "Frames")),
    ("frames-word", _sub("Frames: 3", "Frames: x"), "frames-invalid", "error", line_of(CHAIN, "Frames")),
    ("nan", _sub("2.500000", "nan"), "non-finite", "error", FIRST_FRAME + 1),
    ("inf", _sub("2.500000", "-inf"), "non-finite", "error", FIRST_FRAME + 1),
    ("comma-decimal", _sub("2.500000", "2,500000"), "comma-decimal", "error", FIRST_FRAME + 1),
    ("bad-number", _sub("2.500000", "2.5.0"), "bad-number", "error", FIRST_FRAME + 1),
    ("name-with-space", _sub("JOINT Head", "JOINT Big Head"), "name-space", "error", line_of(CHAIN, "JOINT Head")),
    ("name-pattern", _sub("JOINT Head", "JOINT 2Head"), "name-invalid", "error", line_of(CHAIN, "JOINT Head")),
    ("name-japanese", _sub("JOINT Head", "JOINT 頭"), "name-invalid", "error", line_of(CHAIN, "JOINT Head")),
    ("duplicate-name", _sub("JOINT LeftLeg", "JOINT Spine"), "duplicate-name", "error", line_of(CHAIN, "JOINT LeftLeg")),
    ("root-offset", _sub("\tOFFSET 0.000000 0.000000 0.000000\n\tCHANNELS 6", "\tOFFSET 0.000000 95.000000 0.000000\n\tCHANNELS 6"), "root-offset", "error", 4),
    ("joint-positions", _sub("CHANNELS 3 Zrotation", "CHANNELS 6 Xposition Yposition Zposition Zrotation"), "joint-position-channels", "error", line_of(CHAIN, "CHANNELS 3")),
    ("joint-two-channels", _sub("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 2 Zrotation Xrotation"), "joint-channels", "error", line_of(CHAIN, "CHANNELS 3")),
    ("root-3-channels", _sub("CHANNELS 6 Xposition Yposition Zposition Zrotation", "CHANNELS 3 Zrotation"), "root-channels", "error", 5),
    ("root-rotations-first", _sub("Xposition Yposition Zposition Zrotation Xrotation Yrotation", "Zrotation Xrotation Yrotation Xposition Yposition Zposition"), "root-channels", "error", 5),
    ("rotation-order", _sub("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Yrotation Xrotation"), "rotation-order", "error", line_of(CHAIN, "CHANNELS 3")),
    ("leaf-without-end-site", _sub("\t\t\tEnd Site\n\t\t\t{\n\t\t\t\tOFFSET 0.000000 5.000000 0.000000\n\t\t\t}\n", ""), "missing-end-site", "error", line_of(CHAIN, "JOINT Head")),
    ("trailing-space", _sub("JOINT Head", "JOINT Head "), "trailing-whitespace", "error", line_of(CHAIN, "JOINT Head")),
    ("trailing-tab-on-frame", _sub("45.000000 0.000000\n", "45.000000 0.000000\t\n"), "trailing-whitespace", "error", FIRST_FRAME + 1),
    ("double-space", _sub("1.000000 90.000000", "1.000000  90.000000"), "separator", "error", FIRST_FRAME + 1),
    ("frames-tab", _sub("Frames: 3", "Frames:\t3"), "separator", "error", line_of(CHAIN, "Frames")),
    ("frames-no-space", _sub("Frames: 3", "Frames:3"), "header-format", "error", line_of(CHAIN, "Frames")),
    ("two-roots", lambda t: t.replace("MOTION", "ROOT Other\n{\n\tOFFSET 0.000000 0.000000 0.000000\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tEnd Site\n\t{\n\t\tOFFSET 0.000000 1.000000 0.000000\n\t}\n}\nMOTION"), "multiple-roots", "error", line_of(CHAIN, "MOTION")),
    ("frame-time-zero", _sub("Frame Time: 0.0333333", "Frame Time: 0.0000000"), "frame-time-nonpositive", "error", line_of(CHAIN, "Frame Time")),
    ("frame-time-negative", _sub("Frame Time: 0.0333333", "Frame Time: -0.0333333"), "frame-time-nonpositive", "error", line_of(CHAIN, "Frame Time")),
    ("frame-time-word", _sub("Frame Time: 0.0333333", "Frame Time: fast"), "frame-time-invalid", "error", line_of(CHAIN, "Frame Time")),
    ("frame-time-comma", _sub("Frame Time: 0.0333333", "Frame Time: 0,0333333"), "frame-time-invalid", "error", line_of(CHAIN, "Frame Time")),
    ("frame-time-missing", _sub("Frame Time: 0.0333333\n", ""), "missing-frame-time", "error", line_of(CHAIN, "Frame Time")),
    ("motion-missing", lambda t: t.split("MOTION")[0], "missing-motion", "error", line_of(CHAIN, "MOTION") - 1),
    ("hierarchy-missing", lambda t: t.split("\n", 1)[1], "missing-hierarchy", "error", 1),
    ("truncated-frame", lambda t: t.rsplit(" ", 2)[0] + "\n", "value-count", "error", FIRST_FRAME + 2),
    ("blank-frame-line", _sub("0.000000\n1.000000", "0.000000\n\n1.000000"), "blank-line", "error", FIRST_FRAME + 1),
    ("brace-missing", _sub("\tJOINT Spine\n\t{\n", "\tJOINT Spine\n"), "missing-brace", "error", line_of(CHAIN, "JOINT Spine") + 1),
    ("unclosed", _sub("\t}\n}\nMOTION", "\t}\nMOTION"), "unclosed", "error", line_of(CHAIN, "MOTION") - 1),
    ("offset-count", _sub("OFFSET 5.000000 0.000000 0.000000", "OFFSET 5.000000 0.000000"), "offset-count", "error", line_of(CHAIN, "OFFSET 5.000000")),
    ("channels-before-offset", _sub("\t\tOFFSET 5.000000 0.000000 0.000000\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n", "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tOFFSET 5.000000 0.000000 0.000000\n"), "item-order", "error", line_of(CHAIN, "OFFSET 5.000000")),
    ("end-site-channels", _sub("\t\t\t\tOFFSET 0.000000 5.000000 0.000000\n", "\t\t\t\tOFFSET 0.000000 5.000000 0.000000\n\t\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"), "end-site-channels", "error", line_of(CHAIN, "OFFSET 0.000000 5.000000") + 1),
    ("encoding-free-junk-line", _sub("MOTION", "garbage here\nMOTION"), "unexpected", "error", line_of(CHAIN, "MOTION")),
    # checklist item 13 and formatting: warnings
    ("indent-spaces", _sub("\tJOINT Spine", "    JOINT Spine"), "indent-spaces", "warning", line_of(CHAIN, "JOINT Spine")),
    ("indent-depth", _sub("\tJOINT Spine", "\t\tJOINT Spine"), "indent-depth", "warning", line_of(CHAIN, "JOINT Spine")),
    ("angle-over-360", _sub("10.000000 -5.000000", "400.000000 -5.000000"), "angle-range", "warning", FIRST_FRAME + 2),
    ("angle-jump", _sub("10.000000 -5.000000", "-190.000000 -5.000000"), "angle-jump", "warning", FIRST_FRAME + 2),
    ("zero-length-bone", _sub("OFFSET 5.000000 0.000000 0.000000", "OFFSET 0.000000 0.000000 0.000000"), "zero-length-bone", "warning", line_of(CHAIN, "OFFSET 5.000000")),
    ("mixed-orders", _sub("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Yrotation Xrotation"), "mixed-rotation-order", "warning", line_of(CHAIN, "CHANNELS 3")),
    ("exponent", _sub("2.500000", "2.5e+00"), "number-format", "warning", FIRST_FRAME + 1),
    ("short-decimals", _sub("OFFSET 5.000000", "OFFSET 5.0"), "number-format", "warning", line_of(CHAIN, "OFFSET 5.000000")),
    ("negative-zero", _sub("1.000000 90.000000 2.500000 0.000000", "1.000000 90.000000 2.500000 -0.000000"), "negative-zero", "warning", FIRST_FRAME + 1),
    ("frame-time-digits", _sub("Frame Time: 0.0333333", "Frame Time: 0.033333333"), "number-format", "warning", line_of(CHAIN, "Frame Time")),
    ("no-final-newline", lambda t: t.rstrip("\n"), "no-final-newline", "warning", FIRST_FRAME + 2),
    ("blank-hierarchy-line", _sub("MOTION", "\nMOTION"), "blank-line", "warning", line_of(CHAIN, "MOTION")),
]


@pytest.mark.parametrize(("mutate", "code", "severity", "line"), [p[1:] for p in PITFALLS], ids=[p[0] for p in PITFALLS])
def test_validator_pitfall(mutate: Callable[[str], str], code: str, severity: str, line: int) -> None:
    issues = validate_bvh_text(mutate(CHAIN))
    found = [issue for issue in issues if issue.code == code]
    assert found, f"no {code}; got {[(i.code, i.line) for i in issues]}"
    assert (code, line) in codes(found), [(i.code, i.line) for i in found]
    assert all(issue.severity == severity for issue in found)
    if severity == "error":
        assert has_errors(issues)
    for issue in found:
        assert issue.message_ja and issue.message_en and issue.message_ja != issue.message_en


def test_validator_warnings_are_not_errors() -> None:
    issues = validate_bvh_text(CHAIN.replace("OFFSET 5.000000", "OFFSET 5.0"))
    assert issues and not has_errors(issues)


def test_validator_cuts_repeated_issues() -> None:
    frame = "0.000000 " * 17 + "0.000000 \n"
    text = CHAIN.split("Frames:")[0] + "Frames: 100\nFrame Time: 0.0333333\n" + frame * 100
    found = [i for i in validate_bvh_text(text) if i.code == "trailing-whitespace"]
    assert len(found) == 21
    assert "79 more" in found[-1].message_en


def test_validator_file_encoding(tmp_path: Path) -> None:
    path = tmp_path / "latin1.bvh"
    path.write_bytes(CHAIN.replace("Head", "H\xe9ad").encode("latin-1"))
    assert ("encoding", 10) in codes(validate_bvh_file(path))
    with pytest.raises(DataError):
        validate_bvh_file(tmp_path / "absent.bvh")


def test_validator_survives_garbage() -> None:
    for text in ("", "\n", "}", "{", "MOTION\n", "HIERARCHY\nROOT\n", "Frames: 1\n", "\x00\x01", "End Site\n}\n}\n"):
        assert has_errors(validate_bvh_text(text)), repr(text)


# --------------------------------------------------------------------------------------------
# Property tests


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


@st.composite
def actorsh_document(draw: st.DrawFn) -> BvhDocument:
    """Random document in actorsh's layout (what the generator will write)."""
    count = draw(st.integers(1, 8))
    parents, stack = [-1], [0]
    for j in range(1, count):
        stack = stack[: draw(st.integers(1, len(stack)))]
        parents.append(stack[-1])
        stack.append(j)
    names = draw(st.lists(st.from_regex(r"[A-Za-z][A-Za-z0-9_]{0,8}", fullmatch=True), min_size=count, max_size=count, unique=True))
    leaves = set(range(count)) - set(parents)
    angle = st.floats(-720, 720, allow_nan=False)
    length = st.floats(-100, 100, allow_nan=False)
    frames = draw(st.integers(1, 5))
    offsets = np.array(draw(st.lists(length, min_size=3 * count, max_size=3 * count))).reshape(count, 3)
    offsets[0] = 0.0
    rotations = np.array(draw(st.lists(angle, min_size=frames * count * 3, max_size=frames * count * 3))).reshape(frames, count, 3)
    positions = np.array(draw(st.lists(st.floats(-1e4, 1e4), min_size=frames * 3, max_size=frames * 3))).reshape(frames, 3)
    sites = [np.array(draw(st.lists(length, min_size=3, max_size=3))) if j in leaves else None for j in range(count)]
    frame_time = 1.0 / draw(st.sampled_from([24, 25, 30, 50, 60, 120]))
    return document_from_arrays(names, parents, offsets, rotations, positions, frame_time, end_sites=sites)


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


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(actorsh_document())
def test_property_writer_output_validates_without_errors(doc: BvhDocument) -> None:
    text = format_bvh(doc)
    issues = validate_bvh_text(text)
    assert not has_errors(issues), [i.format("w") for i in issues if i.severity == "error"]
    assert {i.code for i in issues} <= {"angle-range", "angle-jump", "zero-length-bone"}
    assert format_bvh(parse_bvh(text)) == text


@settings(max_examples=200, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False))
def test_property_number_format_is_a_fixed_point(value: float) -> None:
    doc = BvhDocument([BvhJoint("Hips", -1, np.zeros(3), ("Xposition",), np.ones(3))], 0.1, np.array([[value]]))
    text = format_bvh(doc, strict=False)
    line = text.splitlines()[-1]
    assert re.fullmatch(r"-?\d+\.\d{6}", line) and line != "-0.000000"
    assert parse_bvh(text).motion[0, 0] == float(f"{value:.6f}")
    assert format_bvh(parse_bvh(text), strict=False) == text


# --------------------------------------------------------------------------------------------
# The real skeleton and a real-world library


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


SAMPLE_FILES = sorted(SAMPLES.glob("*.bvh")) if SAMPLES.is_dir() else []


@pytest.mark.skipif(not SAMPLE_FILES, reason=f"real-world BVH samples not present at {SAMPLES}")
def test_reads_bandai_namco_walks() -> None:
    for index, path in enumerate(SAMPLE_FILES):
        doc = read_bvh(path)
        assert len(doc.joints) == 22 and doc.names[:2] == ["joint_Root", "Hips"]
        assert all(len(joint.channels) == 6 for joint in doc.joints)
        assert doc.fps == pytest.approx(30.0, rel=1e-4) and doc.n_frames > 100
        positions, _ = forward_kinematics_doc(doc)
        hips = positions[:, 1]
        assert 70.0 < float(np.median(hips[:, 1])) < 110.0  # hip height in cm
        assert abs(hips[-1, 2] - hips[0, 2]) > 300.0  # walks several metres along Z
        if index % 7:
            continue  # the slower checks on one take per style
        text = format_bvh(doc, strict=False)
        assert format_bvh(parse_bvh(text), strict=False) == text
        issue_codes = {issue.code for issue in validate_bvh_file(path)}
        assert "joint-position-channels" in issue_codes and "trailing-whitespace" in issue_codes


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    actorsh_document(),
    st.sampled_from(["\n", "\r\n", "\r"]),
    st.sampled_from(["\t", "  ", " \t"]),
    st.booleans(),
    st.booleans(),
)
def test_property_reader_ignores_layout_noise(doc: BvhDocument, newline: str, indent: str, bom: bool, brace_up: bool) -> None:
    text = format_bvh(doc)
    noisy = text.replace("\t", indent)
    if brace_up:
        noisy = re.sub(r"(ROOT|JOINT|End) ?(\S+)\n[ \t]*\{", r"\1 \2 {", noisy)
    noisy = ("\ufeff" if bom else "") + noisy.replace("\n", newline)
    assert format_bvh(parse_bvh(noisy)) == text


# --- the fast frame-line formatter ----------------------------------------------------------

from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from actorsh.bvh.write import _fmt_row, _motion_text

_EDGE_VALUES = [0.0, -0.0, 5e-7, -5e-7, 4.9999999e-7, 0.0000005, 1.0000005, -2.4999995, 0.1234565,
                999_999_999.0, 1e9, -1e9, 1e12, 123456.7890125, 179.9999995, -180.0]


@settings(max_examples=300, deadline=None)
@given(hnp.arrays(np.float64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=1, max_side=12),
                  elements=st.one_of(st.floats(-1e10, 1e10, allow_nan=False), st.sampled_from(_EDGE_VALUES))))
def test_fast_frame_lines_equal_plain_formatting(values: np.ndarray) -> None:
    expected = "".join(_fmt_row(row) + "\n" for row in values)
    assert _motion_text(values) == expected
