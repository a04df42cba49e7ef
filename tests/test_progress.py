"""The progress bar: drawn on a terminal only, notes always, the JSON on stdout untouched."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from actorsh.cli import main
from actorsh.progress import Progress


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_no_bar_off_a_terminal() -> None:
    stream = io.StringIO()
    with Progress("仕事", stream=stream) as bar:
        assert not bar.enabled
        bar.update(1, 3)
        bar.note("一行")
    assert stream.getvalue() == "一行\n"


def test_a_bar_on_a_terminal_shows_the_count_and_goes_away() -> None:
    stream = _Terminal()
    with Progress("仕事", total=3, stream=stream) as bar:
        assert bar.enabled
        for done in range(1, 4):
            bar.update(done, 3, description="段階")
        bar.note("途中の行")
    text = stream.getvalue()
    assert "途中の行" in text and "3/3" in text


def test_import_json_is_one_object_with_the_bar_elsewhere(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    from tests.library.synthetic import write_foreign_library

    write_foreign_library(tmp_path / "source")
    seen: list[int] = []
    monkeypatch.setattr(Progress, "update", lambda self, done, total=None, description=None: seen.append(done))
    assert main(["corpus", "import", str(tmp_path / "source"), "--label-pattern", r"walk_(style\d)_",
                 "--out", str(tmp_path / "lib"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["clips"] == 4
    assert seen == list(range(1, 10))  # 4 files read, 4 retargeted, the models
