"""How the shell's costs grow with the corpus: search space, model build and turn latency.

For the shipped corpus (450 walks) and protocol corpora of 5 000, 20 000 and 100 000 walks
(the features ``bench_model_protocol.py`` caches in ``.bench-cache/``; each walk gets a word
of its basic emotion, drawn with a fixed seed, since the cache keeps only the emotion), this
builds the weighted model (``method="auto"``), the :class:`actorsh.shell.search.SearchSpace` and a
:class:`actorsh.shell.session.Session` with the paper's policy, then times ``Session.handle`` — parse,
search, answer; what every REPL turn does before its walk is rendered — over the same
500-line mixed script as ``bench_shell.py``. Rendering and writing the walk cost the same at
every corpus size (≈ 5 ms, ``bench_walk.py``) and are left out.

Usage::

    python benchmarks/bench_model_protocol.py --sizes 5000 20000 100000   # once, for the cache
    python benchmarks/bench_shell_scale.py [--sizes 450 5000 20000 100000]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_shell import script_lines  # noqa: E402


def _space(n: int, cache: Path):  # type: ignore[no-untyped-def]
    """Model and search space of ``n`` walks, with the seconds each took to build."""
    from actorsh.model import build_model, default_model
    from actorsh.model.source import shipped_corpus, shipped_lexicon
    from actorsh.shell.search import SearchSpace

    if n == 450:
        started = time.perf_counter()
        model = default_model(True)
        built = time.perf_counter() - started
        started = time.perf_counter()
        space = SearchSpace.from_corpus(model, shipped_corpus())
        return space, built, time.perf_counter() - started, "shipped cache"
    data = np.load(cache / f"features-{n}.npz")
    features, basics = data["features"], [str(b) for b in data["labels"]]
    lexicon = shipped_lexicon()
    rng = np.random.default_rng(n)
    words_of = {b: [w.headword for w in lexicon.words_of(b)] for b in set(basics)}
    words = tuple(words_of[b][rng.integers(len(words_of[b]))] for b in basics)
    started = time.perf_counter()
    model = build_model(features, basics, [f"w{i}" for i in range(n)], weighted=True)
    built = time.perf_counter() - started
    started = time.perf_counter()
    space = SearchSpace(model, words, tuple(basics), tuple(1.0 for _ in basics))
    return space, built, time.perf_counter() - started, model.method


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[450, 5000, 20000, 100000])
    parser.add_argument("--cache", type=Path, default=Path(".bench-cache"))
    parser.add_argument("--lines", type=int, default=500)
    args = parser.parse_args()
    os.environ["ACTORSH_HOME"] = tempfile.mkdtemp(prefix="actorsh-bench-")
    from actorsh.model.source import shipped_lexicon
    from actorsh.nlu.user_lexicon import UserLexicon
    from actorsh.shell.search import make_policy
    from actorsh.shell.session import Session

    lines = script_lines(args.lines)
    print(f"machine: {os.cpu_count()} cores; Python {sys.version.split()[0]}; {len(lines)} lines, paper policy")
    print("| walks | model | model s | search space s | turn median ms | turn p95 ms | turn max ms |")
    print("|---|---|---|---|---|---|---|")
    for n in args.sizes:
        space, built, spaced, method = _space(n, args.cache)
        session = Session(space, make_policy("paper", space, seed=1), shipped_lexicon(), UserLexicon.load(strict=False))
        times = []
        for line in lines:
            started = time.perf_counter()
            session.handle(line)
            times.append((time.perf_counter() - started) * 1000.0)
        times.sort()
        p95 = times[int(0.95 * (len(times) - 1))]
        print(f"| {n} | {method} | {built:.1f} | {spaced:.3f} | {statistics.median(times):.2f} | {p95:.2f} | "
              f"{times[-1]:.2f} |", flush=True)


if __name__ == "__main__":
    main()
