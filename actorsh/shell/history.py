"""What 「戻して」 goes back to: the moments of the conversation, newest last.

A :class:`Moment` is taken before every change of the walk on stage (the policy's snapshot,
the walk shown, the search's target and gait offsets); :class:`History` keeps at most
:data:`UNDO_LIMIT` of them and finds how far back a walk lies — by a count
(「二つ前に戻して」), to the first, or by the feeling it was searched with
(「さっきの悲しいやつに戻して」). The wording of what undo says stays with the session.
"""

from __future__ import annotations

from dataclasses import dataclass, field

UNDO_LIMIT = 1000
"""How many steps 「戻して」 can go back (each holds a policy snapshot, ≈ 1–2 kB)."""


@dataclass(frozen=True)
class Target:
    """What a search looks for: the word, its basic emotion and how it was matched."""

    word: str | None
    basic: str | None
    match: str | None


@dataclass(frozen=True)
class Moment:
    """What undo restores: the policy's state, the walk on stage, the search, its gait offsets."""

    state: object
    shown: int | None
    target: Target | None
    search: int
    offsets: dict[str, float] = field(default_factory=dict)


class History:
    """The moments before each change of the walk shown, at most ``limit`` (default
    :data:`UNDO_LIMIT`, read when a moment is added), oldest dropped first."""

    def __init__(self, limit: int | None = None) -> None:
        self.limit = limit
        self._moments: list[Moment] = []

    def __len__(self) -> int:
        return len(self._moments)

    def remember(self, moment: Moment) -> None:
        self._moments.append(moment)
        if len(self._moments) > (UNDO_LIMIT if self.limit is None else self.limit):  # not every snapshot forever
            del self._moments[0]

    def forget_last(self) -> None:
        """Drop the newest moment (the change it was taken for did not happen)."""
        self._moments.pop()

    def walks(self) -> int:
        """How many earlier walks undo can go back to."""
        return sum(1 for moment in self._moments if moment.shown is not None)

    def steps_to(self, basic: str, current: int | None) -> int | None:
        """How many walks back the latest one searched with ``basic`` lies (not the walk shown), or ``None``."""
        earlier = [moment for moment in self._moments if moment.shown is not None]
        return next((n for n, moment in enumerate(reversed(earlier), start=1) if moment.target is not None
                     and moment.target.basic == basic and moment.shown != current), None)

    def back(self, walks: int) -> Moment:
        """Pop moments until ``walks`` (≥ 1, ≤ :meth:`walks`) earlier walks are gone; the moment to restore."""
        moment = None
        while walks:
            moment = self._moments.pop()
            if moment.shown is not None:
                walks -= 1
        assert moment is not None
        return moment
