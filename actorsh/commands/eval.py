"""``actorsh eval``: the simulated-user study — the paper's Tables 1 and 2, and an honest one.

Kinds of people (``--people-kinds``) × kinds of targets (``--target-kinds``: fresh protocol
trials, a changed protocol, real motion capture from ``--target-library``) × systems (the
paper's policy on trees I and II, and ``--policy NAME`` on both trees). The policies are the
shell's (:mod:`actorsh.shell.policies`): whatever wins here is what a person gets with
``actorsh --policy NAME``. Method and numbers: ``docs/evaluation.md``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from actorsh.errors import EXIT_OK, UsageError
from actorsh.i18n import language, tr


def register(subparsers: Any) -> None:
    """Add the ``eval`` sub-command."""
    from actorsh.evaluate import defaults as study
    from actorsh.evaluate.defaults import DEFAULT_MAX_TURNS

    parser = subparsers.add_parser("eval", help=tr(
        "模擬ユーザによる評価実験(論文の表 1・表 2 と、漏れのない比較)",
        "simulated-user study (the paper's Tables 1 and 2, and an honest comparison)"))
    parser.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    parser.add_argument("--users", type=int, default=study.N_PEOPLE, metavar="N", help=tr(
        f"1 回あたりの人数(既定 {study.N_PEOPLE}; 各人が全種類の人として探す)",
        f"people per seed (default {study.N_PEOPLE}; each is run as every kind of person)"))
    parser.add_argument("--targets", type=int, default=study.N_TARGETS, metavar="N", help=tr(
        f"1 人・目的動作の種類あたりの目的動作数(既定 {study.N_TARGETS})",
        f"targets per person and kind of target (default {study.N_TARGETS})"))
    parser.add_argument("--seeds", type=int, default=study.N_SEEDS, metavar="N", help=tr(
        f"繰り返し(新しい人と目的動作、既定 {study.N_SEEDS})", f"replications with new people and targets (default {study.N_SEEDS})"))
    parser.add_argument("--seed", type=int, default=study.BASE_SEED, metavar="N",
                        help=tr(f"乱数の種(既定 {study.BASE_SEED})", f"study seed (default {study.BASE_SEED})"))
    parser.add_argument("--policy", action="append", default=None, metavar="NAME", help=tr(
        "追加で評価する探索方針(繰り返し可、カンマ区切り可; paper は常に評価)",
        "extra search policy to evaluate (repeatable or comma-separated; paper always runs)"))
    parser.add_argument("--people-kinds", metavar="LIST", default=None, help=tr(
        "人の種類(既定 すべて: first-sight,strict,refining,drifting)",
        "kinds of people (default all: first-sight,strict,refining,drifting)"))
    parser.add_argument("--target-kinds", metavar="LIST", default=None, help=tr(
        "目的動作の種類 fresh,changed,mocap(既定 fresh,changed; --target-library で mocap も)",
        "kinds of target fresh,changed,mocap (default fresh,changed; with --target-library also mocap)"))
    parser.add_argument("--max-turns", type=int, default=DEFAULT_MAX_TURNS, metavar="N", help=tr(
        f"打ち切りまでの提示数(既定 {DEFAULT_MAX_TURNS})", f"walks shown before a person settles (default {DEFAULT_MAX_TURNS})"))
    library = parser.add_argument_group(tr("実際のモーションキャプチャ(corpus import と同じ指定)",
                                           "real motion capture (the options of corpus import)"))
    library.add_argument("--target-library", metavar="DIR", help=tr(
        "BVH フォルダ(または取り込み済みライブラリ)の歩行を目的動作に", "BVH folder (or imported library) whose walks are targets"))
    source = library.add_mutually_exclusive_group()
    source.add_argument("--labels", metavar="CSV", help=tr("ラベル CSV（見出し file,label[,basic]）",
                                                           "label CSV with a file,label[,basic] header"))
    source.add_argument("--label-pattern", metavar="REGEX", help=tr(
        "ファイル名からラベルを取る正規表現（最初のグループ）", "regular expression on the file name; its first group is the label"))
    library.add_argument("--basic-map", metavar="LABEL=BASIC,...", action="append",
                         help=tr("ラベルを基本感情 joy/sad/angry/fear に対応させる", "map labels onto joy/sad/angry/fear"))
    library.add_argument("--rig", metavar="NAME|FILE", help=tr("関節名の対応（既定: 自動判定）",
                                                               "joint-name mapping (default: detect)"))
    parser.add_argument("--svg", metavar="DIR", help=tr(
        "累積最良距離と基準到達(Kaplan–Meier)の図を SVG で書くフォルダ",
        "folder to write the anytime and Kaplan–Meier curves to (SVG)"))
    parser.add_argument("--workers", type=int, default=None, metavar="N", help=tr(
        "並列プロセス数(既定: コア数、最大 2; 1 で並列なし。結果は同じ)",
        "processes (default: the cores, at most 2; 1 = none; the numbers do not change)"))
    parser.add_argument("--replicates", type=int, default=1000, metavar="N",
                        help=tr("ブートストラップの反復数(既定 1000)", "bootstrap replicates (default 1000)"))
    parser.set_defaults(handler=run)


def _names(raw: str | None, known: tuple[str, ...] | list[str], option: str) -> list[str] | None:
    if raw is None:
        return None
    names = [n.strip() for n in raw.split(",") if n.strip()]
    for name in names:
        if name not in known:
            raise UsageError(f"{option} の {name!r} はありません({', '.join(known)})",
                             f"{option}: no {name!r} (choose from {', '.join(known)})")
    if not names:
        raise UsageError(f"{option} が空です", f"{option} is empty")
    return list(dict.fromkeys(names))


def _policies(raw: list[str] | None) -> list[str]:
    from actorsh.evaluate.run import policy_names

    names = [n.strip() for item in (raw or []) for n in item.split(",") if n.strip()]
    known = policy_names()
    for name in names:
        if name not in known:
            raise UsageError(f"探索方針 {name!r} はありません({', '.join(known)})",
                             f"no search policy {name!r} (choose from {', '.join(known)})")
    return list(dict.fromkeys(names))


def _design(args: argparse.Namespace) -> Any:
    """The :class:`~actorsh.evaluate.run.Design` of the options (imports the library if given)."""
    from actorsh.evaluate.defaults import DEFAULT_TARGET_KINDS, PEOPLE_KINDS, TARGET_KINDS
    from actorsh.evaluate.run import Design

    for name, value in (("--users", args.users), ("--targets", args.targets), ("--seeds", args.seeds),
                        ("--max-turns", args.max_turns), ("--replicates", args.replicates)):
        if value < 1:
            raise UsageError(f"{name} は 1 以上です", f"{name} must be at least 1")
    people = _names(args.people_kinds, PEOPLE_KINDS, "--people-kinds") or list(PEOPLE_KINDS)
    default_targets = [*DEFAULT_TARGET_KINDS, *(["mocap"] if args.target_library else [])]
    targets = _names(args.target_kinds, TARGET_KINDS, "--target-kinds") or default_targets
    clips: tuple[Any, ...] = ()
    if "mocap" in targets:
        if not args.target_library:
            raise UsageError("--target-kinds mocap には --target-library DIR が必要です",
                             "--target-kinds mocap needs --target-library DIR")
        clips = tuple(_clips(args))
    elif args.target_library:
        raise UsageError("--target-library を使うなら --target-kinds に mocap を入れてください",
                         "--target-library is given but --target-kinds has no mocap")
    return Design(tuple(people), tuple(targets), args.users, args.targets, args.seeds, args.seed, args.max_turns, clips)


def _clips(args: argparse.Namespace) -> list[Any]:
    from actorsh.evaluate.mocap import MocapSource, mocap_targets, open_library
    from actorsh.library.labels import parse_basic_map

    basic_map = parse_basic_map(args.basic_map)
    folder = Path(args.target_library)
    if not folder.is_dir():
        raise UsageError(f"{folder} はフォルダではありません", f"{folder} is not a folder")
    source = MocapSource(folder, args.label_pattern, Path(args.labels) if args.labels else None, basic_map, args.rig)
    say = None if args.json else (lambda line: print(line, file=sys.stderr))
    return mocap_targets(open_library(source, say), basic_map)


def run(args: argparse.Namespace) -> int:
    """Run the study and print its tables (or JSON)."""
    from actorsh.evaluate import run as study
    from actorsh.evaluate.progress import progress_bar, wanted
    from actorsh.evaluate.summary import summarise
    from actorsh.evaluate.tables import PAPER, format_tables

    started = time.perf_counter()
    systems = study.systems_for(_policies(args.policy))
    design = _design(args)
    inputs = study.shipped_inputs()
    total = design.searches * len(systems)
    from actorsh.evaluate.workers import default_workers

    workers = default_workers() if args.workers is None else args.workers
    if workers < 1:
        raise UsageError("--workers は 1 以上です", "--workers must be at least 1")
    with progress_bar(total, tr("評価中", "evaluating"), wanted() and not args.json) as advance:
        result = study.run_study(inputs, systems, design, progress=advance, workers=workers)
    summary = summarise(result, args.replicates)
    if args.svg:
        from actorsh.evaluate.svg import write_curves

        write_curves(Path(args.svg), summary, english=language() == "en")
    elapsed = time.perf_counter() - started
    settings = {"users": args.users, "targets": args.targets, "seeds": args.seeds, "seed": args.seed,
                "max_turns": args.max_turns, "people_kinds": list(design.people_kinds),
                "target_kinds": list(design.target_kinds), "replicates": args.replicates,
                "systems": {s.name: {"weighted": s.weighted, "policy": s.policy} for s in systems},
                "clips": len(design.clips), "workers": workers}
    if args.json:
        print(json.dumps({**summary, "paper": PAPER, "settings": settings, "seconds": round(elapsed, 3)},
                         ensure_ascii=False))
    else:
        sys.stdout.write(format_tables(summary, english=language() == "en"))
        print(tr(f"\n{design.n_people} 人 × {design.n_targets} 動作 × {len(design.cells)} 条件 × {design.n_seeds} 回 × "
                 f"{len(systems)} システム = {total} 探索、{elapsed:.1f} 秒",
                 f"\n{design.n_people} people × {design.n_targets} targets × {len(design.cells)} cells × "
                 f"{design.n_seeds} seeds × {len(systems)} systems = {total} searches, {elapsed:.1f} s"))
    return EXIT_OK
