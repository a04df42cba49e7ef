"""Helpers shared by several test folders."""

from __future__ import annotations

import shlex
from pathlib import Path

from actorsh.i18n import set_language

REPO = Path(__file__).resolve().parents[1]
BANDAI_SAMPLES = REPO.parent / "shared" / "samples" / "bandai-namco-walk"
"""The 28 real walks of ``../shared`` (never copied into the repository; absent on a fresh
machine, so the tests that read them skip)."""


def make_shell(options: str | list[str], out: Path):  # type: ignore[no-untyped-def]
    """A :class:`actorsh.shell.stage.Shell` assembled exactly as ``actorsh OPTIONS --script -`` would."""
    from actorsh.cli import build_parser
    from actorsh.shell.main import build_shell

    argv = shlex.split(options) if isinstance(options, str) else list(options)
    args = build_parser().parse_args([*argv, "--out", str(out), "--script", "-"])
    if args.lang:
        set_language(args.lang)
    return build_shell(args)
