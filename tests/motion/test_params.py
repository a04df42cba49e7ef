"""The control parameters: names and checked ranges."""

from __future__ import annotations

import pytest

from actorsh.errors import UsageError
from actorsh.motion import params


def test_unknown_parameter_is_a_usage_error() -> None:
    with pytest.raises(UsageError, match="unknown parameter"):
        params.make_params({"sped": 1.0})
