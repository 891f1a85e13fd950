"""Finding the packages of a source folder, as catkin does.

Every folder below `src` (at any depth) holding a package.xml is a package,
and catkin does not look inside a package for more. A folder holding
CATKIN_IGNORE (or colcon's COLCON_IGNORE / AMENT_IGNORE, which catkin_pkg also
honours) is skipped with its subtree, and so is a devel space (marked by
`.catkin`); hidden folders are skipped. Symbolic
links to folders are followed, each real folder visited once.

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
from catkinpy.workspace.model import IGNORE_MARKER, Package
from catkinpy.workspace.package_xml import MANIFEST_NAME, display_path, parse_package_xml

IGNORE_MARKERS = frozenset({IGNORE_MARKER, "COLCON_IGNORE", "AMENT_IGNORE"})
# A devel (or install) space names itself with `.catkin`; its share/PKG copies
# of package.xml are not packages (catkin_pkg's exclude_subspaces).
SUBSPACE_MARKER = ".catkin"


def find_package_folders(src: Path) -> list[Path]:
    """The package folders below `src` (or `src` itself if it is one), in
    path order."""
    found: list[Path] = []
    seen: set[str] = set()
    stack = [src]
    while stack:
        folder = stack.pop()
        real = os.path.realpath(folder)
        if real in seen:
            continue
        seen.add(real)
        try:
            with os.scandir(folder) as entries:
                children = list(entries)
        except OSError:  # unreadable or vanished folders are not packages
            continue
        names = {entry.name for entry in children}
        if names & IGNORE_MARKERS or SUBSPACE_MARKER in names:
            continue
        if MANIFEST_NAME in names:
            found.append(folder)
            continue
        subfolders = sorted(
            entry.name
            for entry in children
            if not entry.name.startswith(".") and _is_folder(entry)
        )
        stack.extend(folder / name for name in reversed(subfolders))
    return sorted(found)


def _is_folder(entry: os.DirEntry[str]) -> bool:
    try:
        return entry.is_dir()
    except OSError:
        return False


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
    )


@dataclass(frozen=True)
class BrokenPackage:
    """A package folder that cannot be used, and why."""

    folder: Path
    error: PackageError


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
            f"{display_path(first.manifest.path)} and {display_path(package.manifest.path)}",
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
