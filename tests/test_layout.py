"""The package's layout rules (README, "Layout"): each layer imports only
the layers before it, at module level and inside functions alike, so there
is no import circle; no module reaches into another's private names; roots
are asked, not probed."""
import ast
from pathlib import Path

import pytest

TOP = Path(__file__).resolve().parents[1]
#: The layers in pipeline order; a module may import its own layer and the
#: ones before it.
LAYERS = ["rotorlag.errors", "rotorlag.physics", "rotorlag.inputs",
          "rotorlag.plots", "userfunctions", "rotorlag.model",
          "rotorlag.analysis", "rotorlag.rotor", "rotorlag.study",
          "rotorlag.report",
          "rotorlag.cli"]


def layer_of(module):
    for i, layer in reversed(list(enumerate(LAYERS))):
        if module == layer or module.startswith(layer + "."):
            return i
    return None


def modules():
    for package in ("rotorlag", "userfunctions"):
        for path in sorted((TOP / package).rglob("*.py")):
            parts = path.relative_to(TOP).with_suffix("").parts
            name = ".".join(p for p in parts if p != "__init__")
            yield name, path


def imports_of(path):
    """(imported module, line, the names) of every import, at any depth."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            yield node.module, node.lineno, [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno, []


def test_every_module_has_a_layer():
    for name, _ in modules():
        if name in ("rotorlag",):
            continue
        assert layer_of(name) is not None, f"{name} is in no layer"


def test_no_module_imports_a_later_layer():
    upward = []
    for name, path in modules():
        mine = layer_of(name)
        if mine is None:
            continue
        for target, line, names in imports_of(path):
            theirs = layer_of(target)
            if theirs is None and target == "rotorlag":
                theirs = 0 if set(names) <= {"__version__", "InputError",
                                             "BladeDataError"} else None
            if theirs is not None and theirs > mine:
                upward.append(f"{path.relative_to(TOP)}:{line} imports "
                              f"{target} ({LAYERS[theirs]} after "
                              f"{LAYERS[mine]})")
    assert not upward, "\n".join(upward)


def test_no_import_circle_between_modules():
    graph = {}
    names = dict(modules())
    for name, path in names.items():
        graph[name] = set()
        for target, _, imported in imports_of(path):
            for candidate in [target] + [f"{target}.{n}" for n in imported]:
                if candidate in names and candidate != name:
                    graph[name].add(candidate)
    state = {}

    def visit(node, trail):
        state[node] = "open"
        for nxt in graph[node]:
            if state.get(nxt) == "open":
                cycle = trail[trail.index(nxt):] + [nxt]
                pytest.fail("import circle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt, trail + [nxt])
        state[node] = "done"

    for node in graph:
        if node not in state:
            visit(node, [node])


def test_no_private_names_across_modules():
    crossing = []
    for name, path in modules():
        for target, line, imported in imports_of(path):
            if target.startswith(("rotorlag", "userfunctions")):
                crossing += [f"{path.relative_to(TOP)}:{line} {target}.{n}"
                             for n in imported if n.startswith("_")
                             and not n.endswith("__")]
    assert not crossing, "\n".join(crossing)


def test_roots_are_asked_not_probed():
    # the root interface (rotorlag.model.roots.Root) answers every question:
    # no getattr/hasattr on roots or their springs outside that module
    probes = []
    for name, path in modules():
        if name == "rotorlag.model.roots":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
                    and node.func.id in ("getattr", "hasattr") and node.args:
                text = ast.unparse(node.args[0])
                if "root" in text or "spring" in text:
                    probes.append(f"{path.relative_to(TOP)}:{node.lineno} "
                                  f"{ast.unparse(node)}")
    assert not probes, "\n".join(probes)
