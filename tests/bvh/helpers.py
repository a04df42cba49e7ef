"""Fixtures and strategies shared by the BVH tests."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from hypothesis import strategies as st

from actorsh.bvh import BvhDocument, document_from_arrays
from tests.support import BANDAI_SAMPLES

FIXTURES = Path(__file__).parent.parent / "fixtures"
CHAIN = (FIXTURES / "chain.bvh").read_text(encoding="utf-8")
SAMPLES = BANDAI_SAMPLES


def line_of(text: str, needle: str, nth: int = 0) -> int:
    """1-based number of the line holding the ``nth`` occurrence of ``needle``."""
    lines = [n for n, line in enumerate(text.split("\n"), start=1) if needle in line]
    return lines[nth]


@st.composite
def actorsh_document(draw: st.DrawFn) -> BvhDocument:
    """Random document in actorsh's layout (what the generator will write)."""
    count = draw(st.integers(1, 8))
    parents, stack = [-1], [0]
    for j in range(1, count):
        stack = stack[: draw(st.integers(1, len(stack)))]
        parents.append(stack[-1])
        stack.append(j)
    names = draw(st.lists(st.from_regex(r"[A-Za-z][A-Za-z0-9_]{0,8}", fullmatch=True), min_size=count, max_size=count, unique=True))
    leaves = set(range(count)) - set(parents)
    angle = st.floats(-720, 720, allow_nan=False)
    length = st.floats(-100, 100, allow_nan=False)
    frames = draw(st.integers(1, 5))
    offsets = np.array(draw(st.lists(length, min_size=3 * count, max_size=3 * count))).reshape(count, 3)
    offsets[0] = 0.0
    rotations = np.array(draw(st.lists(angle, min_size=frames * count * 3, max_size=frames * count * 3))).reshape(frames, count, 3)
    positions = np.array(draw(st.lists(st.floats(-1e4, 1e4), min_size=frames * 3, max_size=frames * 3))).reshape(frames, 3)
    sites = [np.array(draw(st.lists(length, min_size=3, max_size=3))) if j in leaves else None for j in range(count)]
    frame_time = 1.0 / draw(st.sampled_from([24, 25, 30, 50, 60, 120]))
    return document_from_arrays(names, parents, offsets, rotations, positions, frame_time, end_sites=sites)
