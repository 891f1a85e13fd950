"""Finding the packages of a source folder, as catkin does.

Which folders are packages is package_folders.py's rule (catkin's: any
depth, CATKIN_IGNORE, no packages inside packages); this module loads them.

Errors: `discover_packages` reads every package before it fails, so a learner
sees all broken files at once. One broken file raises its own PackageError
(`src/foo/package.xml has 3 problems`); several raise one PackageError whose
details are the problems of all of them, each still `path:line: message`.
`scan_packages` is the lenient form that returns the good packages and the
errors separately (package lookup uses it so that one broken package does not
hide the others).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from catkinpy.errors import PackageError
from catkinpy.workspace.cmake_lists import CMAKE_LISTS, read_cmake_lists
from catkinpy.workspace.model import Package
from catkinpy.workspace.package_folders import MANIFEST_NAME, find_package_folders
from catkinpy.workspace.package_xml import display_path, parse_package_xml


def load_package(folder: Path, *, bundled: bool = False) -> Package:
    """The package in `folder`: its package.xml and CMakeLists.txt."""
    manifest = parse_package_xml(folder / MANIFEST_NAME)
    cmake = read_cmake_lists(folder / CMAKE_LISTS)
    return Package(
        manifest=manifest,
        path=folder,
        project=cmake.project,
        executables=cmake.executables,
        commented_executables=cmake.commented_executables,
        bundled=bundled,
        interfaces=cmake.interfaces,
    )


@dataclass(frozen=True)
class BrokenPackage:
    """A package folder that cannot be used, and why."""

    folder: Path
    error: PackageError


def _located(path: Path, src: Path) -> str:
    """`path` for a message, with the real file when a symlink below `src`
    leads to it: the folder to rename or ignore is the link's target, which
    may lie anywhere. (Links above `src`, as a workspace reached through a
    linked home, are the same for every path and not worth saying.)"""
    real = Path(os.path.realpath(path))
    if real == Path(os.path.realpath(src)) / os.path.relpath(path, src):
        return display_path(path)
    return f"{display_path(path)} (a link to {display_path(real)})"


def scan_packages(src: Path, *, bundled: bool = False) -> tuple[list[Package], list[BrokenPackage]]:
    """Every readable package below `src`, sorted by name, and the others
    (broken files, and the second of two packages with one name)."""
    by_name: dict[str, Package] = {}
    broken: list[BrokenPackage] = []
    for folder in find_package_folders(src):
        try:
            package = load_package(folder, bundled=bundled)
        except PackageError as error:
            broken.append(BrokenPackage(folder, error))
            continue
        first = by_name.get(package.name)
        if first is None:
            by_name[package.name] = package
            continue
        duplicate = PackageError(
            f"two packages are named '{package.name}': "
            f"{_located(first.manifest.path, src)} and {_located(package.manifest.path, src)}",
            hint="package names must be unique: rename one in its package.xml, or put "
            "an empty CATKIN_IGNORE file into the folder of the one to skip",
        )
        broken.append(BrokenPackage(folder, duplicate))
    return [by_name[name] for name in sorted(by_name)], broken


def combine_errors(errors: Sequence[PackageError], src: Path) -> PackageError:
    """One error standing for all of `errors` (the error itself when alone)."""
    if len(errors) == 1:
        return errors[0]
    details: list[str] = []
    for error in errors:
        details.extend(error.details or [error.message])
    return PackageError(
        f"{len(errors)} packages in {display_path(src)} have problems",
        hint=errors[0].hint,
        details=details,
    )


def discover_packages(src: Path, *, bundled: bool = False) -> list[Package]:
    """Every package below `src`, sorted by name. Raises PackageError naming
    every problem of every broken package, or both paths of a duplicate name."""
    packages, broken = scan_packages(src, bundled=bundled)
    if broken:
        raise combine_errors([item.error for item in broken], src)
    return packages
