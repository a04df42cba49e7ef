"""``actorsh words [--basic B] [--json]``: the emotion words actorsh knows.

Examples::

    actorsh words                 # the 220 lexicon words and the words you taught
    actorsh words --basic joy     # only joy (also: 喜び, 1)
    actorsh words --json

Every lexicon headword with its reading, basic emotion, kind and English gloss, and its
other spellings (``lexicon/aliases.tsv``); then the words the person taught the shell
(``learned_words.json``). This is the list ``actorsh walk --word`` and the shell accept.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from actorsh.errors import EXIT_OK, UsageError
from actorsh.i18n import tr
from actorsh.nlu.basics import BASICS, label, parse_basic_answer

_KINDS = {"mimetic": ("擬態語", "mimetic"), "adjective": ("形容詞", "adjective"), "verb": ("動詞", "verb"),
          "noun": ("名詞", "noun"), "adverb": ("副詞", "adverb"), "phrase": ("句", "phrase")}


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``words`` sub-command."""
    parser = subparsers.add_parser(
        "words",
        help=tr("知っている感情語の一覧（語彙と覚えた言葉）", "list the emotion words actorsh knows (lexicon and learned)"),
        description=tr("語彙の見出し語（読み・基本感情・種類・意味・別の書き方）と、シェルで教えた言葉を表示します。"
                       "actorsh walk --word とシェルはこの言葉を受け付けます。",
                       "Lists the lexicon's headwords (reading, basic emotion, kind, gloss, other spellings) and the "
                       "words you taught the shell; actorsh walk --word and the shell accept them."),
    )
    parser.add_argument("--basic", metavar="B", help=tr(
        "この基本感情の言葉だけ（joy / sad / angry / fear、喜び / 悲しみ / 怒り / 恐怖、1〜4）",
        "only this basic emotion (joy / sad / angry / fear, 喜び …, or 1-4)"))
    parser.add_argument("--json", action="store_true", help=tr("JSON 1 オブジェクトで出力", "print one JSON object"))
    parser.set_defaults(handler=run)


def _basic(raw: str | None) -> str | None:
    if raw is None:
        return None
    basic = parse_basic_answer(raw)
    if basic is None:
        choices = ", ".join(f"{b} ({label(b)})" for b in BASICS)
        raise UsageError(f"--basic {raw!r} は基本感情ではありません（{choices}）",
                         f"--basic {raw!r} is not a basic emotion ({choices})")
    return basic


def collect(basic: str | None) -> dict[str, Any]:
    """The words as a JSON-ready dict: ``{"words": [...], "learned": [...], "problem": str|None}``."""
    from actorsh.corpus.lexicon import load_lexicon
    from actorsh.nlu.user_lexicon import UserLexicon

    lexicon = load_lexicon()
    spellings: dict[str, list[str]] = {}
    for variant, headword in lexicon.aliases.items():
        spellings.setdefault(headword, []).append(variant)
    words = [{"headword": w.headword, "reading": w.reading, "basic": w.basic, "kind": w.kind, "gloss": w.gloss,
              "spellings": spellings.get(w.headword, [])}
             for w in lexicon.words if basic is None or w.basic == basic]
    user = UserLexicon.load(strict=False)
    learned = [{"word": word, "basic": b} for word, b in sorted(user.words.items()) if basic is None or b == basic]
    return {"basic": basic, "words": words, "learned": learned, "problem": user.problem}


def run(args: argparse.Namespace) -> int:
    """Print the words (a table, or one JSON object)."""
    from actorsh.textwidth import table_lines

    body = collect(_basic(args.basic))
    if body["problem"]:
        print(f"actorsh: {body['problem']}", file=sys.stderr)
    if args.json:
        print(json.dumps(body, ensure_ascii=False))
        return EXIT_OK
    head = [tr("見出し語", "headword"), tr("読み", "reading"), tr("基本感情", "basic"), tr("種類", "kind"),
            tr("意味（英語）", "gloss"), tr("別の書き方", "other spellings")]
    rows = [[w["headword"], w["reading"], label(w["basic"]), tr(*_KINDS.get(w["kind"], (w["kind"], w["kind"]))),
             w["gloss"], tr("・", ", ").join(w["spellings"][:4]) + (" …" if len(w["spellings"]) > 4 else "")]
            for w in body["words"]]
    lines = table_lines([head, *rows])
    scope = tr(f"{label(body['basic'])}の", f"{label(body['basic'])} ") if body["basic"] else ""
    lines.append(tr(f"（{scope}語彙 {len(rows)} 語）", f"({len(rows)} {scope}lexicon words)"))
    if body["learned"]:
        lines += ["", tr("あなたが教えた言葉:", "words you taught:")]
        lines += ["  " + line for line in table_lines([[e["word"], label(e["basic"])] for e in body["learned"]])]
    sys.stdout.write("\n".join(lines) + "\n")
    return EXIT_OK
