"""Search policies: which walk to present next, given a word and the person's feedback.

This module is the interface — what a policy searches over (:class:`SearchSpace`), what it
decides (:class:`Step`), the :class:`Policy` protocol and the registry (``--policy NAME``,
:data:`POLICIES`, :func:`make_policy`). The paper's policy (§3 of ``reference/paper-ja.md``)
is :class:`actorsh.shell.paper.PaperPolicy`; every choice the paper leaves open is listed in
``docs/shell.md`` §2 and in its docstrings. A policy is a small stateful object behind the
protocol, so another one can be plugged in.

Terms: a *search* starts with an emotion word (or basic emotion) and lasts until the next
one; within a search no rejected walk — and no cluster rejected by 「全然違う」 (18) or
「ちょっと違う」 (72) — is presented again. Walk indices are corpus order (0 … N−1).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol


FEEDBACK_KINDS: tuple[str, ...] = ("coarse", "medium", "fine", "refine")
"""全然違う → 18-cluster level, ちょっと違う → 72-cluster level, 惜しい → adjacent walk;
「いい感じ、もう少し」 (``refine``, DESIGN §3): right direction, go finer — a policy with nothing
better treats it as 惜しい."""


# ---------------------------------------------------------------------------------------
# What a policy searches over


@dataclass(frozen=True)
class SearchSpace:
    """The tree and the labels of the walks it holds.

    Attributes
    ----------
    model
        The :class:`~actorsh.model.EmotionModel` (cuts, leaf order).
    words, basics, intensities
        Corpus labels of every walk, in corpus order (``N`` each).
    """

    model: object
    words: tuple[str, ...]
    basics: tuple[str, ...]
    intensities: tuple[float, ...]
    cluster18: tuple[int, ...] = field(init=False, repr=False)
    cluster72: tuple[int, ...] = field(init=False, repr=False)
    rank: tuple[int, ...] = field(init=False, repr=False)
    leaf_order: tuple[int, ...] = field(init=False, repr=False)
    by_word: dict[str, tuple[int, ...]] = field(init=False, repr=False)
    by_basic: dict[str, tuple[int, ...]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        m = self.model
        n = len(m.ids)  # type: ignore[attr-defined]
        if not (len(self.words) == len(self.basics) == len(self.intensities) == n):
            raise ValueError("labels and model disagree on the number of walks")
        order = tuple(int(i) for i in m.leaf_order)  # type: ignore[attr-defined]
        rank = [0] * n
        for position, index in enumerate(order):
            rank[index] = position
        set_ = object.__setattr__
        set_(self, "cluster18", tuple(int(c) for c in m.cluster18))  # type: ignore[attr-defined]
        set_(self, "cluster72", tuple(int(c) for c in m.cluster72))  # type: ignore[attr-defined]
        set_(self, "rank", tuple(rank))
        set_(self, "leaf_order", order)
        by_word: dict[str, list[int]] = {}
        by_basic: dict[str, list[int]] = {}
        for index in order:  # leaf order, so every pool below is in leaf order too
            by_word.setdefault(self.words[index], []).append(index)
            by_basic.setdefault(self.basics[index], []).append(index)
        set_(self, "by_word", {k: tuple(v) for k, v in by_word.items()})
        set_(self, "by_basic", {k: tuple(v) for k, v in by_basic.items()})

    @classmethod
    def from_corpus(cls, model: object, corpus: object) -> "SearchSpace":
        """The space of a corpus (its walks must be the model's, in the same order)."""
        walks = corpus.walks  # type: ignore[attr-defined]
        if tuple(w.id for w in walks) != tuple(model.ids):  # type: ignore[attr-defined]
            raise ValueError("the model was not built from this corpus")
        return cls(model, tuple(w.word for w in walks), tuple(w.basic for w in walks),
                   tuple(float(w.intensity) for w in walks))

    @property
    def n_walks(self) -> int:
        """``N``."""
        return len(self.words)

    def cluster(self, level: int, index: int) -> int:
        """Cluster id (``1 …``) of walk ``index`` at level 18 or 72."""
        return self.cluster18[index] if level == 18 else self.cluster72[index]


# ---------------------------------------------------------------------------------------
# The interface


@dataclass(frozen=True)
class Step:
    """What a policy decided for one instruction.

    Attributes
    ----------
    walk
        The walk to present now (``None``: nothing could be chosen; the shown walk stays).
    level
        Where the walk was found: ``start`` ``18`` ``72`` ``leaf`` ``degree``.
    exhausted
        What was found used up on the way, in order: ``72`` (no sibling 72-cluster left in
        the 18-cluster), ``leaf`` (no walk left in the 72-cluster), ``clusters`` (every
        cluster rejected: cluster rejections lifted), ``walks`` (every walk rejected: walk
        rejections lifted).
    messages
        Sentences for people (current language) explaining fallbacks and exhaustion.
    """

    walk: int | None
    level: str
    exhausted: tuple[str, ...] = ()
    messages: tuple[str, ...] = ()


class Policy(Protocol):
    """A search policy. One instance serves one shell session."""

    name: str

    @property
    def current(self) -> int | None:
        """The walk presented last (``None`` before the first)."""

    def start(self, word: str | None, basic: str | None, intensity: float = 1.0, *,
              reject_current: bool = False) -> Step:
        """Begin a search for an emotion word (or, with ``word=None``, a basic emotion)."""

    def feedback(self, kind: str, intensity: float | None = None) -> Step:
        """「全然違う」 (``coarse``), 「ちょっと違う」 (``medium``), 「惜しい」 (``fine``),
        「いい感じ、もう少し」 (``refine``)."""

    def adjust(self, intensity: float) -> Step:
        """More or less of the current emotion (もっと / 少し), same word and basic."""

    def snapshot(self) -> object:
        """An opaque copy of the search state (for undo)."""

    def restore(self, state: object) -> None:
        """Return to a state from :meth:`snapshot`."""


class StatePolicy:
    """Undo plumbing shared by policies whose whole search state is one ``self.state`` object
    with a ``current`` field: a snapshot is a copy of it.

    Subclasses set :attr:`state` in ``__init__``; :attr:`deep_snapshots` says whether a
    snapshot must copy deeply (``False`` when the state's arrays are never changed in place).
    """

    state: Any
    deep_snapshots = True

    @property
    def current(self) -> int | None:
        """The walk presented last (``None`` before the first)."""
        return self.state.current

    def snapshot(self) -> object:
        """A copy of the search state (a random generator is not rewound)."""
        return copy.deepcopy(self.state) if self.deep_snapshots else copy.copy(self.state)

    def restore(self, state: object) -> None:
        """Return to a snapshot."""
        if not isinstance(state, type(self.state)):
            raise TypeError(f"not a snapshot of {type(self).__name__}: {type(state).__name__}")
        self.state = copy.deepcopy(state) if self.deep_snapshots else copy.copy(state)


# ---------------------------------------------------------------------------------------
# Registry

POLICIES: dict[str, Callable[[SearchSpace, int | None], Policy]] = {}
"""Policy name → factory ``(space, seed) -> Policy``; ``--policy NAME`` picks one."""


def register_policy(name: str, factory: Callable[[SearchSpace, int | None], Policy]) -> None:
    """Make another policy selectable with ``--policy NAME``."""
    POLICIES[name] = factory


def make_policy(name: str, space: SearchSpace, seed: int | None = None) -> Policy:
    """A new policy by name (``KeyError`` for an unknown one)."""
    return POLICIES[name](space, seed)


# The paper's policy is the default: registered whenever the interface is imported, and so
# are the shell's other policies (lazily: their modules load when one is made).
from actorsh.shell import paper as _paper  # noqa: E402,F401 — registers "paper"
from actorsh.shell import policies as _policies  # noqa: E402,F401 — registers the others
