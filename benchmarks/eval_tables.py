"""The tables of a saved ``actorsh eval --json`` run, as Markdown (for docs/evaluation.md).

    actorsh eval --json ... > run.json
    .venv/bin/python benchmarks/eval_tables.py run.json [--english]
"""

from __future__ import annotations

import argparse
import json
import sys

from actorsh.evaluate.tables import format_tables


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="a file written by actorsh eval --json")
    parser.add_argument("--english", action="store_true")
    args = parser.parse_args(argv)
    with open(args.run, encoding="utf-8") as handle:
        body = json.load(handle)
    sys.stdout.write(format_tables(body, english=args.english))
    settings = body.get("settings", {})
    print(f"\nsettings: {json.dumps(settings, ensure_ascii=False)}; {body.get('seconds')} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
