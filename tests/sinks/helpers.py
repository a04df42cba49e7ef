"""Shared helpers of the sink tests: generated walks and the skip-or-fail rule for oracles."""

from __future__ import annotations

from typing import Any, NoReturn

import pytest

from actorsh.bvh import BvhDocument, format_bvh, parse_bvh
from actorsh.motion import gait
from actorsh.motion.export import motion_to_document
from actorsh.sinks.base import PresentedWalk
from tests.oracles.threejs import oracles_required


def walk_text(cycles: int = 1, fps: float = 30.0, seed: int = 0, **params: float) -> str:
    """BVH text of a generated walk (gait.generate → motion_to_document → format_bvh)."""
    motion = gait.generate(params or None, cycles=cycles, fps=fps, seed=seed)
    return format_bvh(motion_to_document(motion))


def walk_doc(cycles: int = 1, fps: float = 30.0, seed: int = 0, **params: float) -> BvhDocument:
    """The same walk as a document re-read from its text (so numbers match the file)."""
    return parse_bvh(walk_text(cycles, fps, seed, **params))


def presented(text: str, **info: Any) -> PresentedWalk:
    """A :class:`PresentedWalk` without a file."""
    return PresentedWalk(text, None, dict(info))


def unavailable(tool: str, reason: str) -> NoReturn:
    """Skip (or, with ``ACTORSH_REQUIRE_ORACLES=1``, fail) a test whose oracle is missing."""
    if oracles_required():
        pytest.fail(f"{tool} required (ACTORSH_REQUIRE_ORACLES=1) but unavailable: {reason}")
    pytest.skip(f"{tool} unavailable: {reason}")
