"""``actorsh study``: the paper's §4 with a real person (``docs/evaluation.md`` §8).

Systems I and II counterbalanced by participant number; per system ``--targets`` walks, each
imagined from a situation (the paper's prompt) or shown as a clip of real motion capture
(``--target-library``, the options of ``actorsh corpus import``); the search in the real
shell, the satisfaction score, then the comparison test with the two walks side by side
(the web view's study page, keys 1/2, or ``--viewer``). Everything goes into ``study.jsonl``,
which ``actorsh report`` turns into Tables 1 and 2.
"""

from __future__ import annotations

import argparse
import sys
from datetime import datetime
from pathlib import Path
from typing import Any

from actorsh.errors import EXIT_OK, UsageError
from actorsh.i18n import tr


def register(subparsers: Any) -> None:
    """Add the ``study`` sub-command."""
    from actorsh.evaluate.defaults import BASE_SEED

    parser = subparsers.add_parser("study", help=tr(
        "実験参加者による評価(論文 §4: システム I・II、満足度、比較実験)",
        "the paper's study with a real person (systems I and II, satisfaction, comparisons)"))
    parser.add_argument("--participant", type=int, required=True, metavar="N", help=tr(
        "参加者番号(奇数は I から、偶数は II から)", "participant number (odd: system I first, even: II first)"))
    parser.add_argument("--targets", type=int, default=8, metavar="N",
                        help=tr("システムごとの目的動作数(既定 8)", "targets per system (default 8)"))
    parser.add_argument("--comparisons", type=int, default=44, metavar="N",
                        help=tr("探索ごとの比較数(既定 44)", "comparisons per search (default 44)"))
    parser.add_argument("--policy", dest="study_policy", default="paper", metavar="NAME",
                        help=tr("探索方針(既定 paper)", "search policy (default paper)"))
    parser.add_argument("--target-library", dest="study_library", metavar="DIR", help=tr(
        "目的動作を見せる BVH ライブラリ(なければ状況から想像)", "BVH library whose clips are shown as targets (default: imagine from situations)"))
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--labels", dest="study_labels", metavar="CSV", help=tr("ラベル CSV", "label CSV"))
    source.add_argument("--label-pattern", dest="study_pattern", metavar="REGEX", help=tr(
        "ファイル名からラベルを取る正規表現", "regular expression for labels from file names"))
    parser.add_argument("--basic-map", dest="study_basic_map", metavar="LABEL=BASIC,...", action="append",
                        help=tr("ラベルを基本感情に対応させる", "map labels onto basic emotions"))
    parser.add_argument("--web", dest="study_web", nargs="?", const="", default=None, metavar="HOST:PORT",
                        help=tr("ブラウザの実験ページ /study で表示", "show everything on the web view's study page (/study)"))
    parser.add_argument("--viewer", dest="study_viewer", metavar="CMD", help=tr("歩行ごとに実行するビューア",
                                                                             "viewer command run per walk"))
    parser.add_argument("--out", dest="study_out", metavar="DIR",
                        help=tr("記録の出力先(既定: データフォルダ/studies/…)", "output folder (default: data dir/studies/…)"))
    parser.add_argument("--seed", dest="study_seed", type=int, default=BASE_SEED, metavar="N",
                        help=tr(f"計画の種(既定 {BASE_SEED})", f"plan seed (default {BASE_SEED})"))
    parser.add_argument("--script", dest="study_script", metavar="FILE", help=tr(
        "参加者の入力を 1 行ずつファイルから(試験用)", "read the person's lines from a file (for tests)"))
    parser.set_defaults(handler=run)


def _check(args: argparse.Namespace) -> None:
    from actorsh.shell.search import POLICIES

    if args.participant < 1:
        raise UsageError("--participant は 1 以上です", "--participant must be at least 1")
    for name, value in (("--targets", args.targets), ("--comparisons", args.comparisons)):
        if value < 1:
            raise UsageError(f"{name} は 1 以上です", f"{name} must be at least 1")
    if args.study_policy not in POLICIES:
        raise UsageError(f"探索方針 {args.study_policy!r} はありません({', '.join(sorted(POLICIES))})",
                         f"no search policy {args.study_policy!r} (choose from {', '.join(sorted(POLICIES))})")
    if args.study_web is None and args.study_viewer is None and args.study_script is None:
        raise UsageError("歩行を見せる先が必要です: --web か --viewer を指定してください",
                         "the person must see the walks: give --web or --viewer")


def _library(args: argparse.Namespace) -> Any:
    if not args.study_library:
        return None
    from actorsh.evaluate.mocap import MocapSource, open_library
    from actorsh.library.labels import parse_basic_map

    folder = Path(args.study_library)
    if not folder.is_dir():
        raise UsageError(f"{folder} はフォルダではありません", f"{folder} is not a folder")
    source = MocapSource(folder, args.study_pattern, Path(args.study_labels) if args.study_labels else None,
                         parse_basic_map(args.study_basic_map))
    return open_library(source, lambda line: print(line, file=sys.stderr))


def _script_lines(name: str) -> list[str]:
    from actorsh.errors import DataError

    try:
        return Path(name).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"{name} を読めません（UTF-8 のテキストが必要です）: {exc}",
                        f"cannot read {name} (UTF-8 text needed): {exc}") from exc


def _shell_args(args: argparse.Namespace, system: str, folder: Path) -> argparse.Namespace:
    """The options of the shell one system runs, parsed by the shell's own parser (its defaults)."""
    from actorsh.cli import build_parser

    seed = args.study_seed * 10 + (1 if system == "I" else 2)
    argv = ["--script", "study", "--policy", args.study_policy, "--seed", str(seed), "--out", str(folder)]
    if system == "I":
        argv.append("--unweighted")
    return build_parser().parse_args(argv)


def run(args: argparse.Namespace) -> int:
    """Run one person's session."""
    from actorsh.atomic import write_text_atomic  # noqa: F401 — fail early if the package is broken
    from actorsh.evaluate.human import STUDY_LOG, StudyLog, order, plan
    from actorsh.evaluate.human_session import LineSource, SessionConfig, SharedSinks, Views, run_comparisons, run_search
    from actorsh.model.source import shipped_lexicon
    from actorsh.paths import user_data_dir
    from actorsh.shell.main import build_shell
    from actorsh.sinks import build_sinks

    _check(args)
    if args.study_script:
        _script_lines(args.study_script)  # a missing script is an error before anything is written
    library = _library(args)
    clips = library.clips if library is not None else []
    stamp = datetime.now().strftime("%Y-%m-%dT%H-%M-%S")
    folder = Path(args.study_out) if args.study_out else user_data_dir() / "studies" / f"p{args.participant:02d}-{stamp}"
    folder.mkdir(parents=True, exist_ok=True)
    targets = plan(args.participant, args.study_seed, shipped_lexicon(), clips, args.targets)
    sinks = build_sinks(viewer=args.study_viewer, web=args.study_web, notice=lambda line: print(line, file=sys.stderr))
    web = next((s for s in sinks.sinks if getattr(s, "name", "") == "web"), None)
    views = Views(getattr(web, "study", None), sinks, folder)
    if web is not None:
        print(tr(f"実験ページ: {web.url}study", f"study page: {web.url}study"), file=sys.stderr)
    lines = LineSource(_script_lines(args.study_script) if args.study_script else None)
    say = lambda text: print(text, flush=True)  # noqa: E731
    log = StudyLog(folder / STUDY_LOG, {"participant": args.participant, "order": list(order(args.participant)),
                                        "policy": args.study_policy, "seed": args.study_seed, "targets": args.targets,
                                        "comparisons": args.comparisons,
                                        "source": "clips" if library is not None else "imagined",
                                        "library": str(library.path) if library is not None else None})
    config = SessionConfig(args.participant, args.comparisons, args.study_seed,
                           (lambda clip: library.clip_bvh(clip, loops=3, skeleton="actorsh")) if library is not None else None)
    complete, shells = True, {}
    try:
        for target in targets:
            shell = shells.get(target.system)
            if shell is None:
                say(tr(f"― システム {target.system} ―", f"— system {target.system} —"))
                shell = shells[target.system] = build_shell(_shell_args(args, target.system, folder / target.system),
                                                            sinks=SharedSinks(sinks, views))
            search = run_search(shell, target, lines, views, log, say, config.clip_text)
            if search is None:
                complete = False
                break
            log.write("search", **search)
            if not run_comparisons(shell, search, config, lines, views, log, say):
                complete = False
                break
        log.write("end", complete=complete)
    finally:
        for shell in shells.values():
            shell.close()
        sinks.close()
        log.close()
    say(tr(f"記録: {folder / STUDY_LOG}（actorsh report で表 1・表 2）",
           f"log: {folder / STUDY_LOG} (actorsh report gives Tables 1 and 2)"))
    return EXIT_OK
