"""How many lines of the blind phrasing table the parser understands as meant.

Every line of ``actorsh/evaluate/user_phrasings.tsv`` goes through the real parser
(:func:`actorsh.nlu.instruction.parse_instruction`) once, with no learned words:

* ``coarse`` ``medium`` ``fine`` ``refine``: intent ``feedback`` with that kind;
* ``accept``: intent ``accept``; ``more`` / ``less``: an intensity above / below 1;
* emotion templates: each filled with ``--words`` lexicon words (their attributive form,
  as simulated people type them) — intent ``emotion`` with the word's basic emotion;
* word-less situations and idioms: intent ``emotion`` with the line's basic emotion.

The parser never saw this table (it was written blind, for the study). Re-run after any
change of the parser (issue 15).

    .venv/bin/python benchmarks/eval_phrasings.py [--words 3] [--json] [--misread]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from actorsh.evaluate.phrasings import attributive, load_phrasings
from actorsh.model.source import shipped_lexicon
from actorsh.nlu.instruction import parse_instruction


def understood(kind: str, ins: object, basic: str | None = None) -> bool:
    """Whether an :class:`~actorsh.nlu.instruction.Instruction` is what a line of ``kind`` meant."""
    intent, feedback, intensity = ins.intent, ins.feedback, ins.intensity  # type: ignore[attr-defined]
    if kind in ("coarse", "medium", "fine", "refine"):
        return intent == "feedback" and feedback == kind
    if kind == "accept":
        return intent == "accept"
    if kind == "more":
        return intensity > 1.0
    if kind == "less":
        return intensity < 1.0
    return intent == "emotion" and ins.basic == basic  # type: ignore[attr-defined]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--words", type=int, default=3, help="words per emotion template")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--misread", action="store_true", help="list the lines not understood")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    lexicon, table = shipped_lexicon(), load_phrasings()
    rng = np.random.default_rng(args.seed)
    rows: dict[str, list[tuple[str, bool, str]]] = {}
    for kind, lines in table.lines.items():
        for line in lines:
            ins = parse_instruction(line, lexicon, None, trace=False)
            rows.setdefault(kind, []).append((line, understood(kind, ins), ins.intent))
    words = lexicon.words
    for template in table.templates:
        for index in rng.choice(len(words), size=args.words, replace=False):
            word = words[int(index)]
            line = template.replace("{word}", attributive(word.headword, word.kind))
            ins = parse_instruction(line, lexicon, None, trace=False)
            rows.setdefault("emotion template", []).append((line, understood("emotion", ins, word.basic), ins.intent))
    for basic, lines in table.situations.items():
        for line in lines:
            ins = parse_instruction(line, lexicon, None, trace=False)
            rows.setdefault("situation", []).append((line, understood("emotion", ins, basic), f"{ins.intent}:{ins.basic}"))
    summary = {kind: {"lines": len(r), "understood": sum(ok for _, ok, _ in r),
                      "percent": round(100.0 * sum(ok for _, ok, _ in r) / len(r), 1)} for kind, r in rows.items()}
    total = sum(v["lines"] for v in summary.values())
    ok = sum(v["understood"] for v in summary.values())
    seconds = round(time.perf_counter() - started, 2)
    if args.json:
        print(json.dumps({"kinds": summary, "lines": total, "understood": ok, "seconds": seconds}, ensure_ascii=False))
        return 0
    print("| kind | lines | understood as meant |\n|---|---|---|")
    for kind, v in summary.items():
        print(f"| {kind} | {v['lines']} | {v['understood']} ({v['percent']:.1f} %) |")
    print(f"| all | {total} | {ok} ({100.0 * ok / total:.1f} %) |\n\n{seconds} s")
    if args.misread:
        for kind, r in rows.items():
            for line, good, got in r:
                if not good:
                    print(f"{kind}\t{line}\t→ {got}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
