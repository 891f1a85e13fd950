"""Which folders of a source tree are packages, as catkin decides it.

Every folder below `src` (at any depth) holding a package.xml is a package,
and catkin does not look inside a package for more. A folder holding
CATKIN_IGNORE (or colcon's COLCON_IGNORE / AMENT_IGNORE, which catkin_pkg also
honours) is skipped with its subtree, and so is a devel space (marked by
`.catkin`); hidden folders are skipped. Symbolic links to folders are
followed, each real folder visited once.

This module imports nothing heavy: a no-op `make` walks the tree with it
without loading the XML parser.
"""

from __future__ import annotations

import os
from pathlib import Path

from catkinpy.workspace.model import IGNORE_MARKER

MANIFEST_NAME = "package.xml"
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
