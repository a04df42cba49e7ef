"""The tolerant BVH reader (actorsh.bvh.read): real-world layouts, damage named by file and line."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Callable

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from actorsh.bvh import BvhDocument, format_bvh, forward_kinematics_doc, parse_bvh, read_bvh, validate_bvh_file
from actorsh.errors import DataError
from tests.bvh.helpers import CHAIN, FIXTURES, SAMPLES, actorsh_document, line_of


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


SAMPLE_FILES = sorted(SAMPLES.glob("*.bvh")) if SAMPLES.is_dir() else []


@pytest.mark.slow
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
