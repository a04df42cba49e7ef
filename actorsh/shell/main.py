"""``actorsh`` with no sub-command: the interactive shell, or ``--script FILE|-``.

:func:`add_shell_options` adds the shell's options to the top-level parser and
:func:`run_shell` runs it (both called by :mod:`actorsh.cli`). Everything is assembled
here — corpus, model, policy, person's lexicon, output folder, sinks, session log — and
handed to :class:`actorsh.shell.stage.Shell`; the REPL lives in :mod:`actorsh.shell.repl`, the
script runner in :mod:`actorsh.shell.script`.

Learned words are saved to the person's lexicon in the interactive shell; a script run keeps
them for that run only unless ``--learn`` is given.

Exit codes of a script run (``docs/shell.md`` §4): 0 every line processed (unknown input
included); 2 bad usage (``--json`` with ``--pipe``, a script file that cannot be opened);
3 a data file (corpus, model, lexicon) missing or damaged; 4 a walk or the log could not be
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
    group.add_argument("--out", metavar="DIR", help=tr(
        "歩行 BVH の出力先(既定: データフォルダ/sessions/日時)", "folder for the walks (default: data dir/sessions/<time>)"))
    group.add_argument("--seed", type=int, metavar="N", dest="shell_seed",
                       help=tr("乱数の種(同じ種と入力なら同じ結果)", "random seed (same seed and input → same walks)"))
    group.add_argument("--unweighted", action="store_true", dest="shell_unweighted", help=tr(
        "重みなしの木(システム I)", "the unweighted tree (System I)"))
    group.add_argument("--policy", default="paper", metavar="NAME", help=tr(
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
    group.add_argument("--learn", action="store_true", help=tr(
        "スクリプト実行でも覚えた言葉を自分の辞書に保存する(対話シェルでは常に保存)",
        "save the words a script teaches into your own lexicon (the interactive shell always does)"))
    group.add_argument("--cycles", type=int, default=DEFAULT_CYCLES, metavar="N", help=tr(
        f"歩行の周期数(既定 {DEFAULT_CYCLES})", f"gait cycles per walk (default {DEFAULT_CYCLES})"))
    group.add_argument("--fps", type=float, default=DEFAULT_FPS, metavar="F", help=tr(
        f"フレームレート(既定 {DEFAULT_FPS:g})", f"frame rate (default {DEFAULT_FPS:g})"))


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
    if args.policy not in POLICIES:
        raise UsageError(f"探索方針 {args.policy!r} はありません({', '.join(sorted(POLICIES))})",
                         f"no search policy {args.policy!r} (choose from {', '.join(sorted(POLICIES))})")
    if not 1 <= args.cycles <= 20:
        raise UsageError("--cycles は 1〜20 です", "--cycles must be 1-20")
    if not 10.0 <= args.fps <= 240.0:
        raise UsageError("--fps は 10〜240 です", "--fps must be 10-240")


def build_shell(args: argparse.Namespace, *, warn: TextIO | None = None) -> Any:
    """Corpus, model, policy, lexicons, output folder, sinks and log → a :class:`~actorsh.shell.stage.Shell`."""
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
    gaits: Any = None  # an imported library's clips cannot be regenerated: no adjust
    if getattr(args, "corpus", None):
        space, render, corpus_hash, model = _library_space(args, weighted)
    else:
        corpus = shipped_corpus()
        if args.script is None and not shipped_source().is_cached(weighted):  # say why this start is slow
            print(tr("感情表出モデルを作り直しています（数秒かかります）…", "rebuilding the emotion model (a few seconds)…"),
                  file=warn, flush=True)
        model = default_model(weighted)
        space = SearchSpace.from_corpus(model, corpus)
        corpus_hash = corpus.content_hash()
        walks = corpus.walks
        cycles, fps = args.cycles, args.fps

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
            if index >= len(walks):  # synthesised by the policy (e.g. --policy proto / synth)
                params, walk_seed = policy.synthesised_walk(index)
                return format_bvh(motion_to_document(gait.generate(params, cycles=cycles, fps=fps, seed=walk_seed)))
            return format_bvh(motion_to_document(walk_motion(walks[index], cycles=cycles, fps=fps)))

    seed = args.shell_seed if args.shell_seed is not None else random.SystemRandom().randrange(2**31)
    try:
        policy = make_policy(args.policy, space, seed)
    except ValueError as exc:  # e.g. a synthesising policy over an imported library
        raise UsageError(f"探索方針 {args.policy} はこのコーパスでは使えません: {exc}",
                         f"the search policy {args.policy} cannot run on this corpus: {exc}") from exc
    user = UserLexicon.load(strict=False)
    if user.problem:
        print(tr(f"警告: {user.problem}", f"warning: {user.problem}"), file=warn)
    if args.script is not None and not getattr(args, "learn", False):
        # A script run reads the person's words but keeps what it is taught for this run only.
        user = UserLexicon(path=None, words=user.words, learned_at=user.learned_at, problem=user.problem)
    folder = Path(args.out) if args.out else session_folder(user_data_dir() / "sessions")
    for place in (folder, user_data_dir(), *recent_session_folders(user_data_dir() / "sessions")):
        remove_stale_temporaries(place)  # leftovers of a killed earlier run

    sinks = build_sinks(args)
    stage = Stage(folder, render, sinks)
    header = {"policy": args.policy, "weighted": weighted, "seed": seed, "corpus": corpus_hash,
              "model": model.content_hash, "lang": language(), "out": str(folder),
              "mode": "script" if args.script is not None else "repl"}
    try:
        log = SessionLog(folder / LOG_FILE, header)
    except Exception:
        stage.close()
        raise
    session = Session(space, policy, lexicon, user, gaits=gaits)
    return Shell(session, stage, log)


def _library_space(args: argparse.Namespace, weighted: bool) -> tuple[Any, Any, str, Any]:
    """Search space and clip renderer of an imported BVH library (``--corpus DIR``).

    The clips' labels play the role of words and their mapped basic emotions (``--basic-map``
    at import) let Japanese emotion words find them; a clip is presented as captured, trimmed
    to whole cycles and looped ``--cycles`` times (rounded down to whole clip loops, ≥ 1).
    """
    from actorsh.library import load_library
    from actorsh.shell.search import SearchSpace

    library = load_library(args.corpus)
    model = library.model(weighted)
    ids = library.ids
    space = SearchSpace(model, tuple(library.labels), tuple(b or "" for b in library.basics), (1.0,) * len(ids))
    loops = max(1, args.cycles // 4)

    def render(index: int) -> str:
        return library.clip_bvh(ids[index], loops=loops)

    return space, render, f"library:{library.content_hash}", model


# ---------------------------------------------------------------------------------------
# Running


def run_shell(args: argparse.Namespace) -> int:
    """Start the REPL (a terminal) or run a script (``--script``, or stdin that is not a TTY)."""
    _check_args(args)
    script = args.script
    if script is None and (sys.stdin is None or not sys.stdin.isatty()):
        script = "-"
        args.script = "-"
    human = sys.stderr if args.pipe else sys.stdout
    shell = build_shell(args)
    try:
        if script is not None:
            return run_script(shell, script_lines(script), as_json=bool(args.shell_json), out=sys.stdout,
                              human=human)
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
    code = run_repl(shell, console, session, weighted=not args.shell_unweighted, policy=args.policy)
    return EXIT_OUTPUT if shell.output_failed else code
