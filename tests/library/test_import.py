"""``corpus import`` end to end on synthetic foreign-rig walks: files, API, errors, CLI."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterator

import pytest

from actorsh.bvh import has_errors, validate_bvh_text
from actorsh.cli import main
from actorsh.errors import DataError, UsageError
from actorsh.i18n import set_language
from actorsh.library import import_library, load_library
from actorsh.library.labels import parse_basic_map, read_label_csv
from tests.library.synthetic import write_foreign_library

PATTERN = r"walk_(style\d)_"


@pytest.fixture(autouse=True)
def english() -> Iterator[None]:
    set_language("en")
    yield
    set_language("ja")


@pytest.fixture(scope="module")
def source(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("foreign")
    write_foreign_library(folder)
    return folder


@pytest.fixture(scope="module")
def imported(source: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("lib") / "corpus"
    set_language("en")
    import_library(source, out, label_pattern=PATTERN, basic_map={"style0": "joy"})
    return out


def test_library_api(imported: Path) -> None:
    library = load_library(imported)
    assert len(library.ids) == 4 and library.rig == "bandai"
    assert set(library.labels) == {"style0", "style1"}
    assert library.basics == tuple("joy" if label == "style0" else None for label in library.labels)
    assert library.features.shape == (4, 40, 4)
    assert library.with_basic("joy") == [i for i, l in zip(library.ids, library.labels) if l == "style0"]
    for weighted in (True, False):
        model = library.model(weighted)
        assert model.ids == library.ids and model.weighted is weighted
    clip = library.clip(library.ids[0])
    assert clip["cycles"] >= 2 and clip["frames"] == clip["cycle_end"] - clip["cycle_first"]
    assert clip["cycle_starts"][0] == 0 and clip["cycle_starts"][-1] == clip["frames"]
    for skeleton in ("source", "actorsh"):
        text = library.clip_bvh(library.ids[0], loops=2, skeleton=skeleton)
        assert not has_errors(validate_bvh_text(text))
        assert f"Frames: {2 * clip['frames']}\n" in text
    with pytest.raises(UsageError):
        library.clip("nope")
    with pytest.raises(UsageError):
        library.clip_bvh(library.ids[0], loops=0)


def test_manifest_and_files(imported: Path) -> None:
    manifest = json.loads((imported / "manifest.json").read_text(encoding="utf-8"))
    assert manifest["rig"] == "bandai" and manifest["skipped"] == []
    keys = {"id", "source", "label", "basic", "frames", "fps", "cycle_first", "cycle_end", "rig", "seam_deg"}
    assert keys <= set(manifest["clips"][0])
    for name in ("features.npz", "model-weighted.npz", "model-unweighted.npz"):
        assert (imported / name).is_file()
    assert not list(imported.rglob("*.tmp"))


def test_rerun_overwrites_consistently(source: Path, tmp_path: Path) -> None:
    out = tmp_path / "lib"
    import_library(source, out, label_pattern=PATTERN)
    assert len(list((out / "clips").glob("*.bvh"))) == 8
    labels = tmp_path / "labels.csv"
    labels.write_text("file,label,basic\nwalk_style0_000.bvh,calm,\nwalk_style1_001,brisk,joy\n"
                      "walk_style0_002.bvh,calm,sad\n", encoding="utf-8")
    report = import_library(source, out, labels_csv=labels)
    library = load_library(out)
    assert sorted(library.labels) == ["brisk", "calm", "calm"]
    assert dict(zip(library.labels, library.basics))["brisk"] == "joy"
    assert [s.source for s in report.skipped] == ["walk_style1_003.bvh"]
    assert len(list((out / "clips").glob("*.bvh"))) == 6  # the unlabelled clip's files are gone


def test_bad_files_are_reported_and_the_others_imported(source: Path, tmp_path: Path) -> None:
    folder = tmp_path / "mixed"
    folder.mkdir()
    for path in source.glob("*.bvh"):
        (folder / path.name).write_text(path.read_text(encoding="utf-8"), encoding="utf-8")
    good = (source / "walk_style0_000.bvh").read_text(encoding="utf-8")
    lines = good.splitlines()
    lines[-3] = lines[-3].rsplit(" ", 2)[0]  # a truncated frame line
    (folder / "walk_style0_broken.bvh").write_text("\n".join(lines) + "\n", encoding="utf-8")
    motion_at = good.index("MOTION")
    head, frames = good[:motion_at], good[motion_at:].splitlines()
    short = "\n".join([frames[0], "Frames: 20", frames[2], *frames[3:23]]) + "\n"
    (folder / "walk_style1_short.bvh").write_text(head + short, encoding="utf-8")
    report = import_library(folder, tmp_path / "out", label_pattern=PATTERN)
    assert len(report.clips) == 4
    reasons = {s.source: s.en for s in report.skipped}
    assert f"walk_style0_broken.bvh:{len(lines) - 2}:" in reasons["walk_style0_broken.bvh"]
    assert "fewer than one whole gait cycle" in reasons["walk_style1_short.bvh"]


def test_error_messages(source: Path, tmp_path: Path) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(DataError, match="no BVH files"):
        import_library(empty, tmp_path / "o", label_pattern=PATTERN)
    with pytest.raises(UsageError, match="matches none of the file names"):
        import_library(source, tmp_path / "o", label_pattern=r"run_(\w+)")
    with pytest.raises(UsageError, match="known rigs: bandai, cmu, mixamo, motionbuilder"):
        import_library(source, tmp_path / "o", label_pattern=PATTERN, rig="rigify")
    with pytest.raises(UsageError, match="exactly one"):
        import_library(source, tmp_path / "o")
    with pytest.raises(UsageError, match="names labels no file has: happy"):
        import_library(source, tmp_path / "o", label_pattern=PATTERN, basic_map={"happy": "joy"})
    with pytest.raises(DataError, match="only one label"):
        import_library(source, tmp_path / "o", label_pattern=r"(walk)_")
    with pytest.raises(DataError, match="joints of rig mixamo missing"):
        import_library(source, tmp_path / "o", label_pattern=PATTERN, rig="mixamo")
    with pytest.raises(DataError, match="not an imported library"):
        load_library(tmp_path)


def test_label_inputs(tmp_path: Path) -> None:
    assert parse_basic_map(["active=joy, exhausted=sad", "mad=angry"]) == {"active": "joy", "exhausted": "sad", "mad": "angry"}
    with pytest.raises(UsageError, match="must be one of"):
        parse_basic_map(["active=happy"])
    with pytest.raises(UsageError, match="LABEL=basic"):
        parse_basic_map(["active"])
    bad = tmp_path / "bad.csv"
    bad.write_text("name,style\na.bvh,x\n", encoding="utf-8")
    with pytest.raises(UsageError, match="'file' and 'label'"):
        read_label_csv(bad)


def test_cli(source: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "cli"
    code = main(["--lang", "en", "corpus", "import", str(source), "--label-pattern", PATTERN, "--out", str(out),
                 "--basic-map", "style1=sad", "--json"])
    assert code == 0
    result = json.loads(capsys.readouterr().out)
    assert result["clips"] == 4 and result["rig"] == "bandai" and result["labels"] == ["style0", "style1"]
    assert load_library(out).with_basic("sad")
    with pytest.raises(SystemExit) as exited:  # argparse: neither --labels nor --label-pattern
        main(["--lang", "en", "corpus", "import", str(source), "--out", str(out)])
    assert exited.value.code == 2
    # a missing input is a data error (3), as for every command; a file given as the folder too
    assert main(["--lang", "en", "corpus", "import", str(tmp_path / "none"), "--label-pattern", "x", "--out", str(out)]) == 3
    assert "does not exist" in capsys.readouterr().err
    (tmp_path / "file").write_text("x")
    assert main(["--lang", "en", "corpus", "import", str(tmp_path / "file"), "--label-pattern", "x", "--out", str(out)]) == 3
    assert "is not a folder" in capsys.readouterr().err
    assert main(["--lang", "en", "corpus", "import", str(source), "--label-pattern", PATTERN, "--rig",
                 str(tmp_path / "none.tsv"), "--out", str(out)]) == 3
    assert "no such file or folder" in capsys.readouterr().err
