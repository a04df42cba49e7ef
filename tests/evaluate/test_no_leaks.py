"""No leaks, at run time: every policy's walks are a function of the typed lines alone.

For every policy the shell registers (not a list kept here), a simulated person searches;
a spy on the person and target objects records any read from outside the study; then the
lines typed are replayed into a fresh session and must bring the same walks.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
import pytest

from actorsh.evaluate import targets as targets_module
from actorsh.evaluate import users as users_module
from actorsh.evaluate.people import KINDS
from actorsh.evaluate.study import run_search
from actorsh.evaluate.targets import make_targets


def _registered() -> list[str]:
    import actorsh.cli as cli
    from actorsh.shell.search import POLICIES

    cli.build_parser()
    return sorted(POLICIES)


@pytest.mark.slow
@pytest.mark.parametrize("name", _registered())
def test_walks_depend_on_the_lines_only(inputs: Any, name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from actorsh.shell.search import make_policy
    from actorsh.shell.session import Session

    touched: list[str] = []

    def spy(cls: Any) -> None:
        original = cls.__getattribute__

        def get(self: Any, attr: str) -> Any:
            caller = sys._getframe(1).f_globals.get("__name__", "")
            if not caller.startswith(("actorsh.evaluate", "tests.", "numpy", "dataclasses", "copy", "builtins")):
                touched.append(f"{caller}: {cls.__name__}.{attr}")
            return original(self, attr)

        monkeypatch.setattr(cls, "__getattribute__", get)

    space = inputs.spaces[True]
    person = users_module.make_user("u", np.random.default_rng(3))
    row = make_targets(inputs.lexicon, 1, 2, np.random.SeedSequence([21]))[0]
    policy = make_policy(name, space, 4)
    session = Session(space, policy, inputs.lexicon, None, parse=inputs.parse)
    original_walks: list[int | None] = []
    handle = session.handle

    def recording(text: str) -> Any:
        turn = handle(text)
        original_walks.append(turn.walk)
        return turn

    session.handle = recording  # type: ignore[method-assign]
    spy(users_module.SimulatedUser)
    spy(targets_module.Target)
    records = [run_search(session, person, KINDS["strict"], t, t.word, t.basic, inputs.bank, inputs.lexicon,
                          inputs.phrasings, np.random.default_rng(5), 6, getattr(policy, "synthesised_walk", None))
               for t in row]
    monkeypatch.undo()
    assert not touched, touched[:5]
    replay = Session(space, make_policy(name, space, 4), inputs.lexicon, None, parse=inputs.parse)
    shown = [replay.handle(line).walk for record in records for line in record.texts]
    assert shown == original_walks and any(w is not None for w in shown)
