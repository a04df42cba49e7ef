"""``actorsh --script``: the JSON contract, determinism, stdin, --pipe, exit codes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from actorsh import cli
from actorsh.errors import DataError

SCRIPT = "うきうき\n全然違う\n惜しい\nてくてく\n1\n嬉しくない\nちょっと違う\n戻して\n決定 4\n\nasdf\n?\n"
FIELDS = ("line", "input", "intent", "feedback", "word", "basic", "match", "motion", "message")


def run(args: list[str], tmp_path: Path, stdin: str = "") -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("ACTORSH")}
    env["ACTORSH_HOME"] = str(tmp_path / "home")
    return subprocess.run([sys.executable, "-m", "actorsh", *args], input=stdin, capture_output=True, text=True,
                          env=env, cwd=tmp_path, timeout=60)


@pytest.mark.slow
def test_script_json_contract_and_determinism(tmp_path: Path) -> None:
    (tmp_path / "s.txt").write_text(SCRIPT, encoding="utf-8")
    first = run(["--script", "s.txt", "--json", "--seed", "7", "--out", "out"], tmp_path)
    assert first.returncode == 0, first.stderr
    assert first.stderr == ""
    records = [json.loads(line) for line in first.stdout.splitlines()]
    assert len(records) == SCRIPT.count("\n")
    assert [r["line"] for r in records] == list(range(1, len(records) + 1))
    assert [r["input"] for r in records] == SCRIPT.split("\n")[:-1]
    for record in records:
        assert set(FIELDS) <= record.keys()
        if record["motion"] is not None:
            assert set(record["motion"]) == {"id", "word", "basic", "cluster18", "cluster72", "bvh"}
            assert (tmp_path / record["motion"]["bvh"]).exists()
    assert records[0]["motion"]["bvh"] == "out/0001.bvh"
    assert records[9]["intent"] == "empty" and records[10]["intent"] == "unknown"
    # the same script and seed into a fresh folder and home: identical JSON
    other = tmp_path / "again"
    other.mkdir()
    (other / "s.txt").write_text(SCRIPT, encoding="utf-8")
    second = run(["--script", "s.txt", "--json", "--seed", "7", "--out", "out"], other)
    assert second.stdout == first.stdout
    log = [json.loads(line) for line in (tmp_path / "out" / "session.jsonl").read_text(encoding="utf-8").splitlines()]
    assert log[0]["event"] == "start" and log[0]["seed"] == 7 and len(log) == 1 + len(records)


def test_stdin_that_is_not_a_terminal_is_a_script(tmp_path: Path) -> None:
    done = run(["--json", "--seed", "1", "--out", "o"], tmp_path, stdin="とぼとぼ\n全然違う\n")
    assert done.returncode == 0, done.stderr
    records = [json.loads(line) for line in done.stdout.splitlines()]
    assert [r["intent"] for r in records] == ["emotion", "feedback"]
    assert records[0]["basic"] == "sad"


def test_script_without_json_speaks_to_people(tmp_path: Path) -> None:
    done = run(["--script", "-", "--seed", "1", "--out", "o"], tmp_path, stdin="とぼとぼ\nasdf\n惜しい\n")
    assert done.returncode == 0
    lines = done.stdout.splitlines()
    walks = [line for line in lines if line.startswith("▶ ")]
    assert [line.split()[1] for line in walks] == ["o/0001.bvh", "o/0002.bvh"]  # the path, relative to the cwd
    assert (tmp_path / "o" / "0002.bvh").is_file()
    # the first walk line is explained once: the folder, then how to read 18:… › 72:… and [最初]
    assert lines[1] == "BVH の書き出し先: o（いちばん新しい歩行は latest.bvh）"
    assert lines[2].startswith("読み方: 18:") and done.stdout.count("読み方") == 1 and "[最初]" in done.stdout
    assert "どんな気持ちで歩きましょうか" in done.stdout  # nonsense (asdf): the general prompt


def test_english_messages(tmp_path: Path) -> None:
    done = run(["--lang", "en", "--json", "--seed", "1", "--out", "o"], tmp_path, stdin="全然違う\n")
    assert "No walk has been shown yet" in json.loads(done.stdout)["message"]


@pytest.mark.slow
def test_pipe_keeps_stdout_for_bvh_only(tmp_path: Path) -> None:
    done = run(["--pipe", "--seed", "1", "--out", "o"], tmp_path, stdin="うきうき\nasdf\n全然違う\n")
    assert done.returncode == 0, done.stderr
    assert "▶ o/0001.bvh" in done.stderr
    documents = [d for d in done.stdout.split("HIERARCHY") if d.strip()]
    assert not done.stdout.strip() or (done.stdout.startswith("HIERARCHY") and len(documents) == 2)


@pytest.mark.parametrize("args, code", [
    (["--json", "--pipe"], 2),
    (["--script", "missing.txt"], 3),  # a missing input file is 3, as everywhere
    (["--policy", "nope"], 2),
    (["--cycles", "0"], 2),
])
def test_usage_errors(tmp_path: Path, args: list[str], code: int) -> None:
    done = run([*args, "--out", "o"], tmp_path)
    assert done.returncode == code
    assert "Traceback" not in done.stderr and done.stderr


def test_output_that_cannot_be_written_exits_4(tmp_path: Path) -> None:
    (tmp_path / "file").write_text("not a folder")
    done = run(["--json", "--out", "file/sub"], tmp_path, stdin="うきうき\n")
    assert done.returncode == 4 and "Traceback" not in done.stderr


def test_output_failing_mid_run_still_answers_every_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.shell import stage
    from actorsh.errors import OutputError

    def refuse(*_args, **_kwargs):  # type: ignore[no-untyped-def]
        raise OutputError("書けません", "cannot write")

    monkeypatch.setattr(stage, "write_text_atomic", refuse)
    script = tmp_path / "s.txt"
    script.write_text("うきうき\n全然違う\n", encoding="utf-8")
    assert cli.main(["--script", str(script), "--json", "--out", str(tmp_path / "o")]) == 4
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(records) == 2 and records[0]["motion"]["bvh"] is None and "書けません" in records[0]["message"]


def test_damaged_data_exits_3(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from actorsh.model import source as model_source
    def damaged():  # type: ignore[no-untyped-def]
        raise DataError("コーパスが壊れています", "the corpus is damaged")

    monkeypatch.setattr(model_source, "shipped_corpus", damaged)
    assert cli.main(["--script", "-", "--out", str(tmp_path / "o")]) == 3


def test_quit_stops_the_script(tmp_path: Path) -> None:
    done = run(["--json", "--out", "o"], tmp_path, stdin="うきうき\n終わり\nとぼとぼ\n")
    assert [json.loads(line)["intent"] for line in done.stdout.splitlines()] == ["emotion", "command"]
