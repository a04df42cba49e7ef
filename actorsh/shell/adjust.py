"""``adjust``: the walk on stage with some generator parameters changed (beyond the paper).

「もっとゆっくり」「大股で」「背筋を伸ばして」 change the *current* walk: its generator
parameters (a corpus walk's row, or a synthesising policy's walk) plus **offsets**, one step
being :data:`STEP_SHARE` of the parameter's range (``actorsh walk --list``) times the line's
degree (もうちょっと 0.7, かなり 1.3). The offsets hold for the rest of the search — every walk
the policy shows next is shown with them — until a new feeling is named; undo restores them.

An adjusted walk is synthesised: it gets its own index (≥ :data:`BASE_INDEX`, so it never meets
a corpus walk or a policy's own synthesised index), id ``sNNNN`` (numbered from ``s0001``, or
from ``s5001`` beside a policy that synthesises walks of its own), the labels and clusters of
the walk it was made from, and ``"synthesised": true`` in its JSON (README changelog). The
same base walk with the same offsets is always the same index. Walks of an imported library
are clips: they cannot be regenerated, and :meth:`Adjuster.can_adjust` says so.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Mapping

from actorsh.i18n import tr


STEP_SHARE = 0.12
"""One step of an adjustment, as a share of the parameter's range (speed: 0.2 m/s)."""
BASE_INDEX = 1 << 40
"""Adjusted walks are numbered from here (far above any corpus or policy index)."""
SYNTHESISING_FIRST_ID = 5001
"""First ``sNNNN`` number of adjusted walks when the policy synthesises walks too."""

Source = Callable[[int], "tuple[Mapping[str, float], int] | None"]


@dataclass(frozen=True)
class _Adjusted:
    base: int
    params: dict[str, float]
    seed: int
    number: int


def _specs() -> Any:
    from actorsh.motion.params import SPEC_BY_NAME  # imported on first use: numpy is not needed before

    return SPEC_BY_NAME


def clamp_param(name: str, value: float) -> float:
    """``value`` inside the range of parameter ``name``."""
    spec = _specs()[name]
    return round(min(spec.high, max(spec.low, value)), 4)


class Adjuster:
    """The adjusted walks of one session.

    Parameters
    ----------
    source
        ``walk index → (generator parameters, seed)`` for the walks the policy presents
        (corpus rows, a synthesising policy's walks), or ``None`` when walks are clips.
    synthesising
        The policy synthesises walks of its own (ids then start at ``s5001``).
    """

    def __init__(self, source: Source | None, *, synthesising: bool = False) -> None:
        self.source = source
        self._walks: dict[int, _Adjusted] = {}
        self._index: dict[tuple[int, tuple[tuple[str, float], ...]], int] = {}
        self._first = SYNTHESISING_FIRST_ID if synthesising else 1

    @property
    def can_adjust(self) -> bool:
        """Whether walks can be regenerated with other parameters (not for a clip library)."""
        return self.source is not None

    def owns(self, walk: int | None) -> bool:
        """Whether ``walk`` is an adjusted walk of this session."""
        return walk is not None and walk in self._walks

    def base(self, walk: int) -> int:
        """The walk an adjusted walk was made from (itself for any other walk)."""
        found = self._walks.get(walk)
        return walk if found is None else found.base

    def params(self, walk: int) -> tuple[dict[str, float], int] | None:
        """Generator parameters and seed of any walk, ``None`` when it cannot be regenerated."""
        found = self._walks.get(walk)
        if found is not None:
            return dict(found.params), found.seed
        if self.source is None:
            return None
        got = self.source(walk)
        if got is None:
            return None
        params, seed = got
        return {name: float(params[name]) for name in _specs()}, int(seed)

    def add_steps(self, offsets: Mapping[str, float], steps: Mapping[str, float], walk: int) -> dict[str, float]:
        """``offsets`` plus ``steps`` (in steps), kept inside each parameter's range for ``walk``'s base."""
        base = self.params(self.base(walk))
        result = dict(offsets)
        for name, count in steps.items():
            spec = _specs()[name]
            wanted = result.get(name, 0.0) + count * STEP_SHARE * (spec.high - spec.low)
            if base is not None:  # no offset beyond the range: the next step back is felt at once
                origin = base[0][name]
                wanted = clamp_param(name, origin + wanted) - origin
            result[name] = round(wanted, 4)
        return {k: v for k, v in result.items() if v != 0.0}

    def dress(self, walk: int, offsets: Mapping[str, float]) -> int:
        """``walk`` (its base) with ``offsets``: the adjusted walk's index, or ``walk`` when none apply."""
        base = self.base(walk)
        if not offsets:
            return base
        got = self.params(base)
        if got is None:
            return base
        params, seed = got
        for name, delta in offsets.items():
            params[name] = clamp_param(name, params[name] + delta)
        key = (base, tuple(sorted((k, round(v, 4)) for k, v in offsets.items())))
        index = self._index.get(key)
        if index is None:
            index = BASE_INDEX + len(self._walks)
            self._walks[index] = _Adjusted(base, params, seed, self._first + len(self._walks))
            self._index[key] = index
        return index

    def applied(self, before: int | None, after: int) -> dict[str, float]:
        """Parameter changes from walk ``before`` to ``after`` (only those that changed)."""
        if before is None:
            return {}
        old, new = self.params(before), self.params(after)
        if old is None or new is None:
            return {}
        return {name: round(new[0][name] - old[0][name], 4) for name in _specs()
                if abs(new[0][name] - old[0][name]) > 1e-9}

    def synthesised_walk(self, index: int) -> tuple[dict[str, float], int]:
        """Generator parameters and seed of an adjusted walk (for rendering it)."""
        found = self._walks[index]
        return dict(found.params), found.seed

    def describe(self, index: int, base_info: dict[str, Any]) -> dict[str, Any]:
        """``motion_info`` of an adjusted walk from that of its base walk."""
        found = self._walks[index]
        return {**base_info, "id": f"s{found.number:04d}", "synthesised": True}


def at_bound_message(steps: Mapping[str, float]) -> str:
    """The answer to a change the walk cannot take: which parameters are already at their end."""
    from actorsh.motion.params import SPEC_BY_NAME

    ends = [(SPEC_BY_NAME[name], delta > 0) for name, delta in steps.items() if delta]
    # the parameter's name without its explanation in brackets: 「歩幅÷歩調はもう最大です」
    ja = "、".join(f"{spec.ja.split('（')[0]}はもう{'最大' if up else '最小'}" for spec, up in ends)
    en = "; ".join(f"{spec.en.split(':')[0]} is already at its {'maximum' if up else 'minimum'}" for spec, up in ends)
    return tr(f"{ja}です（生成器の範囲の端）。これ以上は変えられません。" if ja else "これ以上は変えられません（生成器の範囲の端です）。",
              f"{en} (the generator's range ends there)." if en else "That is as far as the generator goes.")
