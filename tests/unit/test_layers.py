"""The layers of docs/developing.md, read from the imports themselves: only
the CLI reaches the CLI, and catkinpy/ros/ (what talks to ROS 2) reaches no
command, launch, tutorial, workspace, doctor or web code (the data models it
shares with them, bag formats, the graph picture's model and the interface
layout, are leaves of their own)."""

from __future__ import annotations

import ast
from pathlib import Path

from tests.conftest import REPO

PACKAGE = REPO / "catkinpy"
ABOVE_ROS = {"cli", "launch", "tutorial", "workspace", "doctor", "web"}


def _imported(path: Path) -> set[str]:
    """The catkinpy sub-packages and top modules that `path` imports."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names: list[str] = []
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        elif isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        found.update(n.split(".")[1] for n in names if n.startswith("catkinpy."))
    return found


def _layer_imports(layer: str) -> dict[str, set[str]]:
    return {str(p.relative_to(REPO)): _imported(p) for p in (PACKAGE / layer).rglob("*.py")}


def test_ros_imports_nothing_above_it() -> None:
    upward = {f: sorted(i & ABOVE_ROS) for f, i in _layer_imports("ros").items() if i & ABOVE_ROS}
    assert upward == {}


def test_only_the_cli_imports_the_cli() -> None:
    layers = [p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists() and p.name != "cli"]
    reaching = [f for layer in layers for f, i in _layer_imports(layer).items() if "cli" in i]
    assert reaching == []


def _private_imports(path: Path) -> list[str]:
    """`from catkinpy.x import _name`: a private name of another catkinpy module."""
    return [
        f"{node.module}.{alias.name}"
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("catkinpy")
        for alias in node.names
        if alias.name.startswith("_") and not alias.name.startswith("__")
    ]


def test_no_module_imports_another_modules_private_names() -> None:
    found = {str(p.relative_to(REPO)): _private_imports(p) for p in PACKAGE.rglob("*.py")}
    assert {f: names for f, names in found.items() if names} == {}


def test_the_check_sees_a_private_import(tmp_path: Path) -> None:
    module = tmp_path / "m.py"
    module.write_text("def f():\n    from catkinpy.ros.topics.hz import _reports, reports\n")
    assert _private_imports(module) == ["catkinpy.ros.topics.hz._reports"]


def test_the_check_sees_an_upward_import(tmp_path: Path) -> None:
    module = tmp_path / "m.py"
    module.write_text("def f():\n    from catkinpy.launch.evaluator import Walker\n")
    assert _imported(module) == {"launch"}
