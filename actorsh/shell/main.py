"""``actorsh`` with no sub-command: the interactive shell, or ``--script FILE|-``.

:func:`add_shell_options` adds the shell's options to the top-level parser and
:func:`run_shell` runs it (both called by :mod:`actorsh.cli`). Everything is assembled
here — corpus, model, policy, person's lexicon, output folder, sinks, session log — and
handed to :class:`actorsh.shell.stage.Shell`; the REPL lives in :mod:`actorsh.shell.repl`, the
script runner in :mod:`actorsh.shell.script`.

Learned words are saved to the person's lexicon in the interactive shell; a script run keeps
them for that run only unless ``--learn`` is given.

Exit codes of a script run (``docs/shell.md`` §4): 0 every line processed (unknown input
included); 2 bad usage (``--json`` with ``--pipe``, a shell option with a sub-command, …);
3 an input file missing, unreadable or damaged (the script itself — also one that is not
UTF-8 text —, the corpus, model, lexicon or library); 4 a walk or the log could not be
written (every line is still processed and answered); 130 interrupted.
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path
from typing import Any, TextIO

from actorsh.errors import EXIT_OUTPUT, UsageError
from actorsh.shell.script import run_script, script_lines
from actorsh.i18n import language, tr

DEFAULT_CYCLES = 4
DEFAULT_FPS = 30.0
HISTORY_FILE = "history"


def add_shell_options(parser: argparse.ArgumentParser) -> None:
    """The shell's options (DESIGN §3) on the top-level parser."""
    from actorsh.shell.search import POLICIES

    group = parser.add_argument_group(tr("シェル(サブコマンドなしで起動)", "shell (no sub-command)"))
    group.add_argument("--script", metavar="FILE", help=tr(
        "1 行 1 指示のファイルを実行(- は標準入力)", "replay one instruction per line from FILE (- = stdin)"))
    group.add_argument("--json", action="store_true", dest="shell_json", help=tr(
        "1 行ごとに JSON を 1 行出力", "print one JSON object per input line"))
    group.add_argument("--out", metavar="DIR", dest="shell_out", help=tr(
        "歩行 BVH の出力先(既定: データフォルダ/sessions/日時)", "folder for the walks (default: data dir/sessions/<time>)"))
    group.add_argument("--seed", type=int, metavar="N", dest="shell_seed",
                       help=tr("乱数の種(同じ種と入力なら同じ結果)", "random seed (same seed and input → same walks)"))
    group.add_argument("--unweighted", action="store_true", dest="shell_unweighted", help=tr(
        "重みなしの木(システム I)", "the unweighted tree (System I)"))
    group.add_argument("--policy", default="paper", metavar="NAME", dest="shell_policy", help=tr(
        f"探索方針(既定 paper; {', '.join(sorted(POLICIES))})",
        f"search policy (default paper; {', '.join(sorted(POLICIES))})"))
    group.add_argument("--corpus", metavar="DIR", help=tr(
        "取り込んだ BVH ライブラリ(actorsh corpus import の出力)で動かす",
        "run on an imported BVH library (the output of actorsh corpus import)"))
    group.add_argument("--viewer", metavar="CMD", help=tr("歩行ごとに実行するビューア", "viewer command run per walk"))
    group.add_argument("--pipe", action="store_true", help=tr(
        "BVH を標準出力へ(メッセージは標準エラー)", "BVH documents on stdout (messages on stderr)"))
    group.add_argument("--web", nargs="?", const="", default=None, metavar="HOST:PORT", help=tr(
        "ブラウザで表示(既定 127.0.0.1:8765)", "show the walks in a browser (default 127.0.0.1:8765)"))
    group.add_argument("--vmc", nargs="?", const="", default=None, metavar="HOST:PORT", help=tr(
        "VMC (OSC) で送信(既定 127.0.0.1:39539)", "stream over VMC (OSC) (default 127.0.0.1:39539)"))
    group.add_argument("--allow-remote", action="store_true", help=tr(
        "ローカル以外のアドレスを許可", "allow non-local addresses for --web/--vmc"))
    group.add_argument("--cycles", type=int, default=DEFAULT_CYCLES, metavar="N", dest="shell_cycles", help=tr(
        f"歩行の周期数(既定 {DEFAULT_CYCLES}: ビューアが繰り返す前に歩き方を見て取れる長さ。"
        "actorsh walk の既定 2 は継ぎ目なく繰り返せる最短の長さ)",
        f"gait cycles per walk (default {DEFAULT_CYCLES}: long enough to judge the manner before a viewer "
        "loops; actorsh walk's 2 is the shortest seamless loop)"))
    group.add_argument("--fps", type=float, default=DEFAULT_FPS, metavar="F", dest="shell_fps", help=tr(
        f"フレームレート(既定 {DEFAULT_FPS:g}: 1 手ごとの生成・書き出し・送信を数ミリ秒に保つ。"
        "actorsh walk の既定 60 は編集用のなめらかなファイル向け)",
        f"frame rate (default {DEFAULT_FPS:g}: keeps each turn's regenerate, write and stream within a few ms; "
        "actorsh walk's 60 suits a smooth file for editing)"))
    group.add_argument("--realtime", action="store_true", help=tr(
        "--script で、見せた歩行ごとにその長さだけ待つ(--vmc・--web で各歩行を 1 回ずつ実時間で流す)",
        "with --script, wait out each presented walk's length (so --vmc / --web play every walk once in real time)"))
    group.add_argument("--learn", action="store_true", help=tr(
        "スクリプト実行でも覚えた言葉を自分の辞書に保存する(対話シェルでは常に保存)",
        "save the words a script teaches into your own lexicon (the interactive shell always does)"))
    SHELL_OPTIONS.update({action.dest: (action.option_strings[0], action.default) for action in group._group_actions})


SHELL_OPTIONS: dict[str, tuple[str, Any]] = {}
"""``dest`` → (option string, default) of every shell option (filled by :func:`add_shell_options`)."""


def shell_options_given(args: argparse.Namespace) -> list[str]:
    """The shell options set on the command line (away from their defaults), e.g. ``["--seed"]``.

    A sub-command ignores them, except those it names in its ``uses_shell_options`` default
    (``model show`` reads ``--corpus``); :mod:`actorsh.cli` refuses the rest instead of
    ignoring them silently. Every shell option has a ``dest`` no sub-command uses.
    """
    used = set(getattr(args, "uses_shell_options", ()))
    return [option for dest, (option, default) in SHELL_OPTIONS.items()
            if dest not in used and getattr(args, dest, default) != default]


# ---------------------------------------------------------------------------------------
# Assembly


def build_sinks(args: argparse.Namespace) -> Any:
    """The sinks asked for, through ``actorsh.sinks.build_sinks`` when it exists."""
    from actorsh.sinks.base import SinkSet

    try:
        from actorsh.sinks import build_sinks as build  # type: ignore[attr-defined]
    except ImportError:
        build = None
    if build is None:
        if args.viewer or args.pipe or args.web is not None or args.vmc is not None:
            print(tr("警告: 出力先(--viewer/--pipe/--web/--vmc)はまだ使えません。", "warning: --viewer/--pipe/"
                     "--web/--vmc are not available yet."), file=sys.stderr)
        return SinkSet()
    return build(viewer=args.viewer, pipe=bool(args.pipe), web=args.web, vmc=args.vmc,
                 allow_remote=bool(args.allow_remote))


def _check_args(args: argparse.Namespace) -> None:
    from actorsh.shell.search import POLICIES

    if args.shell_json and args.pipe:
        raise UsageError("--json と --pipe は同時に使えません(どちらも標準出力を使います)",
                         "--json and --pipe cannot be combined (both use stdout)")
    if args.shell_policy not in POLICIES:
        raise UsageError(f"探索方針 {args.shell_policy!r} はありません({', '.join(sorted(POLICIES))})",
                         f"no search policy {args.shell_policy!r} (choose from {', '.join(sorted(POLICIES))})")
    if not 1 <= args.shell_cycles <= 20:
        raise UsageError("--cycles は 1〜20 です", "--cycles must be 1-20")
    if not 10.0 <= args.shell_fps <= 240.0:
        raise UsageError("--fps は 10〜240 です", "--fps must be 10-240")


def build_shell(args: argparse.Namespace, *, warn: TextIO | None = None, sinks: Any = None) -> Any:
    """Corpus, model, policy, lexicons, output folder, sinks and log → a :class:`~actorsh.shell.stage.Shell`.

    ``sinks``: outputs to use instead of those of the options (``actorsh study`` shares one
    web view between the shells of its two systems).
    """
    from actorsh.atomic import remove_stale_temporaries
    from actorsh.bvh import format_bvh
    from actorsh.corpus.walks import walk_motion
    from actorsh.model import default_model
    from actorsh.model.source import shipped_corpus, shipped_lexicon, shipped_source
    from actorsh.motion import gait
    from actorsh.motion.export import motion_to_document
    from actorsh.nlu.user_lexicon import UserLexicon
    from actorsh.paths import user_data_dir
    from actorsh.shell.search import SearchSpace, make_policy
    from actorsh.shell.log import LOG_FILE, SessionLog
    from actorsh.shell.session import Session
    from actorsh.shell.stage import Shell, Stage, recent_session_folders, session_folder

    warn = warn or sys.stderr
    lexicon = shipped_lexicon()
    weighted = not args.shell_unweighted
    parse = None
    gaits: Any = None  # an imported library's clips cannot be regenerated: no adjust
    if getattr(args, "corpus", None):
        space, render, corpus_hash, model, parse = _library_space(args, weighted)
    else:
        corpus = shipped_corpus()
        if args.script is None and not shipped_source().is_cached(weighted):  # say why this start is slow
            print(tr("感情表出モデルを作り直しています（数秒かかります）…", "rebuilding the emotion model (a few seconds)…"),
                  file=warn, flush=True)
        model = default_model(weighted)
        space = SearchSpace.from_corpus(model, corpus)
        corpus_hash = corpus.content_hash()
        walks = corpus.walks
        cycles, fps = args.shell_cycles, args.shell_fps

        def corpus_gaits(index: int) -> tuple[dict[str, float], int] | None:
            """Generator parameters and seed of a walk the policy presents (for ``adjust``)."""
            if index < len(walks):
                return dict(walks[index].params), walks[index].seed
            made = getattr(policy, "synthesised_walk", None)
            return made(index) if callable(made) else None

        gaits = corpus_gaits

        def render(index: int) -> str:
            if session.adjuster.owns(index):  # the walk shown, adjusted (「もっとゆっくり」)
                params, walk_seed = session.adjuster.synthesised_walk(index)
                return format_bvh(motion_to_document(gait.generate(params, cycles=cycles, fps=fps, seed=walk_seed)))
            if index >= len(walks):  # synthesised by the policy (e.g. --policy steer / synth)
                params, walk_seed = policy.synthesised_walk(index)
                return format_bvh(motion_to_document(gait.generate(params, cycles=cycles, fps=fps, seed=walk_seed)))
            return format_bvh(motion_to_document(walk_motion(walks[index], cycles=cycles, fps=fps)))

    seed = args.shell_seed if args.shell_seed is not None else random.SystemRandom().randrange(2**31)
    try:
        policy = make_policy(args.shell_policy, space, seed)
    except ValueError as exc:  # e.g. a synthesising policy over an imported library
        raise UsageError(f"探索方針 {args.shell_policy} はこのコーパスでは使えません: {exc}",
                         f"the search policy {args.shell_policy} cannot run on this corpus: {exc}") from exc
    user = UserLexicon.load(strict=False)
    if user.problem:
        print(tr(f"警告: {user.problem}", f"warning: {user.problem}"), file=warn)
    if args.script is not None and not getattr(args, "learn", False):
        # A script run reads the person's words but keeps what it is taught for this run only.
        user = UserLexicon(path=None, words=user.words, learned_at=user.learned_at, problem=user.problem)
    folder = Path(args.shell_out) if args.shell_out else session_folder(user_data_dir() / "sessions")
    for place in (folder, user_data_dir(), *recent_session_folders(user_data_dir() / "sessions")):
        remove_stale_temporaries(place)  # leftovers of a killed earlier run

    sinks = sinks if sinks is not None else build_sinks(args)
    stage = Stage(folder, render, sinks)
    header = {"policy": args.shell_policy, "weighted": weighted, "seed": seed, "corpus": corpus_hash,
              "model": model.content_hash, "lang": language(), "out": str(folder),
              "mode": "script" if args.script is not None else "repl"}
    try:
        log = SessionLog(folder / LOG_FILE, header)
    except Exception:
        stage.close()
        raise
    session = Session(space, policy, lexicon, user, parse=parse, gaits=gaits)
    return Shell(session, stage, log)


def _library_space(args: argparse.Namespace, weighted: bool) -> tuple[Any, Any, str, Any, Any]:
    """Search space, clip renderer and NLU of an imported BVH library (``--corpus DIR``).

    The clips' labels play the role of words: typed as such (「active」) they are understood
    (:class:`~actorsh.shell.library_words.LabelWords`), and their mapped basic emotions
    (``--basic-map`` at import; ``None`` without) let Japanese emotion words find them. A
    clip is presented as captured, trimmed to whole cycles and looped ``--cycles`` times
    (rounded down to whole clip loops, ≥ 1).
    """
    from actorsh.library import load_library
    from actorsh.shell.library_words import LabelWords
    from actorsh.shell.search import SearchSpace

    library = load_library(args.corpus)
    model = library.model(weighted)
    ids = library.ids
    space = SearchSpace(model, tuple(library.labels), tuple(library.basics), (1.0,) * len(ids))
    loops = max(1, args.shell_cycles // 4)

    def render(index: int) -> str:
        return library.clip_bvh(ids[index], loops=loops)

    parse = LabelWords(dict(zip(library.labels, library.basics)))
    return space, render, f"library:{library.content_hash}", model, parse


# ---------------------------------------------------------------------------------------
# Running


def run_shell(args: argparse.Namespace) -> int:
    """Start the REPL (a terminal) or run a script (``--script``, or stdin that is not a TTY)."""
    _check_args(args)
    script = args.script
    if script is None and (sys.stdin is None or not sys.stdin.isatty()):
        script = "-"
        args.script = "-"
    if script is None and args.realtime:
        raise UsageError("--realtime は --script と一緒に使います（対話シェルは人の速さで進みます）",
                         "--realtime goes with --script (the interactive shell runs at a person's pace)")
    human = sys.stderr if args.pipe else sys.stdout
    lines = script_lines(script) if script is not None else None  # a bad script file: refused before any output
    shell = build_shell(args)
    if script is not None and not args.realtime and (args.vmc is not None or args.web is not None):
        print(tr("注意: --script は待たずに次の行へ進むので、--vmc / --web には各歩行がほんの一瞬しか流れず、"
                 "最後の歩行で終わります。各歩行を 1 回ずつ実時間で流すには --realtime を付けてください。",
                 "note: --script goes on to the next line at once, so --vmc / --web show each walk only for an "
                 "instant and stop after the last; add --realtime to play every walk once in real time."),
              file=sys.stderr)
    try:
        if lines is not None:
            return run_script(shell, lines, as_json=bool(args.shell_json), out=sys.stdout, human=human,
                              realtime=bool(args.realtime))
        return _run_repl(shell, args)
    finally:
        shell.close()


def _run_repl(shell: Any, args: argparse.Namespace) -> int:
    from prompt_toolkit.output import create_output
    from rich.console import Console

    from actorsh.paths import user_data_dir
    from actorsh.shell.repl import learning_index, make_prompt_session, run_repl

    stream = sys.stderr if args.pipe else sys.stdout
    console = Console(file=stream, highlight=False)
    output = create_output(stdout=stream) if args.pipe else None
    session = make_prompt_session(shell, learning_index(shell), user_data_dir() / HISTORY_FILE, output=output)
    code = run_repl(shell, console, session, weighted=not args.shell_unweighted, policy=args.shell_policy,
                    library=bool(getattr(args, "corpus", None)))
    return EXIT_OUTPUT if shell.output_failed else code
