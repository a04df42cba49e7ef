"""``actorsh report LOG... [--json]``: the paper's Table 1 from session logs, Tables 1 and 2 from study logs."""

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
        "report", help=tr("セッションログから表 1、実験ログ(actorsh study)から表 1・表 2",
                          "Table 1 from session logs; Tables 1 and 2 from study logs (actorsh study)"))
    parser.add_argument("logs", nargs="+", metavar="LOG", help=tr(
        "session.jsonl / study.jsonl(フォルダなら中のそれら)", "session.jsonl or study.jsonl files (a folder: those in it)"))
    parser.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    parser.set_defaults(handler=run)


def _expand(paths: list[str]) -> list[Path]:
    from actorsh.evaluate.human import STUDY_LOG
    from actorsh.shell.log import LOG_FILE

    out: list[Path] = []
    for raw in paths:
        path = Path(raw)
        out.extend(sorted([*path.rglob(LOG_FILE), *path.rglob(STUDY_LOG)]) if path.is_dir() else [path])
    return out


def run(args: argparse.Namespace) -> int:
    """Print Table 1 for the logs given."""
    from actorsh.shell.report import format_table1, is_study_log, summarise, table1

    paths = _expand(args.logs)
    for path in paths:
        if not path.is_file():
            raise DataError(f"ログ {path} がありません", f"no log {path}")
    studies = [p for p in paths if is_study_log(p)]
    if studies:
        return _study(studies, args)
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


def _study(paths: list[Path], args: argparse.Namespace) -> int:
    """Tables 1 and 2 of the study logs."""
    from actorsh.shell.report import format_study_tables, study_searches, study_tables

    searches, counts = study_searches(paths, warn=lambda line: print(line, file=sys.stderr))
    table = study_tables(searches, counts)
    if args.json:
        print(json.dumps(table, ensure_ascii=False))
    else:
        sys.stdout.write(format_study_tables(table))
    return EXIT_OK
