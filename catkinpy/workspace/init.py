"""`init_workspace`: mark a folder as the source space (src/) of a workspace.

catkin_init_workspace symlinks `src/CMakeLists.txt` to catkin's
toplevel.cmake; catkinpy writes a small file from
`templates/toplevel_CMakeLists.txt.j2` instead, since nothing runs CMake.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from catkinpy.errors import WorkspaceError
from catkinpy.fsutil import atomic_write
from catkinpy.templating import render
from catkinpy.workspace.model import TOPLEVEL_MARKER

MARKER_TEMPLATE = "toplevel_CMakeLists.txt.j2"


@dataclass(frozen=True)
class InitResult:
    """What `init_workspace` did. `created` is False when the folder was
    already initialised (and nothing was changed)."""

    src: Path
    marker: Path
    created: bool
    # A symlink left by catkin that points nowhere (e.g. /opt/ros/... on
    # another machine) is replaced, as catkin_init_workspace does.
    replaced_dangling_link: bool = False
    notes: tuple[str, ...] = field(default=())


def marker_text() -> str:
    return render(MARKER_TEMPLATE)


def is_initialised(src: Path) -> bool:
    """Whether `src` holds the toplevel marker (a dangling symlink does not count)."""
    return (src / TOPLEVEL_MARKER).exists()


def init_workspace(src: Path) -> InitResult:
    """Write the toplevel marker into `src` (the workspace's src/ folder).

    Raises WorkspaceError when `src` is missing, is not a folder, is a
    package's folder, or cannot be written."""
    src = Path(os.path.abspath(src))
    if not src.exists():
        raise WorkspaceError(
            f'workspace folder "{src}" does not exist',
            hint=f"create it first: mkdir -p {src}",
        )
    if not src.is_dir():
        raise WorkspaceError(
            f'"{src}" is not a folder',
            hint="give the src/ folder of your workspace, e.g. ~/ros_workspace/src",
        )
    if (src / "package.xml").exists():
        raise WorkspaceError(
            f'"{src}" holds a package.xml: it is a package, not the src/ folder of a workspace',
            hint="run init_workspace in the workspace's src/ folder, e.g. ~/ros_workspace/src",
        )
    if src.name != "src" and (src / "src").is_dir():
        raise WorkspaceError(
            f'"{src}" holds a src/ folder: it is the workspace, and the marker belongs in src/',
            hint=f"run it in the src folder: cd {src / 'src'} && catkinpy init_workspace",
        )
    marker = src / TOPLEVEL_MARKER
    if is_initialised(src):
        return InitResult(src=src, marker=marker, created=False)

    notes: list[str] = []
    if src.name != "src":
        notes.append(
            f'note: "{src.name}" is not named src: catkinpy make looks for packages in '
            "WORKSPACE/src"
        )
    dangling = marker.is_symlink()
    try:
        if dangling:
            marker.unlink()
        atomic_write(marker, marker_text())
    except OSError as error:
        raise WorkspaceError(
            f'cannot write "{marker}": {error.strerror or error}',
            hint=f"check that you may write to {src}",
        ) from error
    return InitResult(
        src=src,
        marker=marker,
        created=True,
        replaced_dangling_link=dangling,
        notes=tuple(notes),
    )
