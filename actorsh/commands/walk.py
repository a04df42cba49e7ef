"""``actorsh walk``: one walk from generator parameters or a lexicon word, as BVH.

Examples::

    actorsh walk -o walk.bvh
    actorsh walk --set speed=0.8 --set head_pitch=25 --cycles 4 -o sad.bvh
    actorsh walk --word とぼとぼ --intensity 0.7 -o - | some-viewer
    actorsh walk --word ぷんぷん -o angry.bvh --report angry.svg
    actorsh walk --list
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from actorsh.bvh import format_bvh
from actorsh.errors import EXIT_OK, UsageError
from actorsh.i18n import language, tr
from actorsh.motion import gait
from actorsh.motion.export import motion_to_document
from actorsh.motion.params import PARAM_SPECS, make_params, parse_assignments
from actorsh.atomic import write_text_atomic

if TYPE_CHECKING:
    from actorsh.corpus.lexicon import Word


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``walk`` sub-command."""
    parser = subparsers.add_parser(
        "walk",
        help=tr("歩行を 1 つ BVH に書き出す", "write one walk as BVH"),
        description=tr("生成器のパラメータ（--set）か感情語（--word）から歩行を 1 つ作り、BVH に書き出します。",
                       "Generate one walk from parameters (--set) or an emotion word (--word) and write it as BVH."),
    )
    parser.add_argument("--word", metavar="W", help=tr(
        "感情語（語彙のどの書き方でも可。例: とぼとぼ。一覧は actorsh words）",
        "emotion word, any spelling the lexicon knows (e.g. とぼとぼ; list: actorsh words)"))
    parser.add_argument("--intensity", type=float, default=1.0, metavar="X", help=tr(
        "感情語の歩き方の強さ 0〜1.5（既定 1）", "strength of the word's manner, 0–1.5 (default 1)"))
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help=tr(
        "パラメータを指定（一覧は --list）", "set a parameter (see --list)"))
    length = parser.add_mutually_exclusive_group()
    length.add_argument("--cycles", type=int, metavar="N", help=tr(
        "歩行周期の数（既定 2: 継ぎ目なく繰り返せる最短の長さ。シェルの既定 4 はビューアで見比べる長さ）",
        "whole gait cycles (default 2: the shortest seamless loop; the shell's 4 is for watching in a viewer)"))
    length.add_argument("--seconds", type=float, metavar="S", help=tr(
        "長さ（秒）。周期の整数倍に丸めます", "duration in seconds, rounded to whole cycles"))
    parser.add_argument("--fps", type=float, default=60.0, metavar="F", help=tr(
        "フレームレート（既定 60: 編集ツール向けのなめらかさ。シェルの既定 30 は 1 手を数ミリ秒に保つため）",
        "frames per second (default 60: smooth for editing tools; the shell's 30 keeps a turn within a few ms)"))
    parser.add_argument("--seed", type=int, default=0, metavar="N", help=tr(
        "歩幅ごとのゆらぎの乱数の種（既定 0）", "seed of the stride-to-stride variation (default 0)"))
    parser.add_argument("-o", "--output", metavar="FILE", help=tr(
        "書き出す BVH ファイル（- なら標準出力）", "BVH file to write, or - for stdout"))
    parser.add_argument("--report", metavar="FILE.svg", help=tr(
        "歩き方の図も書き出す: 股・膝・足首の角度曲線と標準の範囲、足の高さ",
        "also draw the gait: hip, knee, ankle curves against the normative band, foot height"))
    parser.add_argument("--norms", metavar="CSV", type=Path, help=tr(
        "--report の標準の範囲（既定: ../shared/reference の CGM2.3 の表があればそれ）",
        "normative band for --report (default: the CGM2.3 table in ../shared/reference, if present)"))
    parser.add_argument("--list", action="store_true", help=tr(
        "パラメータの単位・範囲・既定値を一覧表示", "list the parameters with units, ranges and defaults"))
    parser.set_defaults(handler=run)


DEFAULT_NORMS = Path(__file__).resolve().parents[2].parent / "shared" / "reference" / "gait_mean_curves_CGM23_spont.csv"
"""The CGM2.3 table next to a source checkout (not installed with the package: CC BY-SA data)."""


def run(args: argparse.Namespace) -> int:
    """Generate and write the walk (or list the parameters)."""
    if args.list:
        print(parameter_table())
        return EXIT_OK
    if not args.output and not args.report:
        raise UsageError("出力先を -o FILE（標準出力なら -o -）で指定してください", "give an output with -o FILE (or -o - for stdout)")
    if args.seconds is not None and not (0.2 <= args.seconds <= 3600):
        raise UsageError(f"--seconds は 0.2〜3600 です（{args.seconds}）", f"--seconds must be 0.2..3600, not {args.seconds}")
    overrides = parse_assignments(args.set)
    params = dict(word_params(args.word, args.intensity)) if args.word else {}
    params.update(overrides)
    motion = gait.generate(make_params(params), cycles=args.cycles, seconds=args.seconds, fps=args.fps, seed=args.seed)
    if args.report:
        write_report(args, motion)
    if not args.output:
        return EXIT_OK
    text = format_bvh(motion_to_document(motion))
    if args.output == "-":
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        write_text_atomic(args.output, text)
        print(
            tr(
                f"{args.output} に書き出しました（{motion.n_frames} フレーム、{motion.n_frames / motion.fps:.2f} 秒）",
                f"wrote {args.output} ({motion.n_frames} frames, {motion.n_frames / motion.fps:.2f} s)",
            ),
            file=sys.stderr,
        )
    return EXIT_OK


def write_report(args: argparse.Namespace, motion: gait.Motion) -> None:
    """Draw the gait picture of ``motion`` into ``args.report`` (atomically)."""
    from actorsh.errors import DataError, os_reason
    from actorsh.motion import gait_analysis
    from actorsh.motion.gait_report import gait_curves, read_band, render_gait_svg

    norms = args.norms if args.norms is not None else (DEFAULT_NORMS if DEFAULT_NORMS.is_file() else None)
    band = None
    if norms is not None:
        try:
            band = read_band(norms)
        except OSError as error:
            reason = os_reason(error)
            raise DataError(f"{norms}: 基準帯の表を読めません（{reason}）",
                            f"{norms}: cannot read the normative band table ({reason})") from None
        except (KeyError, ValueError, StopIteration, IndexError):
            raise DataError(f"{norms}: 基準帯の表として読めません（列や数値が正しくありません）",
                            f"{norms}: not a normative band table (wrong columns or values)") from None
    name = args.word or tr("既定の歩行", "default walk")
    title = tr(f"{name} の歩行（{motion.n_frames / motion.fps:.1f} 秒、{len(motion.cycle_starts)} 周期）",
               f"Gait of {name} ({motion.n_frames / motion.fps:.1f} s, {len(motion.cycle_starts)} cycles)")
    svg = render_gait_svg(gait_curves(gait_analysis.from_motion(motion)), band, title)
    write_text_atomic(args.report, svg)
    print(tr(f"{args.report} に歩行の図を書き出しました", f"wrote the gait picture {args.report}"), file=sys.stderr)


def word_params(word: str, intensity: float) -> dict[str, float]:
    """Generator parameters of a lexicon word in any spelling the lexicon knows.

    Raises
    ------
    UsageError
        For an unknown word (with near matches) or an intensity outside 0–1.5.
    """
    if not (0.0 <= intensity <= 1.5):
        raise UsageError(f"--intensity は 0〜1.5 です（{intensity}）", f"--intensity must be 0..1.5, not {intensity}")
    return find_word(word).params(intensity)


def find_word(text: str) -> "Word":
    """The lexicon word spelled ``text``: headword, alias or reading, kana-insensitively.

    Raises
    ------
    UsageError
        When no word matches; the message suggests up to five near spellings.
    """
    import difflib
    import unicodedata

    import jaconv

    from actorsh.corpus.lexicon import load_lexicon

    lexicon = load_lexicon()

    def fold(value: str) -> str:
        return jaconv.kata2hira(unicodedata.normalize("NFKC", value).strip())

    spellings: dict[str, str] = {}
    for word in lexicon.words:
        spellings.setdefault(fold(word.headword), word.headword)
        spellings.setdefault(fold(word.reading), word.headword)
    for variant, headword in lexicon.aliases.items():
        spellings.setdefault(fold(variant), headword)
    key = fold(text)
    if key in spellings:
        return lexicon.word(spellings[key])
    near = difflib.get_close_matches(key, list(spellings), n=12, cutoff=0.5)
    suggestions = list(dict.fromkeys(spellings[n] for n in near))[:5]  # one entry per headword
    hint_ja = f"近い語: {'、'.join(suggestions)}。" if suggestions else ""
    hint_en = f" Close: {', '.join(suggestions)}." if suggestions else ""
    raise UsageError(
        f"「{text}」は語彙にありません。{hint_ja}語の一覧は actorsh words（基本感情ごとなら actorsh words --basic joy）。",
        f"'{text}' is not in the lexicon.{hint_en} List the words with actorsh words (one basic emotion: "
        "actorsh words --basic joy).",
    )


def parameter_table() -> str:
    """The parameters as an aligned text table (terminal columns), in the current language."""
    from actorsh.textwidth import table_lines

    japanese = language() == "ja"
    header = tr("名前", "name"), tr("単位", "unit"), tr("範囲", "range"), tr("既定", "default"), tr("意味", "meaning")
    rows = [(spec.name, spec.unit, f"{spec.low:g}–{spec.high:g}", f"{spec.default:g}", spec.ja if japanese else spec.en)
            for spec in PARAM_SPECS]
    lines = table_lines([header, *rows], align="<<>><")
    lines += ["", tr("English:", "日本語:")]
    lines += [f"  {spec.name}: {spec.en if japanese else spec.ja}" for spec in PARAM_SPECS]
    return "\n".join(lines)
