"""`catkinpy run PKG EXECUTABLE [ARGS ...]` (rosrun).

The node replaces the catkinpy process (os.execve): Ctrl-C and SIGTERM go
straight to it, its exit status is ours and no orphan can be left behind.
Nothing heavy is imported first (no rclpy), so the node starts as fast as
`python node.py` would.
"""

from __future__ import annotations

import typer

from catkinpy.cli.run_direct import run_node

HELP = (
    "Run an executable of a package (mirrors rosrun).\n\n"
    "ROS 1 argument forms are translated: _param:=value sets a private parameter, "
    "__name:=NAME renames the node, __ns:=/NS sets its namespace, from:=to remaps; "
    "--ros-args ... is passed through as is. --prefix runs the node under another "
    "command (gdb, valgrind, python3 -m pdb), as rosrun's does.\n\n"
    "Example: catkinpy run tutorial_pkg tutorial_pkg_node _print_brightness:=true"
)


def register(app: typer.Typer) -> None:
    @app.command(
        "run",
        help=HELP,
        context_settings={
            "ignore_unknown_options": True,
            # Everything after PKG EXECUTABLE is the node's, even --help.
            "allow_interspersed_args": False,
        },
    )
    def run_command(
        package: str = typer.Argument(..., metavar="PKG", help="The package."),
        executable: str = typer.Argument(..., metavar="EXECUTABLE", help="Its executable."),
        args: list[str] | None = typer.Argument(  # noqa: B008
            None, metavar="ARGS...", help="Arguments for the node, ROS 1 or ROS 2 forms."
        ),
        prefix: str = typer.Option(
            "", "--prefix", "-p", metavar="CMD",
            help="Run the node under CMD, e.g. 'gdb -ex run --args' (before PKG).",
            show_default=False,
        ),
        debug: bool = typer.Option(
            False, "--debug", "-d", help="Print where the node is found and its command line."
        ),
    ) -> None:
        run_node(package, executable, list(args or []), prefix, debug)
