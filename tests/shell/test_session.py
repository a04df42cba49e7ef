"""Session behaviour the transcripts do not pin: learning, turns, negation steering (issues 15, 18)."""

from __future__ import annotations

import json
from pathlib import Path

from actorsh.shell.log import read_log
from tests.shell.conftest import make_shell


def _run(options: str, lines: list[str], out: Path) -> tuple[list[dict], object]:
    shell = make_shell(options, out)
    try:
        return [shell.run_line(line) for line in lines], shell.session
    finally:
        shell.close()


def test_a_script_keeps_what_it_learns_to_itself(tmp_path: Path, home: Path) -> None:
    records, _ = _run("--seed 1", ["てくてく", "1", "てくてく歩いて"], tmp_path / "out")
    assert records[1]["learned"] == "てくてく" and records[2]["match"] == "learned"  # for this run
    assert not (home / "learned_words.json").exists()  # the person's lexicon untouched


def test_learn_saves_it(tmp_path: Path, home: Path) -> None:
    _run("--seed 1 --learn", ["てくてく", "1"], tmp_path / "out")
    saved = json.loads((home / "learned_words.json").read_text(encoding="utf-8"))
    assert saved["words"]["てくてく"]["basic"] == "joy"


def test_an_empty_line_is_answered_but_no_turn(tmp_path: Path) -> None:
    records, session = _run("--seed 1", ["てくてく", "", "", "うきうき"], tmp_path / "out")
    assert [r["line"] for r in records] == [1, 2, 3, 4]  # one JSON object per input line
    assert [r["intent"] for r in records] == ["unknown", "empty", "empty", "emotion"]
    assert "取り消しました" in records[1]["message"] and records[2]["message"] == ""
    assert session.turns == 2  # type: ignore[attr-defined]
    turns = [r for r in read_log(tmp_path / "out" / "session.jsonl") if r["event"] == "turn"]
    assert [t["counted"] for t in turns] == [True, False, False, True]


def test_a_feedback_line_leaves_no_question_about_a_leftover_word(tmp_path: Path, home: Path) -> None:
    records, session = _run("--seed 2 --learn", ["うきうき", "全然違う、てくてく", "2"], tmp_path / "out")
    assert records[1]["intent"] == "feedback" and "choices" not in records[1]
    assert records[2]["intent"] == "unknown" and "learned" not in records[2]  # 「2」 teaches nothing
    assert not (home / "learned_words.json").exists()


def test_negation_keeps_or_leaves_the_walk_by_its_feeling(tmp_path: Path) -> None:
    records, _ = _run("--seed 3", ["うきうき", "イライラはなしで", "はしゃがないで"], tmp_path / "out")
    kept, left = records[1], records[2]
    assert kept["motion"]["id"] == records[0]["motion"]["id"] and kept["negated"] == ["angry"]
    assert left["negated"] == ["joy"] and left["basic"] != "joy" and left["motion"]["basic"] != "joy"


def test_an_answer_can_be_a_new_instruction(tmp_path: Path) -> None:
    records, _ = _run("--seed 3", ["てくてく", "全然違う"], tmp_path / "out")
    assert records[1]["intent"] == "feedback" and records[1]["motion"] is None  # read as itself, not as an answer
