"""The cycle finder: foot landings, regular runs, loop trimming."""

from __future__ import annotations

import numpy as np

from actorsh.library.cycles import contact_heights, find_cycles, regular_run, trim_for_loop


def foot_heights(landings: list[int], frames: int, swing: int = 12) -> np.ndarray:
    """A foot that is on the floor (2 cm) except for ``swing`` frames before each landing."""
    heights = np.full(frames, 2.0)
    for landing in landings:
        t = np.arange(max(0, landing - swing), landing)
        heights[t] = 2.0 + 12.0 * np.sin(np.pi * (t - (landing - swing)) / swing)
    return heights


def test_contact_height_is_the_lower_of_ankle_and_toe() -> None:
    positions = np.zeros((2, 3, 3))
    positions[:, 1, 1] = [8.0, 3.0]
    positions[:, 2, 1] = [2.0, 9.0]
    assert contact_heights(positions, 1, 2).tolist() == [2.0, 3.0]


def test_landings_of_a_steady_walk() -> None:
    landings = [20, 50, 80, 110, 140]
    left = foot_heights(landings, 170)
    right = foot_heights([35, 65, 95, 125, 155], 170)
    root = np.column_stack([np.zeros(170), np.arange(170) * 4.5])
    cycles = find_cycles(left, right, root, fps=30.0)
    assert cycles.foot == "left"
    assert np.all(np.abs(cycles.starts - landings) <= 1)
    assert cycles.n_cycles == 4
    assert cycles.first == cycles.starts[0] and cycles.end == cycles.starts[-1]


def test_right_foot_when_the_left_never_lands_twice() -> None:
    left = np.full(120, 2.0)
    right = foot_heights([30, 60, 90], 120)
    root = np.column_stack([np.zeros(120), np.arange(120) * 4.5])
    cycles = find_cycles(left, right, root, fps=30.0)
    assert cycles.foot == "right" and cycles.n_cycles == 2


def test_slow_first_step_and_irregular_cycle_are_dropped() -> None:
    onsets = np.array([0, 30, 60, 90, 120, 180, 210])
    speed = np.concatenate([np.full(30, 1.0), np.full(180, 4.0), [4.0]])  # first cycle at a quarter speed
    root = np.column_stack([np.zeros(211), np.cumsum(speed)])
    run = regular_run(onsets, root)
    assert run.tolist() == [30, 60, 90, 120]


def test_no_regular_cycle_gives_an_empty_run() -> None:
    assert regular_run(np.array([10]), np.zeros((20, 2))).size == 0


def test_trim_only_for_a_clearly_better_loop() -> None:
    starts = np.array([0, 30, 60, 90, 120])
    flat = trim_for_loop(starts, lambda a, b: 3.0)
    assert flat.tolist() == starts.tolist()  # equal seams: keep every cycle
    better_inside = trim_for_loop(starts, lambda a, b: 0.5 if (a, b) == (30, 90) else 6.0)
    assert better_inside.tolist() == [30, 60, 90]
    assert trim_for_loop(starts[:3], lambda a, b: 0.0).tolist() == [0, 30, 60]  # two cycles: untouched
