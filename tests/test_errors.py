"""OS errors in our own words, whatever language the OS speaks."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest

from actorsh.errors import DataError, os_reason, read_input_text
from actorsh.i18n import set_language


@pytest.mark.parametrize(("code", "ja", "en"), [
    (errno.ENOENT, "ファイルやフォルダがありません", "no such file or folder"),
    (errno.EACCES, "読み書きする権限がありません", "permission denied"),
    (errno.ENOSPC, "ディスクの空きがありません", "no space left on the disk"),
    (errno.EISDIR, "ファイルではなくフォルダです", "it is a folder, not a file"),
])
def test_known_errnos_in_both_languages(code: int, ja: str, en: str) -> None:
    error = OSError(code, os.strerror(code))
    assert os_reason(error) == ja
    set_language("en")
    assert os_reason(error) == en


def test_an_errno_without_our_words_keeps_the_os_text_and_its_name() -> None:
    assert os_reason(OSError(errno.ECHILD, os.strerror(errno.ECHILD))) == f"{os.strerror(errno.ECHILD)} (ECHILD)"
    assert os_reason(OSError("odd")) == "odd"


def test_read_input_text(tmp_path: Path) -> None:
    good = tmp_path / "good.txt"
    good.write_bytes("\ufeffうきうき\n".encode("utf-8"))
    assert read_input_text(good, "スクリプト", "the script") == "うきうき\n"
    bad = tmp_path / "bad.txt"
    bad.write_bytes("一行目\n".encode() + b"ab\xff")
    with pytest.raises(DataError) as refused:
        read_input_text(bad, "スクリプト", "the script")
    assert refused.value.exit_code == 3 and "（2 行目、13 バイト目）" in refused.value.message
    with pytest.raises(DataError) as missing:
        read_input_text(tmp_path / "none", "スクリプト", "the script")
    assert missing.value.message.endswith("を読めません: ファイルやフォルダがありません")
