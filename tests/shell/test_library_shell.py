"""``actorsh --corpus DIR``: the shell over an imported BVH library (issue 9)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from actorsh.bvh import parse_bvh, validate_bvh_text
from actorsh.cli import main
from tests.library.synthetic import write_foreign_library


def _imported(tmp_path: Path, capsys) -> Path:  # type: ignore[no-untyped-def]
    """A two-style library imported from synthetic foreign BVH files."""
    source, library = tmp_path / "foreign", tmp_path / "library"
    write_foreign_library(source)
    assert main(["corpus", "import", str(source), "--label-pattern", r"walk_(style\d)_",
                 "--basic-map", "style0=joy,style1=sad", "--out", str(library)]) == 0
    capsys.readouterr()
    return library


def test_shell_presents_imported_clips(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    library = _imported(tmp_path, capsys)
    script = tmp_path / "script.txt"
    script.write_text("うきうき\n全然違う\nとぼとぼ\n惜しい\n決定\n", encoding="utf-8")
    out = tmp_path / "out"
    code = main(["--corpus", str(library), "--script", str(script), "--json", "--seed", "3", "--out", str(out)])
    assert code == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [line["line"] for line in lines] == [1, 2, 3, 4, 5]
    assert lines[0]["motion"]["basic"] == "joy" and lines[0]["motion"]["word"] == "style0"
    assert lines[2]["motion"]["basic"] == "sad" and lines[2]["motion"]["word"] == "style1"
    for line in lines[:4]:
        text = Path(line["motion"]["bvh"]).read_text(encoding="utf-8")
        assert [i for i in validate_bvh_text(text) if i.severity == "error"] == []
        assert parse_bvh(text).names[0] == "Hips"


def test_missing_library_is_a_data_error(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "actorsh", "--lang", "en", "--corpus", str(tmp_path / "none"),
                           "--script", "-", "--json"], input="うきうき\n", capture_output=True, text=True, check=False)
    assert done.returncode == 3
    assert "Traceback" not in done.stderr and str(tmp_path / "none") in done.stderr
    assert done.stdout == ""


def test_library_clips_cannot_be_adjusted_and_say_so(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    library = _imported(tmp_path, capsys)
    script = tmp_path / "script.txt"
    script.write_text("うきうき\nもっとゆっくり\n大股で\n", encoding="utf-8")
    code = main(["--corpus", str(library), "--script", str(script), "--json", "--seed", "3", "--out",
                 str(tmp_path / "out")])
    assert code == 0
    first, slower, longer = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    for line in (slower, longer):
        assert line["intent"] == "adjust" and "作り直せない" in line["message"]
        assert line["motion"] == {**first["motion"], "bvh": line["motion"]["bvh"]}  # the clip stays
        assert "adjust" not in line
