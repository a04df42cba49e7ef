"""Errors a person can cause, each with a plain message and a documented exit code.

Exit codes (also in the README):

====  =====================================================
0     success
1     a check failed (``validate`` found errors)
2     bad usage: unknown option, bad value, unknown word
3     a data file is missing, damaged or unreadable
4     output could not be written (disk full, read-only, …)
70    internal error (a bug): a one-line message, the traceback saved to a file
130   interrupted (Ctrl-C)
====  =====================================================
"""

from __future__ import annotations

import os

from actorsh.i18n import tr

EXIT_OK = 0
EXIT_CHECK_FAILED = 1
EXIT_USAGE = 2
EXIT_DATA = 3
EXIT_OUTPUT = 4
EXIT_INTERNAL = 70
EXIT_INTERRUPTED = 130


class ActorshError(Exception):
    """Base of every error that is shown to a person instead of a traceback.

    Parameters
    ----------
    ja, en
        The message in Japanese and English; the current language picks one.
    exit_code
        Process exit code when this error ends a command.
    """

    exit_code = EXIT_USAGE

    def __init__(self, ja: str, en: str, exit_code: int | None = None) -> None:
        self.ja = ja
        self.en = en
        if exit_code is not None:
            self.exit_code = exit_code
        super().__init__(en)

    @property
    def message(self) -> str:
        """The message in the current language."""
        return tr(self.ja, self.en)


class UsageError(ActorshError):
    """A bad option, parameter value or word."""

    exit_code = EXIT_USAGE


class DataError(ActorshError):
    """A data file (lexicon, corpus, BVH, cache) is missing or damaged."""

    exit_code = EXIT_DATA


class OutputError(ActorshError):
    """Output could not be written."""

    exit_code = EXIT_OUTPUT


_OS_REASONS: dict[str, tuple[str, str]] = {
    "ENOENT": ("ファイルやフォルダがありません", "no such file or folder"),
    "EACCES": ("読み書きする権限がありません", "permission denied"),
    "EPERM": ("この操作は許されていません", "operation not permitted"),
    "EISDIR": ("ファイルではなくフォルダです", "it is a folder, not a file"),
    "ENOTDIR": ("途中の名前がフォルダではありません", "a part of the path is not a folder"),
    "ENOSPC": ("ディスクの空きがありません", "no space left on the disk"),
    "EDQUOT": ("ディスクの割り当て量を超えました", "disk quota exceeded"),
    "EROFS": ("読み取り専用の場所です", "read-only file system"),
    "EEXIST": ("同じ名前がもうあります", "it already exists"),
    "ENAMETOOLONG": ("名前が長すぎます", "the name is too long"),
    "ELOOP": ("シンボリックリンクが循環しています", "too many levels of symbolic links"),
    "EMFILE": ("開いているファイルが多すぎます", "too many open files"),
    "ENFILE": ("開いているファイルが多すぎます", "too many open files"),
    "EIO": ("入出力エラーです（ディスクや接続を確かめてください）", "input/output error (check the disk or connection)"),
    "EBUSY": ("使用中です", "the resource is busy"),
    "ETXTBSY": ("実行中のファイルです", "the file is being executed"),
    "EFBIG": ("ファイルが大きすぎます", "the file is too large"),
    "EINVAL": ("この場所では使えない名前か操作です", "invalid name or operation here"),
    "EADDRINUSE": ("そのポートはもう使われています", "the address is already in use"),
    "EADDRNOTAVAIL": ("そのアドレスはこの計算機にありません", "the address is not available on this machine"),
    "ECONNREFUSED": ("接続を拒否されました", "connection refused"),
    "EHOSTUNREACH": ("相手に届きません", "no route to the host"),
    "ENETUNREACH": ("ネットワークに届きません", "the network is unreachable"),
}
"""errno name → our own words for it (the OS's text is English whatever ``--lang`` says)."""


def os_reason(exc: OSError) -> str:
    """Why an OS call failed, in the current language (``ENOENT`` → 「ファイルやフォルダがありません」).

    The file name is not included (callers name it); an errno without our own words keeps
    the OS's text and its errno name.
    """
    import errno

    name = errno.errorcode.get(exc.errno or -1, "")
    if name in _OS_REASONS:
        return tr(*_OS_REASONS[name])
    text = exc.strerror or str(exc) or type(exc).__name__
    return f"{text} ({name})" if name else text



def read_input_text(path: str | os.PathLike[str], what_ja: str, what_en: str) -> str:
    """An input file's UTF-8 text (a BOM dropped), or a :class:`DataError` (exit 3) saying why.

    ``what_ja`` / ``what_en`` name the file for the message (「スクリプト」, "the script").
    A missing or unreadable file gives the OS's reason in our words; bytes that are not
    UTF-8 give the line and byte where the text stops being UTF-8.
    """
    from pathlib import Path

    target = Path(path)
    try:
        data = target.read_bytes()
    except OSError as exc:
        raise DataError(f"{what_ja} {target} を読めません: {os_reason(exc)}",
                        f"cannot read {what_en} {target}: {os_reason(exc)}") from exc
    try:
        return data.decode("utf-8").removeprefix("\ufeff")
    except UnicodeDecodeError as exc:
        raise not_utf8_text(target, data[:exc.start].count(b"\n") + 1, exc.start + 1, what_ja, what_en) from exc


def not_utf8_text(path: object, line: int, byte: int, what_ja: str, what_en: str) -> DataError:
    """「{what} {path} は UTF-8 のテキストではありません（N 行目、M バイト目）」 as a :class:`DataError`."""
    return DataError(f"{what_ja} {path} は UTF-8 のテキストではありません（{line} 行目、{byte} バイト目）",
                     f"{what_en} {path} is not UTF-8 text (line {line}, byte {byte})")
