"""No leaks, on the import graph: no search policy can reach the simulated users, their
perception or the targets (anything under ``actorsh.evaluate``).

The policies checked are not a list kept here: every policy registered after the CLI has
loaded all its sub-commands, plus every module of ``actorsh/shell/policies/``.
"""

from __future__ import annotations

import pytest

import importlib
from pathlib import Path

from tests.shell.policies.import_graph import closure, import_graph, module_files, path_to

ROOT = Path(__file__).resolve().parents[3]
FORBIDDEN = "actorsh.evaluate"


def _forbidden(name: str) -> bool:
    return name == FORBIDDEN or name.startswith(FORBIDDEN + ".")


def _policy_modules() -> set[str]:
    import actorsh.cli as cli
    from actorsh.shell.search import POLICIES

    cli.build_parser()  # loads every sub-command module, as `actorsh` does
    modules = set()
    for factory in POLICIES.values():
        module = getattr(factory, "module", None) or getattr(factory, "__module__", None)
        assert isinstance(module, str), factory
        modules.add(module)
    files = module_files(ROOT, "actorsh")
    modules |= {name for name in files if name.startswith("actorsh.shell.policies")}
    return modules


@pytest.mark.slow
def test_no_policy_reaches_the_study() -> None:
    graph = import_graph(module_files(ROOT, "actorsh"))
    roots = _policy_modules()
    assert {"actorsh.shell.paper", "actorsh.shell.policies.belief", "actorsh.shell.policies.synth"} <= roots
    for root in sorted(roots):
        reached = closure({root}, graph)
        leaks = sorted(name for name in reached if _forbidden(name))
        assert not leaks, f"{root} reaches {leaks[0]}: " + " → ".join(path_to(leaks[0], reached))


def test_every_registered_factory_resolves_to_a_class_of_its_module() -> None:
    from actorsh.shell.search import POLICIES

    _policy_modules()
    for name, factory in POLICIES.items():
        resolve = getattr(factory, "resolve", None)
        cls = resolve() if callable(resolve) else factory
        assert cls.__module__ == (getattr(factory, "module", None) or cls.__module__), name
        importlib.import_module(cls.__module__)


def test_the_graph_sees_lazy_and_chained_imports(tmp_path: Path) -> None:
    """The checker can fail: a chain through a function-local import is found."""
    pkg = tmp_path / "pkg"
    (pkg / "evaluate").mkdir(parents=True)
    (pkg / "shell").mkdir()
    for folder in (pkg, pkg / "evaluate", pkg / "shell"):
        (folder / "__init__.py").write_text("", encoding="utf-8")
    (pkg / "evaluate" / "percept.py").write_text("X = 1\n", encoding="utf-8")
    (pkg / "helpers.py").write_text("def f():\n    from .evaluate import percept\n    return percept\n", encoding="utf-8")
    (pkg / "shell" / "policy.py").write_text("from pkg import helpers\n", encoding="utf-8")
    (pkg / "shell" / "clean.py").write_text("import math\n", encoding="utf-8")
    graph = import_graph(module_files(tmp_path, "pkg"))
    reached = closure({"pkg.shell.policy"}, graph)
    assert "pkg.evaluate.percept" in reached
    assert path_to("pkg.evaluate.percept", reached) == ["pkg.shell.policy", "pkg.helpers", "pkg.evaluate.percept"]
    assert not any(n.startswith("pkg.evaluate") for n in closure({"pkg.shell.clean"}, graph))


@pytest.mark.slow
def test_the_real_tree_has_the_edge_a_leak_would_use() -> None:
    """Sanity: the graph of actorsh itself sees the study's own imports of the perception."""
    graph = import_graph(module_files(ROOT, "actorsh"))
    assert "actorsh.evaluate.percept" in closure({"actorsh.evaluate.bank"}, graph)
