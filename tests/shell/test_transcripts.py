"""Behaviour stories (``tests/transcripts/*.txt``) replayed through the core the REPL uses."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.shell.conftest import make_shell
from tests.shell.transcript import check_holds, parse_transcript

TRANSCRIPTS = sorted((Path(__file__).resolve().parent / "transcripts").glob("*.txt"))


def replay(path: Path, out: Path) -> list[dict]:
    """Run a transcript's inputs; fail with the story, the line and the JSON on a broken check."""
    story = parse_transcript(path)
    shell = make_shell(story.options, out)
    records: list[dict] = []
    try:
        for step in story.steps:
            for _ in range(step.repeat):
                records.append(json.loads(json.dumps(shell.run_line(step.text), ensure_ascii=False)))
            for check in step.checks:
                if not check_holds(check, records[-1], records):
                    pytest.fail(f"{path.name}:{check.source}: `{check.describe()}` does not hold for "
                                f"input {step.text!r}:\n{json.dumps(records[-1], ensure_ascii=False, indent=1)}")
            for check in step.any_checks:
                if not any(check_holds(check, r, records[: i + 1]) for i, r in enumerate(records)):
                    pytest.fail(f"{path.name}:{check.source}: no line so far has `{check.describe()}`")
    finally:
        shell.close()
    return records


def test_there_are_a_dozen_stories() -> None:
    assert len(TRANSCRIPTS) >= 12


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=lambda p: p.stem)
def test_transcript(path: Path, tmp_path: Path) -> None:
    records = replay(path, tmp_path / "out")
    assert [r["line"] for r in records] == list(range(1, len(records) + 1))
    for record in records:  # every presented walk was written
        motion = record["motion"]
        if motion is not None and motion["bvh"] is not None:
            assert Path(motion["bvh"]).exists()


def test_same_seed_same_transcript(tmp_path: Path) -> None:
    path = TRANSCRIPTS[0]
    first = replay(path, tmp_path / "out")
    second = replay(path, tmp_path / "out")  # same folder: numbering continues, so compare ids only
    assert [r["motion"] and r["motion"]["id"] for r in first] == [r["motion"] and r["motion"]["id"] for r in second]
