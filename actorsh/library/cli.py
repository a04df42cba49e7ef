"""``actorsh corpus import``: the sub-command's parser and handler.

``actorsh/commands/corpus.py`` calls :func:`register_import` with its sub-parsers. Nothing
numeric is imported until the command runs, so ``actorsh --help`` stays fast.

Examples::

    actorsh corpus import ../shared/samples/bandai-namco-walk \\
        --label-pattern 'walk_([a-z]+)_' --basic-map active=joy,exhausted=sad --out lib/
    actorsh corpus import mocap/ --labels labels.csv --rig cmu --out lib/ --json
"""

from __future__ import annotations

import argparse
import json
import sys

from actorsh.errors import EXIT_OK
from actorsh.i18n import tr


def register_import(actions: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``import`` to the ``corpus`` sub-commands."""
    imp = actions.add_parser(
        "import",
        help=tr("BVH ライブラリ（1 つの骨格の歩行）からコーパスを作る", "build a corpus from a BVH library of one skeleton"),
        description=tr(
            "フォルダの BVH 歩行を周期に切り出し、actorsh の 40 自由度へリターゲットして特徴量とモデルを作ります。",
            "Cuts the BVH walks of a folder into whole gait cycles, retargets them onto actorsh's 40 DOFs "
            "and writes features, normalised clips and both models.",
        ),
    )
    imp.add_argument("directory", metavar="DIR", help=tr("BVH ファイルのフォルダ", "folder of BVH files"))
    source = imp.add_mutually_exclusive_group(required=True)
    source.add_argument("--labels", metavar="CSV",
                        help=tr("ラベル CSV（見出し file,label[,basic]）", "label CSV with a file,label[,basic] header"))
    source.add_argument("--label-pattern", metavar="REGEX",
                        help=tr("ファイル名からラベルを取る正規表現（最初のグループ）",
                                "regular expression on the file name; its first group is the label"))
    imp.add_argument("--out", metavar="CORPUS", required=True, help=tr("書き出すフォルダ", "library folder to write"))
    imp.add_argument("--rig", metavar="NAME|FILE",
                     help=tr("関節名の対応（既定: 自動判定）", "joint-name mapping: a known rig or a TSV file (default: detect)"))
    imp.add_argument("--basic-map", metavar="LABEL=BASIC,...", action="append",
                     help=tr("ラベルを基本感情 joy/sad/angry/fear に対応させる", "map labels onto joy/sad/angry/fear"))
    imp.add_argument("--json", action="store_true", help=tr("結果を JSON で出力", "print the result as JSON"))
    imp.set_defaults(handler=run_import)


def run_import(args: argparse.Namespace) -> int:
    """Handler of ``corpus import``; returns the exit code."""
    from actorsh.library.importer import import_library
    from actorsh.library.labels import parse_basic_map

    from actorsh.progress import Progress

    basic_map = parse_basic_map(args.basic_map)
    with Progress(tr("取り込み", "importing")) as bar:  # stderr, and only on a terminal: never in --json output
        report = import_library(
            args.directory, args.out, labels_csv=args.labels, label_pattern=args.label_pattern, rig=args.rig,
            basic_map=basic_map, progress=None if args.json else bar.note, steps=bar.update,
        )
    if args.json:
        print(json.dumps({
            "out": str(report.out), "rig": report.rig, "clips": len(report.clips),
            "cycles": sum(clip["cycles"] for clip in report.clips),
            "labels": sorted({clip["label"] for clip in report.clips}),
            "skipped": [{"source": s.source, "reason": s.en} for s in report.skipped],
        }, ensure_ascii=False))
    n_cycles = sum(clip["cycles"] for clip in report.clips)
    print(tr(f"{report.out} に {len(report.clips)} 動作（{n_cycles} 周期、リグ {report.rig}）を書きました",
             f"wrote {len(report.clips)} clips ({n_cycles} cycles, rig {report.rig}) to {report.out}"), file=sys.stderr)
    if report.skipped:
        print(tr(f"取り込めなかったファイル {len(report.skipped)} 件:", f"{len(report.skipped)} file(s) not imported:"),
              file=sys.stderr)
        for skipped in report.skipped:
            print(f"  {skipped.source}: {skipped.message}", file=sys.stderr)
    return EXIT_OK
