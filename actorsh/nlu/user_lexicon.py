"""The person's own lexicon: words actorsh asked about and learned the answer to.

Stored as JSON in ``actorsh.paths.user_data_dir() / "learned_words.json"``::

    {"version": 1,
     "words": {"てくてく": {"basic": "joy", "learned": "2025-01-01T12:00:00+00:00"}}}

Writes are atomic (temporary file, fsync, rename), so a crash leaves the old or the new
file, never half of one. Several shells may share the file: every change takes an exclusive
lock (``fcntl.flock`` on ``learned_words.json.lock`` beside it), re-reads the file and
applies only its own word under the lock, so no process's words are lost and the latest
answer for a word wins over any older copy a process still holds in memory. A file that cannot be read as this format is *damaged*: loading
it raises :class:`~actorsh.errors.DataError` (or, with ``strict=False``, gives a read-only
empty lexicon carrying the problem), and actorsh never writes over it — the person decides
what to do with it.
"""

from __future__ import annotations

import json
import os
import unicodedata
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable, Iterator, Mapping

try:
    import fcntl
except ImportError:  # Windows: no advisory locks; changes are then not serialised
    fcntl = None  # type: ignore[assignment]

from actorsh.atomic import write_text_atomic
from actorsh.errors import DataError, OutputError, UsageError, os_reason
from actorsh.nlu.basics import BASICS
from actorsh.nlu.normalize import normalize
from actorsh.paths import user_data_dir

FILE_NAME = "learned_words.json"
LOCK_SUFFIX = ".lock"
"""The lock file beside the data file: ``learned_words.json.lock``."""
FORMAT_VERSION = 1
MAX_WORD_CHARS = 40


def default_path() -> Path:
    """Where the person's lexicon lives (``ACTORSH_HOME`` etc. respected)."""
    return user_data_dir() / FILE_NAME


def word_key(word: str) -> str:
    """The normalised form a learned word is stored and looked up under."""
    return normalize(word).kana_text.strip("、。,.!?！？ ")


@dataclass(frozen=True)
class UserLexicon:
    """Learned words → basic emotion.

    Attributes
    ----------
    path
        The JSON file (``None`` for an in-memory lexicon that is never saved).
    words
        Normalised word → basic emotion (``joy`` ``sad`` ``angry`` ``fear``).
    problem
        Why the file could not be read (a damaged file loaded with ``strict=False``);
        such a lexicon refuses to :meth:`learn`.
    """

    path: Path | None = None
    words: Mapping[str, str] = field(default_factory=dict)
    learned_at: Mapping[str, str] = field(default_factory=dict)
    problem: str | None = None

    @classmethod
    def load(cls, path: Path | None = None, *, strict: bool = True) -> "UserLexicon":
        """Read the lexicon at ``path`` (default :func:`default_path`); missing → empty.

        Raises
        ------
        DataError
            When the file exists but is damaged (and ``strict`` is true).
        """
        target = default_path() if path is None else Path(path)
        try:
            words, learned_at = _read(target)
        except DataError as exc:
            if strict:
                raise
            return cls(path=target, problem=exc.message)
        return cls(path=target, words=words, learned_at=learned_at)

    def basic_of(self, word: str) -> str | None:
        """The learned basic emotion of ``word`` (any spelling that normalises the same)."""
        return self.words.get(word_key(word))

    def learn(self, word: str, basic: str, *, now: datetime | None = None) -> "UserLexicon":
        """Remember ``word`` → ``basic``, write the file atomically, return the new lexicon.

        Under the file's lock the file is re-read and only this word is changed, so words
        written by another actorsh process in the meantime are kept and this answer, the
        latest, wins over any older one; the returned lexicon is what the file now holds.

        Raises
        ------
        UsageError
            For an empty/overlong word or an unknown basic emotion.
        DataError
            When the file is damaged (it is left untouched).
        OutputError
            When the file cannot be written.
        """
        key = word_key(word)
        if not key or len(key) > MAX_WORD_CHARS:
            raise UsageError(
                f"覚える言葉は1〜{MAX_WORD_CHARS}文字にしてください: {word!r}",
                f"a word to learn must have 1-{MAX_WORD_CHARS} characters: {word!r}",
            )
        if basic not in BASICS:
            raise UsageError(
                f"基本感情は {', '.join(BASICS)} のどれかです: {basic!r}",
                f"the basic emotion must be one of {', '.join(BASICS)}: {basic!r}",
            )
        if self.problem is not None:
            raise DataError(self.problem, self.problem)
        stamp = (now or datetime.now(timezone.utc)).isoformat(timespec="seconds")

        def add(words: dict[str, str], learned_at: dict[str, str]) -> None:
            words[key] = basic
            learned_at[key] = stamp

        return self._change(add)

    def forget(self, word: str) -> "UserLexicon":
        """Remove ``word`` (no-op when absent), write atomically, return the new lexicon."""
        if self.problem is not None:
            raise DataError(self.problem, self.problem)
        key = word_key(word)

        def remove(words: dict[str, str], learned_at: dict[str, str]) -> None:
            words.pop(key, None)
            learned_at.pop(key, None)

        return self._change(remove)

    def _change(self, edit: Callable[[dict[str, str], dict[str, str]], None]) -> "UserLexicon":
        """Apply ``edit`` to the file's current entries under the lock and write them back.

        The result is what the file now holds: other processes' words are kept and this
        process's older copies never overwrite newer answers.
        """
        if self.path is None:  # in memory only
            words, learned_at = dict(self.words), dict(self.learned_at)
            edit(words, learned_at)
            return UserLexicon(path=None, words=words, learned_at=learned_at)
        with _locked(self.path):
            words, learned_at = _read(self.path)
            edit(words, learned_at)
            write_text_atomic(self.path, _dump(words, learned_at))
        return UserLexicon(path=self.path, words=words, learned_at=learned_at)


@contextmanager
def _locked(path: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``path``'s lock file (``NAME.lock``) while the block runs.

    The lock file, not the data file, is locked: the data file is replaced by a rename on
    every write, and a lock on a replaced file would guard nothing. Where ``fcntl`` does not
    exist (Windows) the block runs unlocked.

    Raises
    ------
    OutputError
        When the lock file cannot be created (read-only or missing folder, …).
    """
    if fcntl is None:
        yield
        return
    lock_path = path.with_name(path.name + LOCK_SUFFIX)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise OutputError(f"覚えた言葉のロックファイル {lock_path} を作れません: {os_reason(exc)}",
                          f"cannot create the learned-words lock file {lock_path}: {os_reason(exc)}") from exc
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing releases the lock


def _damaged(path: Path, why_ja: str, why_en: str) -> DataError:
    return DataError(
        f"覚えた言葉のファイル {path} が壊れています（{why_ja}）。上書きしません。"
        f"直すか別の場所へ移してください。",
        f"the learned-words file {path} is damaged ({why_en}); it will not be overwritten. "
        f"Repair it or move it away.",
    )


def _read(path: Path) -> tuple[dict[str, str], dict[str, str]]:
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        return {}, {}
    except OSError as exc:
        raise DataError(
            f"覚えた言葉のファイル {path} を読めません: {os_reason(exc)}",
            f"cannot read the learned-words file {path}: {os_reason(exc)}",
        ) from exc
    try:
        data: Any = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as exc:
        raise _damaged(path, f"JSONとして読めません: {exc}", f"not valid JSON: {exc}") from exc
    if not isinstance(data, dict) or data.get("version") != FORMAT_VERSION or not isinstance(data.get("words"), dict):
        raise _damaged(path, "形式が違います", f"expected {{'version': {FORMAT_VERSION}, 'words': {{...}}}}")
    words: dict[str, str] = {}
    learned_at: dict[str, str] = {}
    for word, entry in data["words"].items():
        basic = entry.get("basic") if isinstance(entry, dict) else None
        if not isinstance(word, str) or basic not in BASICS:
            raise _damaged(path, f"項目 {word!r} が不正です", f"bad entry {word!r}")
        key = unicodedata.normalize("NFC", word)
        words[key] = basic
        stamp = entry.get("learned")
        if isinstance(stamp, str):
            learned_at[key] = stamp
    return words, learned_at


def _dump(words: Mapping[str, str], learned_at: Mapping[str, str]) -> str:
    body = {
        "version": FORMAT_VERSION,
        "words": {
            word: {"basic": words[word], **({"learned": learned_at[word]} if word in learned_at else {})}
            for word in sorted(words)
        },
    }
    return json.dumps(body, ensure_ascii=False, indent=2) + "\n"
