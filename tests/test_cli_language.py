"""One language on the command line: argparse's words, every --help, --lang anywhere, OS errors."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import pytest

from actorsh.cli import build_parser, main
from actorsh.i18n import set_language

_JAPANESE = re.compile(r"[\u3040-\u30ff\u4e00-\u9fff]")


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        code = main(argv)
    except SystemExit as exc:  # --help and argparse errors exit through SystemExit
        code = int(exc.code or 0)
    captured = capsys.readouterr()
    set_language("ja")
    return code, captured.out, captured.err


@pytest.mark.parametrize(("argv", "japanese", "english"), [
    (["--bogus"], "知らない引数です: --bogus", "unrecognized arguments: --bogus"),
    (["--seed", "abc"], "--seed: 'abc' は整数ではありません", "--seed: 'abc' is not an integer"),
    (["walk", "--fps", "x"], "--fps: 'x' は数ではありません", "--fps: 'x' is not a number"),
    (["model", "show", "--level", "5"], "--level: 5 は選べません（選べるのは 18, 72）",
     "--level: invalid choice: 5 (choose from 18, 72)"),
    (["validate"], "次の引数が必要です: FILE", "the following arguments are required: FILE"),
    (["walk", "--cycles", "2", "--seconds", "3"], "--seconds: --cycles と一緒には使えません",
     "--seconds: not allowed with argument --cycles"),
])
def test_usage_errors_are_in_one_language(argv: list[str], japanese: str, english: str,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = _run(argv, capsys)
    assert code == 2 and japanese in err and "使い方: actorsh" in err, err
    assert not re.search(r"usage:|invalid|unrecognized|required|argument", err), err  # no argparse English
    code, _, err = _run([*argv, "--lang", "en"], capsys)  # --lang after everything
    assert code == 2 and english in err and "usage: actorsh" in err and not _JAPANESE.search(err), err


def _parsers(parser: argparse.ArgumentParser) -> list[argparse.ArgumentParser]:
    found = [parser]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in dict.fromkeys(action.choices.values()):
                found.extend(_parsers(child))
    return found


def test_every_help_is_japanese_by_default_and_english_with_lang_en() -> None:
    set_language("ja")
    for parser in _parsers(build_parser()):
        text = parser.format_help()
        assert "usage:" not in text and "options:" not in text and "show this" not in text, parser.prog
        for action in parser._actions:
            if action.help and action.help != argparse.SUPPRESS:
                assert _JAPANESE.search(action.help), (parser.prog, action.option_strings, action.help)
    set_language("en")
    try:
        for parser in _parsers(build_parser()):
            assert "使い方" not in parser.format_help()
            for action in parser._actions:
                if action.help and action.help != argparse.SUPPRESS:
                    assert re.search("[A-Za-z]{3}", action.help) and not re.match(r"[^\x00-\x7f]", action.help), (
                        parser.prog, action.help)
    finally:
        set_language("ja")


def test_lang_is_accepted_anywhere(capsys: pytest.CaptureFixture[str]) -> None:
    for argv in (["--lang", "en", "lookup", "こわごわ"], ["lookup", "--lang", "en", "こわごわ"],
                 ["lookup", "こわごわ", "--lang=en"]):
        code, out, _ = _run(argv, capsys)
        assert code == 0 and out.startswith("input: “こわごわ”"), (argv, out)
    code, out, _ = _run(["lookup", "--", "--lang"], capsys)  # after --, it is text
    assert code == 0 and "「--lang」" in out
    code, _, err = _run(["lookup", "--lang", "fr", "こわごわ"], capsys)
    assert code == 2 and "--lang は ja か en です" in err


def test_a_shell_option_with_a_sub_command_is_refused_not_ignored(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(["--seed", "3", "walk", "--list"], capsys)
    assert code == 2 and out == "" and "--seed は対話シェル（サブコマンドなし）のオプション" in err
    code, out, _ = _run(["walk", "--seed", "3", "-o", "-"], capsys)  # its own --seed is fine
    assert code == 0 and out.startswith("HIERARCHY")


def test_os_errors_in_our_words_and_a_missing_script_is_3(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "none.txt"
    code, out, err = _run(["--script", str(missing), "--json"], capsys)
    assert (code, out) == (3, "") and f"スクリプト {missing} を読めません: ファイルやフォルダがありません" in err
    code, _, err = _run(["--lang", "en", "--script", str(tmp_path), "--json"], capsys)
    assert code == 3 and "it is a folder, not a file" in err


@pytest.mark.parametrize("data", [b"\x7fELF\x02\x01\x01\x00\x00\x00>\x00\xff\xfe", "うきうき\n".encode("utf-16"),
                                  "うきうき\n".encode("shift_jis")])
def test_a_script_that_is_not_utf8_text_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                   data: bytes) -> None:
    script = tmp_path / "script"
    script.write_bytes(data)
    out_dir = tmp_path / "out"
    code, out, err = _run(["--script", str(script), "--json", "--out", str(out_dir)], capsys)
    assert (code, out) == (3, "") and "UTF-8 のテキストではありません" in err
    assert not out_dir.exists()  # refused before anything was written


def test_a_utf8_script_with_bom_and_crlf_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "script.txt"
    script.write_bytes("\ufeffうきうき\r\n決定 4\r\n".encode("utf-8"))
    code, out, _ = _run(["--script", str(script), "--json", "--seed", "1", "--out", str(tmp_path / "o")], capsys)
    assert code == 0 and [line.count('"line"') for line in out.splitlines()] == [1, 1]
    assert '"input": "うきうき"' in out
