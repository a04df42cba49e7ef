"""The paper's search policy (its §3): which walk to present for a word and for feedback.

Every choice the paper leaves open is stated in :class:`PaperPolicy`'s docstring and in
``docs/shell.md`` §2. Terms: a *search* starts with an emotion word (or basic emotion) and
lasts until the next one; within a search no rejected walk — and no cluster rejected by
「全然違う」 (18) or 「ちょっと違う」 (72) — is presented again. Walk indices are corpus order.
"""

from __future__ import annotations

import random
import statistics
from dataclasses import dataclass, field
from typing import Callable, Iterable, Sequence

from actorsh.i18n import tr
from actorsh.shell.search import FEEDBACK_KINDS, SearchSpace, StatePolicy, Step, register_policy

_Note = tuple[str, str]
"""(exhaustion code or "", message) collected while a move runs."""


@dataclass
class _State:
    word: str | None = None
    basic: str | None = None
    intensity: float = 1.0
    reference: float | None = None
    current: int | None = None
    rejected: set[int] = field(default_factory=set)
    rejected18: set[int] = field(default_factory=set)
    rejected72: set[int] = field(default_factory=set)
    direction: int = 0


class PaperPolicy(StatePolicy):
    """The search of the paper's §3, with actorsh's choices where the paper is silent.

    * **Start** (a word): the walks labelled with the word; when the corpus has none, the
      walks of its basic emotion. From the 18-cluster holding most of them (ties: the
      leftmost in leaf order) one is chosen at random (seeded). The walk shown right now is
      not chosen again when the pool has another.
    * **全然違う** (coarse): the current 18-cluster is rejected. Next, the unrejected
      18-cluster holding most unrejected walks of the word; if none, of the basic emotion;
      if none, any walk. Ties: the cluster nearest in leaf order.
    * **ちょっと違う** (medium): the current 72-cluster is rejected. Next, a sibling 72-cluster
      inside the current 18-cluster — word walks first, then basic, then any — the nearest
      in leaf order. When the 18-cluster has none left: "exhausted", and the nearest
      72-cluster outside it (same tiers).
    * **惜しい** (fine): the unrejected walk nearest in leaf order inside the current
      72-cluster (distance 1, 2, …; ties at random); when none: "exhausted", the nearest
      unrejected walk in leaf order anywhere.
    * **Degree** (もっと… / 少し…, factor ``f`` ≠ 1): a reference intensity ``r`` (the
      shown walk's corpus intensity when it has the searched basic emotion, else the median
      over the searched walks) and a goal ``r·f``; every pool is narrowed to walks with
      intensity ≥ the goal (``f`` > 1) or ≤ it (``f`` < 1), or to its most / least intense
      walks when none qualifies. The factor holds until the next word.
    * **Refine** (「いい感じ、もう少し」, DESIGN §3 ``refine``; beyond the paper): the last move
      went the right way, so go on that way, finer: the unrejected walk nearest in leaf order
      on the side the last move went (left or right), inside the current 72-cluster first,
      then anywhere; with no last move, or nothing on that side, it is 「惜しい」. With a degree
      (「いい感じ、もう少し強く」) only the walks on the asked side of the goal intensity count.
    * **Everything rejected**: cluster rejections are lifted first (message), then walk
      rejections (message); the search goes on.

    Parameters
    ----------
    space
        The tree and labels.
    seed
        Seeds the random choices; the same seed and instructions give the same walks.
    """

    name = "paper"
    feedback_kinds = (*FEEDBACK_KINDS, "refine")
    """The feedback this policy moves on (the session sends ``fine`` for others' ``refine``)."""

    def __init__(self, space: SearchSpace, seed: int | None = None) -> None:
        self.space = space
        self.rng = random.Random(seed)
        self.state = _State()

    # ------------------------------------------------------------------ protocol
    def start(self, word: str | None, basic: str | None, intensity: float = 1.0, *,
              reject_current: bool = False) -> Step:
        """Begin a search (see the class docstring). ``reject_current`` also bars the shown walk."""
        space, previous = self.space, self.state.current
        messages: list[str] = []
        pool: tuple[int, ...] = ()
        if word is not None:
            pool = space.by_word.get(word, ())
            if not pool and basic is not None and space.by_basic.get(basic):  # promise only a search that can run
                messages.append(tr(f"『{word}』の歩行はコーパスにないので、{_basic_ja(basic)}の歩行から探します。",
                                   f"The corpus has no walk for “{word}”; searching the {basic} walks."))
        if not pool and basic is not None:
            word = None
            pool = space.by_basic.get(basic, ())
        if not pool:  # e.g. a library without fear clips, or imported without --basic-map
            from actorsh.shell.render import holdings_text

            missing = tr(f"{_basic_ja(basic)}の歩行はここにありません。", f"There is no {basic} walk here.") if basic \
                else tr("その気持ちの歩行はここにありません。", "There is no walk for that feeling here.")
            return Step(None, "start", messages=(missing + tr("", " ") + holdings_text(space),))
        reference = self._reference(previous, basic, pool)
        self.state = _State(word=word, basic=basic, intensity=float(intensity), reference=reference,
                            current=previous)
        if reject_current and previous is not None:
            self.state.rejected.add(previous)
        candidates = [i for i in pool if i != previous] or list(pool)
        candidates = self._prefer_intensity(candidates)
        cluster = _most_held(candidates, space.cluster18, near=None)
        chosen = self._choose([i for i in candidates if space.cluster18[i] == cluster])
        return self._present(chosen, "start", [("", m) for m in messages])

    def feedback(self, kind: str, intensity: float | None = None) -> Step:
        """Move per the feedback level (see the class docstring)."""
        if kind not in self.feedback_kinds:
            raise ValueError(f"unknown feedback {kind!r}")
        state = self.state
        if state.current is None:
            return Step(None, kind)
        if intensity is not None and intensity != 1.0:
            state.intensity = float(intensity)
            state.reference = self._reference(state.current, state.basic, self._pool_all())
        current = state.current
        state.rejected.add(current)
        if kind == "coarse":
            state.rejected18.add(self.space.cluster18[current])
            return self._retry(self._coarse)
        if kind == "medium":
            state.rejected72.add(self.space.cluster72[current])
            return self._retry(self._medium)
        if kind == "refine":
            return self._retry(self._refine)
        return self._retry(self._fine)

    def adjust(self, intensity: float) -> Step:
        """Stronger / weaker rendition of the searched emotion, from the most-holding cluster."""
        state = self.state
        if state.current is None:
            return Step(None, "degree")
        state.intensity = float(intensity)
        state.reference = self._reference(state.current, state.basic, self._pool_all())
        state.rejected.add(state.current)

        def degree() -> tuple[int | None, str, list[_Note]]:
            for pool in self._tiers(self._allowed):
                candidates = self._prefer_intensity(pool)
                cluster = _most_held(candidates, self.space.cluster18, near=self.space.cluster18[state.current])
                return self._choose([i for i in candidates if self.space.cluster18[i] == cluster]), "degree", []
            return None, "degree", []

        return self._retry(degree)

    # ------------------------------------------------------------------ the three moves
    def _coarse(self) -> tuple[int | None, str, list[_Note]]:
        space, current = self.space, self.state.current
        assert current is not None
        for pool in self._tiers(self._allowed):
            candidates = self._prefer_intensity(pool)
            cluster = _most_held(candidates, space.cluster18, near=space.cluster18[current])
            return self._choose([i for i in candidates if space.cluster18[i] == cluster]), "18", []
        return None, "18", []

    def _medium(self) -> tuple[int | None, str, list[_Note]]:
        space, current = self.space, self.state.current
        assert current is not None
        home18, home72 = space.cluster18[current], space.cluster72[current]
        inside = lambda i: self._allowed(i) and space.cluster18[i] == home18  # noqa: E731
        outside = lambda i: self._allowed(i) and space.cluster18[i] != home18  # noqa: E731
        for pool in self._tiers(inside):
            return self._nearest_cluster72(pool, home72), "72", []
        notes = [("72", tr("この 18 クラスターの中はもう見尽くしたので、隣のクラスターへ移ります。",
                           "Nothing left inside this 18-cluster; moving to the next one."))]
        for pool in self._tiers(outside):
            return self._nearest_cluster72(pool, home72), "72", notes
        return None, "72", notes

    def _fine(self, prefer: bool = False) -> tuple[int | None, str, list[_Note]]:
        """惜しい; ``prefer``: only walks on the asked side of a degree given (refine, beyond the paper)."""
        space, current = self.space, self.state.current
        assert current is not None
        narrow = self._prefer_intensity if prefer else (lambda pool: pool)
        home72 = space.cluster72[current]
        inside = narrow([i for i in space.leaf_order if space.cluster72[i] == home72 and self._allowed(i)])
        if inside:
            return self._nearest_walk(inside, current), "leaf", []
        notes = [("leaf", tr("この 72 クラスターの中はもう見尽くしたので、隣の歩行へ移ります。",
                             "Nothing left inside this 72-cluster; moving to the next walk."))]
        outside = narrow([i for i in space.leaf_order if self._allowed(i)])
        if outside:
            return self._nearest_walk(outside, current), "leaf", notes
        return None, "leaf", notes

    def _refine(self) -> tuple[int | None, str, list[_Note]]:
        space, state = self.space, self.state
        current = state.current
        assert current is not None
        if state.direction:
            side = lambda i: (space.rank[i] - space.rank[current]) * state.direction > 0  # noqa: E731
            home72 = space.cluster72[current]
            for pool in ([i for i in space.leaf_order if space.cluster72[i] == home72 and self._allowed(i) and side(i)],
                         [i for i in space.leaf_order if self._allowed(i) and side(i)]):
                pool = self._prefer_intensity(pool)  # 「いい感じ、もう少し強く」: that side of the goal intensity
                if pool:
                    return self._nearest_walk(pool, current), "leaf", []
        return self._fine(prefer=True)

    # ------------------------------------------------------------------ helpers
    def _retry(self, move: Callable[[], tuple[int | None, str, list[_Note]]]) -> Step:
        """Run a move; when nothing is left, lift cluster rejections, then walk rejections."""
        state = self.state
        chosen, level, notes = move()
        if chosen is None:
            state.rejected18.clear()
            state.rejected72.clear()
            notes = [("clusters", tr("候補のクラスターをすべて見たので、もう一度全体から探します。",
                                     "Every cluster has been shown; searching all of them again."))]
            chosen, level, more = move()
            notes += more
        if chosen is None:
            state.rejected = {state.current} if state.current is not None else set()
            notes += [("walks", tr("候補の歩行をすべて見せました。最初から見直します。",
                                   "Every walk has been shown; starting over."))]
            chosen, level, more = move()
            notes += more
        return self._present(chosen, level, notes)

    def _present(self, chosen: int | None, level: str, notes: Sequence[_Note]) -> Step:
        if chosen is not None:
            previous = self.state.current
            if previous is not None and chosen != previous:
                self.state.direction = 1 if self.space.rank[chosen] > self.space.rank[previous] else -1
            self.state.current = chosen
        exhausted = tuple(dict.fromkeys(code for code, _ in notes if code))
        return Step(chosen, level, exhausted, tuple(dict.fromkeys(text for _, text in notes)))

    def _allowed(self, index: int) -> bool:
        state, space = self.state, self.space
        return (index not in state.rejected and space.cluster18[index] not in state.rejected18
                and space.cluster72[index] not in state.rejected72)

    def _pool_all(self) -> tuple[int, ...]:
        state, space = self.state, self.space
        if state.word is not None and state.word in space.by_word:
            return space.by_word[state.word]
        if state.basic is not None:
            return space.by_basic.get(state.basic, ())
        return space.leaf_order

    def _tiers(self, keep: Callable[[int], bool]) -> Iterable[list[int]]:
        """Non-empty pools, in order: walks of the word, of the basic emotion, any walk."""
        state, space = self.state, self.space
        seen: set[tuple[int, ...]] = set()
        sources: list[Sequence[int]] = []
        if state.word is not None:
            sources.append(space.by_word.get(state.word, ()))
        if state.basic is not None:
            sources.append(space.by_basic.get(state.basic, ()))
        sources.append(space.leaf_order)
        for source in sources:
            pool = [i for i in source if keep(i)]
            key = tuple(pool)
            if pool and key not in seen:
                seen.add(key)
                yield pool

    def _reference(self, shown: int | None, basic: str | None, pool: Sequence[int]) -> float | None:
        space = self.space
        if shown is not None and basic is not None and space.basics[shown] == basic:
            return space.intensities[shown]
        if not pool:
            return None
        return float(statistics.median(space.intensities[i] for i in pool))

    def _prefer_intensity(self, pool: list[int]) -> list[int]:
        """Narrow ``pool`` to the walks on the asked side of the goal intensity."""
        state, space = self.state, self.space
        factor = state.intensity
        if factor == 1.0 or state.reference is None or not pool:
            return pool
        goal = state.reference * factor
        values = [space.intensities[i] for i in pool]
        if factor > 1.0:
            chosen = [i for i, v in zip(pool, values) if v >= goal]
            return chosen or [i for i, v in zip(pool, values) if v == max(values)]
        chosen = [i for i, v in zip(pool, values) if v <= goal]
        return chosen or [i for i, v in zip(pool, values) if v == min(values)]

    def _choose(self, pool: list[int]) -> int | None:
        if not pool:
            return None
        return pool[self.rng.randrange(len(pool))]

    def _nearest_cluster72(self, pool: list[int], home72: int) -> int | None:
        candidates = self._prefer_intensity(pool)
        clusters = sorted({self.space.cluster72[i] for i in candidates}, key=lambda c: (abs(c - home72), c))
        target = clusters[0]
        return self._choose([i for i in candidates if self.space.cluster72[i] == target])

    def _nearest_walk(self, pool: list[int], current: int) -> int | None:
        rank = self.space.rank
        best = min(abs(rank[i] - rank[current]) for i in pool)
        nearest = [i for i in pool if abs(rank[i] - rank[current]) == best]
        return self._choose(self._prefer_intensity(nearest))


def _most_held(pool: Sequence[int], clusters: Sequence[int], near: int | None) -> int | None:
    """The cluster holding most of ``pool``; ties: nearest to ``near`` (or leftmost)."""
    counts: dict[int, int] = {}
    for index in pool:
        counts[clusters[index]] = counts.get(clusters[index], 0) + 1
    if not counts:
        return None
    return min(counts, key=lambda c: (-counts[c], abs(c - near) if near is not None else 0, c))


def _basic_ja(basic: str) -> str:
    from actorsh.nlu.basics import label

    try:
        return label(basic)
    except KeyError:
        return basic


register_policy("paper", PaperPolicy)
