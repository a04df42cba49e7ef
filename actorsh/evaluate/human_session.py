"""Running one person's study session: searches, satisfaction, comparisons, all logged.

Input comes from a :class:`LineSource` (the terminal through a reader thread, or the lines
of a script), output goes to ``say``; the target and the pairs of the comparison test are
shown through :class:`Views` — the web view's study page (``/study``: target beside the
current walk; keys 1/2 for a pair) and any other sink (``--viewer``: the target and both
walks of a pair are written as files and sent to it). A comparison answer may come from
either the page or the terminal (「1」 / 「2」). 「終わり」 or the end of input stops the
session; what was done stays in the log.
"""

from __future__ import annotations

import queue
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from actorsh.evaluate.comparison import comparison_walks
from actorsh.evaluate.human import PlannedTarget, StudyLog
from actorsh.i18n import tr

IDLE = object()
"""What :meth:`LineSource.get` returns when no line came within its timeout."""
QUIT_WORDS = ("終わり", "おわり", "quit", "exit")


class LineSource:
    """Lines typed by the person: from a script (``lines``) or from the terminal (``None``).

    A script that has run out answers like a person who does not type (:data:`IDLE`) when
    ``idle_at_end``, else ``None`` (end of input).
    """

    def __init__(self, lines: Iterable[str] | None = None, prompt: Callable[[str], str] = input,
                 idle_at_end: bool = False) -> None:
        self._queue: "queue.Queue[str | None]" = queue.Queue()
        self._scripted = lines is not None
        self._idle_at_end = idle_at_end
        if lines is not None:
            for line in lines:
                self._queue.put(line.rstrip("\r\n"))
            if not idle_at_end:
                self._queue.put(None)
        else:
            threading.Thread(target=self._read, args=(prompt,), name="actorsh-study-input", daemon=True).start()

    def _read(self, prompt: Callable[[str], str]) -> None:
        while True:
            try:
                self._queue.put(prompt("> "))
            except (EOFError, KeyboardInterrupt):
                self._queue.put(None)
                return

    def get(self, timeout: float | None = None) -> Any:
        """The next line, ``None`` at the end of input, or :data:`IDLE` after ``timeout`` seconds."""
        try:
            return self._queue.get(timeout=timeout)
        except queue.Empty:
            return IDLE


class Views:
    """Where the person sees the target and the comparison pairs.

    Parameters
    ----------
    pair
        The web view's :class:`~actorsh.sinks.web_study.PairState`, or ``None``.
    sinks
        The shell's sinks (a target and pair walks are presented to them too), or ``None``.
    folder
        Where the target and pair walks are written for the other sinks.
    """

    def __init__(self, pair: Any, sinks: Any, folder: Path) -> None:
        self.pair = pair
        self.sinks = sinks
        self.folder = folder
        self.searching = False

    def _send(self, name: str, text: str, info: dict[str, Any]) -> None:
        if self.sinks is None:
            return
        from actorsh.atomic import write_text_atomic
        from actorsh.sinks.base import PresentedWalk

        path = self.folder / name
        write_text_atomic(path, text)
        self.sinks.present(PresentedWalk(text, path, info))

    def search(self, prompt: str, target: tuple[str, str] | None) -> None:
        """A search begins: the target clip (``(label, bvh)``) on the left, the walks on the right."""
        self.searching = True
        if self.pair is not None:
            self.pair.show("search", prompt, target, None)
        if target is not None:
            self._send("target.bvh", target[1], {"id": "target", "word": target[0]})

    def current(self, label: str, text: str) -> None:
        """A walk was presented during a search (the sinks got it from the shell already)."""
        if self.pair is not None and self.searching:
            self.pair.replace(2, label, text)

    def compare(self, prompt: str, left: tuple[str, str], right: tuple[str, str]) -> int:
        """Show a pair; returns its number (for the page's answer)."""
        self.searching = False
        self._send("pair-1.bvh", left[1], {"id": "1", "word": left[0]})
        self._send("pair-2.bvh", right[1], {"id": "2", "word": right[0]})
        return self.pair.show("compare", prompt, left, right) if self.pair is not None else 0


class SharedSinks:
    """The study's sinks as one shell's: walks go to them and to the study page; closing waits
    for the end of the study (both systems' shells share one web view)."""

    def __init__(self, inner: Any, views: Views) -> None:
        self.inner = inner
        self.views = views

    def present(self, walk: Any) -> None:
        """To every sink, and to the study page's current side."""
        self.inner.present(walk)
        info = walk.info or {}
        self.views.current(str(info.get("word") or info.get("id") or ""), walk.bvh_text)

    def close(self) -> None:
        """Nothing: the study closes the real sinks at its end."""


@dataclass
class SessionConfig:
    """What a session needs besides its plan."""

    participant: int
    comparisons: int
    seed: int
    clip_text: Callable[[str], str] | None = None
    """Clip id → BVH text of a target clip (for clip targets)."""


def _choice(lines: LineSource, views: Views, seq: int, say: Callable[[str], None]) -> int | None:
    """1 or 2 from the page or the terminal; ``None`` when the person stopped."""
    while True:
        if views.pair is not None:
            pick = views.pair.wait_choice(seq, 0.1)
            if pick is not None:
                return pick
        line = lines.get(timeout=0.0 if views.pair is not None else None)
        if line is IDLE:
            continue
        if line is None or line.strip() in QUIT_WORDS:
            return None
        if line.strip() in ("1", "2"):
            return int(line.strip())
        say(tr("1 か 2 で答えてください（目的動作に近いほう）。", "Answer 1 or 2 (the walk closer to the target)."))


def run_search(shell: Any, target: PlannedTarget, lines: LineSource, views: Views, log: StudyLog,
               say: Callable[[str], None], clip_text: Callable[[str], str] | None) -> dict[str, Any] | None:
    """One search until 「決定」 with a score; the ``search`` record, or ``None`` when the person stopped."""
    if target.kind == "clip":
        assert clip_text is not None and target.clip is not None
        prompt = tr(f"目的動作 {target.index}: 左の歩き方（{target.label}）を作ってください。",
                    f"Target {target.index}: make the walk on the left ({target.label}).")
        views.search(prompt, (tr("目的動作", "target"), clip_text(target.clip)))
    else:
        prompt = tr(f"目的動作 {target.index}: 状況「{target.text}」— その人の歩き方を思い浮かべ、気持ちを伝えてください。",
                    f"Target {target.index}: the situation 「{target.text}」 — imagine how that person walks, "
                    "then say the feeling.")
        views.search(prompt, None)
    say(prompt)
    log.write("target", system=target.system, index=target.index, target_kind=target.kind,
              situation=target.situation, text=target.text, clip=target.clip, label=target.label)
    shown_at, first_line, accepted_at = time.monotonic(), None, None
    walks, typed = 0, 0
    while True:
        line = lines.get()
        if line is IDLE:
            continue
        if line is None:
            return None
        first_line = first_line if first_line is not None else time.monotonic()
        typed += 1
        record = shell.run_line(line)
        turn = shell.last
        walks += int(bool(turn is not None and turn.presented))
        log.write("turn", system=target.system, target=target.index, **shell._log_record(turn, record))
        if record.get("message"):
            say(record["message"])
        if shell.quit:
            return None
        if turn.intent == "accept" and record.get("motion") and accepted_at is None:
            accepted_at = time.monotonic()
        if turn.intent == "accept" and turn.satisfaction is not None and record.get("motion"):
            break
    found = shell.session.current
    return {"system": target.system, "target": target.index, "seconds": round(accepted_at - shown_at, 3),
            "seconds_from_first_line": round(accepted_at - first_line, 3), "satisfaction": turn.satisfaction,
            "found": record["motion"]["id"], "found_index": int(found), "walks": walks, "lines": typed,
            "synthesised": bool(record["motion"].get("synthesised"))}


def run_comparisons(shell: Any, search: dict[str, Any], config: SessionConfig, lines: LineSource, views: Views,
                    log: StudyLog, say: Callable[[str], None]) -> bool:
    """The comparison test of one found walk; ``False`` when the person stopped."""
    from actorsh.shell.session import motion_info

    space, policy, stage = shell.session.space, shell.session.policy, shell.stage
    found = int(search["found_index"])
    anchor = getattr(policy, "anchor", None)
    home = found if found < space.n_walks else int(anchor(found))
    rng = np.random.default_rng([config.seed, config.participant, 1000 + search["target"], int(search["system"] == "II")])
    others = comparison_walks(space.cluster18, space.cluster18[home], found if found < space.n_walks else None, rng)
    others = [others[i] for i in rng.permutation(len(others))][: config.comparisons]
    found_text = stage.text(found)
    say(tr(f"比較: 2 つの歩き方のうち、目的動作に近いほうを 1 か 2 で選んでください（{len(others)} 組）。",
           f"Comparison: for each pair, choose the walk closer to the target with 1 or 2 ({len(others)} pairs)."))
    for number, other in enumerate(others, start=1):
        found_side = int(rng.integers(1, 3))
        pair = {found_side: ("", found_text), 3 - found_side: ("", stage.text(other))}
        prompt = tr(f"比較 {number}/{len(others)}: 目的動作に近いのは 1 と 2 のどちら？",
                    f"Pair {number}/{len(others)}: which is closer to the target, 1 or 2?")
        seq = views.compare(prompt, pair[1], pair[2])
        say(prompt)
        pick = _choice(lines, views, seq, say)
        if pick is None:
            return False
        log.write("comparison", system=search["system"], target=search["target"], pair=number, found=search["found"],
                  other=motion_info(space, other)["id"], found_side=found_side, choice=pick,
                  closer="found" if pick == found_side else "other")
    return True
