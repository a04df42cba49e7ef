"""Pinned walks: the generator's output for fixed inputs stays what it was when pinned.

A speed-up of the generator must not change a single walk. The fixture
(``tests/fixtures/pinned_walks.json``) holds, for the default walk and a few random parameter
vectors at several frame rates, the frame count and projections of the channels and the root
path onto fixed pseudo-random directions — a few numbers per walk, yet any element that moves
by more than about 1e-7 moves a projection past the tolerance.

After an intended change to the walks, re-pin with
``.venv/bin/python tests/motion/test_pinned_walks.py --write`` and say so in the commit.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from actorsh.motion import gait, params

FIXTURE = Path(__file__).resolve().parents[1] / "fixtures" / "pinned_walks.json"
PROBES = 3
TOLERANCE = 1e-8
"""Absolute tolerance on a projection (a sum of ~10⁴ products of size ~10²: rounding ≈ 1e-11)."""


def pinned_inputs() -> list[tuple[dict[str, float], int, int, float]]:
    """``(params, seed, cycles, fps)`` of every pinned walk."""
    rng = np.random.default_rng(20261217)
    cases: list[tuple[dict[str, float], int, int, float]] = [({}, 0, 2, 60.0)]
    for index in range(11):
        cases.append((params.random_params(rng), index, 1 + index % 2, (20.0, 30.0, 60.0)[index % 3]))
    return cases


def projections(motion: gait.Motion) -> dict[str, list[float]]:
    """The walk's channels ``(F, J, 3)`` and root ``(F, 3)`` projected onto fixed directions."""
    out: dict[str, list[float]] = {}
    for name, values in (("euler", motion.euler), ("root", motion.root_positions)):
        flat = values.reshape(-1)
        directions = np.random.default_rng(flat.size).standard_normal((PROBES, flat.size))
        out[name] = [float(x) for x in directions @ flat]
    return out


def measure_all() -> list[dict[str, object]]:
    """Frame count and projections of every pinned walk."""
    rows: list[dict[str, object]] = []
    for values, seed, cycles, fps in pinned_inputs():
        motion = gait.generate(values, cycles=cycles, fps=fps, seed=seed)
        rows.append({"frames": motion.n_frames, **projections(motion)})
    return rows


@pytest.fixture(scope="module")
def pinned() -> list[dict[str, object]]:
    return json.loads(FIXTURE.read_text(encoding="utf-8"))


def test_every_pinned_walk_is_unchanged(pinned: list[dict[str, object]]) -> None:
    measured = measure_all()
    assert len(measured) == len(pinned)
    for index, (now, then) in enumerate(zip(measured, pinned)):
        assert now["frames"] == then["frames"], f"walk {index}: frame count"
        for name in ("euler", "root"):
            assert np.allclose(now[name], then[name], rtol=0.0, atol=TOLERANCE), f"walk {index}: {name} moved"


def test_the_probes_see_a_tiny_change() -> None:
    """The check can fail: moving one channel of one frame by 1e-6° moves a projection past the tolerance."""
    motion = gait.generate(cycles=1, fps=20.0)
    before = projections(motion)
    motion.euler[3, 5, 1] += 1e-6
    after = projections(motion)
    assert max(abs(a - b) for a, b in zip(before["euler"], after["euler"])) > TOLERANCE


if __name__ == "__main__" and "--write" in sys.argv:
    FIXTURE.write_text(json.dumps(measure_all(), indent=1) + "\n", encoding="utf-8")
    print(f"wrote {FIXTURE}")
