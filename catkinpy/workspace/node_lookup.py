"""Which file `catkinpy run PKG EXE` starts, found as rosrun finds it.

First the package's declared executables (`add_executable`,
`catkin_install_python`), then any file of the package tree with that exact
name that is executable (rosrun's rule) or a Python source. Failures say
what exists instead, and name the commented `add_executable` line a learner
forgot to uncomment.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from catkinpy.errors import PackageError
from catkinpy.workspace.model import TOPLEVEL_MARKER, Package

_SKIPPED_DIRS = {"__pycache__", "build", "devel", "node_modules"}
_MAX_LISTED = 20


@dataclass(frozen=True)
class NodeTarget:
    """What to start: a Python source (run with catkinpy's interpreter) or
    another executable file (exec'd as is, e.g. a shell script)."""

    path: Path
    python: bool


def is_python_source(path: Path) -> bool:
    if path.suffix == ".py":
        return True
    try:
        with path.open("rb") as handle:
            first = handle.readline(200)
    except OSError:
        return False
    return first.startswith(b"#!") and b"python" in first


def _is_executable_file(path: Path) -> bool:
    return path.is_file() and os.access(path, os.X_OK)


def _package_files(root: Path) -> Iterator[Path]:
    """Files of the package tree, without hidden folders, caches and nested packages."""
    for folder, dirs, files in os.walk(root):
        here = Path(folder)
        dirs[:] = sorted(
            d for d in dirs
            if not d.startswith(".") and d not in _SKIPPED_DIRS
            and not (here / d / "package.xml").exists()
        )
        for name in sorted(files):
            yield here / name


def _relative(package: Package, path: Path) -> str:
    try:
        return str(path.relative_to(package.path))
    except ValueError:
        return str(path)


def available_executables(package: Package) -> list[str]:
    """Names `catkinpy run` accepts for `package`: declared ones, then
    executable files of the package tree."""
    names = [exe.name for exe in package.executables]
    for path in _package_files(package.path):
        if _is_executable_file(path) and path.name not in names:
            names.append(path.name)
    return names


def _declared_target(package: Package, name: str) -> NodeTarget | None:
    exe = package.executable(name)
    if exe is None:
        return None
    source = exe.source if exe.source.is_absolute() else package.path / exe.source
    if not source.is_file():
        raise PackageError(
            f"executable {name!r} of package {package.name} is declared at "
            f"{package.path / exe.declared_at} but its source "
            f"{_relative(package, source)} does not exist",
            hint=f"create {source}, or fix the file name in {package.path / TOPLEVEL_MARKER}",
        )
    return NodeTarget(source, python=is_python_source(source) or not _is_executable_file(source))


def find_node(package: Package, name: str) -> NodeTarget:
    """The file `catkinpy run PACKAGE NAME` starts; PackageError if none."""
    declared = _declared_target(package, name)
    if declared is not None:
        return declared
    matches = [p for p in _package_files(package.path) if p.name == name and p.is_file()]
    runnable = [p for p in matches if _is_executable_file(p) or is_python_source(p)]
    if len(runnable) > 1:
        raise PackageError(
            f"package {package.name} has several files named {name!r}",
            details=[_relative(package, p) for p in runnable],
            hint="declare the one to run with add_executable in CMakeLists.txt, "
            "or remove the others",
        )
    if runnable:
        path = runnable[0]
        return NodeTarget(path, python=is_python_source(path))
    if matches:
        raise PackageError(
            f"{matches[0]} is neither executable nor a Python source",
            hint=f"make it executable (`chmod +x {matches[0]}`), or declare a Python node "
            "with add_executable in CMakeLists.txt",
        )
    raise _unknown_executable(package, name)


def _unknown_executable(package: Package, name: str) -> PackageError:
    cmake = package.path / TOPLEVEL_MARKER
    for commented in package.commented_executables:
        if commented.name == name:
            return PackageError(
                f"package {package.name} has no executable {name!r}: its add_executable "
                f"line is commented out at {cmake}:{commented.line}",
                hint=f"uncomment line {commented.line} of {cmake} "
                "(remove the leading #), then run `catkinpy make`",
            )
    available = available_executables(package)
    if not available:
        return PackageError(
            f"package {package.name} has no executable {name!r} (it has none at all)",
            hint=f"declare one in {cmake}, e.g. `add_executable({name} src/{name}.py)`, "
            "then run `catkinpy make`",
        )
    listed = available[:_MAX_LISTED]
    more = len(available) - len(listed)
    return PackageError(
        f"package {package.name} has no executable {name!r}",
        details=[f"available: {', '.join(listed)}" + (f" (and {more} more)" if more else "")],
        hint=f"run one of them: `catkinpy run {package.name} {listed[0]}`",
    )
