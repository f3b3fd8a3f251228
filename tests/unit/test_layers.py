"""The package's layers as a contract (docs/design.md, "Layers").

Every ``import`` of a ``granular`` module anywhere in ``src/granular`` (at the top of a
file or inside a function) is an edge. A module may import from its own layer and the
layers below it, never from a layer above; layers in one row of :data:`LAYERS` are
siblings and do not import each other; and the module graph has no circle. The test
reads the source (an ``ast`` walk), so it sees deferred imports too, and it checks
itself on a copy of the package with a planted back-edge and a planted circle.
"""

from __future__ import annotations

import ast
import shutil
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "granular"

#: Layers from the bottom up; the packages of one row are siblings. ``granular`` itself
#: (the package's front, :mod:`granular.__init__`) sits above them all.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("base",),
    ("laws",),
    ("core",),
    ("numerics",),
    ("scene",),
    ("physics", "mechanics"),
    ("measures",),
    ("io",),
    ("fe_dynamics",),
    ("studies", "figures"),
    ("cli",),
)


def module_name(path: Path, root: Path) -> str:
    rel = path.relative_to(root.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def import_graph(root: Path) -> dict[str, set[str]]:
    """Module -> the package modules it imports (every import statement in the file)."""
    modules = {module_name(p, root): p for p in root.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for mod, path in modules.items():
        targets: set[str] = set()
        package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package.split(".")[: len(package.split(".")) - node.level + 1]
                    base = ".".join(up + ([node.module] if node.module else []))
                # "from pkg import sub" imports the module pkg.sub where there is one
                names = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base
                         for a in node.names]
            for name in names:
                while name and name not in modules:  # a name inside a module
                    name = name.rpartition(".")[0]
                if name.startswith("granular") and name != mod:
                    targets.add(name)
        graph[mod] = targets
    return graph


def layer_of(mod: str) -> tuple[int, str]:
    """(row in LAYERS, subpackage) of a module; the front ``granular`` is above all."""
    parts = mod.split(".")
    if len(parts) == 1:
        return len(LAYERS), ""
    for row, names in enumerate(LAYERS):
        if parts[1] in names:
            return row, parts[1]
    raise AssertionError(f"{mod}: its subpackage {parts[1]!r} is in no layer of LAYERS")


def violations(root: Path) -> list[str]:
    """Every import against the layers, and every circle of the module graph."""
    graph = import_graph(root)
    out = []
    for mod, targets in sorted(graph.items()):
        row, pkg = layer_of(mod)
        for t in sorted(targets):
            trow, tpkg = layer_of(t)
            if trow > row:
                out.append(f"{mod} imports {t}: {tpkg} is a layer above {pkg}")
            elif trow == row and tpkg != pkg:
                out.append(f"{mod} imports {t}: {pkg} and {tpkg} are sibling layers")
    out += [f"circle: {' -> '.join(c)}" for c in circles(graph)]
    return out


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_package_keeps_its_layers():
    assert violations(SRC) == []


def test_every_subpackage_is_in_a_layer():
    subpackages = {p.name for p in SRC.iterdir() if (p / "__init__.py").is_file()}
    subpackages |= {p.stem for p in SRC.glob("*.py") if p.stem != "__init__"}
    listed = {name for row in LAYERS for name in row}
    assert subpackages <= listed, subpackages - listed


@pytest.fixture
def copy_of_the_package(tmp_path):
    dest = tmp_path / "granular"
    shutil.copytree(SRC, dest, ignore=shutil.ignore_patterns("__pycache__"))
    return dest


def test_a_planted_back_edge_is_caught(copy_of_the_package):
    errors = copy_of_the_package / "base" / "errors.py"
    errors.write_text(errors.read_text() + "\n\ndef _late():\n"
                      "    from granular.studies import ch1  # noqa: F401\n")
    found = violations(copy_of_the_package)
    edges = [f for f in found if not f.startswith("circle:")]
    assert edges == ["granular.base.errors imports granular.studies.ch1: studies is a "
                     "layer above base"]
    # the study imports the base, so the back-edge closes a circle too
    assert any("granular.base.errors" in f and "granular.studies.ch1" in f
               for f in found if f.startswith("circle:"))


def test_a_planted_sibling_edge_and_circle_are_caught(copy_of_the_package):
    fig = copy_of_the_package / "figures" / "ch1.py"
    fig.write_text(fig.read_text() + "\nfrom granular.studies import ch1 as _s  # noqa\n")
    kinds = copy_of_the_package / "laws" / "kinds" / "hertz.py"
    kinds.write_text(kinds.read_text() + "\nfrom granular.laws import contact  # noqa\n")
    found = violations(copy_of_the_package)
    assert ("granular.figures.ch1 imports granular.studies.ch1: figures and studies are "
            "sibling layers") in found
    assert any(f.startswith("circle:") and "granular.laws.kinds.hertz" in f
               and "granular.laws.contact" in f for f in found), found
