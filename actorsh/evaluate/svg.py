"""The study's curves as SVG, drawn by our own code: anytime distances and Kaplan–Meier.

``anytime.svg``: per cell (rows: kinds of target, columns: kinds of person) the mean
best-so-far distance after ``k`` turns for every system, its 95 % band, and the oracle (the
nearest corpus walk, dashed). ``criterion.svg``: the Kaplan–Meier share of searches that have
not yet shown a walk within 1.1 × the oracle's distance, after ``k`` turns. Written
atomically (:func:`actorsh.atomic.write_text_atomic`).
"""

from __future__ import annotations

from html import escape
from pathlib import Path
from typing import Any, Mapping, Sequence

from actorsh.atomic import write_text_atomic

COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f")
FONT = "Noto Sans CJK JP, Hiragino Sans, Yu Gothic, Meiryo, sans-serif"
PANEL_W, PANEL_H, MARGIN = 260, 190, 44


def _grid(summary: Mapping[str, Any]) -> tuple[list[str], list[str], list[str]]:
    keys = list(summary["cells"])
    people = list(dict.fromkeys(k.split("/")[0] for k in keys))
    targets = list(dict.fromkeys(k.split("/")[1] for k in keys))
    systems = list(summary["cells"][keys[0]]) if keys else []
    return people, targets, systems


def _polyline(points: Sequence[tuple[float, float]], colour: str, dash: str = "", width: float = 1.6) -> str:
    path = " ".join(f"{x:.1f},{y:.1f}" for x, y in points)
    extra = f' stroke-dasharray="{dash}"' if dash else ""
    return f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="{width}"{extra}/>'


def _panel(x0: float, y0: float, title: str, y_max: float, horizon: int, series: list[tuple[str, str, list, list]],
           oracle: float | None, y_label: str, step: bool) -> list[str]:
    """One panel: axes, bands, curves. ``series``: (name, colour, values, band)."""
    w, h = PANEL_W - MARGIN, PANEL_H - MARGIN
    sx = lambda k: x0 + MARGIN + (k - (0 if step else 1)) / max(1, horizon - (0 if step else 1)) * (w - 8)  # noqa: E731
    sy = lambda v: y0 + 18 + (1.0 - min(max(v, 0.0), y_max) / y_max) * (h - 18)  # noqa: E731
    out = [f'<text x="{x0 + MARGIN}" y="{y0 + 12}" font-size="11" font-weight="bold">{escape(title)}</text>',
           f'<rect x="{x0 + MARGIN}" y="{y0 + 18}" width="{w - 8}" height="{h - 18}" fill="none" stroke="#999"/>']
    for frac in (0.0, 0.5, 1.0):
        v = y_max * frac
        out.append(f'<text x="{x0 + MARGIN - 4}" y="{sy(v) + 3:.1f}" font-size="9" text-anchor="end">{v:.2f}</text>')
    for k in sorted({0 if step else 1, horizon // 2, horizon}):
        out.append(f'<text x="{sx(k):.1f}" y="{y0 + h + 12}" font-size="9" text-anchor="middle">{k}</text>')
    out.append(f'<text x="{x0 + 10}" y="{y0 + 18 + (h - 18) / 2:.1f}" font-size="9" '
               f'transform="rotate(-90 {x0 + 10} {y0 + 18 + (h - 18) / 2:.1f})" text-anchor="middle">{escape(y_label)}</text>')
    for name, colour, values, band in series:
        ks = list(range(0 if step else 1, (0 if step else 1) + len(values)))
        if band:
            upper = [(sx(k), sy(b[1])) for k, b in zip(ks, band) if b[1] is not None]
            lower = [(sx(k), sy(b[0])) for k, b in zip(ks, band) if b[0] is not None]
            if upper and lower:
                pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in upper + lower[::-1])
                out.append(f'<polygon points="{pts}" fill="{colour}" fill-opacity="0.12" stroke="none"/>')
        points: list[tuple[float, float]] = []
        for k, v in zip(ks, values):
            if v is None:
                continue
            if step and points:
                points.append((sx(k), points[-1][1]))
            points.append((sx(k), sy(v)))
        out.append(_polyline(points, colour))
    if oracle is not None:
        out.append(_polyline([(sx(1), sy(oracle)), (sx(horizon), sy(oracle))], "#000", "4 3", 1.0))
    return out


def _document(panels: list[str], legend: list[tuple[str, str]], columns: int, rows: int, title: str) -> str:
    width = columns * PANEL_W + 20
    height = rows * PANEL_H + 60
    items = [f'<text x="10" y="18" font-size="13" font-weight="bold">{escape(title)}</text>']
    for i, (name, colour) in enumerate(legend):
        x = 10 + i * 120
        dash = ' stroke-dasharray="4 3"' if colour == "#000" else ""
        items.append(f'<line x1="{x}" y1="34" x2="{x + 22}" y2="34" stroke="{colour}" stroke-width="2"{dash}/>')
        items.append(f'<text x="{x + 26}" y="38" font-size="11">{escape(name)}</text>')
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" '
            f'font-family="{FONT}">\n<rect width="100%" height="100%" fill="white"/>\n'
            + "\n".join(items + panels) + "\n</svg>\n")


def curves_svg(summary: Mapping[str, Any], which: str, english: bool = False) -> str:
    """``which`` = ``anytime`` or ``criterion``: the SVG text (module docstring)."""
    people, targets, systems = _grid(summary)
    colours = {name: COLOURS[i % len(COLOURS)] for i, name in enumerate(systems)}
    step = which == "criterion"
    panels: list[str] = []
    y_max = 1.0
    if not step:
        y_max = max((v for key in summary["cells"] for s in systems
                     for v in summary["cells"][key][s]["curve"][:1] if v is not None), default=1.0) * 1.1
    for r, tk in enumerate(targets):
        for c, pk in enumerate(people):
            body = summary["cells"].get(f"{pk}/{tk}")
            if body is None:
                continue
            series = []
            for name in systems:
                stats = body[name]
                if step:
                    series.append((name, colours[name], stats["survival"], []))
                else:
                    series.append((name, colours[name], stats["curve"], stats["curve_ci"]))
            oracle = None if step else body[systems[0]]["oracle"]
            label = ("not yet within 1.1 d*" if english else "基準未到達の割合") if step else (
                "best-so-far distance" if english else "最良距離")
            panels += _panel(10 + c * PANEL_W, 44 + r * PANEL_H, f"{pk} / {tk}", y_max, len(body[systems[0]]["curve"]),
                             series, oracle, label, step)
    legend = [(n, colours[n]) for n in systems] + ([] if step else [("oracle d*" if english else "最良コーパス d*", "#000")])
    title = ("Turns until a walk within 1.1 × the nearest corpus walk's distance (Kaplan–Meier)" if english else
             "d* の 1.1 倍以内の歩行が出るまでの手数（Kaplan–Meier）") if step else (
        "Best-so-far distance to the target after k turns (95 % band)" if english else
        "k 手目までの最良距離（95 % 区間）")
    return _document(panels, legend, max(1, len(people)), max(1, len(targets)), title)


def write_curves(folder: Path, summary: Mapping[str, Any], english: bool = False) -> list[Path]:
    """Write ``anytime.svg`` and ``criterion.svg`` into ``folder`` (created)."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for which, name in (("anytime", "anytime.svg"), ("criterion", "criterion.svg")):
        path = folder / name
        write_text_atomic(path, curves_svg(summary, which, english))
        paths.append(path)
    return paths
