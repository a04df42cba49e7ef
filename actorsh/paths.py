"""Where actorsh keeps its files: shipped data beside the package, user data per person.

The shipped lexicon and data live at the top of the repository (``lexicon/``, ``data/``, as
the design card fixes). A wheel installs them inside the package as ``actorsh/lexicon`` and
``actorsh/data`` (``pyproject.toml`` maps the folders there), so both layouts are looked up:
the installed one first, then the source checkout's (also what an editable install sees).
"""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


def _shipped(name: str) -> Path:
    """``actorsh/<name>`` in an installed wheel, else ``<checkout>/<name>``."""
    installed = PACKAGE_DIR / name
    if installed.is_dir():
        return installed
    return PACKAGE_DIR.parent / name


LEXICON_DIR = _shipped("lexicon")
"""Shipped lexicon files (installed with the package)."""
DATA_DIR = _shipped("data")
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
