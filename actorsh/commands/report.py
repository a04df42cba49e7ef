"""``actorsh report LOG... [--json]``: the paper's Table 1 from real session logs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from actorsh.errors import EXIT_OK, DataError
from actorsh.i18n import tr


def register(subparsers: Any) -> None:
    """Add the ``report`` sub-command."""
    parser = subparsers.add_parser(
        "report", help=tr("セッションログから表 1(時間・満足度・手数)", "Table 1 (time, satisfaction, turns) from session logs"))
    parser.add_argument("logs", nargs="+", metavar="LOG", help=tr(
        "session.jsonl(フォルダなら中の session.jsonl)", "session.jsonl files (a folder: its session.jsonl files)"))
    parser.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    parser.set_defaults(handler=run)


def _expand(paths: list[str]) -> list[Path]:
    from actorsh.shell.log import LOG_FILE

    out: list[Path] = []
    for raw in paths:
        path = Path(raw)
        out.extend(sorted(path.rglob(LOG_FILE)) if path.is_dir() else [path])
    return out


def run(args: argparse.Namespace) -> int:
    """Print Table 1 for the logs given."""
    from actorsh.shell.report import format_table1, summarise, table1

    paths = _expand(args.logs)
    summary = summarise(paths, warn=lambda line: print(line, file=sys.stderr))
    if not any(summary.sessions.values()):
        names = ", ".join(args.logs)
        raise DataError(
            f"{names} にセッションの記録がありません。actorsh のセッションフォルダ（既定はデータフォルダの sessions/）"
            "か、その中の session.jsonl を指定してください。",
            f"no session records in {names}; give actorsh session folders (default: the data folder's sessions/) "
            "or their session.jsonl files.",
        )
    table = table1(summary)
    if args.json:
        print(json.dumps(table, ensure_ascii=False))
    else:
        sys.stdout.write(format_table1(table))
    return EXIT_OK
