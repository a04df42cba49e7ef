"""An imported library's own labels (``active``, ``elderly`` …) as words the shell understands.

A library imported without ``--basic-map`` has no basic emotion for its clips, so Japanese
emotion words cannot reach them; its labels can. :class:`LabelWords` wraps the NLU: a line
that names a label as a whole word (「active」「elderly で」, any case or width) and that the
NLU did not read as feedback or a command is an ``emotion`` instruction for that label, with
``match`` ``label`` and the label's mapped basic emotion (or none).
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import replace
from typing import Any, Callable, Mapping

from actorsh.nlu.instruction import Instruction, parse_instruction

LABEL_MATCH = "label"
"""``match`` of an instruction that named a library label."""


def _fold(text: str) -> str:
    return unicodedata.normalize("NFKC", text).casefold()


class LabelWords:
    """The NLU, plus the labels of a library.

    Parameters
    ----------
    basics
        Label → its basic emotion (``joy`` …) or ``None`` when the import mapped none.
    parse
        The NLU underneath (default :func:`~actorsh.nlu.instruction.parse_instruction`).
    """

    def __init__(self, basics: Mapping[str, str | None], parse: Callable[..., Instruction] | None = None) -> None:
        self.basics = dict(basics)
        self._parse = parse or parse_instruction
        names = sorted(self.basics, key=len, reverse=True)  # longest first: "walk_fast" before "walk"
        self._by_folded = {_fold(name): name for name in names}
        self._pattern = re.compile(
            "|".join(rf"(?<![0-9a-z_]){re.escape(_fold(name))}(?![0-9a-z_])" for name in names)) if names else None

    def label_in(self, text: str) -> str | None:
        """The label ``text`` names as a whole word (the longest), or ``None``."""
        if self._pattern is None:
            return None
        found = self._pattern.search(_fold(text))
        return self._by_folded[found.group(0)] if found else None

    def __call__(self, text: str, lexicon: Any, user_lexicon: Any = None, **options: Any) -> Instruction:
        """Parse ``text``; a named label wins over an unknown or emotion reading."""
        parsed = self._parse(text, lexicon, user_lexicon, **options)
        if parsed.intent not in ("unknown", "emotion"):
            return parsed
        name = self.label_in(text)
        if name is None:
            return parsed
        return replace(parsed, intent="emotion", word=name, basic=self.basics[name], match=LABEL_MATCH,
                       intensity=parsed.intensity, negated=False, question=None, unknown_word=None, choices=())
