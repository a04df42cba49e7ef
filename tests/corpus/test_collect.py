"""The terminal collection protocol's pure parts (actorsh.corpus.collect)."""

from __future__ import annotations

from pathlib import Path

import pytest

from actorsh.corpus import collect
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, SPEC_BY_NAME



# --- the terminal protocol: pure parts ---------------------------------------------------


@pytest.mark.parametrize(
    ("answer", "basic"),
    [("1", "joy"), ("２", "sad"), ("怒り", "angry"), ("きょうふ", "fear"), ("Joy", "joy"), (" sad ", "sad"),
     ("anger", "angry"), ("ヨロコビ", "joy"), ("5", None), ("", None), ("うきうき", None)],
)
def test_parse_basic(answer: str, basic: str | None) -> None:
    assert collect.parse_basic(answer) == basic


def test_match_word(lexicon) -> None:  # type: ignore[no-untyped-def]
    assert collect.match_word("うきうき", lexicon).headword == "うきうき"
    assert collect.match_word("ウキウキ", lexicon).headword == "うきうき"
    assert collect.match_word("ｳｷｳｷ", lexicon).headword == "うきうき"
    alias, headword = next(iter(lexicon.aliases.items()))
    assert collect.match_word(alias, lexicon).headword == headword
    assert collect.match_word("なんとなくいい感じ", lexicon) is None


def test_clean_word_and_subject() -> None:
    assert collect.clean_word("  ﾙﾝﾙﾝ  ") == "ルンルン"
    assert collect.clean_word("とても\t嬉しい") == "とても 嬉しい"
    assert collect.clean_word("   ") is None
    assert collect.check_subject("たろう_1") == "たろう_1"
    with pytest.raises(Exception):
        collect.check_subject("a b")


def test_situation_order_is_seeded_and_resumes(lexicon) -> None:  # type: ignore[no-untyped-def]
    order = collect.situation_order("taro", lexicon)
    assert order == collect.situation_order("taro", lexicon)
    assert order != collect.situation_order("hanako", lexicon)
    assert sorted(order) == sorted(s.id for s in lexicon.situations)
    assert collect.next_situation(order, set()) == order[0]
    assert collect.next_situation(order, {order[0]}, [order[1]]) == order[2]
    assert collect.next_situation(order, set(order)) is None


def test_tuning_nudges_within_range(lexicon) -> None:  # type: ignore[no-untyped-def]
    tuning = collect.start_tuning(lexicon.word("うきうき"))
    assert tuning.params["speed"] == lexicon.word("うきうき").params(1.0)["speed"]
    up = collect.apply_action(tuning, "inc")
    assert up.params["speed"] == pytest.approx(tuning.params["speed"] + 1.7 / 20)
    assert collect.apply_action(tuning, "up").name == PARAM_NAMES[-1], "selection wraps"
    top = tuning
    for _ in range(30):
        top = collect.apply_action(top, "inc_big")
    assert top.params["speed"] == SPEC_BY_NAME["speed"].high
    assert collect.apply_action(top, "reset").params == tuning.params
    neutral = collect.start_tuning(None)
    assert neutral.params == {name: DEFAULTS[name] for name in PARAM_NAMES}
    moved = collect.apply_action(collect.apply_action(neutral, "inc"), "down")
    moved = collect.apply_action(moved, "dec")
    assert collect.apply_action(moved, "reset_all").params == neutral.params
    assert "▶ speed" in collect.format_tuning(neutral)


def test_rows_and_ids(tmp_path: Path, lexicon) -> None:  # type: ignore[no-untyped-def]
    corpus = collect.empty_corpus("taro")
    tuning = collect.start_tuning(None)
    first = collect.make_walk(corpus, "taro", "s03", "joy", "いい感じ", tuning, lexicon)
    corpus = collect.add_walk(corpus, first)
    second = collect.make_walk(corpus, "taro", "s04", "joy", "いい感じ", tuning, lexicon)
    assert (first.id, second.id) == ("m0001", "m0002")
    path = tmp_path / "taro.tsv"
    from actorsh.corpus.walks import save_corpus
    save_corpus(collect.add_walk(corpus, second), path)
    loaded = collect.load_or_new(path, "taro", lexicon)
    assert collect.done_situations(loaded, "taro") == {"s03", "s04"}
    assert loaded.walks[0].intensity == {s.id: s for s in lexicon.situations}["s03"].intensity
