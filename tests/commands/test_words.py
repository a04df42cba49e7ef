"""``actorsh words``: the words the shell and ``walk --word`` accept, instead of a file a pip user lacks."""

from __future__ import annotations

import json

import pytest

from actorsh.cli import main
from actorsh.nlu.user_lexicon import UserLexicon
from actorsh.textwidth import display_width


def test_words_lists_the_lexicon_and_what_was_taught(capsys: pytest.CaptureFixture[str]) -> None:
    UserLexicon.load().learn("ぬくぬく", "joy")
    assert main(["words"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["見出し語", "読み", "基本感情", "種類", "意味（英語）", "別の書き方"]
    assert "（語彙 220 語）" in lines and "あなたが教えた言葉:" in lines
    assert any(line.split()[:2] == ["ぬくぬく", "喜び"] for line in lines)
    # columns line up in terminal columns: "読み" starts at the same column on every row
    table = lines[:lines.index("（語彙 220 語）")]
    reading_columns = {display_width(line[:line.index(line.split()[1], len(line.split()[0]))]) for line in table}
    assert len(reading_columns) == 1


def test_words_of_one_basic_emotion_in_json(capsys: pytest.CaptureFixture[str]) -> None:
    for spelling in ("fear", "恐怖", "4"):
        assert main(["words", "--basic", spelling, "--json"]) == 0
        body = json.loads(capsys.readouterr().out)
        assert body["basic"] == "fear" and {w["basic"] for w in body["words"]} == {"fear"}
        assert any(w["headword"] == "びくびく" and "ビクビク" in w["spellings"] for w in body["words"])
    assert main(["words", "--basic", "happy-ish"]) == 2
    assert "基本感情ではありません" in capsys.readouterr().err


def test_an_unknown_walk_word_points_to_words(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--word", "ふわふわぴょん", "-o", "-"]) == 2
    err = capsys.readouterr().err
    assert "近い語: ふわふわ" in err and "actorsh words" in err and "lexicon/words.tsv" not in err
