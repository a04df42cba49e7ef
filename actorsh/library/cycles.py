"""Whole gait cycles of a captured walk, from foot contacts.

The rule (also in ``docs/library.md``):

1. **Contact height** of a foot per frame: the lower of its ankle (``Foot``) and toe
   (``ToeBase``) joint heights, so a heel strike and a toe-first landing both count.
2. **Contact onsets** (swing → stance) of the *left* foot with
   :func:`actorsh.model.features.find_cycle_starts` (smoothing, percentile hysteresis thresholds,
   the onset moved to the frame the foot reaches that stance's floor level). When the left
   foot gives fewer than two onsets the right foot is used.
3. Consecutive onsets delimit **cycles**. A cycle is *regular* when its duration is within
   ``[0.75, 1.33] ×`` the median duration (wide: a landing detected a couple of frames late
   shortens one cycle and lengthens the next) and its mean horizontal root speed is at least
   ``0.8 ×`` the median cycle speed (this drops the slow first and last steps of a walk that
   starts or ends standing, and a cycle that swallowed a missed landing).
4. The clip keeps the **longest run of consecutive regular cycles** (the earliest on ties).
   Fewer than one regular cycle rejects the clip.
5. For looping, :func:`trim_for_loop` may then drop up to one cycle at either end of a run of
   three or more, choosing the range whose end pose best matches its start pose (seam RMS in
   degrees plus 1° per dropped cycle, so a cycle is only dropped for a clearly better loop).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from actorsh.model.features import find_cycle_starts

DURATION_RANGE = (0.75, 1.33)
"""Allowed cycle duration relative to the median cycle."""
MIN_SPEED_RATIO = 0.8
"""Minimum mean root speed of a cycle relative to the median cycle speed."""


@dataclass(frozen=True)
class CycleRange:
    """The whole cycles a clip keeps.

    Attributes
    ----------
    starts
        Shape ``(C + 1,)`` int: frame of every kept onset; cycle ``c`` is
        ``[starts[c], starts[c+1])``.
    foot
        ``"left"`` or ``"right"``: whose landings start the cycles.
    onsets
        Every onset found (before the regularity filter), shape ``(O,)``.
    """

    starts: np.ndarray
    foot: str
    onsets: np.ndarray

    @property
    def n_cycles(self) -> int:
        """Whole cycles kept, ``C``."""
        return max(0, int(self.starts.size) - 1)

    @property
    def first(self) -> int:
        """First frame of the first kept cycle."""
        return int(self.starts[0])

    @property
    def end(self) -> int:
        """First frame after the last kept cycle (the next cycle's first frame)."""
        return int(self.starts[-1])


def contact_heights(positions: np.ndarray, foot: int, toe: int, up_axis: int = 1) -> np.ndarray:
    """The lower of ankle and toe joint heights per frame.

    Parameters
    ----------
    positions
        World joint positions, shape ``(F, J, 3)``.
    foot, toe
        Joint indices of the ankle and the toe.
    up_axis
        Index of the vertical axis (1 = Y up).

    Returns
    -------
    np.ndarray
        Shape ``(F,)``.
    """
    return np.minimum(positions[:, foot, up_axis], positions[:, toe, up_axis])


def regular_run(onsets: np.ndarray, root_xz: np.ndarray) -> np.ndarray:
    """The longest run of consecutive regular cycles (rule 3 and 4).

    Parameters
    ----------
    onsets
        Shape ``(O,)`` increasing frame indices.
    root_xz
        Horizontal root positions, shape ``(F, 2)``.

    Returns
    -------
    np.ndarray
        Shape ``(C + 1,)`` onsets bounding the kept cycles; empty when none is regular.
    """
    onsets = np.asarray(onsets, dtype=int)
    if onsets.size < 2:
        return np.empty(0, dtype=int)
    durations = np.diff(onsets).astype(float)
    travel = np.linalg.norm(root_xz[onsets[1:]] - root_xz[onsets[:-1]], axis=1)
    speeds = travel / durations
    median_d, median_s = np.median(durations), np.median(speeds)
    low, high = DURATION_RANGE
    regular = (durations >= low * median_d) & (durations <= high * median_d)
    if median_s > 0:
        regular &= speeds >= MIN_SPEED_RATIO * median_s
    best_start, best_len, run_start = 0, 0, None
    for index, ok in enumerate(np.append(regular, False)):
        if ok and run_start is None:
            run_start = index
        elif not ok and run_start is not None:
            if index - run_start > best_len:
                best_start, best_len = run_start, index - run_start
            run_start = None
    if best_len == 0:
        return np.empty(0, dtype=int)
    return onsets[best_start:best_start + best_len + 1]


def find_cycles(left_heights: np.ndarray, right_heights: np.ndarray, root_xz: np.ndarray,
                fps: float) -> CycleRange:
    """Whole regular cycles of a clip from both feet's contact heights.

    Parameters
    ----------
    left_heights, right_heights
        Shape ``(F,)``: :func:`contact_heights` of each foot.
    root_xz
        Shape ``(F, 2)``: horizontal root positions (for the speed test).
    fps
        Frame rate.

    Returns
    -------
    CycleRange
        ``n_cycles == 0`` when the clip holds no whole regular cycle.
    """
    left = find_cycle_starts(left_heights, fps)
    foot, onsets = "left", left
    if left.size < 2:
        right = find_cycle_starts(right_heights, fps)
        if right.size >= 2:
            foot, onsets = "right", right
    return CycleRange(regular_run(onsets, root_xz), foot, onsets)


DROP_PENALTY_DEG = 1.0
"""Seam improvement (degrees RMS) that one dropped cycle must buy."""


def trim_for_loop(starts: np.ndarray, seam: Callable[[int, int], float], max_trim: int = 1) -> np.ndarray:
    """The sub-range of a run of cycles that loops best (rule 5).

    Parameters
    ----------
    starts
        Shape ``(C + 1,)``: onsets bounding a run of cycles.
    seam
        ``seam(first, end)`` → pose mismatch between frames ``end`` and ``first``.
    max_trim
        Cycles that may be dropped at each end; only runs keeping at least
        ``max(1, C − 2·max_trim)`` and at least 2 cycles when ``C ≥ 3`` are considered.

    Returns
    -------
    np.ndarray
        The chosen onsets (a contiguous slice of ``starts``) minimising
        ``seam + DROP_PENALTY_DEG · dropped``; ties keep more cycles.
    """
    n = int(starts.size) - 1
    if n < 3:
        return starts
    best, best_key = starts, None
    for head in range(max_trim + 1):
        for tail in range(max_trim + 1):
            if n - head - tail < 2:
                continue
            part = starts[head:starts.size - tail]
            key = (round(seam(int(part[0]), int(part[-1])) + DROP_PENALTY_DEG * (head + tail), 6), -part.size)
            if best_key is None or key < best_key:
                best, best_key = part, key
    return best
