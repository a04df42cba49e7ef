"""p50/p95/max time of ``parse_instruction`` on typical sentences (target: p95 ≤ 2 ms).

Run: ``python benchmarks/bench_parse.py [--rounds N]``. Each sentence is parsed once to
warm the caches (tagger, word index, ML-Ask index, the grammar's tables), then timed ``N``
times. The tokenizer's per-input cache is cleared before every timed call so that tokenizing
is measured too. Wall time and the thread's CPU time are both printed: on a machine shared with
other work the wall-time tail measures the neighbours as much as the parser.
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
DIRECTIONS = [  # issue 15: longer directions (not lines of the development table)
    "怒りより悲しみ寄りで", "上司に理不尽に叱られたあと", "いい感じ、もう少し", "二つ前のがよかった",
    "恐縮ですが、もう少し控えめにお願いできますか", "速さはそのままで歩幅だけ広く", "嬉しくなくもない感じで",
    "しょんぼりってどんな感じ？", "ちゃうちゃう、そやない", "嬉しいけど少し怖い",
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
    for text in DIRECTIONS:
        parse_instruction(text, lexicon)
    for name, texts in (("typical", SENTENCES), ("directions", DIRECTIONS)):
        for trace in (False, True):
            wall: list[float] = []
            cpu: list[float] = []
            for _ in range(args.rounds):
                for text in texts:
                    tokenize.cache_clear()
                    t0, c0 = time.perf_counter_ns(), time.thread_time_ns()
                    parse_instruction(text, lexicon, trace=trace)
                    cpu.append((time.thread_time_ns() - c0) / 1000)
                    wall.append((time.perf_counter_ns() - t0) / 1000)
            print(
                f"{name:10} trace={trace!s:5}  n={len(wall)}  wall p50={statistics.median(wall):7.1f} µs  "
                f"p95={percentile(wall, 0.95):7.1f} µs  max={max(wall):8.1f} µs  |  cpu p50={statistics.median(cpu):7.1f} µs "
                f"p95={percentile(cpu, 0.95):7.1f} µs"
            )
    print(f"first parse of {len(SENTENCES)} sentences incl. index build: {warm * 1000:.1f} ms")


if __name__ == "__main__":
    main()
