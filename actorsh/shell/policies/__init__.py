"""Search policies beyond the paper's: usable in the shell (``--policy NAME``) and in ``actorsh eval``.

A policy sees only what the shell has (DESIGN §4): the corpus, the model, the lexicon, the
generator as a black box and the person's words — never the simulated users, their
perception (:mod:`actorsh.evaluate.percept`) or the targets. ``tests/shell/test_policy_imports.py``
checks it on the import graph: no module reachable from a registered policy is under
``actorsh.evaluate``.

Modules, one job each:

* :mod:`~actorsh.shell.policies.belief` — ``belief``: feedback as rank constraints on a belief over corpus walks
* :mod:`~actorsh.shell.policies.synth` — ``synth``: the same over in-between points of parameter space
* :mod:`~actorsh.shell.policies.prior` — where a word's walk lies in parameter space, estimated from the corpus
* :mod:`~actorsh.shell.policies.geometry` — the shell's own metric over the generator's controls, answer bands
* :mod:`~actorsh.shell.policies.steer` — ``steer``, ``steer-corpus``: a particle belief over parameter space

Registration is lazy: a policy's module is imported when the first instance is made, so the
shell starts as fast as before.
"""

from __future__ import annotations

import importlib
from typing import Any

from actorsh.shell.search import register_policy

FACTORIES: dict[str, tuple[str, str]] = {
    "belief": ("actorsh.shell.policies.belief", "BeliefPolicy"),
    "synth": ("actorsh.shell.policies.synth", "SynthPolicy"),
    "steer": ("actorsh.shell.policies.steer", "SteerPolicy"),
    "steer-corpus": ("actorsh.shell.policies.steer", "SteerCorpusPolicy"),
}
"""Policy name → (module, class) of every policy this package registers."""


class LazyFactory:
    """A policy factory that imports its module on first use.

    Attributes
    ----------
    module, attribute
        Where the policy class lives (the import-graph test reads :attr:`module`).
    """

    def __init__(self, module: str, attribute: str) -> None:
        self.module = module
        self.attribute = attribute

    def resolve(self) -> Any:
        """The policy class."""
        return getattr(importlib.import_module(self.module), self.attribute)

    def __call__(self, space: Any, seed: int | None = None) -> Any:
        return self.resolve()(space, seed)


for _name, (_module, _attribute) in FACTORIES.items():
    register_policy(_name, LazyFactory(_module, _attribute))
