"""Launch files found by package, as `roslaunch PKG FILE` finds them: the
file anywhere in the package, an error when several match (roslaunch's
"multiple files named ..."), except that `launch/FILE` is taken at once,
the tutorial's layout."""

from __future__ import annotations

import os
from pathlib import Path

from catkinpy.errors import LaunchError
from catkinpy.workspace.model import Package

# Build products (a package holding a nested workspace, a copy in devel/) are
# not the package's own files.
SKIPPED_FOLDERS = frozenset({"build", "devel", "install"})


def package_files(package: Path, file_name: str) -> list[Path]:
    """Files called `file_name` in folder `package`, sorted, hidden and
    build folders left out."""
    found: list[Path] = []
    for folder, subfolders, files in os.walk(package):
        subfolders[:] = [
            d for d in subfolders if not d.startswith(".") and d not in SKIPPED_FOLDERS
        ]
        found.extend(Path(folder) / name for name in files if _matches(name, file_name))
    return sorted(found)


def _matches(name: str, wanted: str) -> bool:
    if wanted.startswith("*"):  # "*.launch": listing every launch file
        return name.endswith(wanted[1:])
    return name == wanted


def launch_files(package: Package) -> list[str]:
    """The package's `*.launch` files, relative to it (for messages)."""
    return [str(p.relative_to(package.path)) for p in package_files(package.path, "*.launch")]


def find_launch_file(package: Package, file_name: str) -> Path:
    """`launch/FILE_NAME` of the package, else the only file of that name in
    it (FILE_NAME may also be a path inside the package). Raises LaunchError
    when there is none, or several."""
    direct = [package.path / "launch" / file_name]
    if "/" in file_name:
        direct.append(package.path / file_name)
    for candidate in direct:
        if candidate.is_file():
            return candidate
    matches = package_files(package.path, Path(file_name).name) if "/" not in file_name else []
    if len(matches) == 1:
        return matches[0]
    if matches:
        raise LaunchError(
            f"several files named {file_name} in package {package.name} ({package.path})",
            hint=f"give the path of the one you mean, e.g. catkinpy launch {matches[0]}",
            details=[str(p.relative_to(package.path)) for p in matches],
        )
    raise LaunchError(
        f"no launch file {file_name} in package {package.name} ({package.path})",
        hint="create it in the package's launch/ folder, or use one of the listed files",
        details=launch_files(package) or ["(the package has no .launch files)"],
    )
