"""Command-line entry point: global options, sub-command discovery and exit codes.

Each module in :mod:`actorsh.commands` adds one sub-command through
``register(subparsers)``; the parser it adds sets ``handler`` to a function
``(argparse.Namespace) -> int``. No traceback ever reaches a person: known errors print
their message, Ctrl-C exits 130.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from typing import NoReturn, Sequence

from actorsh import __version__, commands
from actorsh.errors import EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_USAGE, ActorshError
from actorsh.i18n import set_language, tr


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are bilingual and exit with code 2."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        text = tr(f"actorsh: オプションが正しくありません: {message}", f"actorsh: bad usage: {message}")
        self.exit(EXIT_USAGE, text + "\n")


def _pre_scan_language(argv: Sequence[str]) -> None:
    """Apply ``--lang`` before parsing so that parse errors use it too."""
    for index, arg in enumerate(argv):
        if arg == "--lang" and index + 1 < len(argv) and argv[index + 1] in ("ja", "en"):
            set_language(argv[index + 1])
        elif arg.startswith("--lang=") and arg.split("=", 1)[1] in ("ja", "en"):
            set_language(arg.split("=", 1)[1])


def build_parser() -> Parser:
    """The full parser: global options plus every discovered sub-command."""
    parser = Parser(prog="actorsh", description="actorsh — digital actor shell / デジタルアクタシェル")
    parser.add_argument("--version", action="version", version=f"actorsh {__version__}")
    parser.add_argument("--lang", choices=("ja", "en"), default=None, help="message language (default ja)")
    subparsers = parser.add_subparsers(dest="command", parser_class=Parser)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"actorsh.commands.{info.name}")
        module.register(subparsers)
    shell = _shell_module()
    if shell is not None:
        shell.add_shell_options(parser)
    return parser


def _shell_module():  # type: ignore[no-untyped-def]
    """The interactive shell's option hook, once the shell exists."""
    try:
        return importlib.import_module("actorsh.shell.main")
    except ModuleNotFoundError:
        return None


def main(argv: Sequence[str] | None = None) -> int:
    """Run actorsh with ``argv`` (default ``sys.argv[1:]``) and return the exit code."""
    args_list = list(sys.argv[1:] if argv is None else argv)
    _pre_scan_language(args_list)
    try:
        parser = build_parser()
        args = parser.parse_args(args_list)
        if args.lang:
            set_language(args.lang)
        handler = getattr(args, "handler", None)
        if handler is None:
            shell = _shell_module()
            if shell is None:
                parser.print_help(sys.stderr)
                return EXIT_USAGE
            return int(shell.run_shell(args))
        return int(handler(args))
    except ActorshError as exc:
        print(f"actorsh: {exc.message}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(tr("\n中断しました", "\ninterrupted"), file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        # The reader of our stdout went away (e.g. `| head`): not an error of ours.
        try:
            sys.stdout.close()
        except OSError:
            pass
        return 0
    except Exception as exc:  # noqa: BLE001 — a bug of ours: say so plainly, keep the details
        report = _write_crash_report()
        print(
            tr(
                f"actorsh: 内部エラーが起きました（{type(exc).__name__}: {exc}）。"
                f"詳細を {report} に保存しました。お手数ですが報告してください。",
                f"actorsh: internal error ({type(exc).__name__}: {exc}). "
                f"Details were saved to {report}; please report it.",
            ),
            file=sys.stderr,
        )
        return EXIT_INTERNAL


def _write_crash_report() -> str:
    """Save the current exception's traceback in the person's data folder; return where."""
    import datetime
    import traceback

    from actorsh.atomic import write_text_atomic
    from actorsh.paths import user_data_dir

    stamp = datetime.datetime.now().strftime("%Y%m%dT%H%M%S")
    target = user_data_dir() / "crash" / f"crash-{stamp}.txt"
    try:
        write_text_atomic(target, traceback.format_exc())
    except Exception:  # noqa: BLE001 — the report is a courtesy; never fail because of it
        return tr("（保存できませんでした）", "(could not be saved)")
    return str(target)
