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
from typing import Any, NoReturn, Sequence

from actorsh import __version__, cli_text, commands
from actorsh.errors import EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_USAGE, ActorshError, UsageError
from actorsh.i18n import LANGUAGES, set_language, tr

cli_text.install()  # argparse's own messages (usage errors, help headings) in the current language


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are bilingual and exit with code 2."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", cli_text.HelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        text = tr(f"{self.prog}: オプションが正しくありません: {message}\n詳しくは {self.prog} --help",
                  f"{self.prog}: bad usage: {message}\nsee {self.prog} --help")
        self.exit(EXIT_USAGE, text + "\n")


def take_language(argv: Sequence[str]) -> tuple[list[str], str | None]:
    """``argv`` without its ``--lang X`` / ``--lang=X`` (anywhere before ``--``), and the last X.

    ``--lang`` is a global option that may follow the sub-command (``actorsh lookup --lang en
    こわごわ``); it is taken out before parsing, so that parse errors and ``--help`` use it too.

    Raises
    ------
    UsageError
        For a language other than ``ja`` / ``en`` or a ``--lang`` without a value.
    """
    rest: list[str] = []
    chosen: str | None = None
    items = iter(enumerate(argv))
    for index, arg in items:
        if arg == "--":
            rest.extend(argv[index:])
            break
        if arg == "--lang" or arg.startswith("--lang="):
            value = arg.partition("=")[2] if "=" in arg else next(items, (None, None))[1]
            if value not in LANGUAGES:
                raise UsageError(f"--lang は {' か '.join(LANGUAGES)} です（{value!r}）",
                                 f"--lang must be {' or '.join(LANGUAGES)}, not {value!r}")
            chosen = value
            continue
        rest.append(arg)
    return rest, chosen


def build_parser() -> Parser:
    """The full parser: global options plus every discovered sub-command."""
    parser = Parser(prog="actorsh", description=tr(
        "actorsh — デジタルアクタシェル。サブコマンドなしで起動すると対話シェルになります。",
        "actorsh — a digital-actor shell. Without a sub-command it starts the interactive shell."))
    parser.add_argument("--version", action="version", version=f"actorsh {__version__}",
                        help=tr("バージョンを表示して終わる", "show the version and exit"))
    parser.add_argument("--lang", choices=LANGUAGES, default=None, help=tr(
        "メッセージの言語（既定 ja、ACTORSH_LANG でも可。コマンド行のどこに書いてもよい）",
        "message language (default ja, or ACTORSH_LANG; allowed anywhere on the command line)"))
    subparsers = parser.add_subparsers(dest="command", parser_class=Parser, metavar="COMMAND",
                                       title=tr("サブコマンド", "sub-commands"))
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
    try:
        args_list, lang = take_language(args_list)
        if lang:
            set_language(lang)
        parser = build_parser()
        args = parser.parse_args(args_list)
        handler = getattr(args, "handler", None)
        if handler is None:
            shell = _shell_module()
            if shell is None:
                parser.print_help(sys.stderr)
                return EXIT_USAGE
            return int(shell.run_shell(args))
        _refuse_shell_options(args)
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


def _refuse_shell_options(args: argparse.Namespace) -> None:
    """A shell option given with a sub-command would be ignored: say so instead."""
    shell = _shell_module()
    given = shell.shell_options_given(args) if shell is not None else []
    if given:
        names = ", ".join(given)
        raise UsageError(
            f"{names} は対話シェル（サブコマンドなし）のオプションなので、{args.command} では使えません。"
            f"{args.command} のオプションは actorsh {args.command} --help で確かめてください。",
            f"{names}: shell option(s) (no sub-command); {args.command} does not use them. "
            f"See actorsh {args.command} --help for its options.",
        )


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
