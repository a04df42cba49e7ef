"""Two 1-D filters over periodic signals, in NumPy.

The generator smooths curves over one gait cycle, which wraps around. SciPy's
``scipy.ndimage`` has these filters, but importing it costs about half a second of the shell's
start-up on a slow machine; these few lines give the same results (``mode="wrap"``, SciPy's
centring and truncation; ``tests/motion/test_filters.py`` compares them).
"""

from __future__ import annotations

import numpy as np

TRUNCATE = 4.0
"""The Gaussian kernel reaches this many standard deviations each side (SciPy's default)."""


def wrapped_maximum(values: np.ndarray, size: int) -> np.ndarray:
    """Running maximum over ``size`` samples of each row, the rows periodic.

    Parameters
    ----------
    values
        Shape ``(R, N)``: ``R`` periodic signals of ``N`` samples.
    size
        Window length ≥ 1; the window of sample ``i`` is ``i − size // 2 … i + (size − 1) // 2``
        (SciPy's ``maximum_filter1d`` with ``origin=0``).

    Returns
    -------
    np.ndarray
        Shape ``(R, N)``.
    """
    if size < 1:
        raise ValueError("size must be at least 1")
    result = np.array(values, dtype=float, copy=True)
    for shift in range(-(size // 2), (size - 1) // 2 + 1):
        if shift:
            np.maximum(result, np.roll(values, -shift, axis=1), out=result)
    return result


def wrapped_gaussian(values: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian smoothing of each row, the rows periodic.

    Parameters
    ----------
    values
        Shape ``(R, N)``.
    sigma
        Standard deviation in samples (> 0); the kernel is cut at :data:`TRUNCATE` σ and
        normalised to sum 1 (SciPy's ``gaussian_filter1d``, ``mode="wrap"``).

    Returns
    -------
    np.ndarray
        Shape ``(R, N)``.
    """
    if not sigma > 0:
        raise ValueError("sigma must be positive")
    radius = int(TRUNCATE * sigma + 0.5)
    offsets = np.arange(-radius, radius + 1)
    kernel = np.exp(-0.5 * (offsets / sigma) ** 2)
    kernel /= kernel.sum()
    samples = np.asarray(values, dtype=float)
    n = samples.shape[1]
    # Circular convolution by index: each output sample sums its wrapped neighbours.
    index = (np.arange(n)[:, None] + offsets[None, :]) % n
    return samples[:, index] @ kernel
