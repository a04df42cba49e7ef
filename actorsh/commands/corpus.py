"""``actorsh corpus build|info|import``: the walk corpus.

Examples::

    actorsh corpus build                 # regenerate data/corpus.tsv (seed 0)
    actorsh corpus build --seed 3 --out /tmp/c
    actorsh corpus info                  # counts of the shipped corpus
    actorsh corpus info ~/.local/share/actorsh/collect/taro.tsv --cues
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path
from typing import TYPE_CHECKING, Any

from actorsh.errors import EXIT_OK, EXIT_USAGE, UsageError
from actorsh.i18n import tr
from actorsh.nlu.basics import label
from actorsh.paths import DATA_DIR

if TYPE_CHECKING:
    from actorsh.corpus.walks import Corpus


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``corpus`` with its ``build``, ``info`` and ``import`` sub-commands."""
    parser = subparsers.add_parser(
        "corpus", help=tr("歩行コーパス（作成・確認・取り込み）", "the walk corpus (build, info, import)"))
    parser.set_defaults(handler=lambda args: _no_action(parser))
    actions = parser.add_subparsers(dest="corpus_command")

    build = actions.add_parser(
        "build", help=tr("仮想被験者の収集手順でコーパスを作り直す", "rebuild the corpus with the virtual-subject protocol"))
    build.add_argument("--seed", type=int, default=0, metavar="N",
                       help=tr("乱数の種（既定 0 = 同梱のコーパス）", "random seed (default 0 = the shipped corpus)"))
    build.add_argument("--out", metavar="DIR",
                       help=tr("書き出すフォルダ（既定: actorsh/data）", "folder to write corpus.tsv into (default actorsh/data)"))
    build.set_defaults(handler=_build)

    info = actions.add_parser("info", help=tr("コーパスの件数と内訳", "counts of a corpus file"))
    info.add_argument("file", nargs="?", metavar="FILE",
                      help=tr("コーパスファイル（既定: 同梱）", "corpus file (default: the shipped one)"))
    info.add_argument("--cues", action="store_true",
                      help=tr("基本感情ごとの運動学的手がかりの表も出す", "also print the kinematic cue table per basic emotion"))
    info.add_argument("--markdown", action="store_true", help=tr(
        "手がかりの表を docs/corpus.md 用の Markdown（英語）で出す", "print the cue table as docs/corpus.md's Markdown"))
    info.add_argument("--json", action="store_true", help=tr("JSON で出力", "print JSON"))
    info.set_defaults(handler=_info)

    from actorsh.library.cli import register_import  # BVH-library import lives with the library

    register_import(actions)


def _no_action(parser: argparse.ArgumentParser) -> int:
    parser.print_help(sys.stderr)
    return EXIT_USAGE


def _build(args: argparse.Namespace) -> int:
    from actorsh.corpus.protocol import TARGET_WALKS, run_protocol
    from actorsh.corpus.walks import CORPUS_FILE, save_corpus

    if args.seed < 0:
        raise UsageError(f"--seed は 0 以上の整数です（{args.seed}）", f"--seed must be a non-negative integer, not {args.seed}")
    from actorsh.progress import Progress

    started = time.perf_counter()
    with Progress(tr("仮想被験者の収集手順", "virtual-subject protocol")) as bar:
        collection = run_protocol(args.seed, progress=bar.update)
    folder = Path(args.out) if args.out else DATA_DIR
    path = save_corpus(collection.corpus, folder / CORPUS_FILE)
    walks = collection.corpus.walks
    reasons = Counter(collection.dropped.values())
    words = len({walk.word for walk in walks})
    print(
        tr(
            f"{path} を書きました: {len(walks)} 歩行、{words} 語（{len(collection.trials)} 試行から"
            f"物理的失敗 {reasons.get('physical', 0)}、一貫性の低いもの {reasons.get('inconsistent', 0)} を除外）"
            f"、{time.perf_counter() - started:.1f} 秒",
            f"wrote {path}: {len(walks)} walks, {words} words (of {len(collection.trials)} trials, dropped "
            f"{reasons.get('physical', 0)} physical failures and {reasons.get('inconsistent', 0)} inconsistent), "
            f"{time.perf_counter() - started:.1f} s",
        ),
        file=sys.stderr,
    )
    if len(walks) != TARGET_WALKS:
        print(tr(f"注意: {TARGET_WALKS} 歩行になりませんでした", f"note: not {TARGET_WALKS} walks"), file=sys.stderr)
    return EXIT_OK


def summary(corpus: "Corpus") -> dict[str, Any]:
    """Counts of a corpus as a JSON-ready dict."""
    from actorsh.corpus.lexicon import BASIC_EMOTIONS

    walks = corpus.walks
    basics = Counter(walk.basic for walk in walks)
    return {
        "walks": len(walks),
        "subjects": len({walk.subject for walk in walks}),
        "situations": len({walk.situation for walk in walks}),
        "words": len({walk.word for walk in walks}),
        "basic": {basic: basics.get(basic, 0) for basic in BASIC_EMOTIONS},
        "content_hash": corpus.content_hash(),
    }


def _info(args: argparse.Namespace) -> int:
    from actorsh.corpus.walks import load_corpus
    from actorsh.corpus.cues import cue_table, format_cue_table

    corpus = load_corpus(args.file, free_words=args.file is not None)
    counts = summary(corpus)
    table = cue_table(corpus) if args.cues and corpus.walks else None
    if args.json:
        if table is not None:
            counts["cues"] = {"means": table.means, "corpus_mean": table.corpus_mean, "neutral": table.neutral}
        print(json.dumps(counts, ensure_ascii=False))
        return EXIT_OK
    total = max(1, counts["walks"])
    shares = tr("、", ", ").join(f"{label(basic)} {n}" + tr(f"（{100 * n / total:.1f} %）", f" ({100 * n / total:.1f} %)")
                                 for basic, n in counts["basic"].items())
    print(tr(
        f"歩行 {counts['walks']}、被験者 {counts['subjects']}、状況 {counts['situations']}、感情語 {counts['words']}",
        f"{counts['walks']} walks, {counts['subjects']} subjects, {counts['situations']} situations, {counts['words']} words",
    ))
    print(tr(f"基本感情: {shares}", f"basic emotions: {shares}"))
    print(f"sha256: {counts['content_hash']}")
    if table is not None:
        print()
        sys.stdout.write(format_cue_table(table) if args.markdown else cue_text(table))
    return EXIT_OK


_CUE_NAMES = {"speed": ("速さ", "speed"), "stride": ("歩幅", "stride"), "head_pitch": ("うつむき", "head pitch"),
              "trunk_flexion": ("上体の前傾", "trunk flexion"), "arm_swing": ("腕の振り", "arm swing"),
              "elbow_flexion": ("肘の曲がり", "elbow flexion"), "bounce": ("上下の弾み", "bounce")}
_UNIT_NAMES = {"deg": ("度", "deg")}


def cue_text(table: Any) -> str:
    """The cue table for a terminal: aligned columns, names in the current language.

    Each emotion's cell is its mean minus the corpus mean, the direction
    ``reference/gait-facts.md`` §3 expects (↑ ↓, – none) and ✓ / ✗ for agreement.
    """
    from actorsh.corpus.cues import CUE_UNITS, CUES, EXPECTED_DIRECTIONS
    from actorsh.textwidth import table_lines

    arrows = {1: "↑", -1: "↓", 0: "–"}
    head = [tr("手がかり", "cue"), tr("単位", "unit"), tr("中立の歩行", "neutral walk"), tr("コーパス平均", "corpus mean"),
            *(f"{label(b)} Δ" for b in table.means)]
    rows = [head]
    for cue in CUES:
        unit = CUE_UNITS[cue]
        row = [tr(*_CUE_NAMES.get(cue, (cue, cue))), tr(*_UNIT_NAMES.get(unit, (unit, unit))),
               f"{table.neutral[cue]:.3g}", f"{table.corpus_mean[cue]:.3g}"]
        for basic in table.means:
            agree = table.agrees(basic, cue)
            mark = "" if agree is None else (" ✓" if agree else " ✗")
            row.append(f"{table.delta(basic, cue):+.3g} ({arrows[EXPECTED_DIRECTIONS[basic][cue]]}){mark}")
        rows.append(row)
    note = tr("Δ = その感情の平均 − コーパス平均。括弧は期待される向き（gait-facts.md §3）、✓ は一致。",
              "Δ = the emotion's mean − the corpus mean; in brackets the expected direction (gait-facts.md §3), ✓ = agrees.")
    return "\n".join([*table_lines(rows, align="<<>>>>>>"), note]) + "\n"
