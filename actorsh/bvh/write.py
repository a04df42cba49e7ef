"""Writing BVH: the exact bytes actorsh emits, and the checks made before them.

:func:`format_bvh` / :func:`write_bvh` write the byte layout that Blender, three.js and
bvhacker all read: tabs, braces on their own lines, LF, no BOM, ``%.6f`` numbers,
``-0.000000`` normalised, ``Frame Time`` with 7 decimals. Output is a fixed point:
write → read → write gives the same bytes. The frame lines (``motion`` of shape ``(F, C)``)
are formatted with NumPy integer arithmetic, the HIERARCHY once per skeleton.
:func:`convention_problems` says how a document departs from actorsh's layout (DESIGN §3);
:class:`BvhWriteError` is raised for anything that cannot be written.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np

from actorsh.atomic import write_text_atomic
from actorsh.bvh.document import CHANNEL_NAMES, DEFAULT_ROTATION_ORDER, BvhDocument, root_channels, rotation_channels
from actorsh.bvh.syntax import NAME_PATTERN, TOKEN
from actorsh.errors import OutputError


class BvhWriteError(OutputError, ValueError):
    """A document that cannot be written as a correct BVH file (NaN, bad layout, …)."""


def _fmt(value: float) -> str:
    """``%.6f`` without locale and without negative zero."""
    text = f"{value:.6f}"
    return "0.000000" if text == "-0.000000" else text


def _fmt_row(values: Sequence[float] | np.ndarray) -> str:
    """Numbers of one OFFSET or frame line, single spaces."""
    return " ".join(map(_fmt, values))


def _motion_text(motion: np.ndarray) -> str:
    """All frame lines at once, each ``%.6f`` value single-spaced, ending in a newline.

    The bytes are exactly those of :func:`_fmt_row` per line (``%.6f``, negative zero
    normalised), but the digits are produced with NumPy integer arithmetic into one character
    array instead of one Python formatting call per value: this is the hot path of every walk
    written (≈10× faster for a 4-second walk). A row holding a value whose rounding is a
    near-tie, or a magnitude of 10⁹ or more, is formatted by Python instead, so the result never
    depends on the fast path.
    """
    frames, columns = motion.shape
    if columns == 0:
        return "\n" * frames
    with np.errstate(over="ignore", invalid="ignore"):  # huge values overflow: those rows are redone
        scaled = motion * 1e6
        micro = np.rint(scaled)
        magnitude = np.abs(micro)
        # Rows the integer path cannot vouch for: values of 10⁹ or more, or halfway cases where
        # rounding the product may differ from rounding the exact binary value.
        doubtful = np.any(~(magnitude < 1e15) | (np.abs(np.abs(scaled - np.trunc(scaled)) - 0.5) < 1e-6), axis=1)
    whole = np.where(magnitude < 1e15, magnitude, 0.0).astype(np.int64)
    integer, fraction = np.divmod(whole, 1_000_000)
    integer = np.minimum(integer, 999_999_999)  # such rows are doubtful and redone below
    negative = micro < 0  # rounds to a nonzero negative, so "-0.000000" never arises
    int_digits = np.ones(integer.shape, dtype=np.int8)
    for power in range(1, 9):
        int_digits += integer >= 10**power
    start = 10 - int_digits - negative  # first used position of each 18-byte cell
    cells = frames * columns
    # Position-major layout: every write below is a contiguous 1-D gather of N cells.
    chars = np.empty((18, cells), dtype=np.uint8)
    digit_groups = (fraction % 1000, fraction // 1000, integer % 1000, (integer // 1000) % 1000, integer // 1_000_000)
    first_positions = (14, 11, 7, 4, 1)
    for group, first in zip(digit_groups, first_positions):
        flat = group.reshape(-1)
        for offset in range(3):
            chars[first + offset] = _DIGIT_TABLES[offset][flat]
    chars[10] = ord(".")
    chars[0] = ord(" ")
    chars[17] = ord(" ")
    chars[17, columns - 1 :: columns] = ord("\n")
    flat_start = start.reshape(-1)
    negatives = np.flatnonzero(negative.reshape(-1))
    chars[flat_start[negatives], negatives] = ord("-")
    # Back to cell-major order (one contiguous copy), then drop each cell's unused lead.
    cell_major = np.ascontiguousarray(chars.T)
    keep = np.arange(18)[None, :] >= flat_start[:, None]
    lines = cell_major[keep].tobytes().decode("ascii").split("\n")[:-1]
    for row in np.flatnonzero(doubtful):
        lines[row] = _fmt_row(motion[row])
    return "\n".join(lines) + "\n"


_DIGIT_TABLES = tuple(
    np.array([ord(f"{n:03d}"[position]) for n in range(1000)], dtype=np.uint8) for position in range(3)
)
"""ASCII of the hundreds, tens and units digit of 0…999: three arrays of shape ``(1000,)``."""


def convention_problems(doc: BvhDocument, rotation_order: str = DEFAULT_ROTATION_ORDER) -> list[tuple[str, str]]:
    """How ``doc`` departs from actorsh's output layout (DESIGN §3), as ``(ja, en)`` pairs.

    Checks: one root, root OFFSET 0 and channels ``X/Y/Zposition`` + ``rotation_order``,
    every other joint exactly the three rotation channels, unique names matching
    :data:`NAME_PATTERN`, an End Site on every leaf.
    """
    problems: list[tuple[str, str]] = []
    roots = [joint for joint in doc.joints if joint.parent < 0]
    if len(roots) != 1:
        problems.append((f"ROOT は 1 つでなければなりません（{len(roots)} 個）", f"there must be exactly one ROOT, not {len(roots)}"))
    seen: set[str] = set()
    has_child = {joint.parent for joint in doc.joints}
    for j, joint in enumerate(doc.joints):
        if not NAME_PATTERN.fullmatch(joint.name):
            problems.append((f"関節名 {joint.name!r} は [A-Za-z][A-Za-z0-9_]* に合いません", f"joint name {joint.name!r} does not match [A-Za-z][A-Za-z0-9_]*"))
        if joint.name in seen:
            problems.append((f"関節名 {joint.name!r} が重複しています", f"joint name {joint.name!r} is used twice"))
        seen.add(joint.name)
        if joint.parent < 0:
            if np.any(joint.offset != 0.0):
                problems.append((f"ROOT {joint.name} の OFFSET は 0 0 0 でなければなりません", f"ROOT {joint.name} must have OFFSET 0 0 0"))
            if joint.channels != root_channels(rotation_order):
                problems.append((f"ROOT {joint.name} のチャンネルは {' '.join(root_channels(rotation_order))} でなければなりません", f"ROOT {joint.name} channels must be {' '.join(root_channels(rotation_order))}"))
        elif joint.channels != rotation_channels(rotation_order):
            problems.append((f"関節 {joint.name} のチャンネルは {' '.join(rotation_channels(rotation_order))} でなければなりません", f"joint {joint.name} channels must be {' '.join(rotation_channels(rotation_order))}"))
        if j not in has_child and joint.end_site is None:
            problems.append((f"末端の関節 {joint.name} に End Site がありません", f"leaf joint {joint.name} has no End Site"))
    return problems


def _check_structure(doc: BvhDocument) -> None:
    """Raise :class:`BvhWriteError` for a hierarchy that cannot be written."""
    if not doc.joints:
        raise BvhWriteError("関節が 1 つもありません", "the document has no joints")
    if doc.n_channels == 0:
        raise BvhWriteError("チャンネルが 1 つもありません（フレームの行が空になります）", "the document has no channels (frame lines would be empty)")
    stack: list[int] = []
    for j, joint in enumerate(doc.joints):
        if not joint.name or TOKEN.fullmatch(joint.name) is None or joint.name in "{}":
            raise BvhWriteError(f"関節名 {joint.name!r} は書けません（空白や括弧を含まない名前にしてください）", f"joint name {joint.name!r} cannot be written (no whitespace or braces)")
        for name in joint.channels:
            if name not in CHANNEL_NAMES:
                raise BvhWriteError(f"関節 {joint.name} のチャンネル名 {name!r} は不正です", f"joint {joint.name} has an invalid channel name {name!r}")
        # Depth-first order: the parent must be an open ancestor of this joint.
        while stack and stack[-1] != joint.parent:
            stack.pop()
        if joint.parent >= 0 and not stack:
            raise BvhWriteError(f"関節 {joint.name} が深さ優先の順に並んでいません", f"joint {joint.name} is not in depth-first order after its parent")
        stack.append(j)
        for label, vector in (("OFFSET", joint.offset), ("End Site", joint.end_site)):
            if vector is not None and not np.all(np.isfinite(vector)):
                raise BvhWriteError(f"関節 {joint.name} の {label} に有限でない値があります", f"joint {joint.name} has a non-finite {label}")


def _check_motion(doc: BvhDocument) -> None:
    """Raise :class:`BvhWriteError` for frames, Frame Time or values that cannot be written."""
    if doc.n_frames < 1:
        raise BvhWriteError("フレームが 0 です（1 フレーム以上必要です）", "the document has 0 frames (at least 1 is needed)")
    if not (math.isfinite(doc.frame_time) and f"{doc.frame_time:.7f}" != "0.0000000" and doc.frame_time > 0):
        raise BvhWriteError(f"Frame Time {doc.frame_time!r} は正の有限値でなければなりません", f"Frame Time {doc.frame_time!r} must be a positive finite number (≥ 5e-8)")
    if np.isfinite(doc.motion).all():
        return
    bad = np.argwhere(~np.isfinite(doc.motion))
    if bad.size:
        frame, column = (int(v) for v in bad[0])
        joint_name, channel = _column_owner(doc, column)
        raise BvhWriteError(
            f"フレーム {frame} の {joint_name}.{channel} が有限ではありません（{doc.motion[frame, column]}）",
            f"frame {frame}, {joint_name}.{channel} is not finite ({doc.motion[frame, column]})",
        )


def _column_owner(doc: BvhDocument, column: int) -> tuple[str, str]:
    """Joint name and channel name of a motion column."""
    for joint, cols in zip(doc.joints, doc.channel_slices()):
        if cols.start <= column < cols.stop:
            return joint.name, joint.channels[column - cols.start]
    raise IndexError(column)


def _hierarchy_lines(doc: BvhDocument) -> Iterator[str]:
    """The HIERARCHY section, one line at a time, children in document order."""
    children: dict[int, list[int]] = {}
    for j, joint in enumerate(doc.joints):
        children.setdefault(joint.parent, []).append(j)

    def emit(j: int, depth: int) -> Iterator[str]:
        joint, tab = doc.joints[j], "\t" * depth
        yield f"{tab}{'ROOT' if joint.parent < 0 else 'JOINT'} {joint.name}"
        yield f"{tab}{{"
        yield f"{tab}\tOFFSET {_fmt_row(joint.offset)}"
        yield f"{tab}\tCHANNELS {' '.join([str(len(joint.channels)), *joint.channels])}"
        for child in children.get(j, []):
            yield from emit(child, depth + 1)
        if joint.end_site is not None:
            yield f"{tab}\tEnd Site"
            yield f"{tab}\t{{"
            yield f"{tab}\t\tOFFSET {_fmt_row(joint.end_site)}"
            yield f"{tab}\t}}"
        yield f"{tab}}}"

    yield "HIERARCHY"
    for root in children.get(-1, []):
        yield from emit(root, 0)


def format_bvh(doc: BvhDocument, *, strict: bool = True, rotation_order: str = DEFAULT_ROTATION_ORDER) -> str:
    """The BVH text of ``doc``, byte for byte as actorsh writes it.

    Parameters
    ----------
    doc
        The document; ``motion`` shape ``(F, C)`` with ``F >= 1``.
    strict
        Also require actorsh's layout (:func:`convention_problems`), so that the output
        passes :func:`validate_bvh_text` without errors. ``False`` writes any layout, e.g.
        to re-save a file that was read from elsewhere.
    rotation_order
        Rotation order required when ``strict``.

    Raises
    ------
    BvhWriteError
        NaN/inf anywhere, no frames, Frame Time not > 0, names that cannot be written,
        joints not in depth-first order, or (``strict``) a layout problem.
    """
    hierarchy = _checked_hierarchy(doc, strict, rotation_order)
    _check_motion(doc)
    header = f"MOTION\nFrames: {doc.n_frames}\nFrame Time: {doc.frame_time:.7f}\n"
    return hierarchy + header + _motion_text(doc.motion)


_HIERARCHY_CACHE: dict[tuple, str] = {}
"""Checked hierarchy text by skeleton structure: every walk of one skeleton shares it."""


def _checked_hierarchy(doc: BvhDocument, strict: bool, rotation_order: str) -> str:
    """The HIERARCHY part (ending in a newline), after the structural and layout checks.

    Checking and formatting a skeleton is the same for every walk written with it, so the
    result is kept per structure (names, parents, offsets, channels, End Sites).
    """
    key = (strict, rotation_order, tuple(
        (j.name, j.parent, j.offset.tobytes(), j.channels, None if j.end_site is None else j.end_site.tobytes())
        for j in doc.joints
    ))
    text = _HIERARCHY_CACHE.get(key)
    if text is None:
        _check_structure(doc)
        if strict:
            problems = convention_problems(doc, rotation_order)
            if problems:
                ja, en = problems[0]
                raise BvhWriteError(f"actorsh の BVH 形式に合いません: {ja}", f"not in actorsh's BVH layout: {en}")
        text = "\n".join(_hierarchy_lines(doc)) + "\n"
        if len(_HIERARCHY_CACHE) > 64:  # a handful of skeletons in practice; never grow unbounded
            _HIERARCHY_CACHE.clear()
        _HIERARCHY_CACHE[key] = text
    return text


def write_bvh(
    doc: BvhDocument,
    path: str | os.PathLike[str],
    *,
    strict: bool = True,
    rotation_order: str = DEFAULT_ROTATION_ORDER,
) -> Path:
    """Write ``doc`` to ``path`` atomically (temporary file, then rename); see :func:`format_bvh`."""
    return write_text_atomic(path, format_bvh(doc, strict=strict, rotation_order=rotation_order))
