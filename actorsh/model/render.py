"""Views of a model for people and programs: text dendrogram, SVG, JSON, weight bars.

All functions are pure: they take an :class:`~actorsh.model.emotion.EmotionModel` and return
text or a dict; the command decides where it goes.
"""

from __future__ import annotations

import math
from typing import Sequence
from xml.sax.saxutils import escape

import numpy as np

from actorsh.i18n import tr
from actorsh.model.emotion import EmotionModel
from actorsh.model.tree import CutTree
from actorsh.textwidth import display_width, wrap


def _check_level(model: EmotionModel, level: int) -> None:
    model.clusters(level)  # raises ValueError for a level other than 18 / 72


# --------------------------------------------------------------------------- JSON
def model_json(model: EmotionModel, level: int) -> dict:
    """The cut at ``level`` as a JSON-ready dict.

    Returns
    -------
    dict
        ``{"weighted": bool, "level": n, "motions": N, "clusters": [{"id", "size", "label",
        "counts": {class: n}}]}``, clusters in leaf order; ``level`` is the requested level
        (18 or 72) even when a small corpus has fewer clusters.
    """
    _check_level(model, level)
    clusters = []
    for cid in model.clusters_in_leaf_order(level):
        counts = model.cluster_counts(level, cid)
        clusters.append({"id": cid, "size": int(sum(counts.values())),
                         "label": model.label_of_cluster(level, cid), "counts": counts})
    return {"weighted": model.weighted, "level": level, "motions": model.n_motions, "clusters": clusters}


# --------------------------------------------------------------------------- legend
FONT_FAMILY = ("'Noto Sans CJK JP', 'Noto Sans JP', 'Hiragino Sans', 'Hiragino Kaku Gothic ProN', "
               "'Yu Gothic', YuGothic, Meiryo, 'Source Han Sans JP', sans-serif")
"""CSS font stack of the SVG (and the web view): Japanese fonts first, so no text renders as boxes."""


def class_name(name: str) -> str:
    """A class in the current language: a basic emotion's name (喜び), else the label itself."""
    from actorsh.nlu.basics import label

    try:
        return label(name)
    except KeyError:
        return name


def legend(model: EmotionModel) -> str:
    """What the cluster labels mean: ``J = 喜び …; J = ≥ 2/3 of its walks, (J) = ≥ 1/3``."""
    from actorsh.model.labels import BASIC_EMOTIONS

    letters = model.letters
    pairs = tr("・", ", ").join(f"{letters[c]} {class_name(c)}" for c in model.classes)
    example = letters[model.classes[0]] if model.classes else "J"
    kind = "感情" if set(model.classes) <= set(BASIC_EMOTIONS) else "ラベル"
    return tr(
        f"ラベル: {pairs}。{example} = そのグループの歩行の 2/3 以上がその{kind}、"
        f"({example}) = 最も多い{kind}が 1/3 以上 2/3 未満、空欄 = どの{kind}も 1/3 未満（論文の規則）。",
        f"labels: {pairs}. {example} = at least 2/3 of the group's walks have that class, "
        f"({example}) = the most frequent class has 1/3 to 2/3, blank = none reaches 1/3 (the paper's rule).",
    )


# --------------------------------------------------------------------------- geometry
def _node_rows(tree: CutTree) -> np.ndarray:
    """Row of every node (clusters 0 … c−1 at rows 0 … c−1, merges midway between children)."""
    c = tree.n_clusters
    rows = np.zeros(2 * c - 1, dtype=float)
    rows[:c] = np.arange(c)
    for r, (a, b) in enumerate(tree.children):
        rows[c + r] = (rows[a] + rows[b]) / 2.0
    return rows


def _heights(tree: CutTree) -> np.ndarray:
    c = tree.n_clusters
    return np.concatenate([np.zeros(c), tree.heights])


# --------------------------------------------------------------------------- text
_GLYPH_UP_DOWN = "│"


def text_layout(tree: CutTree, columns: int) -> tuple[np.ndarray, np.ndarray]:
    """Row and column of every node of the sideways text dendrogram.

    Clusters sit at column 0 on rows ``0 … c−1``; a merge sits at column
    ``round(height / max height · (columns − 1))``, pushed right when rounding would put it on
    or left of a child's column, on the row midway (rounded down) between its children.

    Returns
    -------
    rows, cols : np.ndarray
        Shape ``(2c − 1,)`` each, int: clusters first, then merges in linkage order.
    """
    c = tree.n_clusters
    heights = _heights(tree)
    top = float(heights.max()) if c > 1 else 0.0
    col = np.zeros(2 * c - 1, dtype=int)
    row = np.zeros(2 * c - 1, dtype=int)
    row[:c] = np.arange(c)
    for r, (a, b) in enumerate(tree.children):
        node = c + r
        wanted = int(round(heights[node] / top * (columns - 1))) if top > 0 else 1
        col[node] = max(wanted, col[a] + 1, col[b] + 1)
        row[node] = (row[a] + row[b]) // 2
    return row, col


def _text_grid(tree: CutTree, columns: int) -> list[list[str]]:
    """Box-drawing dendrogram, leaves as rows, height growing to the right."""
    c = tree.n_clusters
    row, col = text_layout(tree, columns)
    width = max(columns, int(col.max()) + 1)
    grid = [[" "] * width for _ in range(c)]
    root = 2 * c - 2
    for r, (a, b) in enumerate(tree.children):
        node = c + r
        cn, ra, rb, rn = col[node], row[a], row[b], row[node]
        for child, rc in ((a, ra), (b, rb)):
            start = col[child] if child < c else col[child] + 1
            for x in range(start, cn):
                grid[rc][x] = "─"
        for y in range(ra + 1, rb):
            grid[y][cn] = _GLYPH_UP_DOWN
        grid[ra][cn] = "┐"
        grid[rb][cn] = "┘"
        if node == root:
            grid[rn][cn] = "┐" if rn == ra else _GLYPH_UP_DOWN
        else:
            grid[rn][cn] = "┬" if rn == ra else "├"
    if c == 1:
        grid[0][0] = "─"
    return grid


def render_tree_text(model: EmotionModel, level: int, width: int = 80) -> str:
    """The paper's Figs. 1–2 drawn sideways in text.

    Each row is one cluster of the cut (top = leftmost in leaf order): its id, its label by
    the 2/3–1/3 rule and its number of walks; to the right the Ward tree above the cut, the
    column of a merge proportional to its height (dissimilarity). Clusters start at column
    0; a merge is pushed right by one column when rounding would put it on its child's column.

    Parameters
    ----------
    model
        The model.
    level
        18 or 72.
    width
        Target line width (the tree uses what the row prefix leaves).
    """
    _check_level(model, level)
    tree = model.cut_tree(level)
    ids = model.clusters_in_leaf_order(level)
    labels = [model.label_of_cluster(level, cid) for cid in ids]
    sizes = [len(model.cluster_members(level, cid)) for cid in ids]
    lab_w = max([3] + [len(s) for s in labels])
    id_w = len(str(len(ids)))
    size_w = max(4, len(str(max(sizes) if sizes else 0)))
    prefix_w = id_w + 1 + lab_w + 1 + size_w + 1
    columns = max(10, width - prefix_w)
    grid = _text_grid(tree, columns)
    variant = tr("重みあり", "weighted") if model.weighted else tr("重みなし", "unweighted")
    head = tr(f"Ward 木({variant}): {model.n_motions} 歩行 → {len(ids)} クラスター",
              f"Ward tree ({variant}): {model.n_motions} walks → {len(ids)} clusters")
    caption = tr("番号 ラベル 歩行数 | 右へ行くほど非類似度が大きい",
                 "id label walks | merge height (dissimilarity) grows to the right")
    lines = [head, caption]
    for cid, label, size, cells in zip(ids, labels, sizes, grid):
        lines.append(f"{cid:>{id_w}} {label:<{lab_w}} {size:>{size_w}} " + "".join(cells).rstrip())
    top = float(tree.heights.max()) if tree.heights.size else 0.0
    axis_left, axis_right = "0", f"{top:.3g}"
    gap = max(1, columns - len(axis_left) - len(axis_right))
    lines.append(" " * prefix_w + axis_left + " " * gap + axis_right)
    lines.extend(wrap(legend(model), width))
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- SVG
_CLASS_COLOURS = {"J": "#d4a000", "S": "#2f6db5", "A": "#c8322b", "F": "#6c3fa0"}


def render_svg(model: EmotionModel, level: int) -> str:
    """A dendrogram picture (SVG 1.1 text): leaves at the bottom, height = dissimilarity.

    Under every leaf: its number of walks and its label (coloured by the labelled class).
    """
    _check_level(model, level)
    tree = model.cut_tree(level)
    ids = model.clusters_in_leaf_order(level)
    c = tree.n_clusters
    step = 34.0 if c <= 24 else 16.0
    font = 12 if c <= 24 else 8
    left, right, top_m, plot_h, bottom_m = 64.0, 16.0, 40.0, 320.0, 76.0
    width = left + right + step * max(c, 1)
    height = top_m + plot_h + bottom_m
    heights = _heights(tree)
    hmax = float(heights.max()) if c > 1 and heights.max() > 0 else 1.0
    xs = np.zeros(2 * c - 1)
    xs[:c] = left + (np.arange(c) + 0.5) * step
    for r, (a, b) in enumerate(tree.children):
        xs[c + r] = (xs[a] + xs[b]) / 2.0

    def y_of(h: float) -> float:
        return top_m + plot_h * (1.0 - h / hmax)

    variant = tr("重みあり", "weighted") if model.weighted else tr("重みなし", "unweighted")
    title = tr(f"感情表出モデル({variant}、{c} クラスター、{model.n_motions} 歩行)",
               f"Emotion expression model ({variant}, {c} clusters, {model.n_motions} walks)")
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
        f'viewBox="0 0 {width:.0f} {height:.0f}" font-family="{FONT_FAMILY}">',
        f"<title>{escape(title)}</title>",
        f'<rect x="0" y="0" width="{width:.0f}" height="{height:.0f}" fill="white"/>',
        f'<text x="{width / 2:.1f}" y="22" text-anchor="middle" font-size="14">{escape(title)}</text>',
    ]
    # axis
    out.append(f'<line x1="{left - 8:.1f}" y1="{y_of(0):.1f}" x2="{left - 8:.1f}" y2="{y_of(hmax):.1f}" '
               'stroke="#444" stroke-width="1"/>')
    for tick in ticks(hmax):
        y = y_of(tick)
        out.append(f'<line x1="{left - 12:.1f}" y1="{y:.1f}" x2="{left - 8:.1f}" y2="{y:.1f}" stroke="#444"/>')
        out.append(f'<text x="{left - 14:.1f}" y="{y + 4:.1f}" text-anchor="end" font-size="10">{tick:g}</text>')
    out.append(f'<text x="14" y="{top_m + plot_h / 2:.1f}" font-size="11" text-anchor="middle" '
               f'transform="rotate(-90 14 {top_m + plot_h / 2:.1f})">{escape(tr("非類似度", "dissimilarity"))}</text>')
    # links
    parts = []
    for r, (a, b) in enumerate(tree.children):
        yn = y_of(heights[c + r])
        parts.append(f"M{xs[a]:.1f},{y_of(heights[a]):.1f}V{yn:.1f}H{xs[b]:.1f}V{y_of(heights[b]):.1f}")
    if parts:
        out.append(f'<path d="{" ".join(parts)}" fill="none" stroke="#222" stroke-width="1.2"/>')
    # leaves
    for i, cid in enumerate(ids):
        label = model.label_of_cluster(level, cid)
        size = len(model.cluster_members(level, cid))
        colour = _CLASS_COLOURS.get(label.strip("()"), "#555")
        x = xs[i]
        out.append(f'<circle cx="{x:.1f}" cy="{y_of(0):.1f}" r="2.5" fill="{colour}"/>')
        out.append(f'<text x="{x:.1f}" y="{y_of(0) + 16:.1f}" text-anchor="middle" font-size="{font}">{size}</text>')
        if label:
            out.append(f'<text x="{x:.1f}" y="{y_of(0) + 16 + font + 4:.1f}" text-anchor="middle" '
                       f'font-size="{font}" fill="{colour}" font-weight="bold">{escape(label)}</text>')
    key_y = y_of(0) + 16 + 2 * font + 18
    key_x = left
    for name in model.classes:  # the colour key: letter, then the class in words
        letter = model.letters[name]
        colour = _CLASS_COLOURS.get(letter, "#555")
        text = f"{letter} {class_name(name)}"
        out.append(f'<text x="{key_x:.1f}" y="{key_y:.1f}" font-size="11" fill="{colour}" font-weight="bold">'
                   f"{escape(text)}</text>")
        key_x += 16 + 6.5 * display_width(text)
    note = tr("(X) = 1/3 以上 2/3 未満", "(X) = 1/3 to 2/3")
    out.append(f'<text x="{key_x:.1f}" y="{key_y:.1f}" font-size="11" fill="#444">{escape(note)}</text>')
    out.append(f"<desc>{escape(legend(model))}</desc>")
    out.append("</svg>")
    return "\n".join(out) + "\n"


def ticks(top: float, count: int = 5) -> list[float]:
    """Round tick values in ``[0, top]``."""
    if top <= 0:
        return [0.0]
    raw = top / count
    mag = 10 ** math.floor(math.log10(raw))
    step = min((s * mag for s in (1, 2, 2.5, 5, 10) if s * mag >= raw), default=raw)
    return [round(i * step, 10) for i in range(int(top / step) + 1)]


# --------------------------------------------------------------------------- weights
def default_dof_names(model: EmotionModel) -> list[str]:
    """Our skeleton's DOF names when the model has 40 DOFs, else ``dof0 … dofK−1``."""
    from actorsh.motion.skeleton import DOF_NAMES

    if model.n_dofs == len(DOF_NAMES):
        return list(DOF_NAMES)
    return [f"dof{k}" for k in range(model.n_dofs)]


_PARTIAL = " ▏▎▍▌▋▊▉"


def _bar(fraction: float, cells: int) -> str:
    eighths = int(round(max(0.0, min(1.0, fraction)) * cells * 8))
    return "█" * (eighths // 8) + (_PARTIAL[eighths % 8] if eighths % 8 else "")


def render_weights(model: EmotionModel, dof_names: Sequence[str] | None = None, width: int = 80) -> str:
    """``F_k`` per DOF as a horizontal bar chart (DOF order, bars scaled to the largest)."""
    names = list(dof_names) if dof_names is not None else default_dof_names(model)
    if len(names) != model.n_dofs:
        raise ValueError(f"{len(names)} names for {model.n_dofs} DOFs")
    values = model.f_ratio
    name_w = max(len(n) for n in names) if names else 4
    texts = [f"{v:.3g}" for v in values]
    val_w = max(len(t) for t in texts) if texts else 1
    cells = max(10, width - name_w - val_w - 3)
    top = float(values.max()) if values.size and values.max() > 0 else 1.0
    applied = tr("重みとして使用", "used as the weights") if model.weighted else tr(
        "重みなしモデルなので未使用", "not used (unweighted model)")
    classes = tr("・", ", ").join(class_name(c) for c in model.classes)
    lines = wrap(tr(f"分散比 F_k = σ²_B/σ²_W（関節・軸ごと。クラス: {classes}。{applied}）。"
                    "大きいほど、その動きはクラスの間で違う（感情をよく表す）。",
                    f"variance ratio F_k = σ²_B/σ²_W per joint axis (classes: {classes}; {applied}). The larger, "
                    "the more that motion differs between the classes (the more it shows the emotion)."), width)
    for name, text, value in zip(names, texts, values):
        lines.append(f"{name:<{name_w}} {text:>{val_w}} {_bar(value / top, cells)}".rstrip())
    return "\n".join(lines) + "\n"


def weights_json(model: EmotionModel, dof_names: Sequence[str] | None = None) -> dict:
    """``{"weighted": bool, "classes": [...], "dofs": [{"name": str, "F": float}]}`` in DOF order."""
    names = list(dof_names) if dof_names is not None else default_dof_names(model)
    return {"weighted": model.weighted, "classes": list(model.classes),
            "dofs": [{"name": n, "F": float(v)} for n, v in zip(names, model.f_ratio)]}
