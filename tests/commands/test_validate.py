"""``actorsh validate`` through the real CLI entry point."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import pytest

from actorsh.cli import main
from actorsh.i18n import set_language

CHAIN = (Path(__file__).resolve().parents[1] / "fixtures" / "chain.bvh").read_text(encoding="utf-8")


@pytest.fixture(autouse=True)
def japanese() -> Iterator[None]:
    """The language is process-wide: start and end every test in the default (ja)."""
    set_language("ja")
    yield
    set_language("ja")


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_bytes(text.encode("utf-8"))
    return path


def test_clean_file_exits_0(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "ok.bvh", CHAIN)
    assert main(["validate", str(path)]) == 0
    out = capsys.readouterr().out
    assert out.strip() == "1 ファイル: エラー 0 件、警告 0 件"


def test_errors_exit_1_with_file_line_messages_in_japanese(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "brace.bvh", CHAIN.replace("\tJOINT Spine\n\t{\n", "\tJOINT Spine {\n"))
    assert main(["validate", str(path)]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"{path}:6: error: 「{{」は次の行に単独で")
    assert lines[0].endswith("[brace-same-line]")
    assert lines[-1] == "1 ファイル: エラー 1 件、警告 0 件"


def test_english_with_global_lang_option(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "crlf.bvh", CHAIN.replace("\n", "\r\n"))
    assert main(["--lang", "en", "validate", str(path)]) == 1
    out = capsys.readouterr().out
    assert f"{path}:1: error: CRLF line endings" in out
    assert out.splitlines()[-1] == "1 file: 1 error, 0 warnings"


def test_warnings_only_exit_0(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "short.bvh", CHAIN.replace("OFFSET 5.000000", "OFFSET 5.0"))
    assert main(["--lang", "en", "validate", str(path)]) == 0
    out = capsys.readouterr().out
    assert ": warning: " in out and out.splitlines()[-1] == "1 file: 0 errors, 1 warning"
    assert main(["--lang", "en", "validate", "--no-warnings", str(path)]) == 0
    assert capsys.readouterr().out.splitlines() == ["1 file: 0 errors, 1 warning"]


def test_missing_file_exits_3_but_the_others_are_checked(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = write(tmp_path, "bad.bvh", CHAIN.replace("Frames: 3", "Frames: 4"))
    good = write(tmp_path, "good.bvh", CHAIN)
    missing = tmp_path / "missing.bvh"
    assert main(["--lang", "en", "validate", str(missing), str(bad), str(good)]) == 3
    captured = capsys.readouterr()
    assert f"{missing}: error: cannot read" in captured.err
    assert f"{bad}:{CHAIN.split(chr(10)).index('Frames: 3') + 1}: error: 'Frames: 4' but 3 frame lines" in captured.out
    assert captured.out.splitlines()[-1] == "3 files: 1 error, 0 warnings, 1 unreadable"


def test_several_files_sum_up(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    paths = [write(tmp_path, f"{n}.bvh", CHAIN) for n in range(3)]
    paths.append(write(tmp_path, "nan.bvh", CHAIN.replace("2.500000", "nan")))
    assert main(["validate", *map(str, paths)]) == 1
    out = capsys.readouterr().out
    assert "nan.bvh:" in out and "0.bvh:" not in out
    assert out.splitlines()[-1] == "4 ファイル: エラー 1 件、警告 0 件"


def test_rotation_order_option(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "zyx.bvh", CHAIN.replace("Zrotation Xrotation Yrotation", "Zrotation Yrotation Xrotation"))
    assert main(["validate", str(path)]) == 1
    assert main(["validate", "--rotation-order", "ZYX", str(path)]) == 0
    capsys.readouterr()


def test_no_files_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(["validate"])
    assert info.value.code == 2
    capsys.readouterr()


def test_a_binary_file_is_one_plain_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "ls.bvh"
    path.write_bytes(b"\x7fELF\x02\x01\x01" + b"\x00" * 2399 + bytes(range(256)) * 8)
    assert main(["validate", str(path)]) == 1
    out = capsys.readouterr().out
    assert out.splitlines()[0] == f"{path}:1: error: NUL バイトがあります。BVH（テキスト）ではなく、バイナリか UTF-16 のファイルです [binary]"
    assert "\x00" not in out and len(out.splitlines()) == 2


@pytest.mark.parametrize("bad", ["\x01\x02\x1b[31m", "\t" * 3000, "x" * 5000])
def test_text_quoted_from_the_file_is_escaped_and_cut(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                      bad: str) -> None:
    """Control characters never reach the terminal raw; a quoted line is cut to 60 characters."""
    path = write(tmp_path, "odd.bvh", CHAIN.replace("\tJOINT Spine\n", f"\tJOINT Spine\nfoo {bad} bar\n", 1)
                 .replace("ROOT Hips", f"ROOT Hi{bad}ps", 1))
    assert main(["validate", str(path)]) == 1
    out = capsys.readouterr().out
    assert not any(ord(c) < 0x20 and c != "\n" for c in out), repr(out[:300])
    assert max(len(line) for line in out.splitlines()) < 250
    if not bad.startswith("\t"):  # tabs separate tokens; the others are quoted, escaped or cut
        assert ("…(+" in out) if bad.startswith("x") else ("\\x01\\x02\\x1b[31m" in out)


def test_a_missing_file_exits_3_in_plain_japanese(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", str(tmp_path / "none.bvh")]) == 3
    assert f"{tmp_path / 'none.bvh'} を読めません: ファイルやフォルダがありません" in capsys.readouterr().err
