"""``actorsh lookup``: plain text and one JSON object."""

from __future__ import annotations

import json

import pytest

from actorsh.cli import main


def test_lookup_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["lookup", "全然違う、もっと怒って", "--json"]) == 0
    out = capsys.readouterr().out
    body = json.loads(out)
    assert out.count("\n") == 1
    assert (body["intent"], body["feedback"], body["basic"], body["intensity"]) == ("feedback", "coarse", "angry", 1.3)
    assert [s["step"] for s in body["steps"]][:3] == ["normalize", "tokens", "phrases"]


def test_lookup_text(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["lookup", "うれしそうに歩いて"]) == 0
    out = capsys.readouterr().out
    for needle in ("正規化", "形態素", "嬉しい", "一致", "結果: intent=emotion", "basic=joy"):
        assert needle in out


def test_lookup_english_and_question(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--lang", "en", "lookup", "てくてく"]) == 0
    out = capsys.readouterr().out
    assert "question: I don't know" in out


def test_lookup_reports_damaged_user_lexicon(capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.nlu.user_lexicon import default_path

    default_path().parent.mkdir(parents=True)
    default_path().write_text("{", "utf-8")
    assert main(["lookup", "うきうき", "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["basic"] == "joy"
    assert "learned_words.json" in captured.err
    assert default_path().read_text("utf-8") == "{"
