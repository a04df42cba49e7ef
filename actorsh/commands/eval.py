"""``actorsh eval``: the paper's evaluation (Tables 1 and 2) with simulated users.

The policies it compares are the shell's (:mod:`actorsh.shell.policies`), so whatever wins
here is what a person gets with ``actorsh --policy NAME``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from actorsh.errors import EXIT_OK, UsageError
from actorsh.i18n import language, tr


def register(subparsers: Any) -> None:
    """Add the ``eval`` sub-command."""
    from actorsh.evaluate import run as study

    parser = subparsers.add_parser("eval", help=tr(
        "模擬ユーザによる評価実験(論文の表 1・表 2)", "simulated-user study (the paper's Tables 1 and 2)"))
    parser.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    parser.add_argument("--users", type=int, default=study.N_USERS, metavar="N",
                        help=tr(f"ユーザ数(既定 {study.N_USERS})", f"users (default {study.N_USERS})"))
    parser.add_argument("--targets", type=int, default=study.N_TARGETS, metavar="N",
                        help=tr(f"1 人あたりの目的動作数(既定 {study.N_TARGETS})",
                                f"target walks per user (default {study.N_TARGETS})"))
    parser.add_argument("--seeds", type=int, default=study.N_SEEDS, metavar="N", help=tr(
        f"繰り返し(信頼区間用、既定 {study.N_SEEDS})", f"replications for the intervals (default {study.N_SEEDS})"))
    parser.add_argument("--seed", type=int, default=study.BASE_SEED, metavar="N",
                        help=tr(f"乱数の種(既定 {study.BASE_SEED})", f"study seed (default {study.BASE_SEED})"))
    parser.add_argument("--policy", action="append", default=None, metavar="NAME", help=tr(
        "追加で評価する探索方針(繰り返し可、カンマ区切り可; paper は常に評価)",
        "extra search policy to evaluate (repeatable or comma-separated; paper always runs)"))
    parser.add_argument("--max-turns", type=int, default=None, metavar="N", help=tr(
        "打ち切りまでの提示数(既定 15)", "walks shown before a user settles (default 15)"))
    parser.set_defaults(handler=run)


def _policies(raw: list[str] | None) -> list[str]:
    from actorsh.evaluate.run import policy_names

    names = [n.strip() for item in (raw or []) for n in item.split(",") if n.strip()]
    known = policy_names()
    for name in names:
        if name not in known:
            raise UsageError(f"探索方針 {name!r} はありません({', '.join(known)})",
                             f"no search policy {name!r} (choose from {', '.join(known)})")
    return list(dict.fromkeys(names))


def run(args: argparse.Namespace) -> int:
    """Run the study and print Tables 1 and 2 (or JSON)."""
    from actorsh.evaluate import run as study
    from actorsh.evaluate.study import DEFAULT_MAX_TURNS
    from actorsh.evaluate.tables import PAPER, format_tables

    max_turns = DEFAULT_MAX_TURNS if args.max_turns is None else args.max_turns
    for name, value, low in (("--users", args.users, 1), ("--targets", args.targets, 1),
                             ("--seeds", args.seeds, 1), ("--max-turns", max_turns, 1)):
        if value < low:
            raise UsageError(f"{name} は {low} 以上です", f"{name} must be at least {low}")
    systems = study.systems_for(_policies(args.policy))
    started = time.perf_counter()
    inputs = study.shipped_inputs()
    result = study.run_study(inputs, systems, n_users=args.users, n_targets=args.targets, n_seeds=args.seeds,
                             base_seed=args.seed, max_turns=max_turns)
    tables = result.tables()
    elapsed = time.perf_counter() - started
    if args.json:
        body = {
            "systems": {s.name: {"weighted": s.weighted, "policy": s.policy, **tables[s.name]} for s in systems},
            "paper": PAPER,
            "settings": {"users": args.users, "targets": args.targets, "seeds": args.seeds, "seed": args.seed,
                         "max_turns": max_turns},
            "seconds": round(elapsed, 3),
        }
        print(json.dumps(body, ensure_ascii=False))
    else:
        sys.stdout.write(format_tables(tables, english=language() == "en"))
        print(tr(f"\n{args.users} 人 × {args.targets} 動作 × {args.seeds} 回、{elapsed:.1f} 秒",
                 f"\n{args.users} users × {args.targets} targets × {args.seeds} seeds, {elapsed:.1f} s"))
    return EXIT_OK
