"""The collection protocol: virtual subjects (actorsh.collect) and the terminal protocol
for real people (actorsh.collect_tui), the latter driven through a pipe input."""

from __future__ import annotations

from collections import Counter
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from actorsh import collect, collect_tui
from actorsh.bvh import validate_bvh_file
from actorsh.collect import (
    CONFUSION,
    DROPPED,
    Collection,
    PhysicalCheck,
    Trial,
    choose_basic,
    choose_drops,
    choose_word,
    dial,
    physical_check,
    run_protocol,
)
from actorsh.corpus import load_corpus
from actorsh.i18n import set_language
from actorsh.motion import gait
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, SPEC_BY_NAME
from actorsh.motion.quality import Quality
from actorsh.vocab import BASIC_EMOTIONS, load_lexicon

RIGHT, LEFT, UP, DOWN = "\x1b[C", "\x1b[D", "\x1b[A", "\x1b[B"


@pytest.fixture(scope="module")
def collection() -> Collection:
    return run_protocol(0)


@pytest.fixture(scope="module")
def lexicon():  # type: ignore[no-untyped-def]
    return load_lexicon()


# --- the virtual subjects ----------------------------------------------------------------


def test_subjects(collection: Collection, lexicon) -> None:  # type: ignore[no-untyped-def]
    subjects = collection.subjects
    assert [s.name for s in subjects] == [f"s{i}" for i in range(1, 9)]
    owners = Counter(w for s in subjects for words in s.vocabulary.values() for w in words)
    assert set(owners) == {w.headword for w in lexicon.words}
    assert min(owners.values()) >= 2, "every word belongs to at least two vocabularies"
    for subject in subjects:
        size = sum(len(words) for words in subject.vocabulary.values())
        assert 40 <= size < 200, "a subset, not everything"
        for basic, words in subject.vocabulary.items():
            assert words and all(lexicon.word(w).basic == basic for w in words)
        assert np.abs(subject.bias).max() < 0.25
        assert sorted(subject.order) == sorted(s.id for s in lexicon.situations)
        weights = np.array(sorted(subject.weights.values(), reverse=True))
        assert weights[:5].sum() > 5 * np.median(weights), "a few favourites"


def test_confusion_rows_are_distributions_mostly_on_the_diagonal() -> None:
    for intended, row in CONFUSION.items():
        assert set(row) == set(BASIC_EMOTIONS)
        assert sum(row.values()) == pytest.approx(1.0)
        assert row[intended] >= 0.8
    rng = np.random.default_rng(5)
    picks = Counter(choose_basic("sad", rng) for _ in range(4000))
    for basic in BASIC_EMOTIONS:
        assert picks[basic] / 4000 == pytest.approx(CONFUSION["sad"][basic], abs=0.02)


def test_trials(collection: Collection) -> None:
    trials = collection.trials
    assert len(trials) == 480
    assert Counter(t.subject for t in trials) == {f"s{i}": 60 for i in range(1, 9)}
    agreement = np.mean([t.basic == t.intended for t in trials])
    assert 0.8 < agreement < 0.95
    for trial in trials:
        for name in PARAM_NAMES:
            spec = SPEC_BY_NAME[name]
            assert spec.low <= trial.params[name] <= spec.high
            assert trial.params[name] == round(trial.params[name], 4)
    misdials = Counter(t.misdial for t in trials if t.misdial)
    assert set(misdials) == {"reversed", "slip"} and 15 <= sum(misdials.values()) <= 45


def test_exactly_30_dropped_with_reasons(collection: Collection) -> None:
    assert len(collection.dropped) == DROPPED
    assert set(collection.dropped.values()) <= {"physical", "inconsistent"}
    for index, reason in collection.dropped.items():
        if reason == "physical":
            assert not collection.trials[index].check.ok
    assert all(t.index in collection.dropped for t in collection.trials if not t.check.ok)
    # the inconsistent drops are the highest scores among the non-protected walks
    dropped_scores = [collection.scores[i] for i, r in collection.dropped.items() if r == "inconsistent"]
    kept_scores = [collection.scores[t.index] for t in collection.trials if t.index not in collection.dropped]
    assert np.median(dropped_scores) > np.percentile(kept_scores, 95)


def test_drop_rule_catches_most_misdials(collection: Collection) -> None:
    misdials = {t.index for t in collection.trials if t.misdial}
    caught = len(misdials & set(collection.dropped))
    assert caught >= 0.5 * len(misdials)
    assert caught >= 0.5 * DROPPED, "most drops are real failures"


def test_drop_rule_keeps_every_word(collection: Collection) -> None:
    kept = {t.word for t in collection.trials if t.index not in collection.dropped}
    assert len(kept) == 220


def _fake_trial(index: int, word: str, ok: bool = True) -> Trial:
    quality = Quality(0.0 if ok else 0.5, 0.0, 0.0, "Hips.X")
    return Trial(index, "s1", "s01", "joy", "joy", word, 0.5, 0, dict(DEFAULTS), None, PhysicalCheck(quality, 5.0))


def test_choose_drops_physical_first_then_scores_protecting_words() -> None:
    trials = [_fake_trial(0, "a", ok=False), _fake_trial(1, "a"), _fake_trial(2, "b"),
              _fake_trial(3, "b"), _fake_trial(4, "c"), _fake_trial(5, "c")]
    scores = np.array([np.nan, 9.0, 8.0, 1.0, 7.0, 2.0])
    dropped = choose_drops(trials, scores, n_drop=3)
    # trial 1 has the top score but is word a's last walk after the physical drop
    assert dropped == {0: "physical", 2: "inconsistent", 4: "inconsistent"}
    many_failures = [_fake_trial(i, "w", ok=False) for i in range(4)] + [_fake_trial(4, "w")]
    assert set(choose_drops(many_failures, np.zeros(5), n_drop=2)) == {0, 1, 2, 3}


def test_choose_word_covers_new_words_first(collection: Collection) -> None:
    subject = collection.subjects[0]
    words = subject.vocabulary["joy"]
    rng = np.random.default_rng(0)
    covered = {w: 1 for w in words[1:]}
    assert {choose_word(subject, "joy", covered, rng) for _ in range(20)} == {words[0]}
    everything = {w: 1 for w in words}
    picks = Counter(choose_word(subject, "joy", everything, rng) for _ in range(2000))
    favourite = max(words, key=lambda w: subject.weights[w])
    assert picks.most_common(1)[0][0] == favourite


def test_dial_adds_bias_and_noise_and_misdials(collection: Collection, lexicon) -> None:  # type: ignore[no-untyped-def]
    subject = replace(collection.subjects[0], misdial_rate=0.0, noise=0.0)
    target = lexicon.word("とぼとぼ").params(0.8)
    params, misdial = dial(subject, target, np.random.default_rng(1))
    assert misdial is None
    expected = collect.from_unit(collect.to_unit(target) + subject.bias)
    assert params == expected
    always = replace(subject, misdial_rate=1.0)
    kinds = {dial(always, target, np.random.default_rng(seed))[1] for seed in range(20)}
    assert kinds == {"reversed", "slip"}
    reversed_params = next(p for p, k in (dial(always, target, np.random.default_rng(s)) for s in range(20))
                           if k == "reversed")
    assert reversed_params["speed"] > DEFAULTS["speed"] > target["speed"], "speed turned the wrong way"


def test_physical_check() -> None:
    neutral = physical_check(gait.generate({}, cycles=2, fps=30))
    assert neutral.ok and neutral.hand_clearance_cm > 5
    clipping = physical_check(gait.generate(
        {"arm_out": 2, "shoulder_raise": -10, "step_width": 25, "arm_swing": 2.5, "elbow_flexion": 10},
        cycles=2, fps=30))
    assert clipping.reasons == ("self_intersection",)
    skating = PhysicalCheck(Quality(0.05, 1.0, 2.0, "LeftLeg.X"), 1.0)
    assert skating.reasons == ("skating", "penetration", "joint_limit")


def test_other_seeds_also_give_450_walks_and_220_words() -> None:
    corpus = run_protocol(7).corpus
    assert len(corpus) == 450 and len({w.word for w in corpus.walks}) == 220


# --- the terminal protocol: pure parts ---------------------------------------------------


@pytest.mark.parametrize(
    ("answer", "basic"),
    [("1", "joy"), ("２", "sad"), ("怒り", "angry"), ("きょうふ", "fear"), ("Joy", "joy"), (" sad ", "sad"),
     ("anger", "angry"), ("ヨロコビ", "joy"), ("5", None), ("", None), ("うきうき", None)],
)
def test_parse_basic(answer: str, basic: str | None) -> None:
    assert collect_tui.parse_basic(answer) == basic


def test_match_word(lexicon) -> None:  # type: ignore[no-untyped-def]
    assert collect_tui.match_word("うきうき", lexicon).headword == "うきうき"
    assert collect_tui.match_word("ウキウキ", lexicon).headword == "うきうき"
    assert collect_tui.match_word("ｳｷｳｷ", lexicon).headword == "うきうき"
    alias, headword = next(iter(lexicon.aliases.items()))
    assert collect_tui.match_word(alias, lexicon).headword == headword
    assert collect_tui.match_word("なんとなくいい感じ", lexicon) is None


def test_clean_word_and_subject() -> None:
    assert collect_tui.clean_word("  ﾙﾝﾙﾝ  ") == "ルンルン"
    assert collect_tui.clean_word("とても\t嬉しい") == "とても 嬉しい"
    assert collect_tui.clean_word("   ") is None
    assert collect_tui.check_subject("たろう_1") == "たろう_1"
    with pytest.raises(Exception):
        collect_tui.check_subject("a b")


def test_situation_order_is_seeded_and_resumes(lexicon) -> None:  # type: ignore[no-untyped-def]
    order = collect_tui.situation_order("taro", lexicon)
    assert order == collect_tui.situation_order("taro", lexicon)
    assert order != collect_tui.situation_order("hanako", lexicon)
    assert sorted(order) == sorted(s.id for s in lexicon.situations)
    assert collect_tui.next_situation(order, set()) == order[0]
    assert collect_tui.next_situation(order, {order[0]}, [order[1]]) == order[2]
    assert collect_tui.next_situation(order, set(order)) is None


def test_tuning_nudges_within_range(lexicon) -> None:  # type: ignore[no-untyped-def]
    tuning = collect_tui.start_tuning(lexicon.word("うきうき"))
    assert tuning.params["speed"] == lexicon.word("うきうき").params(1.0)["speed"]
    up = collect_tui.apply_action(tuning, "inc")
    assert up.params["speed"] == pytest.approx(tuning.params["speed"] + 1.7 / 20)
    assert collect_tui.apply_action(tuning, "up").name == PARAM_NAMES[-1], "selection wraps"
    top = tuning
    for _ in range(30):
        top = collect_tui.apply_action(top, "inc_big")
    assert top.params["speed"] == SPEC_BY_NAME["speed"].high
    assert collect_tui.apply_action(top, "reset").params == tuning.params
    neutral = collect_tui.start_tuning(None)
    assert neutral.params == {name: DEFAULTS[name] for name in PARAM_NAMES}
    moved = collect_tui.apply_action(collect_tui.apply_action(neutral, "inc"), "down")
    moved = collect_tui.apply_action(moved, "dec")
    assert collect_tui.apply_action(moved, "reset_all").params == neutral.params
    assert "▶ speed" in collect_tui.format_tuning(neutral)


def test_rows_and_ids(tmp_path: Path, lexicon) -> None:  # type: ignore[no-untyped-def]
    corpus = collect_tui.empty_corpus("taro")
    tuning = collect_tui.start_tuning(None)
    first = collect_tui.make_walk(corpus, "taro", "s03", "joy", "いい感じ", tuning, lexicon)
    corpus = collect_tui.add_walk(corpus, first)
    second = collect_tui.make_walk(corpus, "taro", "s04", "joy", "いい感じ", tuning, lexicon)
    assert (first.id, second.id) == ("m0001", "m0002")
    path = tmp_path / "taro.tsv"
    from actorsh.corpus import save_corpus
    save_corpus(collect_tui.add_walk(corpus, second), path)
    loaded = collect_tui.load_or_new(path, "taro", lexicon)
    assert collect_tui.done_situations(loaded, "taro") == {"s03", "s04"}
    assert loaded.walks[0].intensity == {s.id: s for s in lexicon.situations}["s03"].intensity


# --- the terminal protocol: the real loop through a pipe ---------------------------------


def _session(tmp_path: Path, keys: str, lexicon, lang: str = "ja"):  # type: ignore[no-untyped-def]
    messages: list[str] = []
    set_language(lang)
    try:
        with create_pipe_input() as pipe:
            pipe.send_text(keys)
            result = collect_tui.run_session("taro", tmp_path / "taro.tsv", tmp_path / "latest.bvh", lexicon,
                                             input=pipe, output=DummyOutput(), echo=messages.append)
    finally:
        set_language("ja")
    return result, messages


def test_loop_saves_skips_quits_and_resumes(tmp_path: Path, lexicon) -> None:  # type: ignore[no-untyped-def]
    order = collect_tui.situation_order("taro", lexicon)
    keys = ("1\r" "ウキウキ\r" + RIGHT + DOWN + "]" + "xyz" + "\r"   # save situation 1, tuned
            "s\r"                                                     # skip situation 2 at the emotion prompt
            "恐怖\r" "なんか怖い\r" + LEFT + "s"                      # skip situation 3 while tuning
            "4\r" "おどおど\r" "\r"                                   # save situation 4 untouched
            "q\r")                                                    # quit at situation 5
    result, messages = _session(tmp_path, keys, lexicon)
    assert result.saved == ["m0001", "m0002"] and result.skipped == [order[1], order[2]]
    corpus = load_corpus(tmp_path / "taro.tsv", free_words=True)
    first, second = corpus.walks
    proto = collect_tui.start_tuning(lexicon.word("うきうき")).params
    assert (first.situation, first.basic, first.word) == (order[0], "joy", "うきうき")
    assert first.params["speed"] == pytest.approx(proto["speed"] + 1.7 / 20)
    assert first.params["walk_ratio"] == pytest.approx(proto["walk_ratio"] + 0.38 / 5)
    assert (second.situation, second.basic, second.word) == (order[3], "fear", "おどおど")
    assert any("ウキウキ" in m and "うきうき" in m for m in messages), "the word is shown back"
    assert any("なんか怖い" in m and "語彙にない" in m for m in messages)
    assert [i for i in validate_bvh_file(tmp_path / "latest.bvh") if i.severity == "error"] == []
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]

    # rerun: resumes with the first situation neither saved nor skipped in this run → order[1]
    result, messages = _session(tmp_path, "2\rしょんぼり\r\x04", lexicon, lang="en")
    assert result.saved == []
    assert any(order[1] in m for m in messages if m.startswith("[3/60]"))
    assert any("quitting" in m for m in messages)
    assert len(load_corpus(tmp_path / "taro.tsv", free_words=True)) == 2, "quitting mid-tuning saves nothing"


def test_ctrl_c_and_ctrl_d_at_prompts_quit_cleanly(tmp_path: Path, lexicon) -> None:  # type: ignore[no-untyped-def]
    result, messages = _session(tmp_path, "\x03", lexicon)
    assert result.saved == [] and "終了します" in messages[-1]
    result, messages = _session(tmp_path, "1\r\x04", lexicon)
    assert result.saved == [] and "終了します" in messages[-1]
    assert not (tmp_path / "taro.tsv").exists()


def test_bad_answers_are_asked_again(tmp_path: Path, lexicon) -> None:  # type: ignore[no-untyped-def]
    result, messages = _session(tmp_path, "7\r1\r\r" "るんるん\r\r" "q\r", lexicon, lang="en")
    assert result.saved == ["m0001"]
    assert any("answer 1–4" in m for m in messages)
    assert any("type an emotion word" in m for m in messages)


def test_collect_command_needs_a_terminal(capsys) -> None:  # type: ignore[no-untyped-def]
    from actorsh.cli import main
    assert main(["--lang", "en", "collect", "--subject", "taro"]) == 2
    assert "terminal" in capsys.readouterr().err
