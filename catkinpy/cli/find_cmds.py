"""`find PKG` and `list` (rospack find / rospack list)."""

from __future__ import annotations

import typer


def find_command(package: str = typer.Argument(..., metavar="PKG", help="Package name.")) -> None:
    """Print the folder of a package (workspace, ROS_PACKAGE_PATH, then bundled).

    Example: catkinpy find tutorial_pkg
    """
    from catkinpy.workspace.index import find_package

    print(find_package(package).path)


def list_command() -> None:
    """List every package found, one `name path` a line (rospack list).

    Example: catkinpy list
    """
    import sys

    from catkinpy.workspace.index import search_packages

    packages, skipped = search_packages()
    for found in packages:
        print(f"{found.name} {found.path}")
    for broken in skipped:
        print(f"catkinpy list: warning: skipped {broken.error.message}", file=sys.stderr)


def register(root: typer.Typer) -> None:
    root.command("find")(find_command)
    root.command("list")(list_command)
