"""The real Bandai Namco walks (read from ../shared/samples, never copied into the repository)."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.bvh import has_errors, validate_bvh_text
from actorsh.library import import_library, load_library
from actorsh.library.store import Library
from actorsh.model.tree import cut
from actorsh.motion import skeleton
from tests.support import BANDAI_SAMPLES

SAMPLE = BANDAI_SAMPLES
STYLES = ("active", "elderly", "exhausted", "feminine", "masculine", "normal", "youthful")

pytestmark = [pytest.mark.slow, pytest.mark.skipif(not SAMPLE.is_dir(), reason=f"Bandai Namco sample not found at {SAMPLE}")]


@pytest.fixture(scope="module")
def library(tmp_path_factory: pytest.TempPathFactory) -> Library:
    out = tmp_path_factory.mktemp("bandai") / "library"
    report = import_library(SAMPLE, out, label_pattern=r"walk_([a-z]+)_", basic_map={"active": "joy", "exhausted": "sad"})
    assert report.skipped == [] and report.rig == "bandai"
    return load_library(out)


def test_every_walk_is_imported_with_its_cycles(library: Library) -> None:
    assert len(library.ids) == 28
    assert sorted(set(library.labels)) == list(STYLES)
    for clip in library.clips:
        assert clip["cycles"] >= 3, clip["id"]
        durations = np.diff(clip["cycle_starts"]) / clip["fps"]
        assert np.all((durations > 0.7) & (durations < 1.6)), clip["id"]  # one stride ≈ 1 s
        assert clip["seam_deg"] < 12.0


def test_basic_map_reaches_the_clips(library: Library) -> None:
    assert len(library.with_basic("joy")) == 4 and len(library.with_basic("sad")) == 4
    assert library.basics.count(None) == 20


def test_retargeted_angles_are_plausible(library: Library) -> None:
    c = np.concatenate([library.dof_curves(clip_id) for clip_id in library.ids])
    assert c.shape[0] == sum(clip["frames"] for clip in library.clips)
    name = {d.name: k for k, d in enumerate(skeleton.DOFS)}
    for side in ("Left", "Right"):
        knee = c[:, name[f"{side}Leg.X"]]
        assert np.percentile(knee, 2) > -3 and 55 < np.percentile(knee, 98) < 85
        hip = c[:, name[f"{side}UpLeg.X"]]
        assert -20 < np.percentile(hip, 2) < 0 and 25 < np.percentile(hip, 98) < 50
        assert np.percentile(c[:, name[f"{side}ForeArm.Y"]], 1) > -2  # elbows do not hyperextend
        assert 20 < np.median(c[:, name[f"{side}Arm.Z"]]) < 90  # arms hang down from the T-pose


def test_clips_are_valid_and_loop(library: Library) -> None:
    clip_id = library.ids[0]
    for skeleton_name in ("source", "actorsh"):
        assert not has_errors(validate_bvh_text(library.clip_bvh(clip_id, loops=2, skeleton=skeleton_name)))
    doc = library.clip_document(clip_id, loops=2)
    assert doc.names[0] == "Hips" and "joint_Root" not in doc.names
    root = doc.motion[:, :3]
    assert root[-1, 2] - root[0, 2] > 500.0  # two passes walk on toward +Z
    assert abs(root[-1, 0] - root[0, 0]) < 0.1 * (root[-1, 2] - root[0, 2])


def test_styles_form_the_seven_cluster_cut(library: Library) -> None:
    for weighted in (True, False):
        model = library.model(weighted)
        flat = cut(model.linkage, len(library.ids), 7)
        labels = np.array(library.labels)
        majority = sum(np.max(np.unique(labels[flat == cid], return_counts=True)[1]) for cid in np.unique(flat))
        assert majority / len(labels) >= 0.85
    f = library.model(True).f_ratio
    assert f.mean() > 2.0 and np.all(f > 0)
