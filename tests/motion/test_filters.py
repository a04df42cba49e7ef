"""The NumPy periodic filters give SciPy's results (wrap mode), for odd and even windows."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.ndimage import gaussian_filter1d, maximum_filter1d

from actorsh.motion.filters import gaussian_smooth, row_gradient, running_maximum


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 90), size=st.integers(1, 12), seed=st.integers(0, 2**16))
def test_running_maximum_matches_scipy(n: int, size: int, seed: int) -> None:
    values = np.random.default_rng(seed).normal(size=(2, n))
    expected = maximum_filter1d(values, size=size, axis=1, mode="wrap")
    np.testing.assert_allclose(running_maximum(values, size), expected)


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 90), sigma=st.floats(0.3, 6.0), seed=st.integers(0, 2**16))
@pytest.mark.parametrize("edges", ["wrap", "nearest"])
def test_gaussian_smooth_matches_scipy(edges: str, n: int, sigma: float, seed: int) -> None:
    values = np.random.default_rng(seed).normal(size=(2, n))
    expected = gaussian_filter1d(values, sigma=sigma, axis=1, mode=edges)
    np.testing.assert_allclose(gaussian_smooth(values, sigma, edges), expected, atol=1e-12)


def test_filters_refuse_empty_windows() -> None:
    with pytest.raises(ValueError):
        running_maximum(np.zeros((1, 4)), 0)
    with pytest.raises(ValueError):
        gaussian_smooth(np.zeros((1, 4)), 0.0)
    with pytest.raises(ValueError):
        gaussian_smooth(np.zeros((1, 4)), 1.0, edges="reflect")


@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 90), seed=st.integers(0, 2**16))
def test_row_gradient_is_numpys_gradient(n: int, seed: int) -> None:
    values = np.random.default_rng(seed).normal(size=(2, n, 2)) * 50.0
    np.testing.assert_array_equal(row_gradient(values), np.gradient(values, axis=1))
