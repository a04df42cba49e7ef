"""Rotation helpers of the generator: the row-wise dot product gives NumPy's reduction's values."""

from __future__ import annotations

import numpy as np

from actorsh.motion import kinematics


def test_row_dot_is_add_reduce_of_the_products() -> None:
    rng = np.random.default_rng(7)
    for shape in [(3,), (470, 3), (9, 120, 3)]:
        a, b = rng.normal(size=shape) * 60.0, rng.normal(size=shape)
        np.testing.assert_array_equal(kinematics.row_dot(a, b), np.add.reduce(a * b, axis=-1))


def test_a_knee_bent_past_ninety_degrees_reads_as_its_flexion() -> None:
    flexion = np.array([10.0, 89.0, 91.0, 120.0, 150.0])
    matrices = kinematics.axis_rotation("X", np.deg2rad(flexion))
    canonical = kinematics.matrix_to_euler_zxy(matrices)
    assert np.all(np.abs(canonical[flexion > 90.0][:, [0, 2]]) > 179.0)  # the other triple: Z, Y at ±180°
    near = kinematics.matrix_to_euler_zxy_near_rest(matrices)
    np.testing.assert_allclose(near[:, 1], flexion, atol=1e-9)
    np.testing.assert_allclose(near[:, [0, 2]], 0.0, atol=1e-9)


def test_the_near_rest_triple_is_the_same_rotation() -> None:
    rng = np.random.default_rng(3)
    angles = np.column_stack([rng.uniform(-170, 170, 500), rng.uniform(-89, 89, 500), rng.uniform(-170, 170, 500)])
    matrices = kinematics.euler_to_matrix(angles)
    near = kinematics.matrix_to_euler_zxy_near_rest(matrices)
    np.testing.assert_allclose(kinematics.euler_to_matrix(near), matrices, atol=1e-9)
    small = (np.abs(angles[:, 0]) + np.abs(angles[:, 2])) < 90.0  # little twist: the usual triple
    np.testing.assert_allclose(near[small], angles[small], atol=1e-7)


def test_the_written_out_conversions_agree_with_the_matrix_ones() -> None:
    """The generator's fast paths (speed round 2) give the reference functions' values."""
    rng = np.random.default_rng(11)
    angles = np.column_stack([rng.uniform(-170, 170, 300), rng.uniform(-89, 89, 300), rng.uniform(-170, 170, 300)])
    np.testing.assert_allclose(kinematics.euler_zxy_to_matrix(angles), kinematics.euler_to_matrix(angles), atol=1e-12)
    parent = kinematics.euler_to_matrix(angles)
    child = kinematics.euler_to_matrix(np.roll(angles, 1, axis=0)) @ kinematics.axis_rotation("X", np.deg2rad(120.0))
    local = np.swapaxes(parent, -1, -2) @ child
    np.testing.assert_allclose(kinematics.relative_euler_zxy_near_rest(parent, child),
                               kinematics.matrix_to_euler_zxy_near_rest(local), atol=1e-7)
