"""A recording is measured as a shown walk is: on two-cycle windows (clip_properties)."""

from __future__ import annotations

import numpy as np

from actorsh.evaluate.bank import MEASURE_CYCLES
from actorsh.evaluate.percept import PROPERTIES, WINDOW_CYCLES, clip_properties, visible_properties
from actorsh.motion import gait

_PTP = [PROPERTIES.index(name) for name in ("bounce", "sway", "look_around")]


def test_a_shown_walk_and_a_window_are_as_long() -> None:
    assert MEASURE_CYCLES == WINDOW_CYCLES == 2


def test_a_two_cycle_clip_is_measured_whole() -> None:
    walk = gait.generate({}, cycles=2, fps=30.0, seed=3)
    assert np.array_equal(clip_properties(walk), visible_properties(walk))


def test_a_long_clip_is_the_median_of_its_windows() -> None:
    walk = gait.generate({"glance": 20.0, "regularity": 0.3}, cycles=6, fps=30.0, seed=5)
    bounds = list(walk.cycle_starts) + [walk.n_frames]
    windows = []
    for first in range(len(bounds) - 2):
        start, stop = bounds[first], bounds[first + 2]
        windows.append(visible_properties(gait.Motion(
            euler=walk.euler[start:stop], root_positions=walk.root_positions[start:stop], fps=walk.fps,
            phase=walk.phase[start:stop] - walk.phase[start], stance=walk.stance[start:stop],
            cycle_starts=np.array(bounds[first:first + 2]) - start)))
    assert len(windows) == 5
    assert np.allclose(clip_properties(walk), np.median(windows, axis=0))
    # peak-to-peak properties over six wandering cycles exceed those of two: why windows
    whole = visible_properties(walk)
    assert np.all(whole[_PTP] >= clip_properties(walk)[_PTP])
    assert whole[PROPERTIES.index("look_around")] > clip_properties(walk)[PROPERTIES.index("look_around")]
