"""Fit the virtual subjects' habitual styles to real walks; write ``actorsh/corpus/habits.py``.

Run: ``.venv/bin/python benchmarks/fit_habits.py [--library DIR] [--write]`` (about 1 minute).

A person's habitual gait — how fast, how long a step, how they hold trunk, head, shoulders and
arms — colours every walk they dial (:mod:`actorsh.corpus.subjects`). How much people differ,
and in which directions together, is taken from real walks: the shared Bandai Namco sample
(7 acted styles × 4 takes), of which only the takes ``*_001`` and ``*_002`` are used here, so
that ``*_003``/``*_004`` stay out of the fit (they are the same actors and styles: held out
from the fit, not independent of it).

For each of those 14 walks, the generator's parameters are fitted to its visible properties
(:mod:`actorsh.evaluate.percept`, each in units of its spread over these 14 walks; bounded
least squares as in ``generator_reach.py``) with a
small ridge toward the generator's defaults (:data:`RIDGE`), so that parameters the properties
do not see stay put instead of wandering along the fit's null space — a wandering parameter
would add variation that no person's eye sees but the emotion model's features do. The
habit population is then the fits' mean (:data:`~actorsh.corpus.habits.HABIT_CENTRE`) and
their principal axes with standard deviations (:data:`~actorsh.corpus.habits.HABIT_AXES`), in
fractions of each parameter's range. Parameters the fit leaves alone (``path_wander``,
``regularity``, ``hesitation``) keep hand-set values.

Without ``--write`` the module is printed; with it, ``actorsh/corpus/habits.py`` is rewritten
(then ``actorsh corpus build`` and ``actorsh model build``).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import gait_realism  # noqa: E402
from generator_reach import FITTED, fit_walk  # noqa: E402

from actorsh.atomic import write_text_atomic  # noqa: E402
from actorsh.evaluate.percept import PROPERTIES, property_scale  # noqa: E402
from actorsh.evaluate.users import SALIENCE  # noqa: E402
from actorsh.motion.params import DEFAULTS  # noqa: E402

MODULE = Path(__file__).resolve().parents[1] / "actorsh" / "corpus" / "habits.py"
FIT_TAKES = ("_001", "_002")
EVALUATIONS = 60
"""Walks generated per fit, at most."""
RIDGE = 0.1
"""Weight of the pull toward the defaults (per squared fraction of a range), against the
squared perceptual distance."""
MIN_AXIS_SD = 0.01
"""Principal axes with a smaller standard deviation (fraction of a range) are dropped."""
HAND_SET = {"path_wander": (1.0, 1.875)}
"""Habit parameters the fit does not reach: (centre, standard deviation) in their own unit."""
RESIDUAL = 0.3
"""The part of each habit that follows no axis: this fraction of the old hand-set spreads."""
OLD_SPREAD = {
    "speed": 0.09, "walk_ratio": 0.055, "step_width": 1.875, "arm_swing": 0.26, "forearm_swing": 0.19,
    "elbow_flexion": 6, "arm_out": 2.5, "trunk_lean": 3.75, "head_pitch": 5.25, "shoulder_raise": 5,
    "shoulder_forward": 3, "knee_crouch": 3, "foot_lift": 0.19, "vertical_bounce": 0.375,
    "lateral_sway": 0.34, "pelvis_rotation": 0.19, "path_wander": 1.875, "glance": 2,
}
"""The hand-set spreads of the habits before they were fitted (issue 16), parameter units."""


def fit_take(target: np.ndarray, weights: np.ndarray, scale: np.ndarray) -> tuple[dict[str, float], float]:
    """Parameters of one real walk (ridge toward the defaults) and the perceptual distance left."""
    params, residual = fit_walk(target, weights, scale, EVALUATIONS, ridge=RIDGE)
    return params, float(np.sqrt(np.sum(residual ** 2)))


def population(fits: list[dict[str, float]]) -> tuple[dict[str, float], list[tuple[float, dict[str, float]]]]:
    """Centre (parameter units) and principal axes (sd, unit direction; fractions of ranges)."""
    names = list(OLD_SPREAD)
    spans = {spec.name: spec.high - spec.low for spec in FITTED}
    fitted = [name for name in names if name in spans]
    offsets = np.array([[(fit[name] - DEFAULTS[name]) / spans[name] for name in fitted] for fit in fits])
    mean = offsets.mean(axis=0)
    _, singular, directions = np.linalg.svd(offsets - mean, full_matrices=False)
    sds = singular / np.sqrt(len(fits) - 1)
    centre = {name: float(m * spans[name]) for name, m in zip(fitted, mean)}
    centre.update({name: value for name, (value, _) in HAND_SET.items()})
    axes = []
    for sd, direction in zip(sds, directions):
        if sd < MIN_AXIS_SD:
            continue
        sign = 1.0 if direction[np.argmax(np.abs(direction))] > 0 else -1.0
        axes.append((float(sd), {name: float(sign * v) for name, v in zip(fitted, direction)}))
    return centre, axes


def module_text(centre: dict[str, float], axes: list[tuple[float, dict[str, float]]],
                distances: list[float]) -> str:
    """The source of ``actorsh/corpus/habits.py``."""
    residual = {name: round(RESIDUAL * spread, 4) for name, spread in OLD_SPREAD.items()}
    residual.update({name: sd for name, (_, sd) in HAND_SET.items()})
    lines = [
        '"""How people\'s habitual walks differ: the virtual subjects\' style population.',
        "",
        "Generated by ``benchmarks/fit_habits.py --write`` — do not edit by hand. Fitted to the",
        f"Bandai Namco takes ``*{FIT_TAKES[0]}``/``*{FIT_TAKES[1]}`` (7 styles; the generator's parameters fitted to each",
        f"walk's visible properties, ridge {RIDGE} toward the defaults; distances left, in units",
        f"of the 14 walks' spread: median {np.median(distances):.2f}, max {np.max(distances):.2f}). A subject's habit is",
        ":data:`HABIT_CENTRE` + Σ_k z_k · sd_k · axis_k + a residual of sd :data:`HABIT_RESIDUAL` per",
        "parameter, z_k standard normal (:func:`actorsh.corpus.subjects.draw_habit`).",
        '"""',
        "",
        "from __future__ import annotations",
        "",
        "HABIT_CENTRE: dict[str, float] = {",
    ]
    lines += [f'    "{name}": {value:.4f},' for name, value in centre.items()]
    lines += [
        "}",
        '"""Mean habit: offsets from the generator\'s defaults, in each parameter\'s own unit."""',
        "HABIT_AXES: tuple[tuple[float, dict[str, float]], ...] = (",
    ]
    for sd, direction in axes:
        body = ", ".join(f'"{name}": {value:.4f}' for name, value in direction.items())
        lines.append(f"    ({sd:.4f}, {{{body}}}),")
    lines += [
        ")",
        '"""Principal axes of the habits: (standard deviation, unit direction), both in fractions of',
        'each parameter\'s range."""',
        "HABIT_RESIDUAL: dict[str, float] = {",
    ]
    lines += [f'    "{name}": {value},' for name, value in residual.items()]
    lines += [
        "}",
        '"""Standard deviation of the part of a habit along no axis, in each parameter\'s own unit."""',
        "",
    ]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--library", type=Path, help="an imported copy of the real walks (default: import now)")
    parser.add_argument("--write", action="store_true", help="rewrite actorsh/corpus/habits.py")
    args = parser.parse_args()
    weights = np.array([SALIENCE[name] for name in PROPERTIES])
    weights = weights / weights.sum()
    with tempfile.TemporaryDirectory() as tmp:
        library = args.library or gait_realism.import_real(Path(tmp) / "real")
        targets = [values for clip_id, _style, values in gait_realism.real_properties(library)
                   if clip_id.endswith(FIT_TAKES)]
    # Units: the spread of the fitted walks themselves — not the corpus's, which this fit changes.
    scale = property_scale(np.array(targets))
    fits, distances = zip(*(fit_take(target, weights, scale) for target in targets))
    centre, axes = population(list(fits))
    text = module_text(centre, axes, list(distances))
    if args.write:
        write_text_atomic(MODULE, text)
        print(f"wrote {MODULE} ({len(fits)} walks, {len(axes)} axes)", file=sys.stderr)
    else:
        print(text)


if __name__ == "__main__":
    main()
