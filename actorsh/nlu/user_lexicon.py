"""The person's own lexicon: words actorsh asked about and learned the answer to.

Stored as JSON in ``actorsh.paths.user_data_dir() / "learned_words.json"``::

    {"version": 1,
     "words": {"てくてく": {"basic": "joy", "learned": "2025-01-01T12:00:00+00:00"}}}

Writes are atomic (temporary file, fsync, rename), so a crash leaves the old or the new
file, never half of one. A file that cannot be read as this format is *damaged*: loading
it raises :class:`~actorsh.errors.DataError` (or, with ``strict=False``, gives a read-only
empty lexicon carrying the problem), and actorsh never writes over it — the person decides
what to do with it.
"""

from __future__ import annotations

import json
import unicodedata
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Mapping

from actorsh.atomic import write_text_atomic
from actorsh.errors import DataError, UsageError
from actorsh.nlu.basics import BASICS
from actorsh.nlu.normalize import normalize
from actorsh.paths import user_data_dir

FILE_NAME = "learned_words.json"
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

        The file is re-read first so that entries written by another actorsh process in
        the meantime are kept.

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
        words, learned_at = dict(self.words), dict(self.learned_at)
        if self.path is not None:
            on_disk, on_disk_at = _read(self.path)
            words, learned_at = {**on_disk, **words}, {**on_disk_at, **learned_at}
        words[key] = basic
        learned_at[key] = stamp
        if self.path is not None:
            write_text_atomic(self.path, _dump(words, learned_at))
        return UserLexicon(path=self.path, words=words, learned_at=learned_at)

    def forget(self, word: str) -> "UserLexicon":
        """Remove ``word`` (no-op when absent), write atomically, return the new lexicon."""
        if self.problem is not None:
            raise DataError(self.problem, self.problem)
        key = word_key(word)
        words, learned_at = dict(self.words), dict(self.learned_at)
        if self.path is not None:
            on_disk, on_disk_at = _read(self.path)
            words, learned_at = {**on_disk, **words}, {**on_disk_at, **learned_at}
        words.pop(key, None)
        learned_at.pop(key, None)
        if self.path is not None:
            write_text_atomic(self.path, _dump(words, learned_at))
        return UserLexicon(path=self.path, words=words, learned_at=learned_at)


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
            f"覚えた言葉のファイル {path} を読めません: {exc.strerror or exc}",
            f"cannot read the learned-words file {path}: {exc.strerror or exc}",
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
