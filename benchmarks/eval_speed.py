"""How long ``actorsh eval`` takes: the default study, and each policy's study.

Runs the command as a person would (a subprocess per run), and prints wall and CPU seconds
(``resource.getrusage`` of the children) and the machine's load average before each run — a
shared machine's other work shows as wall ≫ CPU / workers.

    .venv/bin/python benchmarks/eval_speed.py                     # default, steer, steer-corpus, belief, synth
    .venv/bin/python benchmarks/eval_speed.py --policies steer --repeat 2
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time


def run(argv: list[str]) -> dict[str, float]:
    """Wall and CPU seconds of one ``actorsh eval`` run (JSON output discarded)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    load = os.getloadavg()[0]
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "actorsh", "eval", "--json", *argv], capture_output=True, text=True,
                          check=True)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    body = json.loads(done.stdout)
    return {"wall": round(wall, 1), "cpu": round((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), 1),
            "load_before": round(load, 2), "searches": sum(c["I"]["searches"] for c in body["cells"].values())
            * len(body["settings"]["systems"])}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policies", default="steer,steer-corpus,belief,synth")
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args(argv)
    print(f"cores: {os.cpu_count()}\n\n| run | searches | wall (s) | CPU (s) | load before |\n|---|---|---|---|---|")
    runs = [("default (paper, I and II)", [])] + [(f"--policy {p}", ["--policy", p]) for p in args.policies.split(",") if p]
    for name, extra in runs:
        for _ in range(args.repeat):
            r = run(extra)
            print(f"| `actorsh eval {' '.join(extra)}` — {name} | {r['searches']:.0f} | {r['wall']} | {r['cpu']} | "
                  f"{r['load_before']} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
