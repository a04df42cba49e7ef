"""What people see: the welcome, one turn's result, the toolbar — as plain text or rich.

Every function takes the turn's JSON object (:func:`actorsh.shell.session.turn_json`), so the
REPL, the script runner without ``--json`` and the tests show the same thing. Lines stay
within 80 columns for typical words (the walk line is ≈ 60 columns).
"""

from __future__ import annotations

from pathlib import Path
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


def walk_name(word: str | None, basic: str | None) -> str:
    """``うきうき（喜び）``; a library label without a basic emotion is just ``elderly``."""
    if not basic:
        return str(word or "-")
    return tr(f"{word}（{basic_name(basic)}）", f"{word} ({basic_name(basic)})") if word else basic_name(basic)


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


def holdings_text(space: Any) -> str:
    """What a search space holds, said plainly: its labels, their walks and basic emotions.

    For an imported library: 「ここにある歩行: active 4（喜び）・elderly 4 …」 and how to reach
    the walks that have no basic emotion (by their label).
    """
    counts: dict[str, list[Any]] = {}
    for word, basic in zip(space.words, space.basics):
        entry = counts.setdefault(word, [0, basic])
        entry[0] += 1
    shown = tr("・", ", ").join(f"{word} {n}" + (tr(f"（{basic_name(basic)}）", f" ({basic_name(basic)})") if basic else "")
                               for word, (n, basic) in sorted(counts.items()))
    if len(counts) > 12:
        shown = tr(f"{len(counts)} 種類のラベルの歩行 {space.n_walks}", f"{space.n_walks} walks of {len(counts)} labels")
    unmapped = sorted(word for word, (_, basic) in counts.items() if not basic)
    text = tr(f"ここにある歩行: {shown}。", f"Walks here: {shown}.")
    if unmapped:
        text += tr(f"基本感情のない歩行はラベル名で呼べます（例: {unmapped[0]}）。",
                   f" Walks without a basic emotion are reached by their label (e.g. {unmapped[0]}).")
    return text


def model_name(weighted: bool, policy: str) -> str:
    """e.g. ``重みあり（システム II）・方針 paper``."""
    if weighted:
        return tr(f"重みあり（システム II）・方針 {policy}", f"weighted (System II), policy {policy}")
    return tr(f"重みなし（システム I）・方針 {policy}", f"unweighted (System I), policy {policy}")


def walk_legend(motion: dict[str, Any] | None = None, width: int = 78) -> str:
    """How to read a walk line and the toolbar (with the first walk, and in the help).

    ``motion`` (a ``--json`` ``motion`` object) gives the example numbers, else 18:5 › 72:21;
    the text is wrapped to ``width`` terminal columns.
    """
    from actorsh.textwidth import wrap

    c18, c72, walk = (motion["cluster18"], motion["cluster72"], motion["id"]) if motion else (5, 21, "m0217")
    text = tr(
        f"読み方: 18:{c18} › 72:{c72} は、木を 18 に分けたときの {c18} 番、72 に分けたときの {c72} 番のグループ。"
        f" {walk} は歩行の番号。 [最初] その言葉の最初の歩行 / [18 分類] 別の大きなグループへ /"
        " [72 分類] 近いグループへ / [隣] すぐ隣の歩き方 / [強さ] 強さを変えた歩行。"
        " 下の帯の『並び 213/450』は木の葉の並びでの位置（近い番号ほど似た歩き方）。",
        f"How to read it: 18:{c18} › 72:{c72} = group {c18} of the tree cut into 18, group {c72} of the cut into 72."
        f" {walk} = the walk's id. [first] the word's first walk / [18-level] another big group /"
        " [72-level] a nearby group / [adjacent] the walk right next to it / [degree] stronger or milder."
        " In the bar below, 'order 213/450' = the place in the tree's leaf order (close numbers walk alike).",
    )
    first, *rest = wrap(text, width - 2)
    return "\n".join([first, *("  " + line for line in rest)])


def short_path(path: str | None, cwd: Path | None = None) -> str:
    """``path`` relative to the working folder when it is inside it, else its file name."""
    if not path:
        return "----"
    target = Path(path)
    try:
        return str(target.resolve().relative_to((cwd or Path.cwd()).resolve()))
    except (ValueError, OSError):
        return target.name


def motion_line(record: dict[str, Any]) -> str | None:
    """``▶ 0003.bvh  うきうき（喜び）  18:5 › 72:21  m0217  [72 分類]`` for a presented walk.

    The file is named by :func:`short_path` (relative to the working folder, or its name in
    the session folder announced with the first walk).
    """
    motion = record.get("motion")
    if not motion:
        return None
    level = record.get("level")
    where = f"  [{tr(*_LEVEL[level])}]" if level in _LEVEL else ""
    return (f"▶ {short_path(motion.get('bvh'))}  {walk_name(motion['word'], motion['basic'])}  "
            f"18:{motion['cluster18']} › 72:{motion['cluster72']}  {motion['id']}{where}")


def folder_line(record: dict[str, Any]) -> str | None:
    """Where the walks go, said once with the first walk: ``BVH の書き出し先: DIR（最新は latest.bvh）``."""
    motion = record.get("motion")
    if not motion or not motion.get("bvh"):
        return None
    folder = Path(motion["bvh"]).parent
    return tr(f"BVH の書き出し先: {folder}（いちばん新しい歩行は latest.bvh）",
              f"BVH files go to {folder} (the newest walk is also latest.bvh)")


def turn_lines(record: dict[str, Any], presented: bool, first: bool = False) -> list[str]:
    """Plain lines for one turn: the walk (when ``presented``), then the message.

    ``first``: this is the session's first walk line, so the output folder and the
    :func:`walk_legend` follow it.
    """
    lines = []
    line = motion_line(record) if presented else None
    if line:
        lines.append(line)
        if first:
            lines.extend(filter(None, [folder_line(record), *walk_legend(record.get("motion")).splitlines()]))
    message = record.get("message") or ""
    lines.extend(message.splitlines())
    return lines


def print_turn(console: Any, record: dict[str, Any], presented: bool, first: bool = False) -> None:
    """Show one turn on a rich ``Console`` (``first``: add the legend, see :func:`turn_lines`)."""
    from rich.text import Text

    line = motion_line(record) if presented else None
    if line:
        console.print(Text(line, style="bold cyan"))
        if first:
            console.print(Text(walk_legend(record.get("motion")), style="dim"))
    message = record.get("message") or ""
    if message:
        style = "yellow" if record.get("intent") == "unknown" else ""
        console.print(Text(message, style=style))


def toolbar_text(info: dict[str, Any] | None, turn: int, total: int | None = None) -> str:
    """`` うきうき（喜び） · 18:5 › 72:21 · 並び 213/450 · m0217 · 3 手目`` — the walk shown now.

    ``info`` is :func:`actorsh.shell.session.motion_info` of the walk (``None`` before the
    first); ``total`` the number of walks (the leaf order's length). The notation is the walk
    line's, explained by :func:`walk_legend`.
    """
    if not info:
        return tr(f" まだ歩行はありません · {turn} 手目 · ? ヘルプ", f" no walk yet · turn {turn} · ? help")
    where = f"18:{info['cluster18']} › 72:{info['cluster72']}"
    order = f"{info['leaf']}/{total}" if total else f"{info['leaf']}"
    name = walk_name(info["word"], info["basic"])
    return tr(f" {name} · {where} · 並び {order} · {info['id']} · {turn} 手目",
              f" {name} · {where} · order {order} · {info['id']} · turn {turn}")
