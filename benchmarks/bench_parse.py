"""p50/p95/max time of ``parse_instruction`` on typical sentences (target: p95 < 1 ms).

Run: ``python benchmarks/bench_parse.py [--rounds N]``. Each sentence is parsed once to
warm the caches (tagger, word index, ML-Ask index), then timed ``N`` times. The tokenizer's
per-input cache is cleared before every timed call so that tokenizing is measured too.
"""

from __future__ import annotations

import argparse
import statistics
import time

from actorsh.nlu.instruction import parse_instruction
from actorsh.nlu.tokenize import tokenize
from actorsh.corpus.lexicon import load_lexicon

SENTENCES = [
    "うきうき歩いて", "とぼとぼ", "全然違う", "ちょっと違う", "惜しい", "もっと怒って",
    "全然違う、もっと怒って", "もう少し元気に", "ちょっと嬉しい感じ", "嬉しくない",
    "うれしそうに歩いて", "肩を落とした感じで", "めっちゃ怖がって", "いいね", "さっきのに戻して",
    "もう一度見せて", "ヘルプ", "ｳｷｳｷ", "ukiuki", "てくてく歩いて", "びくびくしながら",
    "楽しくなさそう", "しょんぼり", "ノリノリで", "😊",
]


def percentile(values: list[float], q: float) -> float:
    """The ``q`` quantile (0–1) of ``values`` by nearest rank."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(q * len(ordered)) - 1))]


def main() -> None:
    """Print per-run numbers in microseconds."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=200)
    args = parser.parse_args()
    lexicon = load_lexicon()
    start = time.perf_counter()
    for text in SENTENCES:
        parse_instruction(text, lexicon)
    warm = time.perf_counter() - start
    for trace in (False, True):
        samples: list[float] = []
        for _ in range(args.rounds):
            for text in SENTENCES:
                tokenize.cache_clear()
                t0 = time.perf_counter_ns()
                parse_instruction(text, lexicon, trace=trace)
                samples.append((time.perf_counter_ns() - t0) / 1000)
        print(
            f"trace={trace!s:5}  n={len(samples)}  p50={statistics.median(samples):7.1f} µs  "
            f"p95={percentile(samples, 0.95):7.1f} µs  max={max(samples):8.1f} µs"
        )
    print(f"first parse of {len(SENTENCES)} sentences incl. index build: {warm * 1000:.1f} ms")


if __name__ == "__main__":
    main()
