"""Where actorsh keeps its files: shipped data inside the package, user data per person."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
LEXICON_DIR = PACKAGE_DIR / "lexicon"
"""Shipped lexicon files (installed with the package)."""
DATA_DIR = PACKAGE_DIR / "data"
"""Shipped corpus and model cache (installed with the package)."""


def user_data_dir() -> Path:
    """The person's own actorsh folder (history, sessions, learned words).

    ``ACTORSH_HOME`` wins; otherwise ``$XDG_DATA_HOME/actorsh`` or
    ``~/.local/share/actorsh``. The folder is not created here.
    """
    explicit = os.environ.get("ACTORSH_HOME")
    if explicit:
        return Path(explicit).expanduser()
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base).expanduser() / "actorsh"
