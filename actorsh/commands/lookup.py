"""``actorsh lookup TEXT [--json]``: how a text is understood, step by step."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from actorsh.errors import EXIT_OK
from actorsh.i18n import tr


def register(subparsers: Any) -> None:
    """Add the ``lookup`` sub-command."""
    parser = subparsers.add_parser(
        "lookup",
        help=tr("入力がどう理解されるかを段階ごとに表示", "show how a text is understood, step by step"),
        description=tr(
            "正規化・形態素・候補語・一致した規則・結果を表示します。",
            "Shows the normalised text, tokens, candidate words, the rule that matched and the result.",
        ),
    )
    parser.add_argument("text", nargs="+", help=tr("調べる文（例: うきうき歩いて）", "text to look up (e.g. うきうき歩いて)"))
    parser.add_argument("--json", action="store_true", help=tr("JSON 1 オブジェクトで出力", "print one JSON object"))
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Parse ``args.text`` with the shipped lexicon and the person's learned words."""
    from actorsh.nlu.instruction import parse_instruction
    from actorsh.nlu.user_lexicon import UserLexicon
    from actorsh.corpus.lexicon import load_lexicon

    lexicon = load_lexicon()
    user = UserLexicon.load(strict=False)
    if user.problem:
        print(f"actorsh: {user.problem}", file=sys.stderr)
    instruction = parse_instruction(" ".join(args.text), lexicon, user)
    if args.json:
        print(json.dumps(instruction.to_json(steps=True), ensure_ascii=False))
    else:
        print(render(instruction.to_json(steps=True)))
    return EXIT_OK


def _tokens_text(tokens: list[dict[str, Any]]) -> list[str]:
    return [
        f"    {t['surface']}\t{t['pos']}\t{t['lemma'] or '-'}\t{t['reading'] or '-'}{'  (unknown)' if t['unknown'] else ''}"
        for t in tokens
    ]


def render(body: dict[str, Any]) -> str:
    """Plain-text report of one :meth:`Instruction.to_json` (with ``steps``)."""
    lines = [tr("入力", "input") + f": {body['input']}"]
    for step in body["steps"]:
        kind = step["step"]
        if kind == "normalize":
            lines.append(tr("正規化", "normalised") + f": {step['text']}" + (f" → {step['kana']}" if step["romaji"] else ""))
        elif kind == "tokens":
            lines.append(tr("形態素 (表層 品詞 語彙素 読み)", "tokens (surface POS lemma reading)") + ":")
            lines.extend(_tokens_text(step["tokens"]))
        elif kind == "phrases":
            found = ", ".join(f"{m['surface']} → {m['act']}:{m['value']}" for m in step["matches"]) or "-"
            lines.append(tr("句", "phrases") + f": {found}")
        elif kind == "acts":
            shown = "  ".join(f"{k}={step[k]}" for k in ("intent", "feedback", "command", "steps", "score")
                              if step.get(k) not in (None, False))
            lines.append(tr("指示", "acts") + f": {shown or '-'}{' (weak)' if step.get('weak') else ''}")
        elif kind == "feelings":
            for m in step["mentions"]:
                marks = "".join(mark for flag, mark in (("negated", " ¬"), ("double", " ¬¬"), ("compared", " <"),
                                                        ("preferred", " !")) if m[flag])
                lines.append(tr("一致", "match") + f": {m['surface']} → {m['word'] or '-'} [{'/'.join(m['basics'])}] "
                             f"{m['match']}{marks}")
            if step["degree"]["words"]:
                lines.append(tr("程度", "degree") + f": {', '.join(step['degree']['words'])} → "
                             f"{step['degree']['factor']}")
            if step["gait"] or step["actions"]:
                lines.append(tr("歩き方", "gait") + f": {step['gait']} {step['actions'] or ''}")
            if step["unresolved"]:
                lines.append(tr("未知", "unknown") + f": {', '.join(step['unresolved'])}")
        elif kind in ("whole", "query"):
            lines.append(tr("全文一致" if kind == "whole" else "質問", "whole input" if kind == "whole" else "question")
                         + f": {step}")
    result = {k: body[k] for k in ("intent", "feedback", "word", "basic", "match", "intensity", "negated", "command")}
    shown = "  ".join(f"{k}={v}" for k, v in result.items() if v not in (None, False))
    lines.append(tr("結果", "result") + f": {shown}")
    if body["question"]:
        lines.append(tr("質問", "question") + f": {body['question']}")
    return "\n".join(lines)
