"""Reading BVH: a parser tolerant of real-world files.

:func:`parse_bvh` / :func:`read_bvh` read CRLF or CR line endings, a BOM, tabs or spaces, any
channel layout and rotation order per joint, ``{`` on the header line, keywords and channel
names in any case, exponents and several roots, into a
:class:`~actorsh.bvh.document.BvhDocument` (motion of shape ``(F, C)``). Damage raises
:class:`~actorsh.errors.DataError` naming the file and line.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Callable

import numpy as np

from actorsh.bvh.document import BvhDocument, BvhJoint
from actorsh.bvh.syntax import CANONICAL_CHANNEL, LINE_BREAK, NUMBER, TOKEN, header_value
from actorsh.errors import DataError, os_reason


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
    if NUMBER.fullmatch(token):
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
        canonical = CANONICAL_CHANNEL.get(name.lower())
        if canonical is None:
            raise tokens.error(name_line, f"チャンネル名「{name}」は不正です（CHANNELS の数が合わない可能性があります）", f"invalid channel name '{name}' (or the CHANNELS count is wrong)")
        if canonical in channels:
            raise tokens.error(name_line, f"チャンネル {canonical} が重複しています", f"channel {canonical} appears twice")
        channels.append(canonical)
    return tuple(channels)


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
    lines = LINE_BREAK.split(text.removeprefix("\ufeff"))
    motion_at = next((i for i, line in enumerate(lines) if line.strip().upper() == "MOTION"), None)
    if motion_at is None:
        raise DataError(f"{source}: MOTION がありません", f"{source}: no MOTION section")
    items = [(token, n + 1) for n, line in enumerate(lines[:motion_at]) for token in TOKEN.findall(line)]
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
    count = header_value(frames_text, "Frames")
    if count is None or not count.isdigit():
        raise error(frames_line, f"「Frames: 数」が必要ですが「{frames_text.strip()}」があります", f"expected 'Frames: N' but found '{frames_text.strip()}'")
    value = header_value(time_text, "Frame Time")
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
            ok = bool(np.all(np.isfinite(motion[f]))) and all(NUMBER.fullmatch(v) for v in values)
        except ValueError:
            ok = False
        if not ok:
            bad = next(v for v in values if not (NUMBER.fullmatch(v) and math.isfinite(float(v))))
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


def read_file_bytes(path: str | os.PathLike[str]) -> bytes:
    """The bytes of a file.

    Raises
    ------
    DataError
        The file is missing or cannot be read.
    """
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise DataError(f"{path} を読めません: {os_reason(exc)}", f"cannot read {path}: {os_reason(exc)}") from exc


def _read_text(path: str | os.PathLike[str]) -> str:
    """File content as UTF-8 text (BOM kept; the parser drops it)."""
    data = read_file_bytes(path)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise DataError(f"{path}:{line}: UTF-8 ではありません", f"{path}:{line}: not UTF-8 text") from exc
