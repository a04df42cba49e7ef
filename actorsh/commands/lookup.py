"""``actorsh lookup TEXT [--json]``: how a text is understood, step by step."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from actorsh.errors import EXIT_OK
from actorsh.i18n import tr
from actorsh.nlu.basics import label, labels
from actorsh.textwidth import table_lines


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
    parser.add_argument("text", nargs="+", metavar="TEXT", help=tr("調べる文（例: うきうき歩いて）", "text to look up (e.g. うきうき歩いて)"))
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


_MATCH = {
    "exact": ("と完全に一致", "matches exactly"),
    "lemma": ("と基本形で一致", "matches by its dictionary form"),
    "reading": ("と読みで一致", "matches by reading"),
    "variant": ("と別の書き方で一致", "matches as another spelling"),
    "learned": ("としてあなたが教えた言葉", "is a word you taught"),
    "lexicon": ("が ML-Ask の感情辞書にある", "is in the ML-Ask emotion dictionary"),
    "label": ("がライブラリのラベル", "is a label of the library"),
}
"""How a word was found (``match``) as a phrase: 「嬉しい」は語彙の『嬉しい』と完全に一致."""

_FEEDBACK = {"coarse": ("全然違う（別の大きなグループへ）", "not it at all (another big group)"),
             "medium": ("ちょっと違う（近いグループへ）", "a little off (a nearby group)"),
             "fine": ("惜しい（すぐ隣の歩き方へ）", "close (the walk right next to it)"),
             "refine": ("いい感じ、もう少し（その方向で細かく）", "nearly (finer, in the same direction)")}

_INTENT = {"accept": ("決定（いまの歩行に決める）", "accept (choose the walk shown)"),
           "undo": ("戻す（一つ前の歩行へ）", "undo (back to the previous walk)"),
           "replay": ("もう一度見せる", "replay the walk"), "help": ("ヘルプを表示", "show the help"),
           "quit": ("終わる", "quit")}


def _q(text: object) -> str:
    return tr(f"「{text}」", f"“{text}”")


def _feeling(word: str | None, basic: str | None, choices: list[str] | None = None) -> str:
    """「嬉しい」（喜び） / 喜び / 喜び・悲しみのどれか."""
    if basic:
        name = label(basic)
        return tr(f"{_q(word)}（{name}）", f"{_q(word)} ({name})") if word else name
    if choices:
        return tr(f"{labels(tuple(choices))}のどれか", f"one of {labels(tuple(choices))}")
    return tr("気持ちは決まらない", "no single feeling")


def _step_lines(step: dict[str, Any]) -> list[str]:
    """One step of the trace as sentences (``[]`` for steps shown elsewhere)."""
    kind = step.get("step")
    if kind == "normalize":
        if step.get("romaji"):
            return [tr(f"正規化: ローマ字をかなにしました: {_q(step['text'])} → {_q(step['kana'])}",
                       f"normalised: romaji read as kana: {_q(step['text'])} → {_q(step['kana'])}")]
        return [tr(f"正規化: {_q(step['text'])}", f"normalised: {_q(step['text'])}")]
    if kind == "tokens":
        rows = [[t["surface"], t["pos"], t["lemma"] or "-", t["reading"] or "-",
                 tr("（辞書にない語）", "(not in the dictionary)") if t["unknown"] else ""] for t in step["tokens"]]
        head = [tr("表層", "surface"), tr("品詞", "part of speech"), tr("基本形", "lemma"), tr("読み", "reading"), ""]
        return [tr("形態素に分けました:", "split into tokens:"), *("    " + line for line in table_lines([head, *rows]))]
    if kind == "phrases":
        if not step["matches"]:
            return [tr("決まった言い回し: なし", "set phrases: none")]
        return [tr(f"決まった言い回し: {_q(m['surface'])}は{_phrase_meaning(m)}",
                   f"set phrase: {_q(m['surface'])} means {_phrase_meaning(m)}") for m in step["matches"]]
    if kind == "whole":
        how = tr(*_MATCH.get(step["match"], (step["match"], step["match"])))
        return [tr(f"入力全体が語彙の『{step['word']}』{how} → {_feeling(step['word'], step['basic'])}",
                   f"the whole input {how} the lexicon's “{step['word']}” → {_feeling(step['word'], step['basic'])}")]
    if kind == "acts":
        return _acts_sentence(step)
    if kind == "feelings":
        return _feelings_lines(step)
    if kind == "query":
        about = tr("・", ", ").join(_q(w) for w in step.get("words") or [])
        return [tr(f"質問です（{about or 'シェルの使い方'}について）", f"a question (about {about or 'the shell'})")]
    if kind == "result":
        return []
    if kind == "fallback":
        return [_fallback_sentence(step)]
    rest = "  ".join(f"{k}={v}" for k, v in step.items() if k != "step")
    return [f"{kind}: {rest}"]


_ACT = {"positive": ("「いい」という評価", "a “that's right”"),
        "continue": ("「続けて」（その方向でもう少し）", "“go on” (more that way)"),
        "chitchat": ("あいさつ・雑談", "small talk"),
        "help": _INTENT["help"], "quit": _INTENT["quit"], "replay": _INTENT["replay"],
        "accept": _INTENT["accept"], "undo": ("戻す", "undo")}


def _phrase_meaning(match: dict[str, Any]) -> str:
    act, value = match["act"], match["value"]
    if act == "feedback" and value in _FEEDBACK:
        return tr(f"評価「{tr(*_FEEDBACK[value])}」", f"the feedback “{tr(*_FEEDBACK[value])}”")
    meaning = tr(*_ACT[act]) if act in _ACT else str(act)
    weak = tr("（感情語がないときだけ）", " (only when no feeling is named)") if match.get("weak") else ""
    return meaning + weak


def _param_name(name: str) -> str:
    from actorsh.motion.params import SPEC_BY_NAME

    spec = SPEC_BY_NAME.get(name)
    return tr(spec.ja.split("（")[0], spec.en.split(" (")[0]) if spec is not None else name


def _undo_text(count: object) -> str:
    """戻す（2 つ前の歩行へ） for an undo of ``count`` steps (``"first"``, a number, or none)."""
    where = (tr("最初の歩行へ", "to the first walk") if count == "first" else
             tr(f"{count} つ前の歩行へ", f"{count} walks back") if count not in (None, 1) else
             tr("一つ前の歩行へ", "to the previous walk"))
    return tr(f"戻す（{where}）", f"undo ({where})")


def _acts_sentence(step: dict[str, Any]) -> list[str]:
    intent = step.get("intent")
    if intent is None:
        return []
    if intent == "feedback":
        what = tr(*_FEEDBACK.get(step["feedback"], (step["feedback"], step["feedback"])))
        line = tr(f"歩行への評価: 「{what}」", f"about the walk: “{what}”")
    elif intent == "undo":
        line = tr("指示: ", "instruction: ") + _undo_text(step.get("steps"))
    elif intent == "accept" and step.get("score") is not None:
        line = tr(f"指示: {tr(*_INTENT['accept'])}、満足度 {step['score']}", f"instruction: accept, satisfaction {step['score']}")
    else:
        line = tr(f"指示: {tr(*_INTENT.get(intent, (intent, intent)))}", f"instruction: {tr(*_INTENT.get(intent, (intent, intent)))}")
    if step.get("weak"):
        line += tr("（感情語があればそちらを優先）", " (a feeling named in the line wins)")
    return [line]


def _mention_sentence(mention: dict[str, Any]) -> str:
    """「怒りじゃなく」は語彙の『怒って』と別の書き方で一致 → 怒り（打ち消されています）."""
    how = tr(*_MATCH.get(mention["match"], (mention["match"], mention["match"])))
    target = tr(f"語彙の『{mention['word']}』", f"the lexicon's “{mention['word']}”") if mention["word"] else ""
    basics = mention["basics"]
    feeling = label(basics[0]) if len(basics) == 1 else tr(f"{labels(tuple(basics))}のどれか", f"one of {labels(tuple(basics))}")
    if mention["match"] == "situation":
        head = tr(f"{_q(mention['surface'])}は気持ちを伴う場面・言い回し", f"{_q(mention['surface'])} is a situation or idiom")
    elif target:
        head = tr(f"{_q(mention['surface'])}は{target}{how}", f"{_q(mention['surface'])} {how} {target}")
    else:
        head = tr(f"{_q(mention['surface'])}は{how.removeprefix('と').removeprefix('が')}", f"{_q(mention['surface'])} {how}")
    marks = [text for flag, text in (("double", ("二重に打ち消されて弱く肯定", "doubly negated: weakly meant")),
                                     ("negated", ("打ち消されています", "negated")),
                                     ("compared", ("比べる側（〜より）", "the one compared against")),
                                     ("preferred", ("こちらが本命", "the one meant"))) if mention.get(flag)]
    if mention.get("double"):
        marks = marks[:1]
    note = tr(f"（{'、'.join(tr(*m) for m in marks)}）", f" ({', '.join(tr(*m) for m in marks)})") if marks else ""
    return tr("照合: ", "lookup: ") + f"{head} → {feeling}{note}"


def _feelings_lines(step: dict[str, Any]) -> list[str]:
    lines = [_mention_sentence(m) for m in step["mentions"]]
    if step["degree"]["words"]:
        words = tr("・", ", ").join(_q(w.replace(" ", "")) for w in step["degree"]["words"])
        lines.append(tr(f"程度を表す言葉: {words} → 強さ ×{step['degree']['factor']}",
                        f"degree words: {words} → strength ×{step['degree']['factor']}"))
    if step["gait"]:
        changes = tr("、", ", ").join(f"{_param_name(name)} {'+' if value > 0 else '−'}" for name, value in step["gait"].items())
        lines.append(tr(f"歩き方の調整: {changes}", f"gait changes: {changes}"))
    if step["actions"]:
        lines.append(tr(f"歩く以外の頼み: {'・'.join(map(str, step['actions']))}",
                        f"requests other than walking: {', '.join(map(str, step['actions']))}"))
    if step["unresolved"]:
        words = tr("・", ", ").join(_q(w) for w in step["unresolved"])
        lines.append(tr(f"気持ちの分からない言葉: {words}", f"words with no known feeling: {words}"))
    return lines


_FALLBACK_LABEL = {
    "degree:more": ("いまの気持ちをもっと強く", "more of the current feeling"),
    "degree:less": ("いまの気持ちを控えめに", "less of the current feeling"),
    "accept": _INTENT["accept"], "undo": _INTENT["undo"], "replay": _INTENT["replay"],
}


def _fallback_label(answer: str) -> str:
    """The fallback's answer (``emotion:sad``, ``feedback:coarse`` …) in words."""
    kind, _, value = answer.partition(":")
    if kind == "emotion":
        return label(value)
    if kind == "feedback":
        return tr(f"評価「{tr(*_FEEDBACK[value])}」", f"the feedback “{tr(*_FEEDBACK[value])}”")
    return tr(*_FALLBACK_LABEL.get(answer, (answer, answer)))


def _fallback_sentence(step: dict[str, Any]) -> str:
    """The statistical fallback answered in place of the grammar's question."""
    return tr(f"文法では読み取れなかったので、統計的な推測（フォールバック）で答えます: "
              f"{_fallback_label(step['label'])}（確からしさ {step['probability']}）",
              f"the grammar could not read it; the statistical fallback answers: "
              f"{_fallback_label(step['label'])} (probability {step['probability']})")


def _result_sentence(body: dict[str, Any]) -> str:
    """What the whole input asks for, as one sentence."""
    intent = body["intent"]
    strength = tr(f"（強さ {body['intensity']}）", f" (strength {body['intensity']})") if body["intensity"] != 1.0 else ""
    feeling = _feeling(body["word"], body["basic"]) if body["basic"] else ""
    excluded = body.get("excluded") or []
    without = tr(f"（{labels(tuple(excluded))}は入れない）", f" (without {labels(tuple(excluded))})") if excluded else ""
    if intent == "emotion":
        if not feeling and body.get("question"):
            return tr(f"気持ちが一つに決まらないので尋ねます{without}。", f"no single feeling: the shell asks{without}.")
        if not feeling:
            return tr(f"いまの気持ちのまま強さを変える指示です{strength}{without}。",
                      f"keep the feeling, change its strength{strength}{without}.")
        return tr(f"{feeling}の気持ちで歩く指示です{strength}{without}。", f"walk with the feeling {feeling}{strength}{without}.")
    if intent == "adjust":
        changes = tr("、", ", ").join(f"{_param_name(name)} {'+' if value > 0 else '−'}" for name, value in body["adjust"].items())
        return tr(f"いまの歩行の歩き方を変える指示です（{changes}）。", f"change the walk shown ({changes}).")
    if intent == "explain":
        return tr("質問への答えです（歩行は変わりません）。", "an answer to a question (the walk does not change).")
    if intent == "feedback":
        kind = tr(*_FEEDBACK.get(body["feedback"], (body["feedback"], body["feedback"])))
        also = tr(f"。気持ちを{feeling}に変えます{strength}", f"; change the feeling to {feeling}{strength}") if feeling else ""
        return tr(f"評価「{kind}」です{also}。", f"the feedback “{kind}”{also}.")
    if intent == "undo":
        return _undo_text(body.get("undo_steps")) + tr("。", ".")
    if intent in ("accept", "undo", "replay"):
        return tr(f"{tr(*_INTENT[intent])}の指示です。", f"{tr(*_INTENT[intent])}.")
    if intent == "command":
        what = tr(*_INTENT[body["command"]]) if body["command"] in _INTENT else str(body["command"])
        return tr(f"コマンド: {what}。", f"command: {what}.")
    if intent == "empty":
        return tr("何も入力されていません。", "nothing was typed.")
    if intent == "unknown":
        return tr("分からない入力です（シェルは次の質問をします）。", "not understood (the shell asks the question below).")
    return tr(f"意図 {intent}。", f"intent {intent}.")


def render(body: dict[str, Any]) -> str:
    """Plain-text report of one :meth:`Instruction.to_json` (with ``steps``), a sentence per step."""
    lines = [tr("入力", "input") + f": {_q(body['input'])}"]
    for step in body["steps"]:
        lines.extend(_step_lines(step))
    lines.append(tr("結果: ", "result: ") + _result_sentence(body))
    if body.get("match") == "fallback":
        lines.append(tr("（この答えは文法ではなく統計的な推測によるものです）",
                        "(this answer comes from the statistical fallback, not from the grammar)"))
    if body["question"]:
        lines.append(tr("質問", "question") + f": {body['question']}")
    return "\n".join(lines)
