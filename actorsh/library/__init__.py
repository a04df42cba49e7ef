"""Imported motion-capture libraries: rig mappings, gait cycles, retargeting onto our 40
DOFs, normalised clips and the library folder the shell can present (``docs/library.md``).

The shell's entry point is :func:`load_library` (``actorsh.library.store``); imports are lazy
so that ``actorsh`` starts without loading this package's numeric code.
"""

from __future__ import annotations

from typing import Any

__all__ = ["Library", "load_library", "import_library"]


def __getattr__(name: str) -> Any:
    if name in ("Library", "load_library"):
        from actorsh.library import store

        return getattr(store, name)
    if name == "import_library":
        from actorsh.library.importer import import_library

        return import_library
    raise AttributeError(name)
