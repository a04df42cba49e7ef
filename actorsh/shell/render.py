"""What people see: the welcome, one turn's result, the toolbar — as plain text or rich.

Every function takes the turn's JSON object (:func:`actorsh.shell.session.turn_json`), so the
REPL, the script runner without ``--json`` and the tests show the same thing. Lines stay
within 80 columns for typical words (the walk line is ≈ 60 columns).
"""

from __future__ import annotations

from typing import Any

from actorsh.i18n import tr
from actorsh.nlu.basics import label

_LEVEL = {"start": ("最初", "first"), "18": ("18 分類", "18-level"), "72": ("72 分類", "72-level"),
          "leaf": ("隣", "adjacent"), "degree": ("強さ", "degree")}


def basic_name(basic: str | None) -> str:
    """喜び / joy … or ``-``."""
    if not basic:
        return "-"
    try:
        return label(basic)
    except KeyError:
        return basic


def welcome_text(model_name: str, n_walks: int) -> str:
    """The greeting with examples (≤ 80 columns)."""
    return tr(
        f"actorsh デジタルアクタ — {n_walks} 歩行、{model_name}\n"
        "気持ちを日本語で伝えてください。例：\n"
        "  うきうき   とぼとぼ   嬉しそうに歩いて   もっと怒って\n"
        "違うときは『全然違う』『ちょっと違う』『惜しい』、決めたら『決定』。\n"
        "ヘルプは『?』、終わりは Ctrl-D。",
        f"actorsh digital actor — {n_walks} walks, {model_name}\n"
        "Tell a feeling in Japanese, e.g.:\n"
        "  うきうき   とぼとぼ   嬉しそうに歩いて   もっと怒って\n"
        "Not it? 『全然違う』『ちょっと違う』『惜しい』; done: 『決定』.\n"
        "'?' for help, Ctrl-D to quit.",
    )


def model_name(weighted: bool, policy: str) -> str:
    """e.g. ``重みあり（システム II）・方針 paper``."""
    if weighted:
        return tr(f"重みあり（システム II）・方針 {policy}", f"weighted (System II), policy {policy}")
    return tr(f"重みなし（システム I）・方針 {policy}", f"unweighted (System I), policy {policy}")


def motion_line(record: dict[str, Any]) -> str | None:
    """``▶ 0003  うきうき（喜び）  18:5 › 72:21  m0217  [72 分類]`` for a presented walk."""
    motion = record.get("motion")
    if not motion:
        return None
    name = motion.get("bvh") or ""
    number = name.rsplit("/", 1)[-1].removesuffix(".bvh") if name else "----"
    level = record.get("level")
    where = f"  [{tr(*_LEVEL[level])}]" if level in _LEVEL else ""
    return (f"▶ {number}  {motion['word']}（{basic_name(motion['basic'])}）  "
            f"18:{motion['cluster18']} › 72:{motion['cluster72']}  {motion['id']}{where}")


def turn_lines(record: dict[str, Any], presented: bool) -> list[str]:
    """Plain lines for one turn: the walk (when ``presented``), then the message."""
    lines = []
    if presented:
        line = motion_line(record)
        if line:
            lines.append(line)
    message = record.get("message") or ""
    lines.extend(message.splitlines())
    return lines


def print_turn(console: Any, record: dict[str, Any], presented: bool) -> None:
    """Show one turn on a rich ``Console``."""
    from rich.text import Text

    if presented:
        line = motion_line(record)
        if line:
            console.print(Text(line, style="bold cyan"))
    message = record.get("message") or ""
    if message:
        style = "yellow" if record.get("intent") == "unknown" else ""
        console.print(Text(message, style=style))


def toolbar_text(info: dict[str, Any] | None, turn: int) -> str:
    """``うきうき · 喜び · 18:5 / 72:21 / 213 · 3 手目`` — the walk shown now, for the toolbar.

    ``info`` is :func:`actorsh.shell.session.motion_info` of the walk (``None`` before the first).
    """
    if not info:
        return tr(f" まだ歩行はありません · {turn} 手目 · ? ヘルプ", f" no walk yet · turn {turn} · ? help")
    path = f"18:{info['cluster18']} / 72:{info['cluster72']} / {info['leaf']}"
    return tr(f" {info['word']} · {basic_name(info['basic'])} · {path} · {info['id']} · {turn} 手目",
              f" {info['word']} · {basic_name(info['basic'])} · {path} · {info['id']} · turn {turn}")
