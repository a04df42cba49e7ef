"""The whole study: design, determinism, summary, tables, curves and the command."""

from __future__ import annotations

import json
import xml.dom.minidom
from pathlib import Path
from typing import Any

import pytest

from actorsh.evaluate.run import Design, run_study, systems_for
from actorsh.evaluate.summary import summarise
from actorsh.evaluate.svg import curves_svg
from actorsh.evaluate.tables import format_tables

SMALL = Design(people_kinds=("first-sight", "strict"), target_kinds=("fresh", "changed"), n_people=2, n_targets=2,
               base_seed=11, max_turns=6)


@pytest.fixture(scope="module")
def small(inputs: Any) -> Any:
    return run_study(inputs, systems_for(["belief"]), SMALL)


@pytest.mark.slow
def test_every_system_meets_the_same_people_and_targets(small: Any) -> None:
    for pk, tk in SMALL.cells:
        orders = [[(o.person, o.target) for o in small.outcomes[(s.name, pk, tk)]] for s in small.systems]
        assert all(order == orders[0] for order in orders) and len(orders[0]) == 4
        d_stars = [[o.d_star for o in small.outcomes[(s.name, pk, tk)]] for s in small.systems]
        assert all(d == d_stars[0] for d in d_stars)


@pytest.mark.slow
def test_same_seed_same_numbers(inputs: Any, small: Any) -> None:
    again = run_study(inputs, systems_for(["belief"]), SMALL)
    a, b = summarise(small, 100), summarise(again, 100)
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)
    other = summarise(run_study(inputs, systems_for([]), Design(**{**SMALL.__dict__, "base_seed": 12})), 100)
    assert other["cells"]["strict/fresh"]["I"] != a["cells"]["strict/fresh"]["I"]


@pytest.mark.slow
def test_summary_holds_tables_measures_and_criteria(small: Any) -> None:
    summary = summarise(small, 200)
    assert set(summary["cells"]) == {"first-sight/fresh", "first-sight/changed", "strict/fresh", "strict/changed"}
    stats = summary["cells"]["strict/changed"]["II+belief"]
    for key in ("seconds_mean", "satisfaction_mean", "turns_median", "gave_up_percent", "comparison_percent",
                "area", "criterion_rmst", "criterion_reached_percent", "understood_percent"):
        low, high = stats[key]["ci"]
        assert low is None or low <= stats[key]["value"] <= high, key
    for key in ("gave_up_percent", "comparison_percent", "criterion_reached_percent"):
        assert 0.0 <= stats[key]["ci"][0] and stats[key]["ci"][1] <= 100.0
    assert len(stats["curve"]) == SMALL.max_turns and len(stats["survival"]) == SMALL.max_turns + 1
    assert all(a >= b for a, b in zip(stats["curve"], stats["curve"][1:]))  # best-so-far never rises
    vs = stats["vs_paper"]
    assert {"gap_share", "criterion_rmst_ratio", "comparison_points", "seconds"} <= set(vs)
    crit = summary["criteria"]["II+belief"]
    assert set(crit["cells"]) == {"first-sight/changed", "strict/changed"}  # fresh targets are not judged
    assert set(summary["coverage"]) == {"fresh", "changed"}
    assert {"emotion", "accept"} <= set(summary["understood"])


@pytest.mark.slow
def test_worker_processes_give_the_same_numbers(inputs: Any) -> None:
    tiny = Design(people_kinds=("drifting",), target_kinds=("changed",), n_people=2, n_targets=1, base_seed=5,
                  max_turns=4)
    one = run_study(inputs, systems_for(["steer"]), tiny, workers=1)
    two = run_study(inputs, systems_for(["steer"]), tiny, workers=2)
    assert one.outcomes == two.outcomes


@pytest.mark.slow
def test_tables_and_curves(small: Any) -> None:
    summary = summarise(small, 100)
    text = format_tables(summary)
    assert "39.61" in text and "表 2" in text and "strict/changed" in text and "II+belief" in text
    english = format_tables(summary, english=True)
    assert "Table 1" in english and "Criteria" in english
    for which in ("anytime", "criterion"):
        svg = curves_svg(summary, which)
        doc = xml.dom.minidom.parseString(svg)
        lines = doc.getElementsByTagName("polyline")
        assert len(lines) >= len(summary["cells"]) * len(small.systems)


def test_cli_json_and_svg(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.cli import main

    code = main(["eval", "--json", "--users", "2", "--targets", "1", "--people-kinds", "first-sight",
                 "--target-kinds", "fresh", "--replicates", "50", "--svg", str(tmp_path / "svg"), "--workers", "1"])
    out, err = capsys.readouterr()
    assert code == 0 and err == ""  # no progress bar without a terminal, nothing but JSON on stdout
    body = json.loads(out)
    assert set(body["cells"]) == {"first-sight/fresh"} and set(body["cells"]["first-sight/fresh"]) == {"I", "II"}
    assert body["settings"]["people_kinds"] == ["first-sight"] and body["paper"]["II"]["comparison_percent"] == 97.57
    assert (tmp_path / "svg" / "anytime.svg").is_file() and (tmp_path / "svg" / "criterion.svg").is_file()


@pytest.mark.parametrize("argv", [
    ["--policy", "nope"],
    ["--people-kinds", "sleepy"],
    ["--target-kinds", "mocap"],
    ["--users", "0"],
    ["--target-library", "/nonexistent", "--label-pattern", "x", "--target-kinds", "fresh"],
])
def test_cli_usage_errors(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.cli import main

    assert main(["eval", *argv]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.strip()


def test_progress_bar_only_on_a_terminal(monkeypatch: pytest.MonkeyPatch) -> None:
    import io

    from actorsh.evaluate import progress

    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    assert not progress.wanted(io.StringIO()) and progress.wanted(Tty())
    fake = Tty()
    monkeypatch.setattr("sys.stderr", fake)
    with progress.progress_bar(3, "evaluating", True) as advance:
        for _ in range(3):
            advance(1)
    assert "evaluating" in fake.getvalue()
    with progress.progress_bar(3, "quiet", False) as advance:
        advance(1)
    assert "quiet" not in fake.getvalue()
