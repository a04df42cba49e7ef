"""argparse's own words — usage errors, help headings — in the current language.

argparse passes every message it writes through ``gettext`` (its module-level ``_`` and
``ngettext``), which is its designed point of translation. :func:`install` points those two
names at :func:`translate` / :func:`ntranslate`, which look the English message id up in
:data:`JAPANESE` when the current language is Japanese and return it unchanged otherwise.
A message id argparse adds in a later Python version falls through to its English text.
"""

from __future__ import annotations

import argparse
from typing import Any

from actorsh.i18n import language

JAPANESE: dict[str, str] = {
    "usage: ": "使い方: ",
    "positional arguments": "引数",
    "options": "オプション",
    "optional arguments": "オプション",
    "show this help message and exit": "このヘルプを表示して終わる",
    "show program's version number and exit": "バージョンを表示して終わる",
    "argument %(argument_name)s: %(message)s": "%(argument_name)s: %(message)s",
    "unrecognized arguments: %s": "知らない引数です: %s",
    "the following arguments are required: %s": "次の引数が必要です: %s",
    "one of the arguments %s is required": "%s のどれかが必要です",
    "not allowed with argument %s": "%s と一緒には使えません",
    "ignored explicit argument %r": "値 %r は使えません（このオプションは値を取りません）",
    "expected one argument": "値が 1 つ必要です",
    "expected at most one argument": "値は 1 つまでです",
    "expected at least one argument": "値が 1 つ以上必要です",
    "ambiguous option: %(option)s could match %(matches)s": "%(option)s があいまいです（%(matches)s のどれか）",
    "unexpected option string: %s": "思いがけないオプションです: %s",
    "invalid %(type)s value: %(value)r": "%(value)r は%(type)sではありません",
    "invalid choice: %(value)r (choose from %(choices)s)": "%(value)r は選べません（選べるのは %(choices)s）",
    "unknown parser %(parser_name)r (choices: %(choices)s)": "サブコマンド %(parser_name)r はありません（%(choices)s）",
    "%(prog)s: error: %(message)s\n": "%(prog)s: エラー: %(message)s\n",
}
"""English argparse message id → Japanese (the same ``%`` placeholders)."""

PLURAL_JAPANESE: dict[str, str] = {"expected %s argument": "値が %s 個必要です"}
"""Singular message id of an ``ngettext`` pair → Japanese (Japanese has one form)."""

TYPE_NAMES: dict[str, tuple[str, str]] = {"int": ("整数", "an integer"), "float": ("数", "a number")}
"""Names of ``type=`` converters as shown in 「invalid … value」."""


class _TypedMessage(str):
    """The 「invalid %(type)s value」 template: ``%`` also puts the type's name into words."""

    def __mod__(self, values: Any) -> str:
        if isinstance(values, dict) and values.get("type") in TYPE_NAMES:
            ja, en = TYPE_NAMES[values["type"]]
            values = {**values, "type": ja if language() == "ja" else en}
        return str.__mod__(str(self), values)


def translate(message: str) -> str:
    """``message`` (an argparse message id) in the current language."""
    if message == "invalid %(type)s value: %(value)r":
        return _TypedMessage(JAPANESE[message] if language() == "ja" else "%(value)r is not %(type)s")
    if language() == "ja":
        return JAPANESE.get(message, message)
    return message


def ntranslate(singular: str, plural: str, count: int) -> str:
    """The ``ngettext`` form of a message in the current language."""
    if language() == "ja" and singular in PLURAL_JAPANESE:
        return PLURAL_JAPANESE[singular]
    return singular if count == 1 else plural


def install() -> None:
    """Route argparse's messages through :func:`translate` (idempotent)."""
    argparse._ = translate  # type: ignore[attr-defined]
    argparse.ngettext = ntranslate  # type: ignore[attr-defined]


class HelpFormatter(argparse.HelpFormatter):
    """argparse's help layout, wrapped by terminal columns (Japanese is two columns a character)."""

    def _split_lines(self, text: str, width: int) -> list[str]:
        from actorsh.textwidth import wrap

        return wrap(" ".join(text.split()), width)

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        from actorsh.textwidth import wrap

        return "\n".join(indent + line for line in wrap(" ".join(text.split()), width - len(indent)))
