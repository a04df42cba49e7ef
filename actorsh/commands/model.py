"""``actorsh model show|weights|build``: the emotion expression model as in the paper's figures."""

from __future__ import annotations

import argparse
import json
import sys

from actorsh import model as model_pkg
from actorsh.atomic import write_text_atomic
from actorsh.errors import EXIT_OK, EXIT_USAGE
from actorsh.i18n import tr
from actorsh.model import render


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``model`` with its ``show`` and ``weights`` sub-commands."""
    parser = subparsers.add_parser(
        "model", help=tr("感情表出モデル(木・重み)を表示", "show the emotion expression model (tree, weights)"))
    parser.set_defaults(handler=lambda args: _no_action(parser))
    actions = parser.add_subparsers(dest="model_command")

    show = actions.add_parser("show", help=tr("クラスター木を表示(論文の図 1・2)", "show the cluster tree (paper's Figs. 1–2)"))
    show.add_argument("--unweighted", action="store_true",
                      help=tr("重みなしモデル(システム I)", "the unweighted model (System I)"))
    show.add_argument("--level", type=int, choices=(18, 72), default=18,
                      help=tr("クラスター数(既定 18)", "number of clusters (default 18)"))
    show.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    show.add_argument("--svg", metavar="FILE", help=tr("樹形図を SVG で保存", "also write the dendrogram as SVG"))
    _corpus_option(show)
    show.set_defaults(handler=_show)

    weights = actions.add_parser("weights", help=tr("関節動作ごとの分散比 F_k", "variance ratio F_k per DOF"))
    weights.add_argument("--unweighted", action="store_true",
                         help=tr("重みなしモデル(システム I)", "the unweighted model (System I)"))
    weights.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    _corpus_option(weights)
    weights.set_defaults(handler=_weights)

    build = actions.add_parser(
        "build", help=tr("特徴量と両モデルのキャッシュを作り直す", "rebuild the features and both model caches"))
    build.add_argument("--out", metavar="DIR",
                       help=tr("書き出すフォルダ(既定: actorsh/data)", "folder to write into (default actorsh/data)"))
    build.set_defaults(handler=_build)


def _build(args: argparse.Namespace) -> int:
    import time
    from pathlib import Path

    from actorsh.model.source import shipped_source
    from actorsh.paths import DATA_DIR

    from actorsh.progress import Progress

    started = time.perf_counter()
    folder = Path(args.out) if args.out else DATA_DIR
    with Progress(tr("特徴量とモデル", "features and models")) as bar:
        written = shipped_source().build_all(folder, progress=bar.update)
    names = ", ".join(str(p) for p in written)
    print(tr(f"書きました: {names}({time.perf_counter() - started:.1f} 秒)",
             f"wrote {names} ({time.perf_counter() - started:.1f} s)"), file=sys.stderr)
    return EXIT_OK


def _no_action(parser: argparse.ArgumentParser) -> int:
    parser.print_help(sys.stderr)
    return EXIT_USAGE


def _corpus_option(parser: argparse.ArgumentParser) -> None:
    """``--corpus DIR`` here or before the sub-command (the shell's option): an imported library's model."""
    parser.add_argument("--corpus", metavar="DIR", default=argparse.SUPPRESS, help=tr(
        "取り込んだ BVH ライブラリ（actorsh corpus import の出力）のモデル（既定: 同梱のコーパス）",
        "the model of an imported BVH library (the output of actorsh corpus import; default: the shipped corpus)"))
    parser.set_defaults(uses_shell_options=("corpus",))


def _model(args: argparse.Namespace) -> model_pkg.EmotionModel:
    """The shipped model, or the library's with ``--corpus DIR`` (a missing library: exit 3)."""
    weighted = not args.unweighted
    folder = getattr(args, "corpus", None)
    if folder is None:
        return model_pkg.default_model(weighted=weighted)
    from actorsh.library import load_library

    library = load_library(folder)
    print(tr(f"ライブラリ {folder}: {len(library.ids)} 動作、ラベル {', '.join(sorted(set(library.labels)))}",
             f"library {folder}: {len(library.ids)} clips, labels {', '.join(sorted(set(library.labels)))}"),
          file=sys.stderr)
    return library.model(weighted)


def _show(args: argparse.Namespace) -> int:
    model = _model(args)
    if args.svg:
        path = write_text_atomic(args.svg, render.render_svg(model, args.level))
        print(tr(f"SVG を書きました: {path}", f"wrote SVG: {path}"), file=sys.stderr)
    if args.json:
        print(json.dumps(render.model_json(model, args.level), ensure_ascii=False))
    else:
        sys.stdout.write(render.render_tree_text(model, args.level))
    return EXIT_OK


def _weights(args: argparse.Namespace) -> int:
    model = _model(args)
    if args.json:
        print(json.dumps(render.weights_json(model), ensure_ascii=False))
    else:
        sys.stdout.write(render.render_weights(model))
    return EXIT_OK
