"""``actorsh validate FILE...``: strict BVH check of each file.

Prints one ``FILE:LINE: error|warning: message [code]`` line per issue (stdout) and a
summary. Exit code: 0 when no file has an error (warnings allowed), 1 when any has one,
3 when a file could not be read at all (the other files are still checked).
"""

from __future__ import annotations

import argparse
import sys

from actorsh.bvh import DEFAULT_ROTATION_ORDER, ROTATION_ORDERS, Issue, validate_bvh_file
from actorsh.errors import EXIT_CHECK_FAILED, EXIT_DATA, EXIT_OK, DataError
from actorsh.i18n import tr


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``validate`` sub-command."""
    parser = subparsers.add_parser(
        "validate",
        help=tr("BVH を厳密に検査（エラーがあれば終了コード 1）", "strict BVH check; exit 1 on any error"),
        description=tr("BVH ファイルを、actorsh が書く形式と読み込みツールが必要とする条件に照らして検査します。"
                       "問題ごとに「ファイル:行: 種類: 説明 [コード]」を 1 行出します。",
                       "Check BVH files against what actorsh writes and what importers need; one "
                       "'FILE:LINE: severity: message [code]' line per issue."),
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help=tr("検査する BVH ファイル", "BVH files to check"))
    parser.add_argument(
        "--rotation-order",
        choices=ROTATION_ORDERS,
        default=DEFAULT_ROTATION_ORDER,
        help=tr(f"求める回転の順序（既定 {DEFAULT_ROTATION_ORDER}。CMU の道具なら ZYX）",
                f"required rotation order (default {DEFAULT_ROTATION_ORDER}; ZYX for CMU tools)"),
    )
    parser.add_argument("--no-warnings", action="store_true", help=tr("エラーだけを表示", "print errors only"))
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Validate every file; see the module docstring for output and exit codes."""
    errors = warnings = unreadable = 0
    for path in args.files:
        try:
            issues = validate_bvh_file(path, rotation_order=args.rotation_order)
        except DataError as exc:
            unreadable += 1
            print(f"{path}: error: {exc.message}", file=sys.stderr)
            continue
        errors += _print_issues(path, issues, show_warnings=not args.no_warnings)
        warnings += sum(issue.severity == "warning" for issue in issues)
    _print_summary(len(args.files), errors, warnings, unreadable)
    if unreadable:
        return EXIT_DATA
    return EXIT_CHECK_FAILED if errors else EXIT_OK


def _print_issues(path: str, issues: list[Issue], *, show_warnings: bool) -> int:
    """Print a file's issues; return how many are errors."""
    for issue in issues:
        if issue.severity == "error" or show_warnings:
            print(issue.format(path))
    return sum(issue.severity == "error" for issue in issues)


def _print_summary(files: int, errors: int, warnings: int, unreadable: int) -> None:
    text = tr(
        f"{files} ファイル: エラー {errors} 件、警告 {warnings} 件" + (f"、読めないファイル {unreadable} 件" if unreadable else ""),
        f"{files} file{'s' if files != 1 else ''}: {errors} error{'s' if errors != 1 else ''}, "
        f"{warnings} warning{'s' if warnings != 1 else ''}" + (f", {unreadable} unreadable" if unreadable else ""),
    )
    print(text)
