"""Shared inputs of the study tests (built once per session: the corpus's properties are cached)."""

from __future__ import annotations

from typing import Any

import pytest


@pytest.fixture(scope="session")
def inputs() -> Any:
    from actorsh.evaluate.run import shipped_inputs

    return shipped_inputs()
