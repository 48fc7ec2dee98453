"""The package's architecture, checked on its imports: no cycles, and no model reaches into
another model's package (they share only the core modules of beamgen/)."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "beamgen"
MODELS = ("paper", "strip", "fem")
APPLICATION = ("cli", "grid", "figures", "reproduce", "spectrum", "__init__")


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, everywhere: bool, text: str | None = None) -> set[str]:
    """beamgen modules imported by ``path`` (or by ``text`` in its place): at module level
    only, or also inside functions."""
    tree = ast.parse(path.read_text(encoding="utf-8") if text is None else text)
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    nodes = ast.walk(tree) if everywhere else tree.body
    found = set()
    for node in nodes:
        if isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            if target.startswith("beamgen"):
                found.add(target)
                found.update(f"{target}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("beamgen"))
    known = {module_name(p) for p in PACKAGE.rglob("*.py")}
    return {name for name in found if name in known} - {module_name(path)}


def runtime_modules() -> list[Path]:
    return [p for p in PACKAGE.rglob("*.py") if not {"derive", "codegen"} & set(p.parts)]


def test_no_import_cycles_at_module_level():
    graph = {module_name(p): imports(p, everywhere=False) for p in runtime_modules()}
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in graph.get(node, ()):
            if state.get(nxt) == 1:
                raise AssertionError("import cycle: " + " -> ".join(path[path.index(nxt):] + [nxt]))
            if nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for node in graph:
        if node not in state:
            visit(node, [node])


def trespasses(path: Path, text: str | None = None) -> list[str]:
    """What a model package's module imports from another model or from the application."""
    parts = module_name(path).split(".")
    if len(parts) < 3 or parts[1] not in MODELS:
        return []
    wrong = []
    for target in imports(path, everywhere=True, text=text):
        other = target.split(".")
        if len(other) > 1 and (other[1] in APPLICATION or (other[1] in MODELS and other[1] != parts[1])):
            wrong.append(target)
    return sorted(wrong)


def test_models_share_only_the_core():
    for path in runtime_modules():
        assert trespasses(path) == [], module_name(path)


def test_the_check_sees_a_cross_model_import():
    """The check can fail: the strip model importing the paper's solver, inside a function, is seen."""
    probe = PACKAGE / "strip" / "model.py"
    text = probe.read_text(encoding="utf-8") + "\n\ndef _probe():\n    from ..paper.solver import solve\n"
    assert "beamgen.paper.solver" in trespasses(probe, text)
