"""Strict checks of the MOTION section: ``Frames:``, ``Frame Time:`` and the frame lines.

The header lines' spelling and spacing; ``Frames:`` an integer > 0 equal to the number of
frame lines; ``Frame Time:`` a positive number with 7 decimals; one finite ``%.6f`` value per
channel on every frame line; and over the whole motion ``(F, C)``, rotation angles beyond
±360° and jumps of more than 180° from one frame to the next.
"""

from __future__ import annotations

import math

import numpy as np

from actorsh.bvh.issues import IssueLog, shown
from actorsh.bvh.syntax import NUMBER, SEVEN_DECIMALS, header_value


class MotionCheck:
    """The lines after ``MOTION``; what is wrong goes to ``log``.

    ``rotation_columns`` comes from the hierarchy: per channel, whether it is a rotation.
    """

    def __init__(self, log: IssueLog, rotation_columns: list[bool]) -> None:
        self.log = log
        self.rotation_columns = rotation_columns
        self.state = "frames-header"  # then "frame-time", then "frames"
        self.frames_declared: int | None = None
        self.frames_line = 0
        self.frame_lines = 0
        self.rows: list[tuple[int, list[float]]] = []

    def motion_header(self, number: int, body: str, tokens: list[str]) -> None:
        """The ``Frames:`` or the ``Frame Time:`` line, whichever is due."""
        keyword = "Frames" if self.state == "frames-header" else "Frame Time"
        value = header_value(body, keyword)
        if value is None:
            code = "missing-frames" if self.state == "frames-header" else "missing-frame-time"
            self.log.error(number, code, f"「{keyword}: 」の行が必要です", f"expected a '{keyword}: ' line")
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
                self.log.error(number, "keyword-case", f"「{keyword}:」と書いてください", f"write '{keyword}:' exactly")
            else:
                self.log.error(number, "header-format", f"「{keyword}: 値」の形で書いてください", f"write '{keyword}: value' exactly")
        elif not body[len(keyword) + 1 : len(keyword) + 2].isspace():  # "Frames:10"; tabs are a separator error
            self.log.error(number, "header-format", f"「{keyword}:」の後に半角空白 1 つと値を書いてください", f"write one space after '{keyword}:'")
        if self.state == "frames-header":
            self.frames_header(number, value)
        else:
            self.frame_time(number, value)

    def frames_header(self, number: int, value: str) -> None:
        self.state = "frame-time"
        self.frames_line = number
        if not value.isdigit():
            self.log.error(number, "frames-invalid", f"Frames の値「{shown(value)}」が整数ではありません", f"Frames value '{shown(value)}' is not an integer")
            return
        self.frames_declared = int(value)
        if self.frames_declared == 0:
            self.log.error(number, "frames-zero", "Frames: 0 は読めない取り込み先があります。静止姿勢の 1 フレームを書いてください", "Frames: 0 breaks importers (Blender IndexError, three.js throws); write one rest frame")

    def frame_time(self, number: int, value: str) -> None:
        self.state = "frames"
        if "," in value or not NUMBER.fullmatch(value) or not math.isfinite(float(value)):
            self.log.error(number, "frame-time-invalid", f"Frame Time の値「{shown(value)}」が数値ではありません", f"Frame Time value '{shown(value)}' is not a number")
            return
        if float(value) <= 0:
            self.log.error(number, "frame-time-nonpositive", f"Frame Time は正でなければなりません（{shown(value)}）", f"Frame Time must be greater than 0 ({shown(value)})")
        elif not SEVEN_DECIMALS.fullmatch(value):
            self.log.warn(number, "number-format", f"Frame Time「{shown(value)}」は小数点以下 7 桁で書いてください", f"write Frame Time '{shown(value)}' with 7 decimals")

    def frame_line(self, number: int, tokens: list[str]) -> None:
        """One frame line: one usable number per channel."""
        self.frame_lines += 1
        expected = len(self.rotation_columns)
        if len(tokens) != expected:
            self.log.error(number, "value-count", f"値が {len(tokens)} 個ありますが、チャンネルは {expected} 個です", f"{len(tokens)} values but {expected} channels")
            return
        values = []
        for token in tokens:
            value = self.log.number(number, token)
            if value is None:
                return  # one report per line is enough
            values.append(value)
        self.rows.append((number, values))

    def finish(self, last_line: int) -> None:
        """The text ended: missing header lines, and ``Frames:`` against the frame lines read."""
        if self.state == "frames-header":
            self.log.error(last_line, "missing-frames", "「Frames: 」の行がありません", "no 'Frames: ' line")
        if self.state in ("frames-header", "frame-time"):
            self.log.error(last_line, "missing-frame-time", "「Frame Time: 」の行がありません", "no 'Frame Time: ' line")
        declared = self.frames_declared
        if declared is not None and declared != self.frame_lines:
            more = declared > self.frame_lines
            self.log.error(
                self.frames_line,
                "frames-mismatch",
                f"Frames: {declared} ですがフレームの行は {self.frame_lines} 行です（{'three.js は落ちます' if more else 'three.js は切り捨て、Blender は全部読みます'}）",
                f"'Frames: {declared}' but {self.frame_lines} frame lines ({'three.js crashes' if more else 'three.js truncates, Blender reads all'})",
            )

    def check_angles(self) -> None:
        """Rotation values beyond ±360°, and jumps of more than 180° between frames."""
        if not self.rows:
            return
        lines = np.array([number for number, _ in self.rows])
        values = np.array([row for _, row in self.rows])[:, np.array(self.rotation_columns, dtype=bool)]
        for frame in np.flatnonzero(np.any(np.abs(values) > 360.0, axis=1)):
            self.log.warn(int(lines[frame]), "angle-range", "絶対値が 360° を超える角度があります", "an angle exceeds 360° in magnitude")
        jumps = np.any(np.abs(np.diff(values, axis=0)) > 180.0, axis=1)
        for frame in np.flatnonzero(jumps):
            self.log.warn(int(lines[frame + 1]), "angle-jump", "前のフレームから 180° を超えて角度が飛んでいます（角度を連続にしてください）", "an angle jumps by more than 180° from the previous frame (unwrap the curve)")
