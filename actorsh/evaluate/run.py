"""The whole study: users × targets × systems × seeds, each search through a real Session.

A *system* is a tree (I = unweighted, II = F-weighted) and a search policy (``paper`` by
default; ``I+belief`` … for another policy). Every seed replicates the study with new users
(:func:`~actorsh.evaluate.users.make_users`), new targets
(:func:`~actorsh.evaluate.targets.make_targets`, each generated once and shared by every
system) and new noise; within a seed every system meets the same users, the same targets
and the same judgement-noise streams (common random numbers), so differences between systems
are differences of the systems.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from actorsh.evaluate.bank import WalkBank, corpus_properties
from actorsh.evaluate.comparison import comparison_score, comparison_walks
from actorsh.evaluate.study import DEFAULT_MAX_TURNS, SearchRecord, run_search
from actorsh.evaluate.tables import Outcome, system_table
from actorsh.evaluate.targets import make_targets
from actorsh.evaluate.users import make_users

N_USERS = 7
N_TARGETS = 8
N_SEEDS = 5
BASE_SEED = 2006
"""Default study seed (each replication ``s`` uses ``SeedSequence([BASE_SEED, s, …])``)."""


@dataclass(frozen=True)
class System:
    """A tree and a policy: ``I`` / ``II`` (paper policy) or ``I+NAME`` / ``II+NAME``."""

    name: str
    weighted: bool
    policy: str


def systems_for(policies: Sequence[str]) -> list[System]:
    """Systems I and II with the paper's policy, then both trees with every other policy."""
    out = [System("I", False, "paper"), System("II", True, "paper")]
    for policy in policies:
        if policy != "paper":
            out += [System(f"I+{policy}", False, policy), System(f"II+{policy}", True, policy)]
    return out


def policy_names() -> list[str]:
    """Policies a study can run: the shell's (:data:`actorsh.shell.search.POLICIES`) and :data:`EXTRA_POLICIES`."""
    from actorsh.shell.search import POLICIES

    return sorted({*POLICIES, *EXTRA_POLICIES})


EXTRA_POLICIES: dict[str, Any] = {}
"""Study-only policies (``name → factory(space, seed)``), e.g. the labelled oracles of
``benchmarks/``; never registered with the shell."""


def make_policy(name: str, space: Any, seed: int | None) -> Any:
    """A policy by name, from :data:`EXTRA_POLICIES` or the shell's registry (``KeyError`` if unknown)."""
    from actorsh.shell.search import POLICIES

    factory = EXTRA_POLICIES.get(name) or POLICIES[name]
    return factory(space, seed)


@dataclass
class Inputs:
    """Everything a study reads: lexicon, corpus, search spaces, walk properties."""

    lexicon: Any
    corpus: Any
    spaces: dict[bool, Any]
    bank: WalkBank


def shipped_inputs() -> Inputs:
    """The shipped lexicon, corpus and both models (properties cached on disk)."""
    from actorsh.model import default_model
    from actorsh.model.source import shipped_corpus, shipped_lexicon, shipped_source
    from actorsh.shell.search import SearchSpace

    corpus, lexicon = shipped_corpus(), shipped_lexicon()
    spaces = {w: SearchSpace.from_corpus(default_model(w), corpus) for w in (False, True)}
    props, seconds = corpus_properties(corpus, shipped_source().key)
    return Inputs(lexicon, corpus, spaces, WalkBank(props, seconds))


@dataclass
class StudyResult:
    """Per system: the outcomes of every seed, and the raw search records."""

    systems: list[System]
    outcomes: dict[str, list[list[Outcome]]] = field(default_factory=dict)
    records: dict[str, list[list[SearchRecord]]] = field(default_factory=dict)

    def tables(self) -> dict[str, dict[str, object]]:
        """:func:`~actorsh.evaluate.tables.system_table` of every system."""
        return {s.name: system_table(self.outcomes[s.name]) for s in self.systems}


def run_study(inputs: Inputs, systems: Sequence[System], *, n_users: int = N_USERS, n_targets: int = N_TARGETS,
              n_seeds: int = N_SEEDS, base_seed: int = BASE_SEED, max_turns: int = DEFAULT_MAX_TURNS
              ) -> StudyResult:
    """Run every search of the study (see the module docstring)."""
    from actorsh.shell.session import Session

    result = StudyResult(list(systems))
    for system in systems:
        result.outcomes[system.name] = []
        result.records[system.name] = []
    bank = inputs.bank
    for s in range(n_seeds):
        users = make_users(n_users, np.random.SeedSequence([base_seed, s, 1]))
        targets = make_targets(inputs.lexicon, n_users, n_targets, np.random.SeedSequence([base_seed, s, 2]))
        for system in systems:
            space = inputs.spaces[system.weighted]
            outcomes: list[Outcome] = []
            records: list[SearchRecord] = []
            for u, (user, row) in enumerate(zip(users, targets)):
                policy = make_policy(system.policy, space, base_seed * 7919 + s * 131 + u)
                session = Session(space, policy, inputs.lexicon, None)
                noise = np.random.default_rng(np.random.SeedSequence([base_seed, s, 3, u]))
                synthesised = getattr(policy, "synthesised_walk", None)
                anchor = getattr(policy, "anchor", None)
                for t, target in enumerate(row):
                    record = run_search(session, user, target, bank, inputs.lexicon, noise, max_turns, synthesised)
                    records.append(record)
                    pick = np.random.default_rng(np.random.SeedSequence([base_seed, s, 4, u, t]))
                    if record.found is None:
                        wins, total = 0.0, 0
                    else:
                        home = record.found if record.found < bank.n_corpus else int(anchor(record.found))  # type: ignore[misc]
                        others = comparison_walks(space.cluster18, space.cluster18[home],
                                                  record.found if record.found < bank.n_corpus else None, pick)
                        found_props, _ = bank.of(record.found, synthesised)
                        wins, total = comparison_score(user, target.properties, found_props,
                                                       bank.properties[others], bank.scale, pick)
                    outcomes.append(Outcome(record.turns, record.seconds, record.satisfaction, wins, total,
                                            record.gave_up, record.recognised))
            result.outcomes[system.name].append(outcomes)
            result.records[system.name].append(records)
    return result
