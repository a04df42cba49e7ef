"""The whole study: people × kinds × targets × systems, each search through a real Session.

A *system* is a tree (I = unweighted, II = F-weighted) and a search policy (``paper`` by
default; ``I+NAME`` / ``II+NAME`` for another of the shell's policies). A *cell* is one kind
of person (:data:`~actorsh.evaluate.people.PEOPLE_KINDS`) searching for one kind of target
(:data:`~actorsh.evaluate.targets.TARGET_KINDS`).

Every seed draws new people (:func:`~actorsh.evaluate.users.make_users`) and new targets,
each generated once and shared by every system and every kind of person; every person is
run as every kind. Within a seed every system meets the same people, the same targets and
the same random streams (common random numbers), so differences between systems are
differences of the systems, and they are paired (:mod:`actorsh.evaluate.bootstrap`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Callable, Sequence

import numpy as np

from actorsh.evaluate.bank import WalkBank, corpus_properties
from actorsh.evaluate.changed import make_changed_targets
from actorsh.evaluate.comparison import comparison_score, comparison_walks
from actorsh.evaluate.defaults import BASE_SEED, DEFAULT_TARGET_KINDS, N_PEOPLE, N_SEEDS, N_TARGETS
from actorsh.evaluate.mocap import assign_clips
from actorsh.evaluate.people import KINDS, PEOPLE_KINDS, word_for_clip  # noqa: F401
from actorsh.evaluate.phrasings import Phrasings, load_phrasings
from actorsh.evaluate.study import DEFAULT_MAX_TURNS, SearchRecord, run_search  # noqa: F401 — re-exported
from actorsh.evaluate.targets import Target, make_targets
from actorsh.evaluate.users import SimulatedUser, make_users, true_distance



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


def baseline(system: System) -> str:
    """The paper's system on the same tree (``I`` or ``II``)."""
    return "II" if system.weighted else "I"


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
    """Everything a study reads: lexicon, corpus, search spaces, walk properties, phrasings."""

    lexicon: Any
    corpus: Any
    spaces: dict[bool, Any]
    bank: WalkBank
    phrasings: Phrasings
    parse: Callable[..., Any]
    word_looks: dict[str, np.ndarray] = field(default_factory=dict)
    word_basics: dict[str, str] = field(default_factory=dict)


def memo_parse(lexicon: Any) -> Callable[..., Any]:
    """The real parser (:func:`~actorsh.nlu.instruction.parse_instruction`), remembered per text.

    Simulated people learn nothing into a lexicon (``user_lexicon`` is ``None``), so the parse
    of a text never changes within a study; the same text is parsed once.
    """
    from actorsh.nlu.instruction import parse_instruction

    @lru_cache(maxsize=None)
    def cached(text: str) -> Any:
        return parse_instruction(text, lexicon, None, trace=False)

    def parse(text: str, lex: Any, user_lexicon: Any = None, trace: bool = False) -> Any:
        if lex is lexicon and user_lexicon is None and not trace:
            return cached(text)
        return parse_instruction(text, lex, user_lexicon, trace=trace)

    return parse


def shipped_inputs() -> Inputs:
    """The shipped lexicon, corpus and both models (properties cached on disk)."""
    from actorsh.model import default_model
    from actorsh.model.source import shipped_corpus, shipped_lexicon, shipped_source
    from actorsh.shell.search import SearchSpace

    corpus, lexicon = shipped_corpus(), shipped_lexicon()
    spaces = {w: SearchSpace.from_corpus(default_model(w), corpus) for w in (False, True)}
    props, seconds = corpus_properties(corpus, shipped_source().key)
    words = np.array([w.word for w in corpus.walks])
    looks = {str(word): props[words == word].mean(axis=0) for word in sorted(set(words.tolist()))}
    basics = {w.word: w.basic for w in corpus.walks}
    return Inputs(lexicon, corpus, spaces, WalkBank(props, seconds), load_phrasings(), memo_parse(lexicon),
                  looks, basics)


@dataclass(frozen=True)
class Design:
    """Who searches for what: kinds of people and targets, how many, seeds, turn limit.

    ``clips`` are the motion-capture targets (:func:`~actorsh.evaluate.mocap.mocap_targets`),
    needed when ``target_kinds`` holds ``mocap``.
    """

    people_kinds: tuple[str, ...] = PEOPLE_KINDS
    target_kinds: tuple[str, ...] = DEFAULT_TARGET_KINDS
    n_people: int = N_PEOPLE
    n_targets: int = N_TARGETS
    n_seeds: int = N_SEEDS
    base_seed: int = BASE_SEED
    max_turns: int = DEFAULT_MAX_TURNS
    clips: tuple[Target, ...] = ()

    @property
    def cells(self) -> list[tuple[str, str]]:
        """``(people kind, target kind)`` of every cell."""
        return [(p, t) for p in self.people_kinds for t in self.target_kinds]

    @property
    def searches(self) -> int:
        """Searches per system."""
        return len(self.cells) * self.n_people * self.n_targets * self.n_seeds


@dataclass(frozen=True)
class Outcome:
    """One search, reduced to what the tables and measures need.

    ``person`` is ``(seed, index)``; ``true`` the noise-free distances of the walks shown,
    ``d_star`` that of the nearest corpus walk, ``fallback`` the mean distance to the corpus
    walks (for a search that showed nothing); ``lines`` ``(meant, understood, own)`` per line
    (:class:`~actorsh.evaluate.study.Line`).
    """

    person: tuple[int, int]
    target: str
    turns: int
    seconds: float
    satisfaction: int
    wins: float
    comparisons: int
    gave_up: bool
    recognised: bool
    true: tuple[float, ...]
    d_star: float
    fallback: float
    lines: tuple[tuple[str, bool, bool], ...] = ()
    found: int | None = None


@dataclass
class StudyResult:
    """Outcomes per ``(system, people kind, target kind)``, all in the same search order."""

    design: Design
    systems: list[System]
    outcomes: dict[tuple[str, str, str], list[Outcome]] = field(default_factory=dict)
    records: dict[tuple[str, str, str], list[SearchRecord]] = field(default_factory=dict)


def make_all_targets(inputs: Inputs, design: Design, s: int) -> dict[str, list[list[Target]]]:
    """Every target kind's targets of replication ``s``: ``kind → [person][target]``."""
    seq = lambda *k: np.random.SeedSequence([design.base_seed, s, *k])  # noqa: E731
    out: dict[str, list[list[Target]]] = {}
    if "fresh" in design.target_kinds:
        out["fresh"] = make_targets(inputs.lexicon, design.n_people, design.n_targets, seq(2), tag=f"{s}:")
    if "changed" in design.target_kinds:
        out["changed"] = make_changed_targets(inputs.lexicon, design.n_people, design.n_targets, seq(5), tag=f"{s}:")
    if "mocap" in design.target_kinds:
        if not design.clips:
            raise ValueError("mocap targets need clips")
        out["mocap"] = assign_clips(list(design.clips), design.n_people, design.n_targets, seq(6))
    return out


def _mind(inputs: Inputs, user: SimulatedUser, target: Target, rng: np.random.Generator) -> tuple[str, str]:
    """The word and basic emotion the person has in mind (a clip's as they name it)."""
    if target.word is not None and target.basic is not None:
        return target.word, target.basic
    word = word_for_clip(user, target.properties, target.basic, inputs.word_looks, inputs.word_basics,
                         inputs.bank.scale, rng)
    return word, target.basic or inputs.word_basics[word]


@dataclass(frozen=True)
class Unit:
    """One person's session on one system in one cell: the unit of work (and of parallelism)."""

    system: System
    people_kind: str
    target_kind: str
    seed: int
    person: int
    user: SimulatedUser
    targets: tuple[Target, ...]
    minds: tuple[tuple[str, str], ...]
    cell_index: tuple[int, int]


def units_of(inputs: Inputs, systems: Sequence[System], design: Design) -> list[Unit]:
    """Every unit of the study, in the order their outcomes are kept."""
    out = []
    for s in range(design.n_seeds):
        people = make_users(design.n_people, np.random.SeedSequence([design.base_seed, s, 1]))
        targets = make_all_targets(inputs, design, s)
        minds = {tk: [[_mind(inputs, user, t, np.random.default_rng([design.base_seed, s, 7, u, i]))
                       for i, t in enumerate(row)] for u, (user, row) in enumerate(zip(people, rows))]
                 for tk, rows in targets.items()}
        for pi, pk in enumerate(design.people_kinds):
            for ti, tk in enumerate(design.target_kinds):
                for system in systems:
                    for u, user in enumerate(people):
                        out.append(Unit(system, pk, tk, s, u, user, tuple(targets[tk][u]),
                                        tuple(minds[tk][u]), (pi, ti)))
    return out


def run_unit(inputs: Inputs, unit: Unit, design: Design) -> list[tuple[Outcome, SearchRecord]]:
    """One person's searches in one session (a fresh policy), with their comparison tests."""
    from actorsh.shell.session import Session

    bank, system, s, u = inputs.bank, unit.system, unit.seed, unit.person
    pi, ti = unit.cell_index
    space = inputs.spaces[system.weighted]
    policy = make_policy(system.policy, space, design.base_seed * 7919 + s * 131 + u)
    session = Session(space, policy, inputs.lexicon, None, parse=inputs.parse)
    noise = np.random.default_rng(np.random.SeedSequence([design.base_seed, s, 3, u, pi, ti]))
    synthesised = getattr(policy, "synthesised_walk", None)
    anchor = getattr(policy, "anchor", None)
    out = []
    for t, (target, (word, basic)) in enumerate(zip(unit.targets, unit.minds)):
        record = run_search(session, unit.user, KINDS[unit.people_kind], target, word, basic, bank, inputs.lexicon,
                            inputs.phrasings, noise, design.max_turns, synthesised)
        pick = np.random.default_rng(np.random.SeedSequence([design.base_seed, s, 4, u, t, pi, ti]))
        wins, total = _compare(record, unit.user, space, bank, synthesised, anchor, pick)
        d = true_distance(unit.user.weights, target.properties, bank.properties, bank.scale)
        out.append((Outcome((s, u), target.id, record.turns, record.seconds, record.satisfaction, wins, total,
                            record.gave_up, record.recognised, record.true, float(d.min()), float(d.mean()),
                            tuple((line.meant, line.understood, line.own) for line in record.lines), record.found),
                    record))
    return out


def run_study(inputs: Inputs, systems: Sequence[System], design: Design,
              progress: Callable[[int], None] | None = None, workers: int = 1) -> StudyResult:
    """Run every search of the study (module docstring); ``progress(n)`` after each unit's ``n`` searches.

    ``workers`` > 1 runs the units in that many processes (:mod:`actorsh.evaluate.workers`);
    the numbers are the same for any number of workers.
    """
    from actorsh.evaluate.workers import execute

    result = StudyResult(design, list(systems))
    for system in systems:
        for pk, tk in design.cells:
            result.outcomes[(system.name, pk, tk)] = []
            result.records[(system.name, pk, tk)] = []
    units = units_of(inputs, systems, design)
    for unit, pairs in zip(units, execute(inputs, units, design, workers, progress or (lambda n: None))):
        key = (unit.system.name, unit.people_kind, unit.target_kind)
        for outcome, record in pairs:
            result.outcomes[key].append(outcome)
            result.records[key].append(record)
    return result


def _compare(record: SearchRecord, user: SimulatedUser, space: Any, bank: WalkBank, synthesised: Any, anchor: Any,
             pick: np.random.Generator) -> tuple[float, int]:
    """The 44-walk comparison test of a search's found walk (``(0, 0)`` when nothing was found)."""
    if record.found is None:
        return 0.0, 0
    found = record.found
    home = found if found < bank.n_corpus else int(anchor(found))
    others = comparison_walks(space.cluster18, space.cluster18[home], found if found < bank.n_corpus else None, pick)
    found_props, _ = bank.of(found, synthesised)
    return comparison_score(user, record.imagined, found_props, bank.properties[others], bank.scale, pick)
