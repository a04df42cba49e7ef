"""``actorsh walk``: files, stdout, words, parameters and their errors."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from actorsh.bvh import parse_bvh, read_bvh, validate_bvh_text
from actorsh.cli import main
from actorsh.errors import EXIT_OK, EXIT_USAGE
from actorsh.i18n import set_language
from actorsh.motion.params import PARAM_NAMES


@pytest.fixture(autouse=True)
def japanese() -> None:
    set_language("ja")
    yield
    set_language("ja")


def test_writes_a_valid_walk(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "walk.bvh"
    assert main(["walk", "--cycles", "3", "--fps", "30", "-o", str(target)]) == EXIT_OK
    text = target.read_text()
    assert validate_bvh_text(text) == []
    document = read_bvh(target)
    assert document.fps == pytest.approx(30.0, rel=1e-5)
    assert document.names[0] == "Hips"
    assert "書き出しました" in capsys.readouterr().err


def test_stdout_carries_only_the_bvh(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--cycles", "1", "-o", "-"]) == EXIT_OK
    out = capsys.readouterr().out
    assert out.startswith("HIERARCHY\n")
    assert validate_bvh_text(out) == []


def test_word_in_any_known_spelling_gives_the_same_walk(capsys: pytest.CaptureFixture[str]) -> None:
    outputs = []
    for spelling in ("とぼとぼ", "トボトボ", "ﾄﾎﾞﾄﾎﾞ"):
        assert main(["walk", "--word", spelling, "--cycles", "1", "-o", "-"]) == EXIT_OK
        outputs.append(capsys.readouterr().out)
    assert outputs[0] == outputs[1] == outputs[2]
    default = parse_bvh(_walk_text(capsys, []))
    tobotobo = parse_bvh(outputs[0])
    # とぼとぼ is slow: less ground covered per second than the default walk.
    def speed(document) -> float:
        root = document.root_positions()
        return (root[-1, 2] - root[0, 2]) / (document.n_frames * document.frame_time)
    assert speed(tobotobo) < 0.8 * speed(default)


def _walk_text(capsys: pytest.CaptureFixture[str], extra: list[str]) -> str:
    assert main(["walk", "--cycles", "1", "-o", "-", *extra]) == EXIT_OK
    return capsys.readouterr().out


def test_set_overrides_the_word(capsys: pytest.CaptureFixture[str]) -> None:
    slow = parse_bvh(_walk_text(capsys, ["--word", "うきうき", "--set", "speed=0.5"]))
    fast = parse_bvh(_walk_text(capsys, ["--word", "うきうき"]))
    assert slow.n_frames > fast.n_frames


def test_intensity_scales_the_manner(capsys: pytest.CaptureFixture[str]) -> None:
    weak = parse_bvh(_walk_text(capsys, ["--word", "しょんぼり", "--intensity", "0.2"]))
    strong = parse_bvh(_walk_text(capsys, ["--word", "しょんぼり", "--intensity", "1.0"]))
    # しょんぼり hangs the head: the stronger the manner, the more the head and neck flex (+X).
    def head_down(document) -> float:  # type: ignore[no-untyped-def]
        angles = document.rotations_deg()
        return float(angles[:, document.joint_index("Head"), 1].mean() + angles[:, document.joint_index("Neck"), 1].mean())
    assert head_down(strong) > head_down(weak) + 3.0


@pytest.mark.parametrize(
    "arguments,needle",
    [
        (["--word", "とぼとぼとぼ", "-o", "-"], "とぼとぼ"),  # near match suggested
        (["--set", "speed=9", "-o", "-"], "speed"),
        (["--set", "speed", "-o", "-"], "名前=値"),
        (["--set", "speed=fast", "-o", "-"], "数値"),
        (["--set", "nosuch=1", "-o", "-"], "nosuch"),
        (["--intensity", "3", "--word", "とぼとぼ", "-o", "-"], "intensity"),
        (["--cycles", "0", "-o", "-"], "周期"),
        (["--fps", "1000", "-o", "-"], "fps"),
        ([], "-o"),
    ],
)
def test_bad_input_is_a_clear_usage_error(arguments: list[str], needle: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", *arguments]) == EXIT_USAGE
    captured = capsys.readouterr()
    assert needle in captured.err
    assert "Traceback" not in captured.err and captured.out == ""


def test_near_matches_are_listed_once(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--word", "ぷんぷんぷん", "-o", "-"]) == EXIT_USAGE
    err = capsys.readouterr().err
    assert "ぷんぷん" in err and "ぷんぷん、ぷんぷん" not in err


def test_english_messages() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "actorsh", "--lang", "en", "walk", "--set", "speed=9", "-o", "-"],
        capture_output=True, text=True, check=False,
    )
    assert done.returncode == EXIT_USAGE
    assert "out of range (0.3..2 m/s)" in done.stderr


def test_list_shows_every_parameter(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--list"]) == EXIT_OK
    out = capsys.readouterr().out
    for name in PARAM_NAMES:
        assert name in out
    assert "歩く速さ" in out and "walking speed" in out
    from actorsh.textwidth import display_width

    rows = out.splitlines()[:len(PARAM_NAMES) + 1]  # the header (名前 単位 範囲 既定 意味) lines up with the rows
    meaning_column = {display_width(row[:row.index(row.split()[4])]) for row in rows}
    assert rows[0].split() == ["名前", "単位", "範囲", "既定", "意味"] and len(meaning_column) == 1


def test_unwritable_output_is_an_output_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["walk", "-o", str(blocker / "walk.bvh")]) == 4
    assert "書き込めません" in capsys.readouterr().err


def test_a_bug_is_reported_without_a_traceback(monkeypatch: pytest.MonkeyPatch, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.motion import gait

    def broken(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise ZeroDivisionError("simulated bug")

    monkeypatch.setenv("ACTORSH_HOME", str(tmp_path))
    monkeypatch.setattr(gait, "generate", broken)
    assert main(["walk", "-o", "-"]) == 70
    err = capsys.readouterr().err
    assert "simulated bug" in err and "Traceback" not in err
    (report,) = (tmp_path / "crash").iterdir()
    assert "ZeroDivisionError" in report.read_text()
