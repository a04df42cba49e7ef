"""Synthesised walks in the real shell: ``actorsh --policy synth|steer|steer-corpus --script - --json``."""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import pytest

SCRIPT = "うきうき\n惜しい\nちょっと違う\n全然違う\n戻して\nもう一回\n喜び\nもっと\n決定 4\n"
MOTION_KEYS = {"id", "word", "basic", "cluster18", "cluster72", "bvh", "synthesised"}


def _run(policy: str, out: Path, capsys: pytest.CaptureFixture[str], seed: int = 1) -> tuple[int, list[dict]]:
    from actorsh.cli import main

    old = sys.stdin
    sys.stdin = io.StringIO(SCRIPT)
    try:
        code = main(["--script", "-", "--json", "--policy", policy, "--out", str(out), "--seed", str(seed)])
    finally:
        sys.stdin = old
    return code, [json.loads(line) for line in capsys.readouterr().out.splitlines()]


@pytest.mark.slow
@pytest.mark.parametrize("policy", ["synth", "steer", "steer-corpus"])
def test_script_gives_json_lines_and_valid_bvh(policy: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.bvh import has_errors, validate_bvh_file

    code, lines = _run(policy, tmp_path, capsys)
    assert code == 0 and len(lines) == SCRIPT.count("\n")
    assert [r["line"] for r in lines] == list(range(1, len(lines) + 1))
    synthesised = [r["motion"] for r in lines if r["motion"] and r["motion"].get("synthesised")]
    assert synthesised, "the policy presented no synthesised walk"
    for motion in synthesised:
        assert set(motion) == MOTION_KEYS
        assert motion["id"][0] == "s" and motion["id"][1:].isdigit() and len(motion["id"]) == 5
        assert motion["basic"] == "joy" and isinstance(motion["word"], str)
        assert isinstance(motion["cluster18"], int) and isinstance(motion["cluster72"], int)
        assert Path(motion["bvh"]).is_file()
    # the first walk is the belief's medoid under the word's prior: a joy walk, for synth possibly
    # another joy word's corpus walk (待ち遠しい on the shipped corpus), for the others the word's own
    assert lines[0]["intent"] == "emotion" and lines[0]["motion"]["basic"] == "joy"
    if policy != "synth":
        assert lines[0]["motion"]["word"] == "うきうき"
    assert lines[4]["intent"] == "undo" and lines[4]["motion"]["id"] == lines[2]["motion"]["id"]
    assert lines[-1]["satisfaction"] == 4
    for path in sorted(tmp_path.glob("[0-9]*.bvh")):
        issues = validate_bvh_file(path)
        assert not has_errors(issues), (path, issues)


def test_same_seed_same_synthesised_walks(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, a = _run("steer", tmp_path / "a", capsys, seed=5)
    _, b = _run("steer", tmp_path / "b", capsys, seed=5)
    assert [r["motion"]["id"] for r in a] == [r["motion"]["id"] for r in b]
    assert (tmp_path / "a" / "0003.bvh").read_text() == (tmp_path / "b" / "0003.bvh").read_text()


@pytest.mark.slow
def test_toolbar_describes_a_synthesised_walk(tmp_path: Path) -> None:
    from actorsh.shell.repl import shell_info
    from actorsh.shell.render import toolbar_text
    from tests.shell.conftest import make_shell

    shell = make_shell("--policy synth --seed 2", tmp_path)
    try:
        shell.run_line("とぼとぼ")
        info = shell_info(shell)
        assert info is not None and info["synthesised"] and info["id"] == "s0001" and info["basic"] == "sad"
        assert "s0001" in toolbar_text(info, 2)
    finally:
        shell.close()


def test_motion_info_without_a_describing_policy_never_fails() -> None:
    from actorsh.model import default_model
    from actorsh.model.source import shipped_corpus
    from actorsh.shell.search import SearchSpace
    from actorsh.shell.session import motion_info

    space = SearchSpace.from_corpus(default_model(True), shipped_corpus())
    info = motion_info(space, space.n_walks + 2)
    assert info["id"] == "s0003" and info["synthesised"] is True
    assert "synthesised" not in motion_info(space, 0)


def test_adjusting_a_synthesised_walk(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """「もっとゆっくり」 on a steer walk (synthesised): a walk of its own (s5001 …), the same labels, a slower speed."""
    from actorsh.cli import main

    old = sys.stdin
    sys.stdin = io.StringIO("うきうき\nもっとゆっくり\n惜しい\n")
    try:
        code = main(["--script", "-", "--json", "--policy", "steer", "--out", str(tmp_path), "--seed", "2"])
    finally:
        sys.stdin = old
    first, slower, nearby = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert code == 0 and slower["intent"] == "adjust" and slower["adjust"]["speed"] < 0
    assert slower["motion"]["id"] == "s5001" and slower["motion"]["synthesised"] is True
    assert slower["motion"]["basic"] == first["motion"]["basic"] and slower["motion"]["word"] == first["motion"]["word"]
    assert nearby["motion"]["id"] not in (first["motion"]["id"], slower["motion"]["id"])
