"""Can the generator make each real walk? Its parameters fitted to every one of the 28 real walks.

Run: ``.venv/bin/python benchmarks/generator_reach.py [--library DIR] [--evaluations N]``
(about 2 minutes on one core).

Issue 16's coverage (``benchmarks/gait_realism.py --coverage-only``) asks whether the shipped
*corpus* holds a walk near each real one. This asks the question before it: whether the
*generator* can make one at all. For each real walk (the shared Bandai Namco sample imported
with ``actorsh corpus import``, retargeted onto our skeleton) a bounded least-squares fit over
the generator's parameters (:func:`scipy.optimize.least_squares`, finite differences, from the
defaults) minimises the same perceptual distance the coverage uses: the evaluation's visible
properties (:mod:`actorsh.evaluate.percept`), base saliences, units of the shipped corpus's
spread. ``regularity``, ``hesitation`` and ``path_wander`` are left at their defaults (they
change no property the distance reads, or only through noise).

A small "reach" with a large coverage distance means the generator can make the walk but the
corpus protocol (its subjects, words, intensities) does not produce one there. The fit reads
the real walk it is fitted to; it is a property of the generator, not an evaluation.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

sys.path.insert(0, str(Path(__file__).resolve().parent))

import gait_realism  # noqa: E402  (the benchmark beside this one: import and clip reading)

from actorsh.corpus.walks import load_corpus  # noqa: E402
from actorsh.evaluate.bank import MEASURE_CYCLES, MEASURE_FPS, measure_walks  # noqa: E402
from actorsh.evaluate.percept import PROPERTIES, property_scale, visible_properties  # noqa: E402
from actorsh.evaluate.users import SALIENCE  # noqa: E402
from actorsh.motion import gait  # noqa: E402
from actorsh.motion.params import DEFAULTS, PARAM_SPECS  # noqa: E402

UNFITTED = frozenset({"regularity", "hesitation", "path_wander"})
FITTED = tuple(spec for spec in PARAM_SPECS if spec.name not in UNFITTED)
_LOW = np.array([spec.low for spec in FITTED])
_SPAN = np.array([spec.high - spec.low for spec in FITTED])


def params_at(units: np.ndarray) -> dict[str, float]:
    """Fitted parameters from fractions of their ranges, shape ``(len(FITTED),)``."""
    values = _LOW + np.clip(units, 0.0, 1.0) * _SPAN
    return {spec.name: float(value) for spec, value in zip(FITTED, values)}


def fit_walk(target: np.ndarray, weights: np.ndarray, scale: np.ndarray, evaluations: int,
             ridge: float = 0.0) -> tuple[dict[str, float], np.ndarray]:
    """Parameters whose walk is nearest ``target``, and the weighted residuals ``(P,)``.

    Parameters
    ----------
    target
        ``(P,)`` visible properties of the real walk.
    weights, scale
        ``(P,)`` saliences (sum 1) and the spread of each property (the distance's units).
    evaluations
        Walks generated at most.
    ridge
        Weight of a pull toward the defaults (per squared fraction of a range): 0 fits the walk
        alone; above 0, parameters the properties do not see stay put (``fit_habits.py``).
    """
    start = (np.array([DEFAULTS[spec.name] for spec in FITTED]) - _LOW) / _SPAN

    def residuals(units: np.ndarray) -> np.ndarray:
        shown = visible_properties(gait.generate(params_at(units), cycles=MEASURE_CYCLES, fps=MEASURE_FPS))
        fit = np.sqrt(weights) * (shown - target) / scale
        return np.concatenate([fit, np.sqrt(ridge) * (units - start)]) if ridge > 0 else fit

    result = least_squares(residuals, start, bounds=(0.0, 1.0), diff_step=0.02, max_nfev=evaluations)
    return params_at(result.x), result.fun[: len(weights)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--library", type=Path, help="an imported copy of the real walks (default: import now)")
    parser.add_argument("--evaluations", type=int, default=60, help="walks generated per fit (default 60)")
    args = parser.parse_args()
    corpus_props, _ = measure_walks(load_corpus().walks)
    scale = property_scale(corpus_props)
    weights = np.array([SALIENCE[name] for name in PROPERTIES])
    weights = weights / weights.sum()
    with tempfile.TemporaryDirectory() as tmp:
        library = args.library or gait_realism.import_real(Path(tmp) / "real")
        clips = gait_realism.real_properties(library)
    print("### Generator reach: parameters fitted to each real walk (perceptual units)\n")
    print("| real walk | nearest corpus walk | fitted walk | largest differences left (z) | parameters at a bound |")
    print("|---|---|---|---|---|")
    reach, nearest = [], []
    for clip_id, _label, target in clips:
        params, residual = fit_walk(target, weights, scale, args.evaluations)
        corpus_distance = float(np.sqrt((weights * ((corpus_props - target) / scale) ** 2).sum(axis=1)).min())
        distance = float(np.sqrt(np.sum(residual ** 2)))
        z = residual / np.sqrt(weights)
        worst = np.argsort(-residual ** 2)[:2]
        bounded = [spec.name for spec in FITTED
                   if min(params[spec.name] - spec.low, spec.high - params[spec.name]) < 1e-6 * (spec.high - spec.low)]
        reach.append(distance)
        nearest.append(corpus_distance)
        print(f"| {clip_id} | {corpus_distance:.2f} | {distance:.2f} | "
              f"{', '.join(f'{PROPERTIES[k]} {z[k]:+.1f}' for k in worst)} | {', '.join(bounded) or '–'} |", flush=True)
    print(f"\nmedian: nearest corpus walk {np.median(nearest):.2f}, fitted walk {np.median(reach):.2f}; "
          f"fitted ≤ 0.5: {sum(d <= 0.5 for d in reach)} of {len(reach)}")


if __name__ == "__main__":
    main()
