"""An imported library the shell cannot map to basic emotions: say what it holds, take its labels."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from actorsh.cli import main
from actorsh.shell.library_words import LabelWords
from tests.library.synthetic import write_foreign_library
from tests.support import make_shell


@pytest.fixture(scope="module")
def libraries(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The synthetic 4-clip library (labels style0, style1) imported twice: no map, and style0=joy."""
    root = tmp_path_factory.mktemp("libraries")
    write_foreign_library(root / "source")
    made = {}
    for name, extra in (("plain", []), ("joy-only", ["--basic-map", "style0=joy"])):
        made[name] = root / name
        assert main(["corpus", "import", str(root / "source"), "--label-pattern", r"walk_(style\d)_",
                     *extra, "--out", str(made[name]), "--json"]) == 0
    return made


def _run(library: Path, lines: list[str], out: Path) -> list[dict]:  # type: ignore[type-arg]
    shell = make_shell(["--corpus", str(library), "--json", "--seed", "1"], out)
    try:
        return [shell.run_line(line) for line in lines]
    finally:
        shell.close()


def test_without_a_basic_map_a_feeling_gets_what_the_library_holds(libraries: dict[str, Path], tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    capsys.readouterr()
    first, second, third = _run(libraries["plain"], ["うきうき", "style1", "全然違う"], tmp_path / "o")
    assert first["motion"] is None and "探します" not in first["message"]  # no promise of a search that cannot run
    assert "喜びの歩行はここにありません" in first["message"]
    assert "style0 2・style1 2" in first["message"] and "ラベル名で呼べます" in first["message"]
    assert (second["intent"], second["word"], second["basic"], second["match"]) == ("emotion", "style1", None, "label")
    assert second["motion"]["word"] == "style1" and second["motion"]["basic"] is None  # null, not ""
    assert Path(second["motion"]["bvh"]).is_file()
    assert third["intent"] == "feedback" and third["motion"]["id"] != second["motion"]["id"]


def test_a_missing_basic_emotion_is_said_plainly(libraries: dict[str, Path], tmp_path: Path) -> None:
    joy, fear, label = _run(libraries["joy-only"], ["うきうき", "びくびく", "Style1 で"], tmp_path / "o")
    assert joy["motion"]["basic"] == "joy" and joy["motion"]["word"] == "style0"
    assert fear["motion"]["id"] == joy["motion"]["id"]  # the walk shown stays
    assert "恐怖の歩行はここにありません" in fear["message"] and "探します" not in fear["message"]
    assert "style0 2（喜び）・style1 2" in fear["message"]
    assert label["word"] == "style1" and label["motion"]["basic"] is None


def test_labels_are_whole_words_in_any_case_or_width() -> None:
    words = LabelWords({"active": "joy", "walk": None, "walk_fast": None})
    assert words.label_in("ACTIVE") == "active" and words.label_in("ａｃｔｉｖｅで歩いて") == "active"
    assert words.label_in("walk_fast") == "walk_fast" and words.label_in("walk") == "walk"
    assert words.label_in("inactive") is None and words.label_in("activeness") is None


def test_model_show_uses_the_library_or_refuses(libraries: dict[str, Path], tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    capsys.readouterr()
    assert main(["model", "show", "--corpus", str(libraries["plain"]), "--json"]) == 0
    body = json.loads(capsys.readouterr().out)
    assert body["motions"] == 4 and sum(c["size"] for c in body["clusters"]) == 4
    assert main(["--corpus", str(libraries["plain"]), "model", "show"]) == 0  # before the sub-command too
    out = capsys.readouterr()
    assert "4 歩行" in out.out and "S style0・S style1" not in out.out and "style0" in out.out
    assert main(["model", "show", "--corpus", str(tmp_path / "none")]) == 3
    assert "取り込んだライブラリではありません" in capsys.readouterr().err
