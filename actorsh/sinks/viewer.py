"""``--viewer CMD``: start the person's own viewer on each new walk.

``CMD`` is a command template. ``{}`` stands for the BVH file's path (anywhere in an
argument, e.g. ``--file={}``); without ``{}`` the path is appended as the last argument.

- A plain command is split with :func:`shlex.split` and started with
  :class:`subprocess.Popen` **without a shell**, so paths with spaces need no quoting.
- A command that uses shell syntax (``|``, ``&``, ``;``, ``<``, ``>``, ``$``, backquote,
  parentheses) runs through ``/bin/sh -c`` with the path quoted by :func:`shlex.quote`.
- ``blender`` alone is a preset: Blender with :mod:`actorsh.sinks.blender_open`, which
  imports the walk (with the fix Debian's Blender 3.4 needs) and plays it. One Blender
  window serves the whole session: actorsh keeps the newest walk in one file
  (:data:`FOLLOW_FILE`, replaced atomically) which the script watches and reloads; a new
  window opens only if the person has closed the last one.

The viewer is started from a background thread, in its own session (Ctrl-C at the prompt
does not reach it), with stdin and stdout detached so it can neither read the person's
typing nor write into ``--pipe``/``--json`` output; its stderr goes to a log file. Viewers
are left running when the shell ends.
"""

from __future__ import annotations

import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

from actorsh.atomic import write_text_atomic
from actorsh.errors import OutputError, UsageError
from actorsh.i18n import tr
from actorsh.sinks.base import PresentedWalk
from actorsh.sinks.latest import LatestWorker

SHELL_CHARACTERS = frozenset("|&;<>$`()\n")
"""Characters that make a viewer command run through ``/bin/sh``."""

BLENDER_PRESET = "blender"
FOLLOW_FILE = "current.bvh"
"""The file the Blender preset follows, in the viewer's temporary folder."""
EARLY_EXIT_SECONDS = 3.0
"""A viewer that exits with an error within this time is reported (once)."""


def blender_script() -> Path:
    """Path of the Blender start-up script shipped with actorsh."""
    return Path(__file__).resolve().with_name("blender_open.py")


def blender_command(blender: str = "blender") -> list[str]:
    """The ``--viewer blender`` preset as a template: opens, plays and follows ``{}`` in Blender."""
    return [blender, "--python", str(blender_script()), "--", "{}", "--follow"]


def needs_shell(template: str) -> bool:
    """Whether ``template`` uses shell syntax and must run through ``/bin/sh``."""
    return any(ch in SHELL_CHARACTERS for ch in template)


def expand_command(template: str, path: Path | str) -> tuple[list[str] | str, bool]:
    """The command to run for one file.

    Parameters
    ----------
    template
        The ``--viewer`` value.
    path
        The BVH file.

    Returns
    -------
    command, shell
        An argument list and ``False``, or a shell command string and ``True``.

    Raises
    ------
    UsageError
        For an empty template or unbalanced quotes.
    """
    path = str(path)
    if template.strip() == BLENDER_PRESET:
        return [arg.replace("{}", path) for arg in blender_command()], False
    if needs_shell(template):
        quoted = shlex.quote(path)
        return (template.replace("{}", quoted) if "{}" in template else f"{template} {quoted}"), True
    try:
        args = shlex.split(template)
    except ValueError as exc:
        raise UsageError(f"--viewer のコマンドを解釈できません（{exc}）", f"cannot parse the --viewer command ({exc})") from exc
    if not args:
        raise UsageError("--viewer のコマンドが空です", "the --viewer command is empty")
    if any("{}" in arg for arg in args):
        return [arg.replace("{}", path) for arg in args], False
    return [*args, path], False


def program_of(template: str) -> str | None:
    """The program a non-shell template starts (``None`` for shell commands)."""
    if template.strip() == BLENDER_PRESET:
        return "blender"
    if needs_shell(template):
        return None
    try:
        args = shlex.split(template)
    except ValueError:
        return None
    return args[0] if args else None


class ViewerSink(LatestWorker):
    """Run a viewer command for every new walk.

    Parameters
    ----------
    template
        The command template (see the module docstring).
    warn_once
        ``warn_once(key, line)`` of the owning :class:`~actorsh.sinks.base.SinkSet`.
    """

    name = "viewer"

    def __init__(self, template: str, warn_once: Callable[[str, str], None]) -> None:
        expand_command(template, "x.bvh")  # fail early on a malformed template
        self.template = template
        self._warn_once = warn_once
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self._log_path: Path | None = None
        self.processes: list[subprocess.Popen[bytes]] = []
        self._count = 0
        self.follows = template.strip() == BLENDER_PRESET  # one window that reloads the newest walk
        program = program_of(template)
        if program is not None and shutil.which(program) is None:
            self._missing(program)
        self._start_worker()

    def _stopped(self) -> None:
        """Running viewers are left alone; finished ones are reaped."""
        self._reap()

    def _run(self) -> None:
        while True:
            item = self._slot.take(timeout=None)
            if item is None:
                return
            self._start(*item)

    def _workdir(self) -> Path:
        if self._tmp is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="actorsh-viewer-")
        return Path(self._tmp.name)

    def _start(self, version: int, walk: PresentedWalk) -> None:
        self._reap()
        self._count += 1
        path = walk.path
        if self.follows:
            path = self._workdir() / FOLLOW_FILE
            try:
                write_text_atomic(path, walk.bvh_text)
            except OutputError as exc:
                self._warn_once("viewer:write", tr(f"警告: {exc.ja}", f"warning: {exc.en}"))
                return
            if self.processes:  # the open window reloads the file by itself
                return
        elif path is None:
            path = self._workdir() / f"walk-{self._count:04d}.bvh"
            path.write_text(walk.bvh_text, encoding="utf-8", newline="\n")
        command, shell = expand_command(self.template, Path(path).resolve())
        if self._log_path is None:
            self._log_path = self._workdir() / "viewer.log"
        try:
            with open(self._log_path, "ab") as log:
                process = subprocess.Popen(
                    command, shell=shell, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                    stderr=log, start_new_session=True, close_fds=True,
                )
        except FileNotFoundError:
            self._missing(command[0] if isinstance(command, list) else command)
            return
        except OSError as exc:
            self._warn_once("viewer:start", tr(f"警告: ビューアを起動できません（{exc}）。",
                                               f"warning: cannot start the viewer ({exc})."))
            return
        self.processes.append(process)
        self._watch_early_exit(process, version)

    def _watch_early_exit(self, process: subprocess.Popen[bytes], version: int) -> None:
        deadline = time.monotonic() + EARLY_EXIT_SECONDS
        while time.monotonic() < deadline and not self._slot.closed:
            code = process.poll()
            if code is not None:
                if code != 0:
                    self._warn_once(
                        "viewer:exit",
                        tr(f"警告: ビューアが終了コード {code} で終わりました（ログ: {self._log_path}）。",
                           f"warning: the viewer exited with code {code} (log: {self._log_path})."),
                    )
                return
            if self._slot.wait_newer(version, 0.1):
                return  # a newer walk is waiting; do not delay it

    def _missing(self, program: str) -> None:
        self._warn_once(
            "viewer:missing",
            tr(f"警告: ビューア「{program}」が見つかりません。--viewer のコマンドを確認してください。",
               f"warning: viewer program '{program}' not found; check the --viewer command."),
        )

    def _reap(self) -> None:
        self.processes = [p for p in self.processes if p.poll() is None]


def main(argv: list[str] | None = None) -> int:
    """``python -m actorsh.sinks.viewer [--print-script]``: the Blender preset's command line.

    With ``--print-script``, only the path of ``blender_open.py``.
    """
    args = sys.argv[1:] if argv is None else argv
    if "--print-script" in args:
        print(blender_script())
    else:
        print(shlex.join(blender_command()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
