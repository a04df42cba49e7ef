"""Where presented walks go: BVH files, ``latest.bvh``, the sinks; and the turn loop's glue.

:class:`Stage` turns a corpus walk into BVH text (regenerated from its parameters, cached
per walk), writes it atomically as ``NNNN.bvh`` (the presentation number) in the output
folder, points ``latest.bvh`` at it (a hard link renamed into place, so the data is
written and fsynced once; a copy where links are not possible) and hands it to the sinks.

:class:`Shell` runs one line through :class:`~actorsh.shell.session.Session`, the stage and the
:class:`~actorsh.shell.log.SessionLog` and returns the DESIGN §3 JSON object. The REPL,
the script runner and the tests all use it.
"""

from __future__ import annotations

from collections import OrderedDict

import os
import re
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

from actorsh.atomic import write_text_atomic
from actorsh.errors import OutputError
from actorsh.i18n import tr
from actorsh.shell.turns import Turn, motion_info, turn_json

if TYPE_CHECKING:  # pragma: no cover - the stage never needs the NLU itself
    from actorsh.shell.session import Session

LATEST = "latest.bvh"
_NUMBERED = re.compile(r"^(\d{4,})\.bvh$")


def session_folder(root: Path, now: datetime | None = None) -> Path:
    """A new folder for one session's walks: ``root/2026-12-13T07-10-00`` (``-2``… if taken)."""
    stamp = (now or datetime.now()).strftime("%Y-%m-%dT%H-%M-%S")
    folder = root / stamp
    suffix = 2
    while folder.exists():
        folder = root / f"{stamp}-{suffix}"
        suffix += 1
    return folder


def recent_session_folders(root: str | os.PathLike[str], count: int = 20) -> list[Path]:
    """The ``count`` newest folders under ``root`` by name (session folders are timestamps)."""
    try:
        names = sorted((entry.name for entry in os.scandir(root) if entry.is_dir(follow_symlinks=False)),
                       reverse=True)
    except OSError:
        return []
    return [Path(root) / name for name in names[:count]]


def next_number(folder: Path) -> int:
    """One more than the highest ``NNNN.bvh`` already in ``folder`` (1 for a new folder)."""
    try:
        names = os.listdir(folder)
    except OSError:
        return 1
    numbers = [int(m.group(1)) for m in map(_NUMBERED.match, names) if m]
    return max(numbers, default=0) + 1


def _point_latest(folder: Path, target: Path, text: str) -> None:
    """Make ``folder/latest.bvh`` the same content as ``target``, atomically."""
    latest = folder / LATEST
    tmp = folder / f".{LATEST}.{os.getpid()}.tmp"
    try:
        os.link(target, tmp)
        os.replace(tmp, latest)
        return
    except OSError:
        try:
            tmp.unlink()
        except OSError:
            pass
    write_text_atomic(latest, text)


TEXT_CACHE_WALKS = 32
"""How many walks' BVH text a session keeps for re-presenting (undo, replay)."""


class Stage:
    """Writes presented walks and hands them to the sinks.

    Parameters
    ----------
    folder
        Output folder (created on the first walk).
    render
        ``walk index → BVH text`` (e.g. regenerate the corpus walk and format it).
    sinks
        A :class:`~actorsh.sinks.base.SinkSet` (or anything with ``present`` / ``close``).
    """

    def __init__(self, folder: Path, render: Callable[[int], str], sinks: Any = None) -> None:
        self.folder = Path(folder)
        self._render = render
        self.sinks = sinks
        # Recently shown walks' text (bounded: a long session must not keep every walk).
        self._texts: OrderedDict[int, str] = OrderedDict()
        self._number: int | None = None

    def text(self, walk: int) -> str:
        """BVH text of a walk (made once per walk and session)."""
        text = self._texts.get(walk)
        if text is None:
            text = self._texts[walk] = self._render(walk)
            if len(self._texts) > TEXT_CACHE_WALKS:
                self._texts.popitem(last=False)
        else:
            self._texts.move_to_end(walk)
        return text

    def present(self, walk: int, info: dict[str, Any]) -> Path:
        """Write ``walk`` as the next ``NNNN.bvh`` and ``latest.bvh``; send it to the sinks.

        Raises
        ------
        OutputError
            When the folder or file cannot be written (the sinks still get the walk).
        """
        from actorsh.sinks.base import PresentedWalk

        text = self.text(walk)
        if self._number is None:
            self._number = next_number(self.folder)
        path = self.folder / f"{self._number:04d}.bvh"
        self._number += 1
        error: OutputError | None = None
        try:
            write_text_atomic(path, text)
            _point_latest(self.folder, path, text)
        except OutputError as exc:
            error = exc
        if self.sinks is not None:
            self.sinks.present(PresentedWalk(bvh_text=text, path=None if error else path,
                                             info={**info, "presentation": path.stem}))
        if error is not None:
            raise error
        return path

    def close(self) -> None:
        """Close the sinks."""
        if self.sinks is not None:
            self.sinks.close()


class Shell:
    """One line → session turn → walk written → log record → JSON object.

    Parameters
    ----------
    session
        The :class:`~actorsh.shell.session.Session`.
    stage
        The :class:`Stage`.
    log
        A :class:`~actorsh.shell.log.SessionLog` or ``None``.
    """

    def __init__(self, session: Session, stage: Stage, log: Any = None) -> None:
        self.session = session
        self.stage = stage
        self.log = log
        self.last: Turn | None = None
        self.last_path: Path | None = None
        self.last_text: str | None = None
        """BVH text of the walk the last line presented (``None`` when it presented none)."""
        self.output_failed = False
        self._paths: dict[int, Path] = {}
        self._accepted: tuple[int, int] | None = None  # (walk, search) the last 決定 named

    def run_line(self, text: str) -> dict[str, Any]:
        """Handle one input line; the returned dict is its ``--json`` object."""
        turn = self.session.handle(text)
        path = self._paths.get(turn.walk) if turn.walk is not None else None
        message = turn.message
        self.last_text = None
        if turn.presented and turn.walk is not None:
            info = {**motion_info(self.session.space, turn.walk, self.session), "turn": turn.line}
            try:
                path = self.stage.present(turn.walk, info)
                self._paths[turn.walk] = path
            except OutputError as exc:
                self.output_failed = True
                path = None
                message = " ".join(m for m in (message, exc.message) if m)
            self.last_text = self.stage.text(turn.walk)
        if turn.intent == "accept" and turn.walk is not None and self._accepted != (turn.walk, turn.search):
            self._accepted = (turn.walk, turn.search)  # name the chosen walk once (not again for the score)
            chosen = self._chosen_text(turn.walk, path)
            message = "\n".join(m for m in (chosen, message) if m)
        record = turn_json(turn, self.session.space, str(path) if path is not None else None, self.session)
        record["message"] = message
        self.last, self.last_path = turn, path
        if self.log is not None:
            try:
                self.log.turn(self._log_record(turn, record))
            except OutputError as exc:
                self.output_failed = True
                record["message"] = " ".join(m for m in (record["message"], exc.message) if m)
        return record

    def _chosen_text(self, walk: int, path: Path | None) -> str:
        """「選んだ歩行: m0182 足取り軽く（喜び） — out/0003.bvh」 for a 決定."""
        from actorsh.shell.render import walk_name

        info = motion_info(self.session.space, walk, self.session)
        what = f"{info['id']} {walk_name(info['word'], info['basic'])}"
        if path is None:
            return tr(f"選んだ歩行: {what}（ファイルには書き出せませんでした）",
                      f"Chosen walk: {what} (it could not be written to a file)")
        return tr(f"選んだ歩行: {what} — {path}", f"Chosen walk: {what} — {path}")

    @staticmethod
    def _log_record(turn: Turn, record: dict[str, Any]) -> dict[str, Any]:
        motion = record["motion"]
        return {
            "line": turn.line, "input": turn.text, "intent": turn.intent, "feedback": turn.feedback,
            "word": turn.word, "basic": turn.basic, "motion": motion["id"] if motion else None,
            "bvh": motion["bvh"] if motion else None, "presented": turn.presented, "search": turn.search,
            "level": turn.level, "satisfaction": turn.satisfaction, "counted": turn.counted,
            # what the person taught on this line (saved in learned_words.json), for audit and replay
            "learned": {"word": turn.learned, "basic": turn.basic} if turn.learned else None,
        }

    @property
    def quit(self) -> bool:
        """The person asked to stop."""
        return self.session.quit

    def close(self) -> None:
        """Close the sinks and the log."""
        self.stage.close()
        if self.log is not None:
            self.log.close()
