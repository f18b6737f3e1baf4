"""The package's layers, read from its imports (ast): one direction, no cycles.

    cli -> studies | analysis -> algorithms -> training | evaluation -> curriculum
        -> rl | teachers -> envs -> sim -> levels -> storage -> core

A module may import its own subpackage and any layer below its own; ``training`` and
``evaluation`` are peers and never import each other, and so are ``rl`` and ``teachers``,
and ``studies`` and ``analysis``. ``algorithms`` (one subpackage per algorithm, each
registered from the root package's import) sits on the training loop and below the
studies. ``storage`` (the run folder and the run record) imports only ``core``. Imports
inside functions count too.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "passnav"

#: layer -> rank; a module may import layers of lower rank (and its own layer).
RANK = {
    "core": 0,
    "storage": 1,
    "levels": 2,
    "sim": 3,
    "envs": 4,
    "teachers": 5,
    "rl": 5,
    "curriculum": 6,
    "training": 7,
    "evaluation": 7,
    "algorithms": 8,
    "studies": 9,
    "analysis": 9,
    "cli": 10,
    "__main__": 11,
}


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path) -> set[str]:
    """Every passnav module named by an import in ``path`` (top level or inside functions)."""
    tree = ast.parse(path.read_text(), str(path))
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "passnav"}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if node.module.split(".")[0] == "passnav":
                found.add(node.module)
    return found


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None  # None: the root package itself


def _graph() -> dict[str, set[str]]:
    return {_module_name(p): _imports(p) for p in sorted(PACKAGE.rglob("*.py"))}


def test_every_module_belongs_to_a_known_layer():
    unknown = sorted(m for m in _graph() if _layer(m) is not None and _layer(m) not in RANK)
    assert not unknown, f"modules outside the layers {sorted(RANK)}: {unknown}"


def test_imports_run_one_way():
    wrong = []
    for module, imported in _graph().items():
        src = _layer(module)
        for target in imported:
            dst = _layer(target)
            if src is None or dst is None or dst == src:
                continue  # the root __init__ (registration) and imports within a layer
            if RANK[dst] >= RANK[src]:
                wrong.append(f"{module} imports {target} ({src} may not import {dst})")
    assert not wrong, "imports against the layer direction:\n" + "\n".join(sorted(wrong))


def test_the_storage_layer_imports_only_core():
    """The run folder and the run record (``passnav.storage``) read and write files with the
    standard library, numpy and ``core``: no torch, no other passnav layer."""
    wrong = {m: sorted(t for t in imported if _layer(t) not in ("core", "storage"))
             for m, imported in _graph().items() if _layer(m) == "storage"}
    assert any(m.endswith("run_folder") for m in wrong), "passnav.storage has no run folder"
    assert not any(wrong.values()), f"storage imports beyond core: {wrong}"
    for path in (PACKAGE / "storage").rglob("*.py"):
        tree = ast.parse(path.read_text(), str(path))
        heavy = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        heavy |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        assert not {h for h in heavy if h.split(".")[0] in ("torch", "stable_baselines3")}, path


def test_no_import_cycles():
    graph = _graph()
    modules = set(graph)

    def targets(module: str) -> set[str]:
        out = set()
        for t in graph[module]:
            while t and t not in modules:  # "from passnav.x import y" names module passnav.x
                t = t.rpartition(".")[0]
            if t and t != module and t != "passnav":
                out.add(t)
        return out

    state: dict[str, int] = {}
    cycle: list[str] = []

    def visit(m: str, stack: list[str]) -> bool:
        state[m] = 1
        for t in sorted(targets(m)):
            if state.get(t) == 1:
                cycle.extend(stack[stack.index(t):] + [m, t] if t in stack else [m, t])
                return True
            if state.get(t) is None and visit(t, stack + [m]):
                return True
        state[m] = 2
        return False

    for m in sorted(modules):
        if state.get(m) is None and visit(m, []):
            break
    assert not cycle, "import cycle: " + " -> ".join(cycle)


@pytest.mark.parametrize("bad, message", [
    ("from passnav.training.train import train\n", "levels may not import training"),
    ("def f():\n    from passnav.cli import app\n", "levels may not import cli"),
])
def test_the_checker_catches_an_upward_import(tmp_path, monkeypatch, bad, message):
    """A planted upward import (even inside a function) is reported."""
    fake = tmp_path / "passnav"
    (fake / "levels").mkdir(parents=True)
    (fake / "levels" / "bad.py").write_text(bad)
    (fake / "training").mkdir()
    (fake / "training" / "train.py").write_text("")
    monkeypatch.setitem(globals(), "PACKAGE", fake)
    with pytest.raises(AssertionError, match=message):
        test_imports_run_one_way()
