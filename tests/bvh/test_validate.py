"""The strict BVH validator (actorsh.bvh.validate): one negative case per pitfall row and checklist item."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import pytest
from hypothesis import HealthCheck, given, settings

from actorsh.bvh import BvhDocument, Issue, format_bvh, has_errors, parse_bvh, validate_bvh_file, validate_bvh_text
from actorsh.errors import DataError
from tests.bvh.helpers import CHAIN, actorsh_document, line_of


def codes(issues: list[Issue]) -> set[tuple[str, int]]:
    return {(issue.code, issue.line) for issue in issues}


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


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(actorsh_document())
def test_property_writer_output_validates_without_errors(doc: BvhDocument) -> None:
    text = format_bvh(doc)
    issues = validate_bvh_text(text)
    assert not has_errors(issues), [i.format("w") for i in issues if i.severity == "error"]
    assert {i.code for i in issues} <= {"angle-range", "angle-jump", "zero-length-bone"}
    assert format_bvh(parse_bvh(text)) == text
