"""Shell speed: per-turn latency over a 500-line script, and start-up time.

Run: ``.venv/bin/python benchmarks/bench_shell.py [--lines 500] [--runs 5] [--json]``

* **turn** — in-process, the same :class:`actorsh.shell.stage.Shell` the REPL uses: parse → search →
  walk regenerated → BVH written (atomic, fsynced) + ``latest.bvh`` + log record (fsynced);
  once for a realistic mixed script, once for feedback only (every line a walk not shown
  before, so no cached BVH text). Target: p95 < 20 ms.
* **start-up** — ``actorsh --script EMPTY --json`` until it exits; ``actorsh --script - --json``
  until its first JSON line for one word; the REPL in a pseudo-terminal until its first
  prompt. Target: < 1.5 s to the first prompt.

Everything runs with a temporary ``ACTORSH_HOME``; the model caches are the installed ones.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import select
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ACTORSH = Path(sys.executable).parent / "actorsh"

WORDS = ["うきうき", "とぼとぼ", "ずかずか", "おどおど", "嬉しそうに歩いて", "肩を落として", "もっと怒って",
         "少し怖そうに", "わくわく", "しょんぼり", "いらいら", "びくびく", "ルンルン", "がっかり"]
FEEDBACK = ["全然違う", "ちょっと違う", "惜しい", "全然違う、もっと怒って", "もっと", "戻して", "もう一回"]
OTHER = ["決定 4", "?", "asdf", "てくてく", "1", ""]


def script_lines(count: int, seed: int = 0) -> list[str]:
    """A realistic mix: a word, a few feedbacks, sometimes 決定 / help / noise."""
    rng = random.Random(seed)
    lines: list[str] = []
    while len(lines) < count:
        lines.append(rng.choice(WORDS))
        lines.extend(rng.choice(FEEDBACK) for _ in range(rng.randint(1, 5)))
        if rng.random() < 0.5:
            lines.append(rng.choice(OTHER))
    return lines[:count]


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def feedback_only(count: int) -> list[str]:
    """The worst case: every line presents a walk not shown before (no BVH text cached)."""
    return [("全然違う", "ちょっと違う", "惜しい")[i % 3] for i in range(count)]


def bench_turns(lines: int, script: list[str] | None = None) -> dict[str, float]:
    """Milliseconds per line through the in-process shell."""
    from actorsh.cli import build_parser
    from actorsh.shell.main import build_shell

    with tempfile.TemporaryDirectory() as tmp:
        os.environ["ACTORSH_HOME"] = str(Path(tmp) / "home")
        args = build_parser().parse_args(["--script", "-", "--seed", "1", "--out", str(Path(tmp) / "out")])
        shell = build_shell(args)
        shell.run_line("うきうき")  # the first parse builds indexes (≈ 0.1 s), like a start-up cost
        times = []
        for text in script if script is not None else script_lines(lines):
            started = time.perf_counter()
            shell.run_line(text)
            times.append((time.perf_counter() - started) * 1000.0)
        shell.close()
    return {"lines": lines, "p50_ms": statistics.median(times), "p95_ms": percentile(times, 0.95),
            "max_ms": max(times), "mean_ms": statistics.fmean(times)}


def _env(home: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("ACTORSH")}
    env.update(ACTORSH_HOME=home, TERM="xterm-256color", PROMPT_TOOLKIT_NO_CPR="1")
    return env


def bench_startup(runs: int) -> dict[str, float]:
    """Seconds: empty script to exit; one word to its JSON line; REPL to its first prompt."""
    empty, first_json, prompt = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        env = _env(str(Path(tmp) / "home"))
        script = Path(tmp) / "empty.txt"
        script.write_text("")
        for _ in range(runs):
            started = time.perf_counter()
            subprocess.run([str(ACTORSH), "--script", str(script), "--json", "--out", str(Path(tmp) / "o")],
                           env=env, check=True, capture_output=True)
            empty.append(time.perf_counter() - started)

            started = time.perf_counter()
            child = subprocess.Popen([str(ACTORSH), "--script", "-", "--json", "--out", str(Path(tmp) / "o")],
                                     env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
            assert child.stdin is not None and child.stdout is not None
            child.stdin.write("うきうき\n")
            child.stdin.flush()
            json.loads(child.stdout.readline())
            first_json.append(time.perf_counter() - started)
            child.stdin.close()
            child.wait()

            prompt.append(_pty_first_prompt(env, Path(tmp) / "o"))
    result = {"empty_script_s": statistics.median(empty), "first_json_s": statistics.median(first_json)}
    if all(p is not None for p in prompt):
        result["first_prompt_pty_s"] = statistics.median(p for p in prompt if p is not None)
    return result


def _pty_first_prompt(env: dict[str, str], out: Path) -> float | None:
    try:
        import fcntl
        import struct
        import termios
    except ImportError:
        return None
    master, slave = os.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
    started = time.perf_counter()
    child = subprocess.Popen([str(ACTORSH), "--out", str(out)], stdin=slave, stdout=slave, stderr=slave, env=env,
                             start_new_session=True)
    os.close(slave)
    seen, elapsed = b"", None
    deadline = started + 20
    while time.perf_counter() < deadline:
        ready, _, _ = select.select([master], [], [], 0.05)
        if ready:
            seen += os.read(master, 65536)
            if "指示>".encode() in seen:
                elapsed = time.perf_counter() - started
                break
    os.write(master, b"\x04")
    try:
        child.wait(timeout=10)
    except subprocess.TimeoutExpired:
        child.kill()
    os.close(master)
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lines", type=int, default=500)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    result = {"turn": bench_turns(args.lines), "turn_new_walks": bench_turns(args.lines, feedback_only(args.lines)),
              "startup": bench_startup(args.runs)}
    if args.json:
        print(json.dumps(result))
        return
    start = result["startup"]
    for key, title in (("turn", "mixed script"), ("turn_new_walks", "feedback only (a new walk every line)")):
        turn = result[key]
        print(f"turn, {title}, {turn['lines']} lines: p50 {turn['p50_ms']:.2f} ms, p95 {turn['p95_ms']:.2f} ms, "
              f"max {turn['max_ms']:.2f} ms (target p95 < 20 ms)")
    print(f"start-up (median of {args.runs}): empty script {start['empty_script_s']:.2f} s, "
          f"first JSON line {start['first_json_s']:.2f} s"
          + (f", first prompt in a pty {start['first_prompt_pty_s']:.2f} s" if "first_prompt_pty_s" in start else "")
          + " (target < 1.5 s)")


if __name__ == "__main__":
    main()
