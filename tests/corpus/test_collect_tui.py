"""The terminal collection protocol's loop (actorsh.corpus.collect_tui), driven through a pipe input."""

from __future__ import annotations

from pathlib import Path

import pytest
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from actorsh.corpus import collect, collect_tui
from actorsh.bvh import validate_bvh_file
from actorsh.corpus.walks import load_corpus
from actorsh.i18n import set_language


RIGHT, LEFT, UP, DOWN = "\x1b[C", "\x1b[D", "\x1b[A", "\x1b[B"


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
    order = collect.situation_order("taro", lexicon)
    keys = ("1\r" "ウキウキ\r" + RIGHT + DOWN + "]" + "xyz" + "\r"   # save situation 1, tuned
            "s\r"                                                     # skip situation 2 at the emotion prompt
            "恐怖\r" "なんか怖い\r" + LEFT + "s"                      # skip situation 3 while tuning
            "4\r" "おどおど\r" "\r"                                   # save situation 4 untouched
            "q\r")                                                    # quit at situation 5
    result, messages = _session(tmp_path, keys, lexicon)
    assert result.saved == ["m0001", "m0002"] and result.skipped == [order[1], order[2]]
    corpus = load_corpus(tmp_path / "taro.tsv", free_words=True)
    first, second = corpus.walks
    proto = collect.start_tuning(lexicon.word("うきうき")).params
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
