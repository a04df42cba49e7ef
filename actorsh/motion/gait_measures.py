"""What a motion-analysis lab would report about a walk, from joint positions alone.

Built on :mod:`actorsh.motion.gait_analysis` (events, segment angles, cycles), so generated
and captured walks are measured the same way; used by ``benchmarks/gait_realism.py``,
``benchmarks/emotion_legibility.py`` and the tests. Three groups:

* :func:`leg_measures` — the swing and contact tells: knee at heel strike, time spent within
  1° of the knee's most extended angle, peak knee speed, the knee's change in the 1/30 s after
  contact, loading-response flexion, thigh retraction before contact, stance dorsiflexion
  peak, a second bump of the ankle's height in swing, heel-rise and toe-off timing;
* :func:`variation_measures` — stride-length and stride-time CV, head and trunk roll, how
  close the two most similar cycles are (exact repetition = 0), arm–opposite-leg
  correlation, left/right asymmetry;
* :func:`cue_measures` — the emotion cues of gait-facts.md §3: speed, cadence, stride, head
  pitch, trunk lean, arm swing, elbow flexion, vertical bounce, heel impact.

Every function returns plain floats (NaN when the walk has too few cycles to tell).
"""

from __future__ import annotations

import numpy as np
from scipy.signal import find_peaks, savgol_filter

from actorsh.motion import gait_analysis as ga
from actorsh.motion.gait_analysis import SIDES, WalkPositions


def _nanmean(values: list[float]) -> float:
    finite = [v for v in values if np.isfinite(v)]
    return float(np.mean(finite)) if finite else float("nan")


def _swing_window(events: ga.Events, start: int, end: int) -> tuple[int, int] | None:
    """(toe-off, next strike) inside the cycle [start, end]."""
    offs = events.toe_offs[(events.toe_offs > start) & (events.toe_offs < end)]
    return (int(offs[0]), end) if offs.size else None


def leg_measures(walk: WalkPositions) -> dict[str, float]:
    """Knee, thigh and ankle tells of swing and contact, both legs averaged.

    Returns
    -------
    dict[str, float]
        ``knee_at_strike`` (°), ``knee_near_extreme_pct`` (% of frames within 1° of the walk's
        least knee flexion), ``knee_speed_peak`` (°/s, median over cycles of the cycle's
        peak), ``knee_jump_after_contact`` (°, mean |change| over the 1/30 s after a strike),
        ``loading_flexion`` (°, most knee flexion in the 15 % after a strike minus the
        flexion at the strike), ``thigh_retraction`` (°, peak swing thigh inclination minus the
        inclination at the next strike), ``dorsiflexion_peak`` (°, stance maximum),
        ``second_ankle_bump`` (cm, prominence of the second-highest maximum of the ankle's
        height in swing; 0 for one peak), ``heel_rise_pct`` and ``toe_off_pct`` (% of the cycle).
    """
    fps = walk.fps
    lag = max(1, int(round(fps / 30.0)))
    floor = ga.floor_height(walk)
    rows: dict[str, list[float]] = {key: [] for key in (
        "knee_at_strike", "knee_near_extreme_pct", "knee_speed_peak", "knee_jump_after_contact",
        "loading_flexion", "thigh_retraction", "dorsiflexion_peak", "second_ankle_bump",
        "heel_rise_pct", "toe_off_pct")}
    for side in SIDES:
        events = ga.gait_events(walk, side)
        knee = ga.knee_flexion(walk, side)
        thigh = ga.thigh_inclination(walk, side)
        ankle = ga.ankle_dorsiflexion(walk, side)
        height = walk.joints[f"{side}Foot"][:, 1] - floor
        speed = np.abs(np.gradient(knee)) * fps
        rows["knee_near_extreme_pct"].append(100.0 * float(np.mean(knee < knee.min() + 1.0)))
        for start, end in ga.cycles(events):
            n = end - start
            rows["knee_at_strike"].append(float(knee[start]))
            rows["knee_speed_peak"].append(float(speed[start:end].max()))
            rows["knee_jump_after_contact"].append(float(abs(knee[start + lag] - knee[start])))
            loading = knee[start : start + max(2, int(round(0.15 * n)))]
            rows["loading_flexion"].append(float(loading.max() - knee[start]))
            swing = _swing_window(events, start, end)
            if swing is None:
                continue
            off, strike = swing
            rows["toe_off_pct"].append(100.0 * (off - start) / n)
            rows["thigh_retraction"].append(float(thigh[off : strike + 1].max() - thigh[strike]))
            rows["dorsiflexion_peak"].append(float(ankle[start:off].max()))
            swing_height = height[off : strike + 1]
            peaks, props = find_peaks(np.concatenate([[-np.inf], swing_height, [-np.inf]]), prominence=0.0)
            prominences = np.sort(props["prominences"])[::-1] if peaks.size else np.zeros(0)
            rows["second_ankle_bump"].append(float(prominences[1]) if prominences.size > 1 else 0.0)
            stance_height = height[start:off]
            low = int(np.argmin(stance_height))
            risen = np.flatnonzero(stance_height[low:] > stance_height[low] + 1.0)
            if risen.size:
                rows["heel_rise_pct"].append(100.0 * (low + risen[0]) / n)
    return {key: _nanmean(values) for key, values in rows.items()}


def normative_fit(walk: WalkPositions, side: str, curve: str, mean: np.ndarray, sd: np.ndarray) -> dict[str, float]:
    """How a mean cycle of one curve sits in a normative band (mean ± 1 SD every 2 %).

    ``curve`` is ``"knee"``, ``"thigh"`` or ``"ankle"``; ``mean`` and ``sd`` have shape
    ``(51,)``. Returns ``in_band_pct``, ``rms`` (°) and ``r`` (correlation with the mean).
    """
    signal = {"knee": ga.knee_flexion, "thigh": ga.thigh_inclination, "ankle": ga.ankle_dorsiflexion}[curve](walk, side)
    ours = ga.mean_cycle(signal, ga.gait_events(walk, side))
    return {
        "in_band_pct": 100.0 * float(np.mean(np.abs(ours - mean) <= sd)),
        "rms": float(np.sqrt(np.mean((ours - mean) ** 2))),
        "r": float(np.corrcoef(ours, mean)[0, 1]),
    }


def _per_cycle_ptp(signal: np.ndarray, events: ga.Events) -> float:
    return _nanmean([float(np.ptp(signal[a : b + 1])) for a, b in ga.cycles(events)])


def variation_measures(walk: WalkPositions) -> dict[str, float]:
    """Stride-to-stride variation, roll, repetition, arm–leg coupling and asymmetry.

    Returns
    -------
    dict[str, float]
        ``stride_length_cv`` and ``stride_time_cv`` (%, per foot, averaged), ``head_roll`` and
        ``trunk_roll`` (°, peak to peak per cycle: Neck→head top and Hips→Neck tilted
        sideways), ``closest_cycles_cm`` (RMS difference of root-relative joint positions
        between the two most alike left cycles, resampled to 51 points), ``arm_leg_r``
        (correlation of each upper arm's swing with the opposite thigh), ``step_asymmetry_pct``
        and ``arm_asymmetry_pct`` (|left − right| / mean of step length and arm swing).
    """
    forward = walk.heading()
    events = {side: ga.gait_events(walk, side) for side in SIDES}
    lengths, times = [], []
    for side in SIDES:
        strikes = events[side].strikes
        if strikes.size >= 3:
            stride = np.diff(walk.joints[f"{side}Foot"][strikes] @ forward)
            lengths.append(100.0 * float(stride.std() / stride.mean()))
            duration = np.diff(strikes) / walk.fps
            times.append(100.0 * float(duration.std() / duration.mean()))
    head_roll = ga.lateral_tilt(walk, "HeadTop", "Neck")
    trunk_roll = ga.lateral_tilt(walk, "Neck", "Hips")
    left = events["Left"]
    root = walk.joints["Hips"]
    names = [name for name in walk.joints if name != "HeadTop"]
    relative = np.stack([walk.joints[name] - root for name in names], axis=1).reshape(walk.n_frames, -1)
    shapes = [np.stack([ga.resample_cycle(relative[:, k], a, b) for k in range(relative.shape[1])]) for a, b in ga.cycles(left)]
    closest = float("nan")
    if len(shapes) >= 2:
        closest = min(float(np.sqrt(np.mean((shapes[i] - shapes[j]) ** 2)))
                      for i in range(len(shapes)) for j in range(i + 1, len(shapes)))
    arm = {side: ga.upper_arm_swing(walk, side) for side in SIDES}
    thigh = {side: ga.thigh_inclination(walk, side) for side in SIDES}
    arm_leg = _nanmean([float(np.corrcoef(arm["Left"], thigh["Right"])[0, 1]),
                        float(np.corrcoef(arm["Right"], thigh["Left"])[0, 1])])
    steps = {}
    for side, other in (("Left", "Right"), ("Right", "Left")):
        mine, theirs = events[side].strikes, events[other].strikes
        values = []
        for strike in mine:
            before = theirs[theirs < strike]
            if before.size:
                values.append(float((walk.joints[f"{side}Foot"][strike] - walk.joints[f"{other}Foot"][before[-1]]) @ forward))
        steps[side] = np.mean(values) if values else np.nan
    swing = {side: _per_cycle_ptp(arm[side], events[side]) for side in SIDES}
    return {
        "stride_length_cv": _nanmean(lengths),
        "stride_time_cv": _nanmean(times),
        "head_roll": _nanmean([_per_cycle_ptp(head_roll, events[s]) for s in SIDES]),
        "trunk_roll": _nanmean([_per_cycle_ptp(trunk_roll, events[s]) for s in SIDES]),
        "closest_cycles_cm": closest,
        "arm_leg_r": arm_leg,
        "step_asymmetry_pct": 100.0 * abs(steps["Left"] - steps["Right"]) / (0.5 * (steps["Left"] + steps["Right"])),
        "arm_asymmetry_pct": 100.0 * abs(swing["Left"] - swing["Right"]) / (0.5 * (swing["Left"] + swing["Right"])),
    }


CUE_NAMES: tuple[str, ...] = (
    "speed", "cadence", "stride", "head_pitch", "trunk_lean", "arm_swing_cm", "arm_swing_deg",
    "elbow_flexion", "bounce", "impact",
)
"""Emotion cues of :func:`cue_measures`, in a fixed order."""
CUE_UNITS: dict[str, str] = {
    "speed": "m/s", "cadence": "steps/min", "stride": "m", "head_pitch": "°", "trunk_lean": "°",
    "arm_swing_cm": "cm", "arm_swing_deg": "°", "elbow_flexion": "°", "bounce": "cm", "impact": "m/s²",
}


def cue_measures(walk: WalkPositions) -> dict[str, float]:
    """The emotion cues of gait-facts.md §3 measured on the positions.

    ``speed`` (root's forward slope), ``cadence`` (steps/min from strike intervals),
    ``stride`` (m, heel strike to heel strike of one foot), ``head_pitch`` (°, head→head top
    tilted forward = looking down), ``trunk_lean`` (°, Hips→Neck tilted forward),
    ``arm_swing_cm`` (wrist travel forward and back relative to the pelvis, per cycle),
    ``arm_swing_deg`` (upper arm's sagittal swing), ``elbow_flexion`` (° mean), ``bounce``
    (cm, pelvis height peak to peak per cycle), ``impact`` (m/s², the pelvis's peak upward
    acceleration in the 15 % of the cycle after each strike: how hard the body is caught).
    """
    forward = walk.heading()
    fps = walk.fps
    root = walk.joints["Hips"]
    time = np.arange(walk.n_frames) / fps
    events = {side: ga.gait_events(walk, side) for side in SIDES}
    durations = np.concatenate([np.diff(events[s].strikes) for s in SIDES]) / fps
    strides = np.concatenate([np.diff(walk.joints[f"{s}Foot"][events[s].strikes] @ forward) for s in SIDES]) / 100.0
    wrist = {s: (walk.joints[f"{s}Hand"] - root) @ forward for s in SIDES}
    window = max(5, int(round(0.12 * fps)) | 1)
    height = savgol_filter(root[:, 1], window, 3) / 100.0
    accel = np.gradient(np.gradient(height)) * fps**2
    impacts = []
    for side in SIDES:
        for start, end in ga.cycles(events[side]):
            impacts.append(float(accel[start : start + max(2, int(0.15 * (end - start)))].max()))
    elbows = np.concatenate([ga.elbow_flexion(walk, s) for s in SIDES])
    return {
        "speed": float(np.polyfit(time, root @ forward, 1)[0]) / 100.0,
        "cadence": 120.0 / float(np.mean(durations)) if durations.size else float("nan"),
        "stride": float(np.mean(strides)) if strides.size else float("nan"),
        "head_pitch": float(np.mean(ga.sagittal_tilt(walk, "HeadTop", "Head"))),
        "trunk_lean": float(np.mean(ga.sagittal_tilt(walk, "Neck", "Hips"))),
        "arm_swing_cm": _nanmean([_per_cycle_ptp(wrist[s], events[s]) for s in SIDES]),
        "arm_swing_deg": _nanmean([_per_cycle_ptp(ga.upper_arm_swing(walk, s), events[s]) for s in SIDES]),
        "elbow_flexion": float(elbows.mean()),
        "bounce": _nanmean([_per_cycle_ptp(root[:, 1], events[s]) for s in SIDES]),
        "impact": _nanmean(impacts),
    }


def own_phase_cycle(motion: "object", dof: str, samples: int = 51) -> np.ndarray:
    """Both legs' mean cycle of one anatomical leg angle, read in the walk's own gait phase.

    ``dof`` is a DOF name without its side (``"Leg.X"`` knee flexion, ``"Foot.X"`` ankle
    dorsiflexion); each frame of a :class:`~actorsh.motion.gait.Motion` goes to its leg's phase
    bin (0 = that leg's initial contact, the right leg half a cycle later) — as normative curves
    are normalised, not by kinematic events. Returns shape ``(samples,)`` over 0…100 % (the last
    sample is the first again).
    """
    from actorsh.motion import skeleton  # noqa: PLC0415  (the motion layer, only for its DOF names)

    angles = motion.dof_angles()  # type: ignore[attr-defined]
    bins_per_cycle = samples - 1
    cycles = []
    for side, offset in zip(SIDES, (0.0, 0.5)):
        bins = np.round(((motion.phase - offset) % 1.0) * bins_per_cycle).astype(int) % bins_per_cycle  # type: ignore[attr-defined]
        signal = angles[:, skeleton.DOF_NAMES.index(f"{side}{dof}")]
        cycle = np.array([signal[bins == k].mean() for k in range(bins_per_cycle)])
        cycles.append(np.append(cycle, cycle[0]))
    return np.mean(cycles, axis=0)
