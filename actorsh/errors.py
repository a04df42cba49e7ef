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
