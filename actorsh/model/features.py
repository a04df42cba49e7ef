"""Gait features: the paper's DC + harmonics 1–3 of every DOF curve, per gait cycle.

A walk is periodic in its gait cycle, so its Fourier spectrum is taken over the *gait
phase*, not over frames:

1. Each whole cycle ``[s_i, s_{i+1})`` between two consecutive cycle starts (the same gait
   event every time, e.g. left heel strike) is resampled to ``n_samples`` points at phases
   ``φ_j = j / n_samples`` by linear interpolation between frames. Cycle starts may be
   fractional frame positions.
2. The DFT of every resampled cycle gives coefficients ``c_h`` with the convention

   ``x(φ) = c_0 + Σ_{h≥1} Re(c_h · exp(2πi h φ))``

   so ``c_0`` is the mean angle (real), ``|c_h|`` the amplitude of harmonic ``h`` in degrees
   and ``arg c_h`` its phase relative to the cycle start.
3. The complex coefficients are averaged over cycles. Because every cycle starts at the same
   gait event, phase 0 means the same thing in every cycle, so averaging complex values is
   meaningful (a phase drift would cancel, not blur, an inconsistent harmonic).

Only DC and harmonics 1–3 are kept: a ``(K, 4)`` complex array per motion, i.e. 4 × 40 = 160
complex numbers for our skeleton. :func:`as_real` lays them out as real columns.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from actorsh.errors import DataError

N_HARMONICS = 4
"""DC plus harmonics 1, 2 and 3."""
N_REAL_PER_DOF = 2 * N_HARMONICS
"""Real columns per DOF in :func:`as_real`: (Re c0, Im c0, Re c1, Im c1, …, Im c3)."""
DEFAULT_SAMPLES = 64


def _whole_cycles(starts: np.ndarray, n_frames: int) -> np.ndarray:
    """Pairs ``(start, end)`` of the whole cycles that lie inside ``[0, n_frames - 1]``."""
    starts = np.sort(np.asarray(starts, dtype=float).ravel())
    starts = starts[(starts >= 0.0) & (starts <= n_frames - 1)]
    pairs = np.column_stack([starts[:-1], starts[1:]]) if starts.size >= 2 else np.empty((0, 2))
    return pairs[pairs[:, 1] > pairs[:, 0]]


def resample_cycles(dof_curves: np.ndarray, cycle_starts: Sequence[float] | np.ndarray,
                    n_samples: int = DEFAULT_SAMPLES, periodic: bool = False) -> np.ndarray:
    """Every whole gait cycle resampled to ``n_samples`` phase points.

    Parameters
    ----------
    dof_curves
        Shape ``(F, K)``: DOF angles in degrees at frames ``0 … F-1``.
    cycle_starts
        Frame positions (integer or fractional) where cycles start, the same gait event each
        time. Consecutive starts delimit one whole cycle; positions outside the clip are
        ignored.
    n_samples
        Phase samples per cycle.
    periodic
        The clip loops seamlessly (frame ``F`` is frame 0 again, as in the generator's
        whole-cycle walks): a cycle may end at frame ``F``.

    Returns
    -------
    np.ndarray
        Shape ``(C, n_samples, K)``: cycle ``c`` sample ``j`` is the curve at frame
        ``s_c + j / n_samples · (s_{c+1} - s_c)`` (linear interpolation between frames).

    Raises
    ------
    DataError
        When the clip holds no whole cycle.
    """
    curves = np.asarray(dof_curves, dtype=float)
    if curves.ndim != 2 or curves.shape[0] < 2:
        raise DataError(
            f"DOF 曲線の形が正しくありません: {curves.shape}(フレーム数 × DOF 数が必要)",
            f"DOF curves have shape {curves.shape}; expected (frames, DOFs)",
        )
    if periodic:
        curves = np.concatenate([curves, curves[:1]], axis=0)
    n_frames = curves.shape[0]
    cycles = _whole_cycles(np.asarray(cycle_starts), n_frames)
    if cycles.shape[0] == 0:
        raise DataError(
            "完全な歩行周期がありません(周期の開始が 2 つ以上必要です)",
            "no whole gait cycle: at least two cycle starts inside the clip are needed",
        )
    phase = np.arange(n_samples) / n_samples  # (M,)
    times = cycles[:, :1] + phase[None, :] * (cycles[:, 1:] - cycles[:, :1])  # (C, M)
    lower = np.clip(np.floor(times).astype(int), 0, n_frames - 2)
    frac = (times - lower)[..., None]  # (C, M, 1)
    return curves[lower] * (1.0 - frac) + curves[lower + 1] * frac


def gait_features(dof_curves: np.ndarray, cycle_starts: Sequence[float] | np.ndarray,
                  n_samples: int = DEFAULT_SAMPLES, periodic: bool = False) -> np.ndarray:
    """DC and harmonics 1–3 of every DOF, averaged over the whole gait cycles.

    Parameters
    ----------
    dof_curves
        Shape ``(F, K)``: DOF angles in degrees (K = 40 for our skeleton, any K otherwise).
    cycle_starts
        Frame positions where cycles start (e.g. left heel strikes); see
        :func:`resample_cycles`.
    n_samples
        Phase samples per cycle for the DFT (≥ 8).
    periodic
        The clip loops seamlessly, so its last cycle may end at frame ``F`` (≡ frame 0).

    Returns
    -------
    np.ndarray
        Complex, shape ``(K, 4)``: ``[:, 0]`` the mean angle (imaginary part 0),
        ``[:, h]`` the harmonic ``h`` with ``x(φ) = c_0 + Σ Re(c_h e^{2πihφ})``.
    """
    if n_samples < 2 * N_HARMONICS:
        raise ValueError(f"n_samples must be at least {2 * N_HARMONICS}")
    cycles = resample_cycles(dof_curves, cycle_starts, n_samples, periodic)  # (C, M, K)
    spectrum = np.fft.rfft(cycles, axis=1)[:, :N_HARMONICS, :] / n_samples  # (C, 4, K)
    spectrum[:, 1:, :] *= 2.0
    mean = spectrum.mean(axis=0).T  # (K, 4)
    mean[:, 0] = mean[:, 0].real
    return mean


def cycle_starts_from_phase(phase: Sequence[float] | np.ndarray) -> np.ndarray:
    """Fractional frames where a known gait phase passes a whole number of cycles.

    Parameters
    ----------
    phase
        Shape ``(F,)``: gait phase in cycles at every frame, increasing (e.g. the generator's
        ``Motion.phase``, 0 at the first left initial contact).

    Returns
    -------
    np.ndarray
        Float frame positions of every integer phase from ``ceil(phase[0])`` up to the phase
        one frame past the clip (extrapolated linearly, with a quarter-frame tolerance), so a
        seamless loop's last cycle ends at frame ``F``. Exact where a rounded frame index would jitter the cycle start.
    """
    ph = np.asarray(phase, dtype=float)
    if ph.ndim != 1 or ph.size < 2 or np.any(np.diff(ph) <= 0):
        raise DataError("歩行位相は増加する 1 次元系列でなければなりません",
                        "gait phase must be an increasing 1-D series")
    step = ph[-1] - ph[-2]
    extended = np.append(ph, ph[-1] + step)
    frames = np.arange(extended.size, dtype=float)
    # a whole phase within a quarter frame past the extrapolated end counts as frame F
    whole = np.arange(np.ceil(ph[0] - 1e-9), np.floor(extended[-1] + 0.25 * step) + 1)
    return np.interp(whole, extended, frames)


def as_real(features: np.ndarray) -> np.ndarray:
    """Real layout of complex gait features.

    Parameters
    ----------
    features
        Complex, shape ``(N, K, 4)`` or ``(K, 4)`` (one motion).

    Returns
    -------
    np.ndarray
        Shape ``(N, K*8)`` float: DOF ``k`` occupies columns ``8k … 8k+7`` as
        ``(Re c0, Im c0, Re c1, Im c1, Re c2, Im c2, Re c3, Im c3)``.
    """
    feats = np.asarray(features)
    if feats.ndim == 2:
        feats = feats[None]
    if feats.ndim != 3 or feats.shape[2] != N_HARMONICS:
        raise ValueError(f"features must have shape (N, K, {N_HARMONICS}); got {feats.shape}")
    real = np.stack([feats.real, feats.imag], axis=-1)  # (N, K, 4, 2)
    return real.reshape(feats.shape[0], -1).astype(float)


def from_real(real: np.ndarray, n_dofs: int) -> np.ndarray:
    """Inverse of :func:`as_real`: shape ``(N, K*8)`` → complex ``(N, K, 4)``."""
    arr = np.asarray(real, dtype=float).reshape(-1, n_dofs, N_HARMONICS, 2)
    return arr[..., 0] + 1j * arr[..., 1]


def _min_run_filter(contact: np.ndarray, min_run: int) -> np.ndarray:
    """Remove contact and swing runs shorter than ``min_run`` frames (flip them)."""
    state = contact.copy()
    for _ in range(3):  # a few passes settle alternating short runs
        change = np.flatnonzero(np.diff(state.astype(np.int8))) + 1
        bounds = np.concatenate([[0], change, [state.size]])
        lengths = np.diff(bounds)
        short = np.flatnonzero(lengths < min_run)
        # never flip the first or last run: their true length is unknown
        short = short[(short > 0) & (short < lengths.size - 1)]
        if short.size == 0:
            break
        for run in short:
            state[bounds[run]:bounds[run + 1]] = not state[bounds[run]]
    return state


def _refine_onsets(heights: np.ndarray, contact: np.ndarray, onsets: np.ndarray, margin: float) -> np.ndarray:
    """Move each onset to the first frame of its contact run within ``margin`` of the run's floor.

    The hysteresis threshold is crossed while the foot is still descending; the landing is
    when it reaches the floor level of that stance (the run's median height).
    """
    refined = onsets.copy()
    ends = np.flatnonzero(contact[:-1] & ~contact[1:]) + 1
    for i, onset in enumerate(onsets):
        later = ends[ends > onset]
        stop = int(later[0]) if later.size else heights.size
        run = heights[onset:stop]
        near = np.flatnonzero(run <= np.median(run) + margin)
        if near.size:
            refined[i] = onset + int(near[0])
    return refined


def find_cycle_starts(contact_heights: Sequence[float] | np.ndarray, fps: float,
                      min_cycle_seconds: float = 0.3, min_phase_seconds: float = 0.05) -> np.ndarray:
    """Frames where a foot lands (swing → contact onsets): the starts of its gait cycles.

    Parameters
    ----------
    contact_heights
        Shape ``(F,)``: either a foot's height above the floor (any unit) or a boolean
        contact series (``True`` = on the floor).
    fps
        Frames per second of the series.
    min_cycle_seconds
        Onsets closer than this to the previous kept onset are ignored (noise, double
        detections); a walking stride lasts 0.8–1.4 s, a running one ≥ 0.5 s.
    min_phase_seconds
        Contact or swing runs shorter than this are treated as noise and merged into the
        surrounding phase.

    Returns
    -------
    np.ndarray
        Integer frame indices, increasing. Consecutive onsets delimit one whole cycle; a
        contact already under way at frame 0 is not an onset, so every returned onset
        starts a cycle that is observed from its first frame.

    Notes
    -----
    Heights are smoothed with a ≈ 40 ms moving average, then a foot is *in contact* below
    ``q05 + 0.25·(q95 − q05)`` and *in swing* above ``q05 + 0.5·(q95 − q05)`` (hysteresis:
    between the two the previous state holds), with ``q05``/``q95`` the 5th/95th percentiles of
    the series, so units and floor offset do not matter. Each onset is then moved to the first
    frame of its stance within ``0.1·(q95 − q05)`` of that stance's median height (the foot
    has reached the floor), so that the event is the landing itself, not the threshold
    crossing on the way down.
    """
    series = np.asarray(contact_heights)
    if series.ndim != 1 or series.size < 3 or fps <= 0:
        raise DataError(
            "接地系列が正しくありません(1 次元で 3 フレーム以上、fps > 0)",
            "contact series must be 1-D with at least 3 frames and fps > 0",
        )
    if series.dtype == bool:
        contact = series.copy()
    else:
        heights = series.astype(float)
        if not np.all(np.isfinite(heights)):
            raise DataError("足の高さに非有限値があります", "foot heights contain non-finite values")
        window = max(1, int(round(0.04 * fps)) | 1)
        if window > 1:
            padded = np.pad(heights, window // 2, mode="edge")
            heights = np.convolve(padded, np.ones(window) / window, mode="valid")
        q05, q95 = np.percentile(heights, [5.0, 95.0])
        span = q95 - q05
        if span <= 0:
            return np.empty(0, dtype=int)
        low, high = q05 + 0.25 * span, q05 + 0.5 * span
        contact = np.empty(heights.size, dtype=bool)
        state = bool(heights[0] <= low)
        for index, value in enumerate(heights):
            if value <= low:
                state = True
            elif value >= high:
                state = False
            contact[index] = state
    contact = _min_run_filter(contact, max(1, int(round(min_phase_seconds * fps))))
    onsets = np.flatnonzero(~contact[:-1] & contact[1:]) + 1
    if series.dtype != bool:
        onsets = _refine_onsets(heights, contact, onsets, 0.1 * span)
    kept: list[int] = []
    min_gap = min_cycle_seconds * fps
    for onset in onsets:
        if not kept or onset - kept[-1] >= min_gap:
            kept.append(int(onset))
    return np.asarray(kept, dtype=int)
