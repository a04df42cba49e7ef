"""Check that two source trees generate the same walks (for speed-ups of the generator).

Run once per tree, then compare::

    PYTHONPATH=/tmp/mainA .venv/bin/python benchmarks/same_walks.py dump /tmp/walks_main.npz
    .venv/bin/python benchmarks/same_walks.py dump /tmp/walks_branch.npz
    .venv/bin/python benchmarks/same_walks.py compare /tmp/walks_main.npz /tmp/walks_branch.npz

``dump`` generates, for ``--count`` random parameter vectors
(``params.random_params(np.random.default_rng(0))``, seed = index), the walk at 4 s / 60 fps,
2 cycles / 30 fps and 2 cycles / 100 fps, plus the default walk, and saves every channel, the
root path, the phase, the stance flags and the cycle starts. ``compare`` prints the largest
absolute difference per quantity (0 everywhere: bit-identical) and exits 1 if any exceeds
``--tolerance`` (degrees / cm) or a frame count differs.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from actorsh.motion import gait, params

SETTINGS = (("4s60", {"seconds": 4.0, "fps": 60.0}), ("2c30", {"cycles": 2, "fps": 30.0}),
            ("2c100", {"cycles": 2, "fps": 100.0}))
QUANTITIES = ("euler", "root_positions", "phase", "stance", "cycle_starts")


def dump(path: str, count: int) -> None:
    """Generate every walk of the check and save its arrays to ``path`` (``.npz``)."""
    rng = np.random.default_rng(0)
    vectors = [params.random_params(rng) for _ in range(count)]
    arrays: dict[str, np.ndarray] = {}
    for name, length in SETTINGS:
        for index, values in enumerate(vectors):
            motion = gait.generate(values, seed=index, **length)
            for quantity in QUANTITIES:
                arrays[f"{name}/{index}/{quantity}"] = np.asarray(getattr(motion, quantity), dtype=float)
    default = gait.generate(seconds=4.0, fps=60.0)
    for quantity in QUANTITIES:
        arrays[f"default/0/{quantity}"] = np.asarray(getattr(default, quantity), dtype=float)
    np.savez_compressed(path, **arrays)
    print(f"{path}: {len(arrays) // len(QUANTITIES)} walks ({gait.__file__})")


def compare(first: str, second: str, tolerance: float) -> int:
    """Largest absolute difference per quantity between two dumps; 1 if any walk differs."""
    a, b = np.load(first), np.load(second)
    if sorted(a.files) != sorted(b.files):
        print("the dumps hold different walks")
        return 1
    worst = {quantity: 0.0 for quantity in QUANTITIES}
    shape_mismatches = 0
    for key in a.files:
        quantity = key.rsplit("/", 1)[1]
        if a[key].shape != b[key].shape:
            shape_mismatches += 1
            continue
        if a[key].size:
            worst[quantity] = max(worst[quantity], float(np.max(np.abs(a[key] - b[key]))))
    walks = len(a.files) // len(QUANTITIES)
    print(f"{walks} walks compared; frame-count mismatches: {shape_mismatches}")
    for quantity, value in worst.items():
        print(f"max |difference| of {quantity}: {value:.3g}")
    return 1 if shape_mismatches or max(worst.values()) > tolerance else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    actions = parser.add_subparsers(dest="action", required=True)
    dumping = actions.add_parser("dump")
    dumping.add_argument("path")
    dumping.add_argument("--count", type=int, default=300)
    comparing = actions.add_parser("compare")
    comparing.add_argument("first")
    comparing.add_argument("second")
    comparing.add_argument("--tolerance", type=float, default=1e-6)
    args = parser.parse_args()
    if args.action == "dump":
        dump(args.path, args.count)
        sys.exit(0)
    sys.exit(compare(args.first, args.second, args.tolerance))


if __name__ == "__main__":
    main()
