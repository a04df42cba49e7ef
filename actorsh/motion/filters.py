"""Two 1-D filters over rows of samples, and their gradient, in NumPy.

The generator smooths curves over one gait cycle, which wraps around (and a few over
stance phases, whose ends are held). SciPy's
``scipy.ndimage`` has these filters, but importing it costs about half a second of the shell's
start-up on a slow machine; these few lines give the same results (``mode="wrap"`` or
``"nearest"``, SciPy's centring and truncation; ``tests/motion/test_filters.py`` compares them).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

TRUNCATE = 4.0
"""The Gaussian kernel reaches this many standard deviations each side (SciPy's default)."""


def running_maximum(values: np.ndarray, size: int) -> np.ndarray:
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
    samples = np.asarray(values, dtype=float)
    result = samples.copy()
    n = samples.shape[1]
    before, after = size // 2, (size - 1) // 2
    if before > n or after > n:  # a window longer than the row: roll round it
        for shift in range(-before, after + 1):
            if shift:
                np.maximum(result, np.roll(samples, -shift, axis=1), out=result)
        return result
    # One wrapped copy of each row, then the window's samples are slices of it (no roll per shift).
    padded = np.concatenate([samples[:, n - before:], samples, samples[:, :after]], axis=1)
    for shift in range(-before, after + 1):
        if shift:
            np.maximum(result, padded[:, before + shift : before + shift + n], out=result)
    return result


def gaussian_smooth(values: np.ndarray, sigma: float, edges: str = "wrap") -> np.ndarray:
    """Gaussian smoothing of each row.

    Parameters
    ----------
    values
        Shape ``(R, N)``.
    sigma
        Standard deviation in samples (> 0); the kernel is cut at :data:`TRUNCATE` σ and
        normalised to sum 1 (SciPy's ``gaussian_filter1d``).
    edges
        ``"wrap"``: each row is periodic; ``"nearest"``: a row's end samples repeat beyond it.

    Returns
    -------
    np.ndarray
        Shape ``(R, N)``.
    """
    if not sigma > 0:
        raise ValueError("sigma must be positive")
    if edges not in ("wrap", "nearest"):
        raise ValueError(f"unknown edges {edges!r}")
    radius, kernel = _gaussian_kernel(float(sigma))
    samples = np.asarray(values, dtype=float)
    # Pad each row by the kernel's radius (wrapped round, or its end samples held), then a
    # "valid" convolution of the padded rows laid end to end: the outputs whose window lies in
    # one padded row are that row's, one per input sample (each the same products and sums as
    # a convolution per row); the 2·radius outputs straddling two rows are dropped. One
    # convolution call instead of one per row.
    rows, n = samples.shape
    width = n + 2 * radius
    padded = _padded(samples, radius, edges)
    flat = np.empty(rows * width)
    flat[: rows * width - 2 * radius] = np.convolve(padded.reshape(-1), kernel, mode="valid")
    return flat.reshape(rows, width)[:, :n]


@lru_cache(maxsize=64)
def _gaussian_kernel(sigma: float) -> tuple[int, np.ndarray]:
    """Radius and normalised kernel ``(2·radius + 1,)`` of a Gaussian of ``sigma`` samples (a walk
    smooths with the same few σ over and over: made once each)."""
    radius = int(TRUNCATE * sigma + 0.5)
    offsets = np.arange(-radius, radius + 1)
    kernel = np.exp(-0.5 * (offsets / sigma) ** 2)
    kernel /= kernel.sum()
    kernel.flags.writeable = False
    return radius, kernel


def _padded(samples: np.ndarray, radius: int, edges: str) -> np.ndarray:
    """Rows ``(R, N)`` extended by ``radius`` samples each side: ``(R, N + 2·radius)``."""
    rows, n = samples.shape
    if edges == "wrap" and radius > n:  # a kernel wider than the row wraps round it more than once
        return np.pad(samples, ((0, 0), (radius, radius)), mode="wrap")
    padded = np.empty((rows, n + 2 * radius))  # written in place: no np.pad or np.repeat overhead
    padded[:, radius : radius + n] = samples
    if edges == "wrap":
        padded[:, :radius], padded[:, radius + n :] = samples[:, n - radius :], samples[:, :radius]
    else:  # "nearest": the end samples held
        padded[:, :radius], padded[:, radius + n :] = samples[:, :1], samples[:, -1:]
    return padded


def row_gradient(samples: np.ndarray) -> np.ndarray:
    """``np.gradient(samples, axis=1)`` (unit spacing) without its set-up cost, the same values.

    Parameters
    ----------
    samples
        Shape ``(R, N, ...)`` with ``N ≥ 2``: ``R`` signals of ``N`` samples.

    Returns
    -------
    np.ndarray
        Same shape: central differences inside, one-sided ones at both ends.
    """
    result = np.empty_like(samples, dtype=float)
    result[:, 1:-1] = (samples[:, 2:] - samples[:, :-2]) / 2.0
    result[:, 0] = samples[:, 1] - samples[:, 0]
    result[:, -1] = samples[:, -1] - samples[:, -2]
    return result
