"""Joint-name mappings: shipped files, detection by name overlap, custom files, errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from actorsh.bvh import parse_bvh
from actorsh.errors import DataError, UsageError
from actorsh.library.rigs import detect_rig, known_rigs, load_rig, parse_rig, resolve
from actorsh.motion.skeleton import JOINT_NAMES
from tests.library.synthetic import BANDAI_NAMES

MB = list(JOINT_NAMES)
CMU = ["Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RHipJoint", "RightUpLeg",
       "RightLeg", "RightFoot", "RightToeBase", "LowerBack", "Spine", "Spine1", "Neck", "Neck1", "Head",
       "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftFingerBase", "RightShoulder", "RightArm",
       "RightForeArm", "RightHand", "RightFingerBase"]
MIXAMO_BARE = ["Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "HeadTop_End", "LeftShoulder", "LeftArm",
               "LeftForeArm", "LeftHand", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "LeftUpLeg",
               "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"]
MIXAMO = [f"mixamorig:{name}" for name in MIXAMO_BARE]


def test_shipped_rigs_map_all_joints() -> None:
    rigs = known_rigs()
    assert {"bandai", "cmu", "mixamo", "motionbuilder"} <= set(rigs)
    for rig in rigs.values():
        assert set(rig.candidates) == set(JOINT_NAMES), rig.name


@pytest.mark.parametrize(("names", "rig", "picks"), [
    (list(BANDAI_NAMES.values()) + ["joint_Root"], "bandai", {"LeftArm": "UpperArm_L"}),
    (CMU, "cmu", {"Spine": "LowerBack", "Chest": "Spine1", "Neck": "Neck"}),
    (MIXAMO, "mixamo", {"Hips": "mixamorig:Hips", "Chest": "mixamorig:Spine2"}),
    (MB, "motionbuilder", {"Chest": "Chest"}),
])
def test_detection_by_name_overlap(names: list[str], rig: str, picks: dict[str, str]) -> None:
    found = detect_rig(names)
    assert found.rig.name == rig
    assert found.complete
    for ours, theirs in picks.items():
        assert found.joints[ours] == theirs


def test_namespace_is_optional() -> None:
    # a Mixamo export without the namespace still maps with the mixamo file
    resolution = resolve(load_rig("mixamo"), MIXAMO_BARE)
    assert resolution.complete and resolution.joints["Chest"] == "Spine2"
    assert resolution.exact == 0


def test_reader_keeps_colons_in_joint_names() -> None:
    text = ("HIERARCHY\nROOT mixamorig:Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition "
            "Zrotation Xrotation Yrotation\n\tJOINT mixamorig:Spine\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 "
            "Zrotation Xrotation Yrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 10 0\n\t\t}\n\t}\n}\n"
            "MOTION\nFrames: 1\nFrame Time: 0.033333\n0 90 0 0 0 0 0 0 0\n")
    assert parse_bvh(text).names == ["mixamorig:Hips", "mixamorig:Spine"]


def test_custom_rig_file_with_comments_and_alternatives(tmp_path: Path) -> None:
    lines = ["# my studio rig"] + [f"{ours}\tX_{ours}" for ours in JOINT_NAMES] + ["Chest\tUpperChest  # fallback"]
    path = tmp_path / "studio.tsv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    rig = load_rig(str(path))
    assert rig.candidates["Chest"] == ("X_Chest", "UpperChest")
    names = [f"X_{n}" for n in JOINT_NAMES if n != "Chest"] + ["UpperChest"]
    assert resolve(rig, names).joints["Chest"] == "UpperChest"


def test_unknown_rig_lists_the_known_ones() -> None:
    with pytest.raises(UsageError) as info:
        load_rig("blender-rigify")
    assert "bandai" in info.value.en and "mixamo" in info.value.en and "cmu" in info.value.en


def test_bad_mapping_lines_name_file_and_line() -> None:
    with pytest.raises(DataError, match=r"x.tsv:2: .*not an actorsh joint"):
        parse_rig("Hips\tpelvis\nPelvis\tpelvis\n", "x.tsv")
    with pytest.raises(DataError, match=r"x.tsv:1: expected two"):
        parse_rig("Hips pelvis\n", "x.tsv")


def test_no_rig_fits_names_the_closest_and_what_it_misses() -> None:
    with pytest.raises(DataError) as info:
        detect_rig(["Hips", "Spine", "Head"])
    assert "--rig" in info.value.en and "missing" in info.value.en
