"""The ``proto`` policy: prior from the word's prototype, answers as bands, synthesised walks."""

from __future__ import annotations

import ast
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from actorsh.evaluate import targets as targets_module
from actorsh.evaluate import users as users_module
from actorsh.evaluate.run import make_policy, policy_names, run_study, shipped_inputs, systems_for
from actorsh.evaluate.study import run_search
from actorsh.evaluate.targets import make_targets

POLICY_MODULES = ("proto", "prior", "seen")
PRIVATE = ("actorsh.evaluate.users", "actorsh.evaluate.targets", "actorsh.evaluate.study",
           "actorsh.evaluate.comparison", "actorsh.evaluate.run", "actorsh.evaluate.timing")


@pytest.fixture(scope="module")
def inputs():  # type: ignore[no-untyped-def]
    return shipped_inputs()


def test_policy_modules_import_nothing_of_the_users() -> None:
    folder = Path(__file__).resolve().parents[2] / "actorsh" / "evaluate"
    for name in POLICY_MODULES:
        tree = ast.parse((folder / f"{name}.py").read_text(encoding="utf-8"))
        imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        assert not imported & set(PRIVATE), (name, imported & set(PRIVATE))


def test_policy_never_reads_the_user_or_the_target(inputs, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from actorsh.shell.session import Session

    touched: list[str] = []
    policy_modules = {f"actorsh.evaluate.{m}" for m in POLICY_MODULES}

    def spy(cls):  # type: ignore[no-untyped-def]
        original = cls.__getattribute__

        def get(self, name):  # type: ignore[no-untyped-def]
            caller = sys._getframe(1).f_globals.get("__name__", "")
            if caller in policy_modules:
                touched.append(f"{caller}: {cls.__name__}.{name}")
            return original(self, name)

        monkeypatch.setattr(cls, "__getattribute__", get)

    space = inputs.spaces[True]
    user = users_module.make_user("u", np.random.default_rng(3))
    row = make_targets(inputs.lexicon, 1, 3, np.random.SeedSequence([21]))[0]
    policy = make_policy("proto", space, 4)
    session = Session(space, policy, inputs.lexicon, None)
    spy(users_module.SimulatedUser)
    spy(targets_module.Target)
    records = [run_search(session, user, t, inputs.bank, inputs.lexicon, np.random.default_rng(5), 8,
                          policy.synthesised_walk) for t in row]
    assert not touched
    # the walks depend on the typed lines only: replaying them gives the same walks
    replay_policy = make_policy("proto", space, 4)
    replay = Session(space, replay_policy, inputs.lexicon, None)
    for record in records:
        for line in record.lines:
            replay.handle(line)
    assert sorted(replay_policy.shown) == sorted(policy.shown)
    assert [replay_policy.synthesised_walk(w) for r in records for w in r.walks] == \
        [policy.synthesised_walk(w) for r in records for w in r.walks]


def test_first_walk_is_the_prototype_at_a_typical_intensity(inputs) -> None:  # type: ignore[no-untyped-def]
    from actorsh.corpus.subjects import to_unit

    space = inputs.spaces[True]
    policy = make_policy("proto", space, 0)
    step = policy.start("とぼとぼ", "sad")
    assert step.walk == space.n_walks and step.level == "start"
    params, _ = policy.synthesised_walk(step.walk)
    word = inputs.lexicon.word("とぼとぼ")
    k = float(np.median(policy.know.prior.intensities["sad"]))
    gap = np.abs(to_unit(params) - to_unit(word.params(k)))
    assert gap.max() < 0.1  # the prototype, moved only by the cloud's mean style and noise
    info = policy.describe(step.walk)
    assert info["id"] == "s0001" and info["synthesised"] and info["word"] == "とぼとぼ"
    assert 0 <= policy.anchor(step.walk) < space.n_walks


def test_answers_move_the_walk_and_stay_in_range(inputs) -> None:  # type: ignore[no-untyped-def]
    from actorsh.motion.params import make_params

    space = inputs.spaces[False]
    policy = make_policy("proto", space, 1)
    first = policy.start(None, "angry").walk
    seen = {first}
    for kind in ("coarse", "medium", "fine", "fine"):
        step = policy.feedback(kind)
        assert step.walk is not None and step.walk not in seen
        seen.add(step.walk)
        params, seed = policy.synthesised_walk(step.walk)
        make_params(params)
        assert isinstance(seed, int)
    state = policy.snapshot()
    before = policy.current
    policy.feedback("coarse")
    policy.restore(state)
    assert policy.current == before
    assert policy.adjust(1.5).walk is not None


def test_accepting_teaches_the_style(inputs) -> None:  # type: ignore[no-untyped-def]
    space = inputs.spaces[True]
    policy = make_policy("proto", space, 2)
    policy.start("うきうき", "joy")
    policy.feedback("fine")
    before = policy.style
    policy.accepted()
    policy.accepted()  # once per search
    assert policy.style.searches == before.searches + 1
    assert np.all(policy.style.var < before.var)
    fresh = make_policy("proto-fresh", space, 2)
    fresh.start("うきうき", "joy")
    fresh.accepted()
    assert fresh.style.searches == 0


def test_selectable_and_deterministic(inputs) -> None:  # type: ignore[no-untyped-def]
    import actorsh.commands.eval  # noqa: F401 — what the CLI loads
    from actorsh.shell.search import POLICIES

    assert {"proto", "proto-fresh", "synth", "synth-seen", "belief"} <= set(POLICIES)
    assert {"proto", "proto-fresh"} <= set(policy_names())
    kw = dict(n_users=2, n_targets=2, n_seeds=1, base_seed=13, max_turns=6)
    a = run_study(inputs, systems_for(["proto"]), **kw)
    b = run_study(inputs, systems_for(["proto"]), **kw)
    assert json.dumps(a.tables(), sort_keys=True) == json.dumps(b.tables(), sort_keys=True)
    walks = [w for seed in a.records["II+proto"] for r in seed for w in r.walks]
    assert walks and all(w >= inputs.bank.n_corpus for w in walks)


def test_cli_json_with_proto(capsys) -> None:  # type: ignore[no-untyped-def]
    from actorsh.cli import main

    assert main(["eval", "--json", "--users", "1", "--targets", "2", "--seeds", "1", "--policy", "proto"]) == 0
    body = json.loads(capsys.readouterr().out)
    assert set(body["systems"]) == {"I", "II", "I+proto", "II+proto"}
    for name in ("I+proto", "II+proto"):
        system = body["systems"][name]
        assert system["policy"] == "proto"
        for key in ("turns_median", "turns_median_ci", "comparison_percent", "comparison_percent_ci",
                    "seconds_mean", "satisfaction_mean", "gave_up_percent", "per_seed"):
            assert key in system
