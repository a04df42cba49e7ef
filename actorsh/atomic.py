"""Atomic file writes: a reader never sees a partial file at the destination."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from actorsh.errors import OutputError


def _current_umask() -> int:
    """The process umask (reading it requires setting it; restored at once)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


# Read once at import: os.umask can only be read by setting it, which is not thread-safe.
_UMASK = _current_umask()


def write_text_atomic(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` via a temporary file in the same folder and ``os.replace``.

    The temporary file is flushed and fsynced before the rename, so after a crash the
    destination holds either the old content or the complete new content.

    Raises
    ------
    OutputError
        When the folder cannot be created or written (read-only, full disk, …).
    """
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise OutputError(
            f"{target} に書き込めません: {exc.strerror or exc}",
            f"cannot write {target}: {exc.strerror or exc}",
        ) from exc
    try:
        # mkstemp creates 0600; give the file the mode a plain open() would (or keep the old one).
        try:
            mode = target.stat().st_mode & 0o777
        except OSError:
            mode = 0o666 & ~_UMASK
        os.chmod(tmp_name, mode)
        with os.fdopen(fd, "w", encoding=encoding, newline="") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp_name, target)
    except OSError as exc:
        try:
            os.unlink(tmp_name)
        except OSError:
            pass
        raise OutputError(
            f"{target} に書き込めません: {exc.strerror or exc}",
            f"cannot write {target}: {exc.strerror or exc}",
        ) from exc
    return target
