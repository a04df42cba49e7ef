"""Class sets, their letters, and the paper's 2/3–1/3 cluster-label rule."""

from __future__ import annotations

from collections import Counter
from typing import Iterable, Mapping, Sequence

BASIC_EMOTIONS: tuple[str, ...] = ("joy", "sad", "angry", "fear")
"""The paper's four basic emotions, in the order of its figures (J, S, A, F)."""

BASIC_LETTERS: dict[str, str] = {"joy": "J", "sad": "S", "angry": "A", "fear": "F"}


def class_order(labels: Iterable[str]) -> tuple[str, ...]:
    """The classes of a label set in display order.

    The four basic emotions come first in the paper's order (all four are listed whenever
    every label is one of them, even if a class is empty); other label sets are sorted.
    """
    present = set(labels)
    if present <= set(BASIC_EMOTIONS):
        return BASIC_EMOTIONS
    basic = [name for name in BASIC_EMOTIONS if name in present]
    return tuple(basic + sorted(present - set(BASIC_EMOTIONS)))


def class_letters(classes: Sequence[str]) -> dict[str, str]:
    """A short upper-case tag per class.

    Basic emotions get J/S/A/F; any other class its first letter, upper-cased. Where first
    letters collide, the colliding classes get their shortest distinct prefix instead
    (``surprise``/``sad`` → ``SU``/``SA``), so tags stay unambiguous.
    """
    letters: dict[str, str] = {}
    others = [name for name in classes if name not in BASIC_LETTERS]
    taken = {BASIC_LETTERS[name] for name in classes if name in BASIC_LETTERS}
    for name in classes:
        if name in BASIC_LETTERS:
            letters[name] = BASIC_LETTERS[name]
    for name in others:
        length = 1
        while True:
            tag = name[:length].upper() or "?"
            rivals = [o for o in others if o != name and o[:length].upper() == tag]
            if (tag not in taken and not rivals) or length >= len(name):
                break
            length += 1
        letters[name] = tag
    return letters


def label_counts(member_labels: Iterable[str], classes: Sequence[str]) -> dict[str, int]:
    """How many members carry each class, in ``classes`` order (zeros included)."""
    counter = Counter(member_labels)
    return {name: int(counter.get(name, 0)) for name in classes}


def cluster_label(counts: Mapping[str, int], letters: Mapping[str, str]) -> str:
    """The paper's label of one cluster.

    ``"J"`` when one class holds ≥ 2/3 of the members, ``"(J)"`` when the most frequent class
    holds ≥ 1/3 and < 2/3, ``""`` otherwise (and for an empty cluster). Ties between equally
    frequent classes go to the one listed first in ``counts``. Integer arithmetic: no
    rounding at exactly 2/3 or 1/3.
    """
    size = sum(counts.values())
    if size == 0:
        return ""
    best = max(counts, key=lambda name: counts[name])  # first of the maxima
    top = counts[best]
    if 3 * top >= 2 * size:
        return letters[best]
    if 3 * top >= size:
        return f"({letters[best]})"
    return ""
