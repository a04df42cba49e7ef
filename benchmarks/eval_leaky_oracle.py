"""The LEAKY ORACLE beside the paper's policy and ``steer``: what reading the people's own eyes is worth.

``oracle-steer`` (``benchmarks/oracles/leaky_steer.py``) is ``steer`` measuring walks with the
simulated people's own visible properties — the former ``proto`` policy's leak — which no
real system has. It is registered with the study only (never the shell) and labelled as an
oracle in every table. Same design and tables as ``actorsh eval``.

    .venv/bin/python benchmarks/eval_leaky_oracle.py                  # fresh + changed targets
    .venv/bin/python benchmarks/eval_leaky_oracle.py --users 6 --targets 3 --json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "oracles"))

from actorsh.evaluate.defaults import BASE_SEED, N_PEOPLE, N_TARGETS  # noqa: E402
from actorsh.evaluate.run import Design, run_study, shipped_inputs, systems_for  # noqa: E402
from actorsh.evaluate.summary import summarise  # noqa: E402
from actorsh.evaluate.tables import format_tables  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--users", type=int, default=N_PEOPLE)
    parser.add_argument("--targets", type=int, default=N_TARGETS)
    parser.add_argument("--seed", type=int, default=BASE_SEED)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    import leaky_steer  # type: ignore[import-not-found]

    leaky_steer.register()
    started = time.perf_counter()
    inputs = shipped_inputs()
    design = Design(n_people=args.users, n_targets=args.targets, base_seed=args.seed)
    result = run_study(inputs, systems_for(["steer", "oracle-steer"]), design)
    summary = summarise(result)
    seconds = round(time.perf_counter() - started, 1)
    if args.json:
        print(json.dumps({**summary, "seconds": seconds}, ensure_ascii=False))
    else:
        print("LEAKY ORACLE: oracle-steer reads the simulated people's own perception (never a policy of the shell)\n")
        sys.stdout.write(format_tables(summary, english=True))
        print(f"\n{design.searches * len(result.systems)} searches, {seconds} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
