"""``actorsh study`` with scripted people: the plan, the log, and Tables 1 and 2 from it."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from actorsh.evaluate.human import order, plan

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)

TRANSCRIPT = Path(__file__).parent / "transcripts" / "study_p2.txt"


def _lines(path: Path) -> str:
    return "\n".join(line for line in path.read_text(encoding="utf-8").splitlines() if not line.startswith("#")) + "\n"


def test_systems_are_counterbalanced_and_situations_not_repeated(inputs: Any) -> None:
    assert order(1) == ("I", "II") and order(2) == ("II", "I")
    targets = plan(3, 7, inputs.lexicon, targets=8)
    assert [t.system for t in targets] == ["I"] * 8 + ["II"] * 8
    assert len({t.situation for t in targets}) == 16 and all(t.kind == "imagined" and t.text for t in targets)
    assert plan(3, 7, inputs.lexicon, targets=8) == targets and plan(4, 7, inputs.lexicon)[0].system == "II"
    clips = [{"id": f"c{i}", "label": "a" if i % 2 else "b"} for i in range(5)]
    shown = plan(1, 7, inputs.lexicon, clips, targets=4)
    assert all(t.kind == "clip" for t in shown) and len({t.clip for t in shown[:5]}) == 5


@pytest.fixture(scope="module")
def study_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from actorsh.cli import main

    folder = tmp_path_factory.mktemp("study")
    script = folder / "script.txt"
    script.write_text(_lines(TRANSCRIPT), encoding="utf-8")
    code = main(["study", "--participant", "2", "--targets", "2", "--comparisons", "2", "--script", str(script),
                 "--out", str(folder / "out")])
    assert code == 0
    return folder / "out" / "study.jsonl"


def test_the_log_holds_every_step(study_log: Path) -> None:
    records = [json.loads(line) for line in study_log.read_text(encoding="utf-8").splitlines()]
    assert records[0]["event"] == "start" and records[0]["kind"] == "actorsh-study" and records[0]["order"] == ["II", "I"]
    searches = [r for r in records if r["event"] == "search"]
    assert [(s["system"], s["target"], s["satisfaction"]) for s in searches] == [
        ("II", 1, 5), ("II", 2, 4), ("I", 1, 2), ("I", 2, 3)]
    assert all(s["seconds"] >= s["seconds_from_first_line"] >= 0 for s in searches)
    comparisons = [r for r in records if r["event"] == "comparison"]
    assert len(comparisons) == 8 and {c["choice"] for c in comparisons} <= {1, 2}
    for c in comparisons:
        assert c["closer"] == ("found" if c["choice"] == c["found_side"] else "other") and c["other"] != c["found"]
    turns = [r for r in records if r["event"] == "turn"]
    assert [t["input"] for t in turns if t["system"] == "II" and t["target"] == 2] == ["とぼとぼ", "決定", "4"]
    assert records[-1] == {**records[-1], "event": "end", "complete": True}


def test_report_gives_tables_1_and_2(study_log: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.cli import main

    records = [json.loads(line) for line in study_log.read_text(encoding="utf-8").splitlines()]
    assert main(["report", str(study_log.parent), "--json"]) == 0
    table = json.loads(capsys.readouterr().out)
    for system in ("I", "II"):
        rows = [r for r in records if r["event"] == "search" and r["system"] == system]
        pairs = [r for r in records if r["event"] == "comparison" and r["system"] == system]
        assert table[system]["searches"] == 2 and table[system]["comparisons"] == 4
        assert table[system]["satisfaction"]["value"] == pytest.approx(sum(r["satisfaction"] for r in rows) / 2)
        assert table[system]["time"]["value"] == pytest.approx(sum(r["seconds"] for r in rows) / 2, abs=1e-3)
        won = sum(p["closer"] == "found" for p in pairs)
        assert table[system]["comparison_percent"]["value"] == pytest.approx(100 * won / 4)
        low, high = table[system]["comparison_percent"]["ci"]
        assert 0 <= low <= high <= 100
    assert table["counts"] == {"participants": 1, "complete_sessions": 1, "orders": {"I,II": 0, "II,I": 1}}
    assert main(["report", str(study_log)]) == 0
    text = capsys.readouterr().out
    assert "表 2" in text and "97.57" in text and "II→I 1" in text


def test_stopping_keeps_what_was_done(tmp_path: Path) -> None:
    from actorsh.cli import main

    script = tmp_path / "s.txt"
    script.write_text("うきうき\n決定 4\n1\n終わり\n", encoding="utf-8")
    assert main(["study", "--participant", "1", "--targets", "2", "--comparisons", "3", "--script", str(script),
                 "--out", str(tmp_path / "o")]) == 0
    records = [json.loads(line) for line in (tmp_path / "o" / "study.jsonl").read_text(encoding="utf-8").splitlines()]
    assert [r["event"] for r in records].count("comparison") == 1
    assert records[-1]["event"] == "end" and records[-1]["complete"] is False


@pytest.mark.parametrize("argv", [
    ["--participant", "0", "--script", "x"],
    ["--participant", "1"],  # nowhere to show the walks
    ["--participant", "1", "--script", "x", "--policy", "nope"],
    ["--participant", "1", "--script", "x", "--target-library", "/nonexistent", "--label-pattern", "x"],
])
def test_usage_errors(argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.cli import main

    script = tmp_path / "x.txt"
    script.write_text("うきうき\n", encoding="utf-8")
    assert main(["study", *(str(script) if a == "x" else a for a in argv)]) == 2
    assert "Traceback" not in capsys.readouterr().err


def test_a_missing_script_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.cli import main

    assert main(["study", "--participant", "1", "--script", str(tmp_path / "none.txt"), "--out", str(tmp_path / "o")]) == 3
    assert "none.txt" in capsys.readouterr().err and not (tmp_path / "o").exists()
