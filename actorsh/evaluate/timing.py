"""The time a search takes a person: a documented seconds-per-turn model.

For every walk shown the person watches :data:`WATCH_CYCLES` gait cycles of it (its own
cycle duration) and takes :data:`JUDGE_SECONDS` to decide; for every line typed they think
(:data:`THINK_WORD_SECONDS` before the emotion word, :data:`THINK_LINE_SECONDS` before a
feedback phrase, 決定 or an answer) and type :data:`CHAR_SECONDS` per character (kana input
with conversion). The time to the target runs from the first keystroke of the word to the
「決定」 (included); the satisfaction digit after it is not part of it.
"""

from __future__ import annotations

WATCH_CYCLES = 2.0
JUDGE_SECONDS = 1.5
THINK_WORD_SECONDS = 2.0
THINK_LINE_SECONDS = 0.5
CHAR_SECONDS = 0.4


def watch_seconds(cycle_seconds: float) -> float:
    """Watching and judging one walk."""
    return WATCH_CYCLES * cycle_seconds + JUDGE_SECONDS


def typing_seconds(text: str, first: bool = False) -> float:
    """Thinking and typing one line (``first``: the emotion word that starts a search)."""
    return (THINK_WORD_SECONDS if first else THINK_LINE_SECONDS) + CHAR_SECONDS * len(text)
