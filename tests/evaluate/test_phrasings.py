"""The phrasing table: loading, bad files, attributive forms, the first line of a search."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from actorsh.errors import DataError
from actorsh.evaluate.phrasings import LINE_KINDS, attributive, load_phrasings, parse_phrasings, typed_emotion


def test_the_shipped_table_has_every_kind() -> None:
    table = load_phrasings()
    assert set(table.lines) == set(LINE_KINDS)
    assert all(len(v) >= 20 for v in table.lines.values())
    assert len(table.templates) >= 50 and all(t.count("{word}") == 1 for t in table.templates)
    assert all(len(table.situations[b]) >= 10 for b in ("joy", "sad", "angry", "fear"))


@pytest.mark.parametrize("text", [
    "",
    "kind\ttext\n",
    "kind\tstrength\ttext\ncoarse\t-\n",
    "kind\tstrength\ttext\nshout\t-\tおい\n",
    "kind\tstrength\ttext\nemotion\t-\t感じで\n",
    "kind\tstrength\ttext\ncoarse\t-\t全然違う\n",  # other kinds have no lines
])
def test_bad_tables_are_data_errors(text: str) -> None:
    with pytest.raises(DataError):
        parse_phrasings(text, "t.tsv")


@pytest.mark.parametrize("word,kind,expected", [
    ("うきうき", "mimetic", "うきうきした"),
    ("嬉しい", "adjective", "嬉しい"),
    ("上機嫌", "noun", "上機嫌な"),
    ("絶望", "noun", "絶望の"),
    ("不安げ", "noun", "不安げな"),
    ("陽気", "noun", "陽気な"),
    ("肩を落として", "phrase", "肩を落とした"),
    ("喜んで", "verb", "喜んだ"),
    ("地団駄を踏んで", "phrase", "地団駄を踏んだ"),
    ("踊るように", "phrase", "踊るような"),
    ("足取り軽く", "phrase", "足取り軽い"),
    ("笑顔で", "phrase", "笑顔の"),
])
def test_attributive_forms(word: str, kind: str, expected: str) -> None:
    assert attributive(word, kind) == expected


def test_typed_emotion_follows_the_habit(inputs: Any) -> None:
    table = inputs.phrasings
    rng = np.random.default_rng(0)
    only = lambda habit: {habit: 1.0}  # noqa: E731
    assert typed_emotion(inputs.lexicon, table, "とぼとぼ", "sad", only("headword"), rng) == ("とぼとぼ", "headword")
    assert typed_emotion(inputs.lexicon, table, "とぼとぼ", "sad", only("katakana"), rng) == ("トボトボ", "katakana")
    assert typed_emotion(inputs.lexicon, table, "とぼとぼ", "sad", only("basic"), rng) == ("悲しみ", "basic")
    text, habit = typed_emotion(inputs.lexicon, table, "とぼとぼ", "sad", only("template"), rng)
    assert habit == "template" and "とぼとぼした" in text and "{word}" not in text
    text, habit = typed_emotion(inputs.lexicon, table, "とぼとぼ", "sad", only("situation"), rng)
    assert habit == "situation" and text in table.situations["sad"]
    # a habit that does not apply falls back to the headword
    assert typed_emotion(inputs.lexicon, table, "嬉しい", "joy", only("katakana"), rng) == ("嬉しい", "headword")
