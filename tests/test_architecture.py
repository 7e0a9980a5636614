"""The architecture of docs/architecture.md, checked: imports go only down the layers, no module
imports itself round a cycle, and the optional extras are imported at load time only in viz and
study."""

from __future__ import annotations

import ast
import subprocess
import sys
import tomllib
from pathlib import Path

import grimp
import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "bitangent"
EXTRAS = {"matplotlib", "scipy", "tqdm", "PIL"}
WHERE_EXTRAS_LIVE = ("bitangent.viz", "bitangent.study")


@pytest.fixture(scope="module")
def graph():
    return grimp.build_graph("bitangent", cache_dir=None)


def test_the_import_linter_contracts_are_kept():
    run = subprocess.run(
        [sys.executable, "-c", "from importlinter.cli import lint_imports_command as c; c()",
         "--no-cache", "--no-logo"],
        cwd=ROOT, capture_output=True, text=True, timeout=120)
    if run.returncode:
        pytest.fail(run.stdout + run.stderr, pytrace=False)


def test_the_testing_contract_is_on_once_the_module_exists(graph):
    if "bitangent.testing" not in graph.modules:
        pytest.skip("bitangent.testing does not exist yet")
    contracts = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    assert any("bitangent.testing" in c.get("source_modules", ())
               for c in contracts["contracts"]), \
        "bitangent.testing exists: uncomment its forbidden contract in pyproject.toml"


def test_no_module_imports_itself_round_a_cycle(graph):
    cycles = set()
    for importer in graph.modules:
        for imported in graph.find_modules_directly_imported_by(importer):
            back = graph.find_shortest_chain(importer=imported, imported=importer)
            if back:
                ring = (importer, *back[:-1])
                first = ring.index(min(ring))  # each cycle once, not once per edge
                cycles.add(ring[first:] + ring[:first])
    assert not cycles, "import cycles:\n" + "\n".join(
        " -> ".join((*ring, ring[0])) for ring in sorted(cycles))


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _load_time_imports(tree: ast.Module):
    """(line, top-level package) of every import that runs when the module is loaded: outside
    function bodies, `require("pkg", ...)` calls included."""
    nodes = list(tree.body)
    while nodes:
        node = nodes.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            continue
        if isinstance(node, ast.Import):
            yield from ((node.lineno, alias.name.split(".")[0]) for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            yield node.lineno, node.module.split(".")[0]
        elif (isinstance(node, ast.Call) and getattr(node.func, "id", None) == "require"
              and node.args and isinstance(node.args[0], ast.Constant)):
            yield node.lineno, str(node.args[0].value).split(".")[0]
        nodes.extend(ast.iter_child_nodes(node))


def test_the_extras_are_imported_at_load_time_only_in_viz_and_study():
    offenders = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = _module_name(path)
        if ".".join(module.split(".")[:2]) in WHERE_EXTRAS_LIVE:
            continue
        for line, package in _load_time_imports(ast.parse(path.read_text(), str(path))):
            if package in EXTRAS:
                offenders.append(f"{module}:{line} imports {package}")
    assert not offenders, "\n".join(offenders)
