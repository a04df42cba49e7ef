"""BVH files: data model, writer, tolerant reader and strict validator.

Three jobs, one format (see ``reference/bvh-interop.md`` and DESIGN §3):

- :func:`format_bvh` / :func:`write_bvh` write the exact byte layout that Blender, three.js
  and bvhacker all read: tabs, braces on their own lines, LF, no BOM, ``%.6f`` numbers,
  ``-0.000000`` normalised, ``Frame Time`` with 7 decimals. Output is a fixed point:
  write → read → write gives the same bytes.
- :func:`parse_bvh` / :func:`read_bvh` read real-world files (CRLF or CR, BOM, any channel
  layout and rotation order per joint, ``{`` on the header line, exponents). Damage raises
  :class:`~actorsh.errors.DataError` naming the file and line.
- :func:`validate_bvh_text` lists every way a text departs from what actorsh writes, as
  :class:`Issue` objects with line numbers: the writer checklist and the importer pitfall
  table of ``bvh-interop.md`` are errors, the softer checks are warnings.

Position channels on joints other than the root (e.g. the Bandai Namco dataset) are read
the way Blender reads them: the channel values *replace* the joint's OFFSET as its
translation from the parent. (three.js instead adds them to the OFFSET, which is why the
validator rejects such files for output.)
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator, Literal, Sequence

import numpy as np

from actorsh.atomic import write_text_atomic
from actorsh.errors import DataError, OutputError
from actorsh.i18n import tr
from actorsh.motion.kinematics import euler_to_matrix, forward_kinematics

POSITION_CHANNELS: tuple[str, ...] = ("Xposition", "Yposition", "Zposition")
ROTATION_CHANNELS: tuple[str, ...] = ("Xrotation", "Yrotation", "Zrotation")
CHANNEL_NAMES: tuple[str, ...] = POSITION_CHANNELS + ROTATION_CHANNELS
DEFAULT_ROTATION_ORDER = "ZXY"
ROTATION_ORDERS: tuple[str, ...] = ("ZXY", "ZYX")
"""Rotation orders the writer and validator accept for actorsh output (ZYX for CMU tools)."""

NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*")
_CANONICAL_CHANNEL = {name.lower(): name for name in CHANNEL_NAMES}
# A plain decimal number, optionally with exponent: no nan/inf, no commas, no underscores.
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_SIX_DECIMALS = re.compile(r"-?\d+\.\d{6}")
_SEVEN_DECIMALS = re.compile(r"\d+\.\d{7}")
# Braces become tokens of their own, so "JOINT Spine{" and "{ OFFSET …" still parse.
_TOKEN = re.compile(r"[{}]|[^\s{}]+")
_LINE_BREAK = re.compile(r"\r\n|\r|\n")


def rotation_channels(order: str) -> tuple[str, ...]:
    """BVH channel names of an Euler order, e.g. ``"ZXY"`` → Zrotation Xrotation Yrotation."""
    return tuple(f"{axis}rotation" for axis in order)


def root_channels(order: str = DEFAULT_ROTATION_ORDER) -> tuple[str, ...]:
    """The six root channels actorsh writes: positions X Y Z, then rotations in ``order``."""
    return POSITION_CHANNELS + rotation_channels(order)


# ---------------------------------------------------------------------------------------------
# Data model


@dataclass(eq=False)
class BvhJoint:
    """One ROOT or JOINT of a BVH hierarchy.

    Attributes
    ----------
    name
        Joint name as in the file.
    parent
        Index of the parent joint in :attr:`BvhDocument.joints`, ``-1`` for a root.
    offset
        Rest offset from the parent, shape ``(3,)``.
    channels
        Channel names in file order, e.g. ``("Zrotation", "Xrotation", "Yrotation")``.
    end_site
        Offset of the joint's End Site, shape ``(3,)``, or ``None``.
    """

    name: str
    parent: int
    offset: np.ndarray
    channels: tuple[str, ...]
    end_site: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.offset = np.asarray(self.offset, dtype=float).reshape(3)
        self.channels = tuple(self.channels)
        if self.end_site is not None:
            self.end_site = np.asarray(self.end_site, dtype=float).reshape(3)

    @property
    def rotation_order(self) -> str:
        """Euler order of the rotation channels, completed to three axes.

        Axes without a channel are appended in X, Y, Z order; their angle is always zero,
        so where they go does not change the rotation.
        """
        axes = [name[0] for name in self.channels if name in ROTATION_CHANNELS]
        return "".join(axes + [axis for axis in "XYZ" if axis not in axes])

    @property
    def has_positions(self) -> bool:
        """Whether the joint has any position channel."""
        return any(name in POSITION_CHANNELS for name in self.channels)


@dataclass(eq=False)
class BvhDocument:
    """A whole BVH file: hierarchy plus motion.

    Attributes
    ----------
    joints
        ROOT and JOINT entries in depth-first file order (End Sites live on their joint).
    frame_time
        Seconds per frame, > 0.
    motion
        Channel values, shape ``(F, C)`` with ``C`` the total channel count, columns in
        file order.
    """

    joints: list[BvhJoint]
    frame_time: float
    motion: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        self.motion = np.asarray(self.motion, dtype=float)
        if self.motion.ndim == 1 and self.motion.size == self.n_channels:
            self.motion = self.motion.reshape(1, -1)
        if self.motion.ndim != 2 or self.motion.shape[1] != self.n_channels:
            raise ValueError(
                f"motion must have shape (frames, {self.n_channels}), not {self.motion.shape}"
            )

    @property
    def n_frames(self) -> int:
        """Number of frames ``F``."""
        return int(self.motion.shape[0])

    @property
    def n_channels(self) -> int:
        """Total number of channels ``C``."""
        return sum(len(joint.channels) for joint in self.joints)

    @property
    def fps(self) -> float:
        """Frames per second (``1 / frame_time``)."""
        return 1.0 / self.frame_time

    @property
    def names(self) -> list[str]:
        """Joint names in file order."""
        return [joint.name for joint in self.joints]

    @property
    def parents(self) -> list[int]:
        """Parent index per joint (``-1`` for roots)."""
        return [joint.parent for joint in self.joints]

    @property
    def offsets(self) -> np.ndarray:
        """Rest offsets, shape ``(J, 3)``."""
        return np.array([joint.offset for joint in self.joints]).reshape(-1, 3)

    def joint_index(self, name: str) -> int:
        """Index of the joint called ``name`` (``KeyError`` when absent)."""
        for index, joint in enumerate(self.joints):
            if joint.name == name:
                return index
        raise KeyError(name)

    def channel_slices(self) -> list[slice]:
        """Columns of :attr:`motion` that belong to each joint, in joint order."""
        slices, start = [], 0
        for joint in self.joints:
            slices.append(slice(start, start + len(joint.channels)))
            start += len(joint.channels)
        return slices

    def rotation_orders(self) -> list[str]:
        """Each joint's Euler order (see :attr:`BvhJoint.rotation_order`)."""
        return [joint.rotation_order for joint in self.joints]

    def rotations_deg(self) -> np.ndarray:
        """Euler angles per joint in the joint's own order.

        Returns
        -------
        np.ndarray
            Shape ``(F, J, 3)``; ``[:, j, i]`` is the angle about axis
            ``rotation_orders()[j][i]`` in degrees (0 for an axis without a channel).
        """
        result = np.zeros((self.n_frames, len(self.joints), 3))
        for j, (joint, cols) in enumerate(zip(self.joints, self.channel_slices())):
            order = joint.rotation_order
            for k, name in enumerate(joint.channels):
                if name in ROTATION_CHANNELS:
                    result[:, j, order.index(name[0])] = self.motion[:, cols.start + k]
        return result

    def local_translations(self) -> np.ndarray:
        """Each joint's translation from its parent, per frame.

        The OFFSET, with every axis that has a position channel replaced by that
        channel's value (Blender's reading of position channels).

        Returns
        -------
        np.ndarray
            Shape ``(F, J, 3)``.
        """
        result = np.broadcast_to(self.offsets, (self.n_frames, len(self.joints), 3)).copy()
        for j, (joint, cols) in enumerate(zip(self.joints, self.channel_slices())):
            for k, name in enumerate(joint.channels):
                if name in POSITION_CHANNELS:
                    result[:, j, "XYZ".index(name[0])] = self.motion[:, cols.start + k]
        return result

    def root_positions(self) -> np.ndarray:
        """Translation of the first root per frame, shape ``(F, 3)``.

        The position channels where present, else the OFFSET (see
        :meth:`local_translations`). For actorsh files (root OFFSET 0) this is simply the
        ``Xposition Yposition Zposition`` columns.
        """
        return self.local_translations()[:, 0]

    def end_site_joints(self) -> list[int]:
        """Indices of the joints that have an End Site, in file order."""
        return [j for j, joint in enumerate(self.joints) if joint.end_site is not None]


def document_from_arrays(
    names: Sequence[str],
    parents: Sequence[int],
    offsets: np.ndarray,
    rotations_deg: np.ndarray,
    root_positions: np.ndarray,
    frame_time: float,
    end_sites: Sequence[np.ndarray | Sequence[float] | None] | None = None,
    rotation_order: str = DEFAULT_ROTATION_ORDER,
) -> BvhDocument:
    """Build a document in actorsh's layout (root 6 channels, others 3 rotations).

    Parameters
    ----------
    names, parents
        Per joint, depth-first order; ``parents[0] == -1``.
    offsets
        Shape ``(J, 3)``; the root's row is written as given (actorsh uses zeros).
    rotations_deg
        Shape ``(F, J, 3)``, columns in ``rotation_order``.
    root_positions
        Shape ``(F, 3)``.
    frame_time
        Seconds per frame.
    end_sites
        Per joint an End Site offset ``(3,)`` or ``None``; default: none.
    rotation_order
        ``"ZXY"`` (default) or another order string.
    """
    rotations_deg = np.asarray(rotations_deg, dtype=float)
    root_positions = np.asarray(root_positions, dtype=float).reshape(-1, 3)
    offsets = np.asarray(offsets, dtype=float).reshape(-1, 3)
    sites = list(end_sites) if end_sites is not None else [None] * len(names)
    joints = []
    for j, name in enumerate(names):
        channels = root_channels(rotation_order) if parents[j] < 0 else rotation_channels(rotation_order)
        site = None if sites[j] is None else np.asarray(sites[j], dtype=float)
        joints.append(BvhJoint(name, int(parents[j]), offsets[j], channels, site))
    columns = []
    for j, parent in enumerate(parents):
        if parent < 0:
            columns.append(root_positions)
        columns.append(rotations_deg[:, j])
    return BvhDocument(joints, float(frame_time), np.concatenate(columns, axis=1))


# ---------------------------------------------------------------------------------------------
# Forward kinematics


def _local_rotation_matrices(doc: BvhDocument) -> np.ndarray:
    """Local rotation matrices per frame and joint, shape ``(F, J, 3, 3)``."""
    angles = doc.rotations_deg()
    matrices = np.empty(angles.shape[:2] + (3, 3))
    for j, order in enumerate(doc.rotation_orders()):
        matrices[:, j] = euler_to_matrix(angles[:, j], order)
    return matrices


def forward_kinematics_doc(doc: BvhDocument) -> tuple[np.ndarray, np.ndarray]:
    """World positions and orientations of every joint of a document.

    Position channels replace the OFFSET on their axes (see :meth:`BvhDocument.local_translations`).

    Returns
    -------
    positions : np.ndarray
        Shape ``(F, J, 3)``, in the file's units.
    rotations : np.ndarray
        World rotation matrices, shape ``(F, J, 3, 3)``.
    """
    local_rotations = _local_rotation_matrices(doc)
    translations = doc.local_translations()
    parents = doc.parents
    roots = [j for j, parent in enumerate(parents) if parent < 0]
    if len(roots) == 1 and not any(joint.has_positions for joint in doc.joints[1:]):
        # The common case: static bones, one moving root.
        offsets = doc.offsets
        offsets[0] = 0.0
        return forward_kinematics(parents, offsets, local_rotations, translations[:, 0])
    return _forward_kinematics_animated(parents, translations, local_rotations)


def _forward_kinematics_animated(
    parents: Sequence[int], translations: np.ndarray, local_rotations: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """FK where every joint's translation may change per frame.

    Parameters
    ----------
    parents
        Parent index per joint; parents come first.
    translations
        Shape ``(F, J, 3)``.
    local_rotations
        Shape ``(F, J, 3, 3)``.

    Returns
    -------
    positions, rotations
        Shapes ``(F, J, 3)`` and ``(F, J, 3, 3)``.
    """
    positions = np.empty(translations.shape)
    rotations = np.empty(local_rotations.shape)
    for joint, parent in enumerate(parents):
        if parent < 0:
            rotations[:, joint] = local_rotations[:, joint]
            positions[:, joint] = translations[:, joint]
        else:
            rotations[:, joint] = rotations[:, parent] @ local_rotations[:, joint]
            moved = np.einsum("fij,fj->fi", rotations[:, parent], translations[:, joint])
            positions[:, joint] = positions[:, parent] + moved
    return positions, rotations


def end_site_positions(doc: BvhDocument) -> np.ndarray:
    """World positions of the End Sites.

    Returns
    -------
    np.ndarray
        Shape ``(F, E, 3)``, End Sites in the order of :meth:`BvhDocument.end_site_joints`.
    """
    positions, rotations = forward_kinematics_doc(doc)
    joints = doc.end_site_joints()
    result = np.empty((doc.n_frames, len(joints), 3))
    for e, j in enumerate(joints):
        site = doc.joints[j].end_site
        result[:, e] = positions[:, j] + rotations[:, j] @ site
    return result


# ---------------------------------------------------------------------------------------------
# Writer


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


_NEGATIVE_ZERO = re.compile(r"(^| )-0\.000000(?= |$)", re.MULTILINE)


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
        if not joint.name or _TOKEN.fullmatch(joint.name) is None or joint.name in "{}":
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


# ---------------------------------------------------------------------------------------------
# Reader


class _Tokens:
    """Hierarchy tokens with their 1-based line numbers."""

    def __init__(self, items: list[tuple[str, int]], source: str, last_line: int) -> None:
        self.items = items
        self.pos = 0
        self.source = source
        self.last_line = last_line

    def error(self, line: int, ja: str, en: str) -> DataError:
        return DataError(f"{self.source}:{line}: {ja}", f"{self.source}:{line}: {en}")

    def peek(self) -> tuple[str, int] | None:
        return self.items[self.pos] if self.pos < len(self.items) else None

    def next(self, what_ja: str, what_en: str) -> tuple[str, int]:
        item = self.peek()
        if item is None:
            raise self.error(self.last_line, f"{what_ja}の前にファイルが終わっています", f"file ends before {what_en}")
        self.pos += 1
        return item

    def expect(self, word: str) -> int:
        token, line = self.next(f"「{word}」", f"'{word}'")
        if token.upper() != word.upper():
            raise self.error(line, f"「{word}」が必要ですが「{token}」があります", f"expected '{word}' but found '{token}'")
        return line

    def number(self, what_ja: str, what_en: str) -> float:
        token, line = self.next(what_ja, what_en)
        return _parse_number(token, lambda ja, en: self.error(line, ja, en))


def _parse_number(token: str, error: Callable[[str, str], DataError]) -> float:
    """Parse one plain decimal number or raise ``error(ja, en)``."""
    if _NUMBER.fullmatch(token):
        value = float(token)
        if math.isfinite(value):
            return value
    if "," in token:
        raise error(f"数値「{token}」に小数点としてコンマが使われています", f"number '{token}' uses a comma as decimal separator")
    raise error(f"「{token}」は有限の数値ではありません", f"'{token}' is not a finite number")


def _parse_joint(tokens: _Tokens, joints: list[BvhJoint], parent: int, header_line: int) -> None:
    """Parse ``name { OFFSET … CHANNELS … children }`` after a ROOT/JOINT keyword."""
    name_parts = []
    while (item := tokens.peek()) is not None and item[1] == header_line and item[0] != "{":
        name_parts.append(tokens.next("", "")[0])
    if not name_parts:
        raise tokens.error(header_line, "関節名がありません", "joint name missing")
    tokens.expect("{")
    # Names with spaces are joined with "_", as Blender does.
    joint = BvhJoint("_".join(name_parts), parent, np.zeros(3), ())
    index = len(joints)
    joints.append(joint)
    has_offset = False
    while True:
        token, line = tokens.next("「}」", "'}'")
        word = token.upper()
        if word == "}":
            break
        if word == "OFFSET":
            joint.offset = np.array([tokens.number("OFFSET の値", "OFFSET values") for _ in range(3)])
            has_offset = True
        elif word == "CHANNELS":
            joint.channels = _parse_channels(tokens, line)
        elif word == "JOINT":
            _parse_joint(tokens, joints, index, line)
        elif word == "END":
            tokens.expect("Site")
            if joint.end_site is not None:
                raise tokens.error(line, f"関節 {joint.name} に End Site が 2 つあります", f"joint {joint.name} has two End Sites")
            tokens.expect("{")
            tokens.expect("OFFSET")
            joint.end_site = np.array([tokens.number("End Site の OFFSET", "End Site OFFSET") for _ in range(3)])
            tokens.expect("}")
        else:
            raise tokens.error(line, f"関節 {joint.name} の中に予期しない「{token}」があります", f"unexpected '{token}' inside joint {joint.name}")
    if not has_offset:
        raise tokens.error(header_line, f"関節 {joint.name} に OFFSET がありません", f"joint {joint.name} has no OFFSET")


def _parse_channels(tokens: _Tokens, line: int) -> tuple[str, ...]:
    token, count_line = tokens.next("チャンネル数", "the channel count")
    if not token.isdigit():
        raise tokens.error(count_line, f"チャンネル数「{token}」が整数ではありません", f"channel count '{token}' is not an integer")
    channels = []
    for _ in range(int(token)):
        name, name_line = tokens.next("チャンネル名", "a channel name")
        canonical = _CANONICAL_CHANNEL.get(name.lower())
        if canonical is None:
            raise tokens.error(name_line, f"チャンネル名「{name}」は不正です（CHANNELS の数が合わない可能性があります）", f"invalid channel name '{name}' (or the CHANNELS count is wrong)")
        if canonical in channels:
            raise tokens.error(name_line, f"チャンネル {canonical} が重複しています", f"channel {canonical} appears twice")
        channels.append(canonical)
    return tuple(channels)


def _header_value(line: str, keyword: str) -> str | None:
    """The value after ``Frames:`` / ``Frame Time:`` (any case and spacing), or None."""
    pattern = r"\s*" + r"\s*".join(keyword.split()) + r"\s*:?\s*(\S+)\s*"
    match = re.fullmatch(pattern, line, flags=re.IGNORECASE)
    return match.group(1) if match else None


def parse_bvh(text: str, source: str = "<string>") -> BvhDocument:
    """Read a BVH text, tolerant of real-world variation.

    Accepted: BOM, CRLF/CR line endings, tabs or spaces, ``{`` on the header line, keywords
    and channel names in any case, any channels and rotation order per joint, several roots,
    exponent numbers, blank lines, ``Frames: 0``. Joint names containing spaces get ``_``.

    Raises
    ------
    DataError
        ``source:line:`` plus what is wrong: missing MOTION, bad numbers (NaN, commas),
        a frame line with the wrong number of values, ``Frames:`` not equal to the number of
        frame lines, Frame Time not > 0, …
    """
    lines = _LINE_BREAK.split(text.removeprefix("\ufeff"))
    motion_at = next((i for i, line in enumerate(lines) if line.strip().upper() == "MOTION"), None)
    if motion_at is None:
        raise DataError(f"{source}: MOTION がありません", f"{source}: no MOTION section")
    items = [(token, n + 1) for n, line in enumerate(lines[:motion_at]) for token in _TOKEN.findall(line)]
    tokens = _Tokens(items, source, motion_at + 1)
    tokens.expect("HIERARCHY")
    joints: list[BvhJoint] = []
    while tokens.peek() is not None:
        token, line = tokens.next("ROOT", "ROOT")
        if token.upper() != "ROOT":
            raise tokens.error(line, f"ROOT が必要ですが「{token}」があります", f"expected ROOT but found '{token}'")
        try:
            _parse_joint(tokens, joints, -1, line)
        except RecursionError:  # thousands of nested joints: damaged or hostile, not a skeleton
            raise tokens.error(line, "関節の入れ子が深すぎます", "joints are nested too deeply") from None
    if not joints:
        raise tokens.error(motion_at + 1, "ROOT がありません", "no ROOT in the HIERARCHY")
    frame_time, motion = _parse_motion(lines, motion_at + 1, sum(len(j.channels) for j in joints), source)
    return BvhDocument(joints, frame_time, motion)


def _parse_motion(lines: list[str], start: int, n_channels: int, source: str) -> tuple[float, np.ndarray]:
    """Parse ``Frames:``, ``Frame Time:`` and the frame lines from ``lines[start:]``."""

    def error(line: int, ja: str, en: str) -> DataError:
        return DataError(f"{source}:{line}: {ja}", f"{source}:{line}: {en}")

    body = [(n + 1, line) for n, line in enumerate(lines) if n >= start and line.strip()]
    if len(body) < 2:
        raise error(len(lines), "Frames: と Frame Time: の行がありません", "missing 'Frames:' and 'Frame Time:' lines")
    (frames_line, frames_text), (time_line, time_text) = body[0], body[1]
    count = _header_value(frames_text, "Frames")
    if count is None or not count.isdigit():
        raise error(frames_line, f"「Frames: 数」が必要ですが「{frames_text.strip()}」があります", f"expected 'Frames: N' but found '{frames_text.strip()}'")
    value = _header_value(time_text, "Frame Time")
    if value is None:
        raise error(time_line, f"「Frame Time: 秒」が必要ですが「{time_text.strip()}」があります", f"expected 'Frame Time: seconds' but found '{time_text.strip()}'")
    frame_time = _parse_number(value, lambda ja, en: error(time_line, ja, en))
    if frame_time <= 0:
        raise error(time_line, f"Frame Time は正でなければなりません（{value}）", f"Frame Time must be positive ({value})")
    rows = body[2:]
    if len(rows) != int(count):
        where = rows[-1][0] if len(rows) > int(count) else max(len(lines), 1)
        raise error(where, f"Frames: {count} ですがフレームの行は {len(rows)} 行です", f"'Frames: {count}' but there are {len(rows)} frame lines")
    motion = np.empty((len(rows), n_channels))
    for f, (number, line) in enumerate(rows):
        values = line.split()
        if len(values) != n_channels:
            raise error(number, f"値が {len(values)} 個ありますが、チャンネルは {n_channels} 個です（行が途中で切れていませんか）", f"{len(values)} values but {n_channels} channels (truncated line?)")
        try:
            motion[f] = [float(v) for v in values]
            ok = bool(np.all(np.isfinite(motion[f]))) and all(_NUMBER.fullmatch(v) for v in values)
        except ValueError:
            ok = False
        if not ok:
            bad = next(v for v in values if not (_NUMBER.fullmatch(v) and math.isfinite(float(v))))
            _parse_number(bad, lambda ja, en: error(number, ja, en))
    return frame_time, motion


def read_bvh(path: str | os.PathLike[str]) -> BvhDocument:
    """Read a BVH file (UTF-8, BOM allowed); see :func:`parse_bvh`.

    Raises
    ------
    DataError
        The file is missing, unreadable, not UTF-8, or not a correct BVH file.
    """
    return parse_bvh(_read_text(path), source=str(path))


def _read_text(path: str | os.PathLike[str]) -> str:
    """File content as UTF-8 text (BOM kept; the parser drops it)."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise DataError(f"{path} を読めません: {exc.strerror or exc}", f"cannot read {path}: {exc.strerror or exc}") from exc
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise DataError(f"{path}:{line}: UTF-8 ではありません", f"{path}:{line}: not UTF-8 text") from exc


# ---------------------------------------------------------------------------------------------
# Strict validator


Severity = Literal["error", "warning"]


@dataclass(frozen=True)
class Issue:
    """One problem found by :func:`validate_bvh_text`.

    Attributes
    ----------
    line
        1-based line number.
    severity
        ``"error"`` (breaks an importer or the writer contract) or ``"warning"``.
    code
        Stable short identifier, e.g. ``"brace-same-line"``.
    message_ja, message_en
        The explanation in both languages.
    """

    line: int
    severity: Severity
    code: str
    message_ja: str
    message_en: str

    @property
    def message(self) -> str:
        """The message in the current language."""
        return tr(self.message_ja, self.message_en)

    def format(self, source: str) -> str:
        """``source:line: severity: message`` (compiler style, one line)."""
        return f"{source}:{self.line}: {self.severity}: {self.message} [{self.code}]"


MAX_ISSUES_PER_CODE = 20
"""Repeated issues of one code (e.g. on every frame line) are cut to this many plus a summary."""


@dataclass
class _Open:
    """A ROOT/JOINT/End Site block being read by the validator."""

    kind: Literal["root", "joint", "end"]
    name: str
    line: int
    opened: bool = False
    offset_line: int = 0
    channels_line: int = 0
    children: int = 0
    end_sites: int = 0


class _Validator:
    """Line-by-line strict checker; collects issues instead of stopping at the first."""

    def __init__(self, rotation_order: str) -> None:
        self.order = rotation_order
        self.issues: list[Issue] = []
        self.stack: list[_Open] = []
        self.pending: _Open | None = None
        self.state = "start"
        self.roots = 0
        self.names: dict[str, int] = {}
        self.rotation_columns: list[bool] = []  # per motion column: is it a rotation?
        self.orders: list[tuple[int, str]] = []
        self.frames_declared: int | None = None
        self.frames_line = 0
        self.frame_lines = 0
        self.rows: list[tuple[int, list[float]]] = []
        self.format_warned: set[tuple[int, str]] = set()

    # -- helpers ----------------------------------------------------------------------------

    def error(self, line: int, code: str, ja: str, en: str) -> None:
        self.issues.append(Issue(line, "error", code, ja, en))

    def warn(self, line: int, code: str, ja: str, en: str) -> None:
        self.issues.append(Issue(line, "warning", code, ja, en))

    def number(self, line: int, token: str, decimals: re.Pattern[str] = _SIX_DECIMALS) -> float | None:
        """Check one number token; report and return None when it is not usable."""
        if "," in token:
            self.error(line, "comma-decimal", f"「{token}」: 小数点にコンマが使われています（ロケールの問題）。three.js は 0 と読み、Blender は読めません", f"'{token}': comma used as decimal separator (locale bug); three.js reads garbage, Blender fails")
            return None
        if token.lower().lstrip("+-") in ("nan", "inf", "infinity"):
            self.error(line, "non-finite", f"「{token}」: NaN や無限大は使えません", f"'{token}': NaN/inf is not allowed (importers accept it silently and break)")
            return None
        if not _NUMBER.fullmatch(token) or not math.isfinite(float(token)):
            self.error(line, "bad-number", f"「{token}」は数値ではありません", f"'{token}' is not a finite number")
            return None
        if (line, "format") in self.format_warned:
            pass  # one formatting warning per line is enough
        elif token == "-0.000000":
            self.format_warned.add((line, "format"))
            self.warn(line, "negative-zero", "-0.000000 は 0.000000 と書いてください", "write -0.000000 as 0.000000")
        elif not decimals.fullmatch(token):
            self.format_warned.add((line, "format"))
            digits = "7" if decimals is _SEVEN_DECIMALS else "6"
            self.warn(line, "number-format", f"「{token}」: 小数点以下 {digits} 桁の固定小数点で書いてください", f"'{token}': write fixed-point with {digits} decimals")
        return float(token)

    def check_name(self, line: int, name: str) -> None:
        if " " in name:
            self.error(line, "name-space", f"関節名「{name}」に空白があります（three.js は最初の語だけ、Blender は _ でつなぎます）", f"joint name '{name}' contains a space (three.js keeps the first word, Blender joins with _)")
        elif not NAME_PATTERN.fullmatch(name):
            self.error(line, "name-invalid", f"関節名「{name}」は [A-Za-z][A-Za-z0-9_]* に合いません", f"joint name '{name}' does not match [A-Za-z][A-Za-z0-9_]*")
        if name in self.names:
            self.error(line, "duplicate-name", f"関節名「{name}」は {self.names[name]} 行目と重複しています", f"joint name '{name}' already used on line {self.names[name]}")
        else:
            self.names[name] = line

    # -- whole text ---------------------------------------------------------------------------

    def run(self, text: str) -> list[Issue]:
        if text.startswith("\ufeff"):
            self.error(1, "bom", "先頭に BOM があります（Blender は BVH と認識しません）", "file starts with a UTF-8 BOM (Blender rejects it)")
            text = text[1:]
        parts = re.split(r"(\r\n|\r|\n)", text)
        lines, endings = parts[0::2], parts[1::2]
        self.check_endings(endings)
        if text and not text.endswith(("\n", "\r")):
            self.warn(len(lines), "no-final-newline", "最後の行が改行で終わっていません", "the last line does not end with a newline")
        elif lines and lines[-1] == "":
            lines.pop()
        if not lines:
            self.error(1, "empty", "ファイルが空です", "the file is empty")
            return self.issues
        for number, line in enumerate(lines, start=1):
            self.check_line(number, line)
        self.finish(len(lines))
        return self.issues

    def check_endings(self, endings: list[str]) -> None:
        for ending, code, ja, en in (("\r\n", "crlf", "CRLF", "CRLF"), ("\r", "cr", "CR のみ", "CR-only")):
            found = [n for n, e in enumerate(endings, start=1) if e == ending]
            if found:
                self.error(found[0], code, f"改行が {ja} です（{len(found)} 行）。LF にしてください", f"{en} line endings ({len(found)} lines); use LF")

    def check_line(self, number: int, line: str) -> None:
        if line != line.rstrip():
            self.error(number, "trailing-whitespace", "行末に空白があります（bvhacker が名前を読み違えます）", "trailing whitespace (bvhacker misreads names)")
        body = line.strip()
        if not body:
            if self.state == "frames":
                self.error(number, "blank-line", "フレームの間に空行があります", "blank line among the frame lines")
            else:
                self.warn(number, "blank-line", "空行があります", "blank line")
            return
        tokens = body.split()
        if " ".join(tokens) != body:
            self.error(number, "separator", "区切りは半角空白 1 つにしてください（タブや連続した空白があります）", "separate items with exactly one space (found tabs or several spaces)")
        if self.state == "frames":
            if line != line.lstrip():
                self.warn(number, "indent", "フレームの行は字下げしないでください", "frame lines should not be indented")
            self.frame_line(number, tokens)
        elif self.state in ("frames-header", "frame-time"):
            self.motion_header(number, body, tokens)
        else:
            self.check_indent(number, line, tokens)
            self.hierarchy_line(number, tokens)

    def check_indent(self, number: int, line: str, tokens: list[str]) -> None:
        leading = line[: len(line) - len(line.lstrip())]
        depth = len(self.stack) - (1 if tokens[0] == "}" else 0)
        if tokens[0] in ("HIERARCHY", "MOTION"):
            depth = 0
        if " " in leading:
            self.warn(number, "indent-spaces", "字下げにはタブを使ってください", "indent with tabs, not spaces")
        elif len(leading) != max(depth, 0):
            self.warn(number, "indent-depth", f"字下げはタブ {max(depth, 0)} 個のはずです", f"expected an indent of {max(depth, 0)} tabs")

    # -- hierarchy ------------------------------------------------------------------------------

    def keyword(self, number: int, token: str, exact: str) -> bool:
        """Whether ``token`` is ``exact`` in any case; report a case mismatch."""
        if token.upper() != exact.upper():
            return False
        if token != exact:
            self.error(number, "keyword-case", f"キーワード「{token}」は「{exact}」と書いてください（three.js は大文字小文字を区別します）", f"keyword '{token}' must be spelled '{exact}' (three.js is case-sensitive)")
        return True

    def hierarchy_line(self, number: int, tokens: list[str]) -> None:
        first = tokens[0]
        if self.state == "start":
            self.state = "hierarchy"
            is_header = self.keyword(number, first, "HIERARCHY")
            if not is_header or len(tokens) != 1:
                self.error(number, "missing-hierarchy", "1 行目は HIERARCHY だけの行でなければなりません", "the first line must be just HIERARCHY")
            if is_header:
                return
        if self.pending is not None and first != "{":
            self.error(number, "missing-brace", f"{self.pending.line} 行目の後に「{{」だけの行が必要です", f"expected a line with only '{{' after line {self.pending.line}")
            self.open_pending()
        brace = len(tokens) > 1 and tokens[-1] == "{"
        if brace:
            self.error(number, "brace-same-line", "「{」は次の行に単独で書いてください（Blender も three.js も読めません）", "put '{' on its own line (Blender and three.js both fail on this)")
            tokens = tokens[:-1]
        if first == "{":
            self.brace_open(number, tokens)
        elif first == "}":
            self.brace_close(number, tokens)
        elif self.keyword(number, first, "ROOT"):
            self.root(number, tokens)
        elif self.keyword(number, first, "JOINT"):
            self.joint(number, tokens)
        elif self.keyword(number, first, "End"):
            self.end_site(number, tokens)
        elif self.keyword(number, first, "OFFSET"):
            self.offset(number, tokens)
        elif self.keyword(number, first, "CHANNELS"):
            self.channels(number, tokens)
        elif self.keyword(number, first, "MOTION"):
            self.motion(number, tokens)
        else:
            self.error(number, "unexpected", f"予期しない行「{' '.join(tokens)}」", f"unexpected line '{' '.join(tokens)}'")
        if brace and self.pending is not None:
            self.open_pending()

    def open_pending(self) -> None:
        assert self.pending is not None
        self.pending.opened = True
        self.stack.append(self.pending)
        self.pending = None

    def brace_open(self, number: int, tokens: list[str]) -> None:
        if len(tokens) > 1:
            self.error(number, "one-item-per-line", "「{」の行には他に何も書かないでください", "nothing else may follow '{' on its line")
        if self.pending is None:
            self.error(number, "unexpected", "対応する ROOT/JOINT/End Site のない「{」です", "'{' without a ROOT, JOINT or End Site before it")
            return
        self.open_pending()

    def brace_close(self, number: int, tokens: list[str]) -> None:
        if len(tokens) > 1:
            self.error(number, "one-item-per-line", "「}」の行には他に何も書かないでください", "nothing else may follow '}' on its line")
        if not self.stack:
            self.error(number, "unexpected", "対応する「{」のない「}」です", "'}' without a matching '{'")
            return
        block = self.stack.pop()
        if not block.offset_line:
            self.error(block.line, "missing-offset", f"{block.name} に OFFSET がありません", f"{block.name} has no OFFSET")
        if block.kind != "end" and not block.channels_line:
            self.error(block.line, "missing-channels", f"{block.name} に CHANNELS がありません", f"{block.name} has no CHANNELS")
        if block.kind != "end" and block.children == 0 and block.end_sites == 0:
            self.error(block.line, "missing-end-site", f"末端の関節 {block.name} に End Site がありません", f"leaf joint {block.name} has no End Site")

    def root(self, number: int, tokens: list[str]) -> None:
        self.roots += 1
        if self.roots > 1:
            self.error(number, "multiple-roots", "ROOT が 2 つ以上あります（three.js は 1 つしか読みません）", "more than one ROOT (three.js reads only one)")
        if self.stack:
            self.error(number, "unexpected", "ROOT が他の関節の中にあります", "ROOT inside another joint")
        self.new_block(number, tokens, "root")

    def joint(self, number: int, tokens: list[str]) -> None:
        parent = self.stack[-1] if self.stack else None
        if parent is None or parent.kind == "end":
            self.error(number, "unexpected", "JOINT は ROOT か JOINT の中に書いてください", "JOINT must be inside a ROOT or JOINT")
        else:
            parent.children += 1
        self.new_block(number, tokens, "joint")

    def new_block(self, number: int, tokens: list[str], kind: Literal["root", "joint"]) -> None:
        name = " ".join(tokens[1:])
        if not name:
            self.error(number, "name-missing", "関節名がありません", "joint name missing")
        else:
            self.check_name(number, name)
        self.pending = _Open(kind, name or "?", number)

    def end_site(self, number: int, tokens: list[str]) -> None:
        if len(tokens) != 2 or tokens[1].upper() != "SITE":
            self.error(number, "unexpected", "「End Site」と書いてください", "expected 'End Site'")
        elif tokens[1] != "Site":
            self.keyword(number, tokens[1], "Site")
        parent = self.stack[-1] if self.stack else None
        if parent is None or parent.kind == "end":
            self.error(number, "unexpected", "End Site は関節の中に書いてください", "End Site must be inside a joint")
        else:
            parent.end_sites += 1
            if parent.end_sites > 1:
                self.error(number, "multiple-end-sites", f"{parent.name} に End Site が 2 つ以上あります", f"{parent.name} has more than one End Site")
        self.pending = _Open("end", f"{parent.name if parent else '?'}/End Site", number)

    def current(self, number: int, keyword: str) -> _Open | None:
        if not self.stack:
            self.error(number, "unexpected", f"{keyword} が関節の外にあります", f"{keyword} outside any joint")
            return None
        return self.stack[-1]

    def offset(self, number: int, tokens: list[str]) -> None:
        block = self.current(number, "OFFSET")
        if block is None:
            return
        if block.offset_line:
            self.error(number, "duplicate-offset", f"{block.name} に OFFSET が 2 つあります", f"{block.name} has two OFFSETs")
        elif block.channels_line or block.children or block.end_sites:
            self.error(number, "item-order", "OFFSET は「{」の直後に書いてください", "OFFSET must come right after '{'")
        block.offset_line = number
        if len(tokens) != 4:
            self.error(number, "offset-count", f"OFFSET には数が 3 つ必要です（{len(tokens) - 1} 個）", f"OFFSET needs 3 numbers, found {len(tokens) - 1}")
            return
        values = [self.number(number, token) for token in tokens[1:]]
        if any(value is None for value in values):
            return
        if block.kind == "root" and any(values):
            self.error(number, "root-offset", "ROOT の OFFSET は 0 0 0 にしてください（three.js は OFFSET を位置チャンネルに足します）", "ROOT OFFSET must be 0 0 0 (three.js adds it to the position channels)")
        elif block.kind != "root" and not any(values):
            self.warn(number, "zero-length-bone", f"{block.name} の OFFSET が 0 です（長さ 0 の骨）", f"{block.name} has a zero OFFSET (zero-length bone)")

    def channels(self, number: int, tokens: list[str]) -> None:
        block = self.current(number, "CHANNELS")
        if block is None:
            return
        if block.kind == "end":
            self.error(number, "end-site-channels", "End Site に CHANNELS は書けません", "End Site cannot have CHANNELS")
            return
        if block.channels_line:
            self.error(number, "duplicate-channels", f"{block.name} に CHANNELS が 2 つあります", f"{block.name} has two CHANNELS lines")
            return
        if not block.offset_line or block.children or block.end_sites:
            self.error(number, "item-order", "CHANNELS は OFFSET の直後に書いてください", "CHANNELS must come right after OFFSET")
        block.channels_line = number
        names = tokens[2:]
        if len(tokens) < 2 or not tokens[1].isdigit() or int(tokens[1]) != len(names):
            self.error(number, "channel-count", f"CHANNELS の数が名前の数（{len(names)}）と合いません", f"the CHANNELS count does not match the {len(names)} names listed")
        canonical = []
        for name in names:
            exact = _CANONICAL_CHANNEL.get(name.lower())
            if exact is None:
                self.error(number, "channel-name", f"チャンネル名「{name}」は不正です", f"invalid channel name '{name}'")
                exact = name
            elif exact != name:
                self.error(number, "channel-case", f"チャンネル名「{name}」は「{exact}」と書いてください（three.js は値を捨て、以降の列がずれます）", f"channel '{name}' must be spelled '{exact}' (three.js drops it and misreads every later column)")
            if exact in canonical:
                self.error(number, "channel-duplicate", f"チャンネル {exact} が重複しています", f"channel {exact} listed twice")
            canonical.append(exact)
        self.rotation_columns += [name in ROTATION_CHANNELS for name in canonical]
        rotations = "".join(name[0] for name in canonical if name in ROTATION_CHANNELS)
        expected = " ".join(rotation_channels(self.order))
        if block.kind == "root":
            if tuple(canonical) != root_channels(self.order) and (len(canonical) != 6 or tuple(canonical[:3]) != POSITION_CHANNELS):
                self.error(number, "root-channels", "ROOT は 6 チャンネル（Xposition Yposition Zposition の後に回転 3 つ）にしてください", "ROOT must have 6 channels: Xposition Yposition Zposition, then 3 rotations")
        else:
            if any(name in POSITION_CHANNELS for name in canonical):
                self.error(number, "joint-position-channels", "ROOT 以外の関節に位置チャンネルがあります（three.js では骨の長さが 2 倍になります）", "position channels on a non-root joint (three.js doubles the bone length)")
            if len(rotations) != 3 or len(canonical) != 3:
                self.error(number, "joint-channels", f"ROOT 以外の関節は回転 3 チャンネル（{expected}）にしてください", f"non-root joints must have exactly 3 rotation channels ({expected})")
        if len(rotations) == 3:
            self.orders.append((number, rotations))
            if rotations != self.order:
                self.error(number, "rotation-order", f"回転の順序は {expected} にしてください（{rotations} になっています）", f"rotation order must be {expected} (found {rotations})")

    def motion(self, number: int, tokens: list[str]) -> None:
        if len(tokens) != 1:
            self.error(number, "one-item-per-line", "MOTION の行には他に何も書かないでください", "nothing else may follow MOTION on its line")
        if self.pending is not None or self.stack:
            self.error(number, "unclosed", "MOTION の前に閉じていない「{」があります", "unclosed '{' before MOTION")
            self.stack.clear()
            self.pending = None
        if self.roots == 0:
            self.error(number, "missing-root", "ROOT がありません", "no ROOT in the HIERARCHY")
        self.state = "frames-header"

    # -- motion ---------------------------------------------------------------------------------

    def motion_header(self, number: int, body: str, tokens: list[str]) -> None:
        keyword = "Frames" if self.state == "frames-header" else "Frame Time"
        value = _header_value(body, keyword)
        if value is None:
            code = "missing-frames" if self.state == "frames-header" else "missing-frame-time"
            self.error(number, code, f"「{keyword}: 」の行が必要です", f"expected a '{keyword}: ' line")
            # Read the line as whatever should come next.
            if self.state == "frames-header":
                self.state = "frame-time"
                self.motion_header(number, body, tokens)
            else:
                self.state = "frames"
                self.frame_line(number, tokens)
            return
        if not body.startswith(f"{keyword}:"):
            if body.upper().startswith(f"{keyword.upper()}:"):
                self.error(number, "keyword-case", f"「{keyword}:」と書いてください", f"write '{keyword}:' exactly")
            else:
                self.error(number, "header-format", f"「{keyword}: 値」の形で書いてください", f"write '{keyword}: value' exactly")
        elif not body[len(keyword) + 1 : len(keyword) + 2].isspace():  # "Frames:10"; tabs are a separator error
            self.error(number, "header-format", f"「{keyword}:」の後に半角空白 1 つと値を書いてください", f"write one space after '{keyword}:'")
        if self.state == "frames-header":
            self.frames_header(number, value)
        else:
            self.frame_time(number, value)

    def frames_header(self, number: int, value: str) -> None:
        self.state = "frame-time"
        self.frames_line = number
        if not value.isdigit():
            self.error(number, "frames-invalid", f"Frames の値「{value}」が整数ではありません", f"Frames value '{value}' is not an integer")
            return
        self.frames_declared = int(value)
        if self.frames_declared == 0:
            self.error(number, "frames-zero", "Frames: 0 は読めない取り込み先があります。静止姿勢の 1 フレームを書いてください", "Frames: 0 breaks importers (Blender IndexError, three.js throws); write one rest frame")

    def frame_time(self, number: int, value: str) -> None:
        self.state = "frames"
        if "," in value or not _NUMBER.fullmatch(value) or not math.isfinite(float(value)):
            self.error(number, "frame-time-invalid", f"Frame Time の値「{value}」が数値ではありません", f"Frame Time value '{value}' is not a number")
            return
        if float(value) <= 0:
            self.error(number, "frame-time-nonpositive", f"Frame Time は正でなければなりません（{value}）", f"Frame Time must be greater than 0 ({value})")
        elif not _SEVEN_DECIMALS.fullmatch(value):
            self.warn(number, "number-format", f"Frame Time「{value}」は小数点以下 7 桁で書いてください", f"write Frame Time '{value}' with 7 decimals")

    def frame_line(self, number: int, tokens: list[str]) -> None:
        self.frame_lines += 1
        expected = len(self.rotation_columns)
        if len(tokens) != expected:
            self.error(number, "value-count", f"値が {len(tokens)} 個ありますが、チャンネルは {expected} 個です", f"{len(tokens)} values but {expected} channels")
            return
        values = []
        for token in tokens:
            value = self.number(number, token)
            if value is None:
                return  # one report per line is enough
            values.append(value)
        self.rows.append((number, values))

    def finish(self, last_line: int) -> None:
        if self.state in ("start", "hierarchy"):
            if self.pending is not None or self.stack:
                self.error(last_line, "unclosed", "閉じていない「{」があります", "unclosed '{'")
            self.error(last_line, "missing-motion", "MOTION がありません", "no MOTION section")
            return
        if self.state == "frames-header":
            self.error(last_line, "missing-frames", "「Frames: 」の行がありません", "no 'Frames: ' line")
        if self.state in ("frames-header", "frame-time"):
            self.error(last_line, "missing-frame-time", "「Frame Time: 」の行がありません", "no 'Frame Time: ' line")
        declared = self.frames_declared
        if declared is not None and declared != self.frame_lines:
            more = declared > self.frame_lines
            self.error(
                self.frames_line,
                "frames-mismatch",
                f"Frames: {declared} ですがフレームの行は {self.frame_lines} 行です（{'three.js は落ちます' if more else 'three.js は切り捨て、Blender は全部読みます'}）",
                f"'Frames: {declared}' but {self.frame_lines} frame lines ({'three.js crashes' if more else 'three.js truncates, Blender reads all'})",
            )
        self.check_orders()
        self.check_angles()
        self.issues = _collapse(self.issues)

    def check_orders(self) -> None:
        distinct = {order for _, order in self.orders}
        if len(distinct) > 1:
            first = self.orders[0][1]
            line = next(number for number, order in self.orders if order != first)
            self.warn(line, "mixed-rotation-order", f"回転の順序が関節ごとに違います（{', '.join(sorted(distinct))}）", f"rotation orders differ between joints ({', '.join(sorted(distinct))})")

    def check_angles(self) -> None:
        if not self.rows:
            return
        lines = np.array([number for number, _ in self.rows])
        values = np.array([row for _, row in self.rows])[:, np.array(self.rotation_columns, dtype=bool)]
        for frame in np.flatnonzero(np.any(np.abs(values) > 360.0, axis=1)):
            self.warn(int(lines[frame]), "angle-range", "絶対値が 360° を超える角度があります", "an angle exceeds 360° in magnitude")
        jumps = np.any(np.abs(np.diff(values, axis=0)) > 180.0, axis=1)
        for frame in np.flatnonzero(jumps):
            self.warn(int(lines[frame + 1]), "angle-jump", "前のフレームから 180° を超えて角度が飛んでいます（角度を連続にしてください）", "an angle jumps by more than 180° from the previous frame (unwrap the curve)")


def _collapse(issues: list[Issue]) -> list[Issue]:
    """Sort by line; keep at most :data:`MAX_ISSUES_PER_CODE` issues per code plus a summary."""
    kept: list[Issue] = []
    extra: dict[str, list[Issue]] = {}
    counts: dict[str, int] = {}
    for issue in sorted(issues, key=lambda item: item.line):
        counts[issue.code] = counts.get(issue.code, 0) + 1
        if counts[issue.code] <= MAX_ISSUES_PER_CODE:
            kept.append(issue)
        else:
            extra.setdefault(issue.code, []).append(issue)
    for code, rest in extra.items():
        first = rest[0]
        kept.append(Issue(
            first.line, first.severity, code,
            f"{first.message_ja}（この行から同じ問題がさらに {len(rest)} 件）",
            f"{first.message_en} (this and {len(rest) - 1} more like it)",
        ))
    return sorted(kept, key=lambda item: item.line)


def validate_bvh_text(text: str, *, rotation_order: str = DEFAULT_ROTATION_ORDER) -> list[Issue]:
    """Check a BVH text against everything actorsh's writer guarantees.

    Errors: each item of the writer checklist and each row of the importer pitfall table
    in ``bvh-interop.md`` (BOM, CRLF/CR, ``{`` on a header line, keyword/channel case,
    ``Frames:`` ≠ frame lines, ``Frames: 0``, NaN/inf, comma decimals, bad names, non-zero
    ROOT OFFSET, position channels below the root, root layout, rotation order, leaf without
    End Site, trailing whitespace, separators, duplicate names, several ROOTs, Frame Time).
    Warnings: indentation, number formatting, |angle| > 360°, jumps > 180°, zero-length
    bones, mixed rotation orders, blank lines in the hierarchy, missing final newline.

    Parameters
    ----------
    text
        The file's content decoded as UTF-8 (a leading BOM is reported, not stripped).
    rotation_order
        Required Euler order (``"ZXY"``; ``"ZYX"`` for the CMU option).

    Returns
    -------
    list[Issue]
        Sorted by line; empty when the text is exactly what actorsh would write.
    """
    return _Validator(rotation_order).run(text)


def validate_bvh_file(path: str | os.PathLike[str], *, rotation_order: str = DEFAULT_ROTATION_ORDER) -> list[Issue]:
    """:func:`validate_bvh_text` on a file; bytes that are not UTF-8 are an ``encoding`` error.

    Raises
    ------
    DataError
        The file is missing or cannot be read.
    """
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise DataError(f"{path} を読めません: {exc.strerror or exc}", f"cannot read {path}: {exc.strerror or exc}") from exc
    try:
        return validate_bvh_text(data.decode("utf-8"), rotation_order=rotation_order)
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        issue = Issue(line, "error", "encoding", "UTF-8 ではないバイトがあります", "bytes that are not UTF-8")
        issues = validate_bvh_text(data.decode("utf-8", errors="replace"), rotation_order=rotation_order)
        return sorted([issue, *issues], key=lambda item: item.line)


def has_errors(issues: Sequence[Issue]) -> bool:
    """Whether any issue is an error (warnings do not count)."""
    return any(issue.severity == "error" for issue in issues)
