"""Atomic file writes: a reader never sees a partial file at the destination."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any, BinaryIO, Callable

from actorsh.errors import OutputError, os_reason


def _current_umask() -> int:
    """The process umask (reading it requires setting it; restored at once)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


# Read once at import: os.umask can only be read by setting it, which is not thread-safe.
_UMASK = _current_umask()


def write_atomic(path: str | os.PathLike[str], write: Callable[[BinaryIO], None],
                 what_ja: str = "", what_en: str = "") -> Path:
    """Create ``path`` atomically: ``write(handle)`` fills a temporary file in the same folder,
    which is flushed, fsynced and renamed over the destination.

    After a crash the destination holds either the old content or the complete new one; on
    an error the temporary file is removed. ``what_ja`` / ``what_en`` name the content in the
    error message (e.g. 「モデル」 / "the model").

    Raises
    ------
    OutputError
        When the folder cannot be created or written (read-only, full disk, …).
    """
    target = Path(path)
    subject_ja = f"{what_ja}を " if what_ja else ""
    subject_en = f"{what_en} to " if what_en else ""

    def failure(exc: OSError) -> OutputError:
        return OutputError(
            f"{subject_ja}{target} に書き込めません: {os_reason(exc)}",
            f"cannot write {subject_en}{target}: {os_reason(exc)}",
        )

    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise failure(exc) from exc
    try:
        handle = os.fdopen(fd, "wb")  # owns fd from here on: closed on every path below
    except OSError as exc:
        os.close(fd)
        os.unlink(tmp_name)
        raise failure(exc) from exc
    try:
        # mkstemp creates 0600; give the file the mode a plain open() would (or keep the old one).
        try:
            mode = target.stat().st_mode & 0o777
        except OSError:
            mode = 0o666 & ~_UMASK
        os.fchmod(handle.fileno(), mode)
        with handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp_name, target)
    except OSError as exc:
        try:
            os.unlink(tmp_name)
        except OSError:
            pass
        raise failure(exc) from exc
    return target


def write_text_atomic(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically (see :func:`write_atomic`)."""
    data = text.encode(encoding)
    return write_atomic(path, lambda handle: handle.write(data))


def write_npz_atomic(path: str | os.PathLike[str], what_ja: str = "", what_en: str = "", **arrays: Any) -> Path:
    """``numpy.savez`` of ``arrays`` to ``path`` atomically (see :func:`write_atomic`)."""
    import numpy as np

    return write_atomic(path, lambda handle: np.savez(handle, **arrays), what_ja, what_en)


STALE_AFTER_S = 3600.0
"""A temporary file this old was left by a writer that was killed (a live write takes < 1 s)."""


def remove_stale_temporaries(folder: str | os.PathLike[str], older_than_s: float = STALE_AFTER_S) -> int:
    """Delete the temporary files :func:`write_atomic` leaves when its process is killed.

    Only files named like its temporaries (``.NAME.XXXXXXXX.tmp``) and last modified more
    than ``older_than_s`` ago, so a write in progress is never touched. Errors are ignored
    (a folder that does not exist or cannot be listed has nothing to clean).

    Returns
    -------
    int
        How many files were removed.
    """
    import time

    removed = 0
    cutoff = time.time() - older_than_s
    try:
        candidates = list(Path(folder).glob(".*.tmp"))
    except OSError:
        return 0
    for candidate in candidates:
        try:
            if candidate.is_file() and not candidate.is_symlink() and candidate.stat().st_mtime < cutoff:
                candidate.unlink()
                removed += 1
        except OSError:
            continue
    return removed

