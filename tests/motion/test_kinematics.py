"""Rotation helpers of the generator: the row-wise dot product gives NumPy's reduction's values."""

from __future__ import annotations

import numpy as np

from actorsh.motion import kinematics


def test_row_dot_is_add_reduce_of_the_products() -> None:
    rng = np.random.default_rng(7)
    for shape in [(3,), (470, 3), (9, 120, 3)]:
        a, b = rng.normal(size=shape) * 60.0, rng.normal(size=shape)
        np.testing.assert_array_equal(kinematics.row_dot(a, b), np.add.reduce(a * b, axis=-1))
