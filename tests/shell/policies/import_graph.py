"""A static import graph of a source tree: which modules a module can ever import.

Every ``import`` and ``from … import`` anywhere in a file counts — at the top, inside
functions (lazy imports) or under ``if`` — and importing ``a.b.c`` also runs ``a`` and
``a.b`` (their ``__init__``). ``importlib.import_module("a.b")`` with a literal counts too.
"""

from __future__ import annotations

import ast
from pathlib import Path


def module_files(root: Path, package: str) -> dict[str, Path]:
    """``dotted name → file`` of every module of ``package`` found under ``root``."""
    out: dict[str, Path] = {}
    base = root / package.replace(".", "/")
    for path in base.rglob("*.py"):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _parents(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


def imports_of(name: str, path: Path, known: set[str]) -> set[str]:
    """Modules of ``known`` that module ``name`` (file ``path``) imports, parents included."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    is_package = path.name == "__init__.py"
    here = name if is_package else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(tree):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here.split(".")
                base = base[: len(base) - (node.level - 1)]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            targets = [module] + [f"{module}.{alias.name}" for alias in node.names]
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "import_module":
            if node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                targets = [node.args[0].value]
        for target in targets:
            found.update(p for p in _parents(target) if p in known)
    found.discard(name)
    return found


def import_graph(files: dict[str, Path]) -> dict[str, set[str]]:
    """``module → modules it imports`` for every module of ``files`` (each file parsed once)."""
    known = set(files)
    return {name: imports_of(name, path, known) for name, path in files.items()}


def closure(roots: set[str], graph: dict[str, set[str]]) -> dict[str, str | None]:
    """Every module reachable from ``roots``, each with the module that first imported it."""
    known = set(graph)
    reached: dict[str, str | None] = {}
    stack = [(r, None) for r in sorted(roots)]
    for root in sorted(roots):
        for parent in _parents(root)[:-1]:
            if parent in known:
                stack.append((parent, root))
    while stack:
        name, via = stack.pop()
        if name in reached or name not in known:
            continue
        reached[name] = via
        stack.extend((child, name) for child in sorted(graph[name]))
    return reached


def path_to(target: str, reached: dict[str, str | None]) -> list[str]:
    """The chain of imports from a root to ``target``."""
    chain = [target]
    while reached.get(chain[-1]) is not None:
        chain.append(str(reached[chain[-1]]))
    return chain[::-1]
