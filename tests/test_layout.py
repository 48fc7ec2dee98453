"""The package's architecture, checked on its imports: no cycles, and no model reaches into
another model's package (they share only the core modules of beamgen/), but where BUILT_ON
says one model is built on another."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "beamgen"
MODELS = ("paper", "strip", "fem", "fem3d")
# The 3-D FEM is the 2-D FEM's pencil (beamgen.fem.model.coupled_pencil, beam_blocks), eigensolvers
# and count (beamgen.fem.eigen, beamgen.fem.count) on a 3-D assembly.
BUILT_ON = {"fem3d": ("fem",), "plate": ("tank",)}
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


def cycle(graph: dict[str, set[str]]) -> list[str]:
    """One import cycle of ``graph`` (module -> the modules it imports), as a path that ends
    where it starts; [] where there is none (depth-first search)."""
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> list[str]:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state and (found := visit(nxt, path + [nxt])):
                return found
        state[node] = 2
        return []

    for node in sorted(graph):
        if node not in state and (found := visit(node, [node])):
            return found
    return []


def test_no_import_cycles_anywhere():
    """Every module of the package, its imports inside functions counted too: a cycle that a
    late import hides at load time is still a cycle of the design."""
    graph = {module_name(p): imports(p, everywhere=True) for p in PACKAGE.rglob("*.py")}
    assert cycle(graph) == [], "import cycle: " + " -> ".join(cycle(graph))


def test_the_cycle_check_can_fail():
    """A late import of the tank solver from beamgen.tank.dry (the cycle the package once had)
    is seen, and so is a loop of three."""
    probe = PACKAGE / "tank" / "dry.py"
    text = probe.read_text(encoding="utf-8") + "\n\ndef _probe():\n    from .solver import solve\n"
    graph = {module_name(p): imports(p, everywhere=True) for p in PACKAGE.rglob("*.py")}
    graph[module_name(probe)] = imports(probe, everywhere=True, text=text)
    assert cycle(graph)[0] == cycle(graph)[-1] and "beamgen.tank.solver" in cycle(graph)
    assert cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]


def trespasses(path: Path, text: str | None = None) -> list[str]:
    """What a model package's module imports from another model or from the application."""
    parts = module_name(path).split(".")
    if len(parts) < 3 or parts[1] not in MODELS:
        return []
    wrong = []
    for target in imports(path, everywhere=True, text=text):
        other = target.split(".")
        foreign = other[1] in MODELS and other[1] != parts[1] and other[1] not in BUILT_ON.get(parts[1], ())
        if len(other) > 1 and (other[1] in APPLICATION or foreign):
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


def test_built_on_admits_only_what_it_names():
    """fem3d may import fem (BUILT_ON) but not the strip model, and fem may not import fem3d."""
    probe = PACKAGE / "fem3d" / "model.py"
    assert trespasses(probe) == []
    text = probe.read_text(encoding="utf-8") + "\n\ndef _probe():\n    from ..strip.model import solve_strip\n"
    assert "beamgen.strip.model" in trespasses(probe, text)
    back = PACKAGE / "fem" / "eigen.py"
    text = back.read_text(encoding="utf-8") + "\n\ndef _probe():\n    from ..fem3d.solve import solve_fem3d\n"
    assert "beamgen.fem3d.solve" in trespasses(back, text)
