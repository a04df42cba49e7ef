"""User-facing language selection.

Messages are written inline as ``tr("日本語", "English")`` so each module owns its own
wording; the process-wide language (``ja`` by default, ``en`` with ``--lang en`` or
``ACTORSH_LANG=en``) picks one.
"""

from __future__ import annotations

import os

LANGUAGES: tuple[str, ...] = ("ja", "en")
"""The message languages (``--lang``)."""
_current = os.environ.get("ACTORSH_LANG", "ja") if os.environ.get("ACTORSH_LANG") in LANGUAGES else "ja"


def set_language(lang: str) -> None:
    """Select the language of every later message (``ja`` or ``en``)."""
    global _current
    if lang not in LANGUAGES:
        raise ValueError(f"unknown language {lang!r}; choose from {LANGUAGES}")
    _current = lang


def language() -> str:
    """The language messages are currently given in."""
    return _current


def tr(ja: str, en: str) -> str:
    """Return the message in the current language."""
    return ja if _current == "ja" else en
