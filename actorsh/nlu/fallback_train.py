"""Train the statistical fallback (:mod:`~actorsh.nlu.fallback`) on the development tables.

Run (a build step; writes ``data/nlu_fallback.npz`` atomically)::

    .venv/bin/python -m actorsh.nlu.fallback_train [--out PATH] [--threshold T] [TABLE.tsv ...]

The tables default to ``tests/nlu/directions_dev*.tsv`` (columns ``id kind text intent basic
feedback degree adjust note``, ``benchmarks/nlu_directions.py``). Each line's text is normalised
by the parser itself (the grammar alone, no fallback) so that the features are those the
fallback sees at run time; its label is :func:`label_of`. Same tables, same model: the build is
deterministic (``tests/nlu/test_fallback.py`` checks the shipped file against a fresh build).
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import re
import sys
from collections.abc import Sequence
from pathlib import Path

from actorsh.nlu.fallback import BASICS, MODEL_PATH, FallbackModel, line_features, save, train

REPO = Path(__file__).resolve().parents[2]
TABLES_DIR = REPO / "tests" / "nlu"
THRESHOLD = 0.95
"""The posterior the fallback needs to act, chosen by leave-one-table-out (docs/nlu.md, round 8)."""


def default_tables() -> list[Path]:
    """The development tables, in name order."""
    return sorted(TABLES_DIR.glob("directions_dev*.tsv"))


def read_table(path: Path) -> list[dict[str, str]]:
    """The rows of one table (``#`` ids are comments)."""
    with path.open(encoding="utf-8", newline="") as handle:
        reader = csv.DictReader(handle, delimiter="\t", quoting=csv.QUOTE_NONE)
        return [{k: (v or "").strip() for k, v in row.items() if k} for row in reader
                if row.get("id") and not row["id"].startswith("#")]


def label_of(row: dict[str, str]) -> str:
    """The fallback's class of one table row (:data:`~actorsh.nlu.fallback.LABELS`).

    ``emotion`` with a basic → ``emotion:X``; keeping the current feeling with a degree →
    ``degree:more|less``, with a verdict → ``feedback:LEVEL``; ``feedback`` (no feeling named) →
    ``feedback:LEVEL``; ``accept``, ``replay``, ``unknown``; ``undo`` one step; everything else
    (a gait change, a question, a command, a mixed or negated feeling, a feedback that names the
    feeling) → ``other``.
    """
    intent, basic, level, degree = row["intent"], row["basic"], row["feedback"], row["degree"]
    has_level = level in ("coarse", "medium", "fine", "refine")
    if intent == "emotion":
        if basic in BASICS:
            return f"emotion:{basic}"
        if basic == "-" and has_level:
            return f"feedback:{level}"
        if basic == "-" and degree in ("more", "less"):
            return f"degree:{degree}"
        return "other"
    if intent == "feedback":
        return f"feedback:{level}" if has_level and basic in ("", "-") else "other"
    if intent == "undo":
        count = re.search(r"\bcount=(\w+)", row["note"])
        return "undo" if count is None or count.group(1) == "1" else "other"
    if intent in ("accept", "replay", "unknown"):
        return intent
    return "other"


def normalized_line(text: str, lexicon: object) -> str:
    """The parser's normalised text of ``text`` (the grammar alone)."""
    from actorsh.nlu.instruction import parse_instruction

    return parse_instruction(text, lexicon, trace=False, fallback=False).normalized  # type: ignore[arg-type]


def examples(tables: Sequence[Path], lexicon: object | None = None) -> list[tuple[list[str], str]]:
    """``(features, label)`` of every row of ``tables``, in table and row order."""
    if lexicon is None:
        from actorsh.corpus.lexicon import load_lexicon

        lexicon = load_lexicon()
    return [(line_features(normalized_line(row["text"], lexicon)), label_of(row))
            for path in tables for row in read_table(path)]


def tables_digest(tables: Sequence[Path]) -> str:
    """SHA-256 over the tables' names and bytes, in the order given."""
    digest = hashlib.sha256()
    for path in tables:
        digest.update(path.name.encode("utf-8") + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def build(tables: Sequence[Path] | None = None, *, threshold: float = THRESHOLD,
          lexicon: object | None = None) -> FallbackModel:
    """The model trained on ``tables`` (default: every development table)."""
    chosen = list(tables) if tables is not None else default_tables()
    return train(examples(chosen, lexicon), threshold=threshold, tables=tables_digest(chosen))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Train the NLU's statistical fallback on the development tables.")
    parser.add_argument("tables", nargs="*", type=Path, help="tables (default: tests/nlu/directions_dev*.tsv)")
    parser.add_argument("--out", type=Path, default=MODEL_PATH)
    parser.add_argument("--threshold", type=float, default=THRESHOLD)
    args = parser.parse_args(argv)
    tables = args.tables or default_tables()
    model = build(tables, threshold=args.threshold)
    save(model, args.out)
    print(f"{args.out}: {len(model.labels)} classes, {len(model.vocab)} features, "
          f"threshold {model.threshold}, {args.out.stat().st_size} bytes, from {len(tables)} tables")
    return 0


if __name__ == "__main__":
    sys.exit(main())
