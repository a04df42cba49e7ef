"""``actorsh collect``: the paper's collection protocol (§2.1) for a real person.

Examples::

    actorsh collect --subject taro
    actorsh --lang en collect --subject alice --out alice.tsv --bvh /tmp/watch.bvh

The person's walks go to ``<user data>/collect/<subject>.tsv`` (same format as the shipped
``corpus.tsv``); the walk being tuned is rewritten to ``latest.bvh`` beside it after every
change. Rerunning resumes with the next situation. See :mod:`actorsh.corpus.collect_tui`.
"""

from __future__ import annotations

import argparse
import getpass
import sys
from pathlib import Path

from actorsh.errors import EXIT_OK, UsageError
from actorsh.i18n import tr


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``collect`` sub-command."""
    parser = subparsers.add_parser(
        "collect",
        help=tr("歩行データを集める（論文 2.1 の手順を対話で）", "collect walks interactively (the paper's §2.1 protocol)"),
        description=tr("状況ごとに基本感情と感情語を答え、キー操作で歩き方を調整して保存します。",
                       "For each situation: pick a basic emotion, type an emotion word, tune the walk with keys, save."),
    )
    parser.add_argument("--subject", metavar="NAME", help=tr("被験者名（既定: ログイン名）", "subject name (default: login name)"))
    parser.add_argument("--out", metavar="FILE", help=tr("保存先（既定: <ユーザーデータ>/collect/<名前>.tsv）",
                                                          "file to save to (default <user data>/collect/<NAME>.tsv)"))
    parser.add_argument("--bvh", metavar="FILE", help=tr("調整中の歩行の BVH（既定: 保存先と同じフォルダの latest.bvh）",
                                                          "BVH of the walk being tuned (default latest.bvh beside --out)"))
    parser.add_argument("--order-seed", type=int, default=0, metavar="N",
                        help=tr("状況の提示順の種（既定 0）", "seed of the situation order (default 0)"))
    parser.set_defaults(handler=run)


def _login_name() -> str:
    try:
        return getpass.getuser()
    except Exception:  # noqa: BLE001 - no login name available (containers)
        return "subject"


def run(args: argparse.Namespace) -> int:
    """Run the interactive protocol."""
    from actorsh.corpus.collect_tui import run_session
    from actorsh.corpus.collect import check_subject, default_out
    from actorsh.corpus.lexicon import load_lexicon

    if not (sys.stdin.isatty() and sys.stdout.isatty()):
        raise UsageError("actorsh collect は端末で実行してください", "actorsh collect needs a terminal")
    subject = check_subject(args.subject or _login_name())
    out = Path(args.out).expanduser() if args.out else default_out(subject)
    bvh = Path(args.bvh).expanduser() if args.bvh else out.parent / "latest.bvh"
    run_session(subject, out, bvh, load_lexicon(), seed=args.order_seed)
    return EXIT_OK
