"""`catkinpy launch PKG FILE.launch [name:=value ...]` / `catkinpy launch PATH`
(roslaunch): read a ROS 1 launch file and inspect it in roslaunch's formats.
"""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from catkinpy.errors import LaunchError, PackageError, UsageError

if TYPE_CHECKING:
    from catkinpy.launch.plan import LaunchPlan
    from catkinpy.launch.spawn import PackageFinder
    from catkinpy.workspace.model import Package

HELP = (
    "Run a ROS 1 XML launch file (mirrors roslaunch): PKG FILE.launch finds the file in "
    "the package, PATH names it directly; name:=value sets the file's <arg>s. Ctrl-C stops "
    "every node (SIGINT, then SIGTERM, then SIGKILL).\n\n"
    "--nodes, --dump-params, --files, --find-node NODE and --ros-args (the file's <arg>s "
    "with default and doc) print what roslaunch prints; --args NODE the command line the "
    "launch starts NODE with; --ros2-args each node's ROS 2 arguments; with these nothing "
    "is started or run (a <param command=...> shows the command).\n\n"
    "Example: catkinpy launch tutorial_pkg tutorial_2.launch use_gazebo:=true"
)
INSPECTIONS = "--nodes/--args/--find-node/--dump-params/--files/--ros-args/--ros2-args"


def split_target(words: list[str]) -> tuple[list[str], list[str]]:
    """(PKG FILE | PATH words, name:=value words), as roslaunch tells them apart."""
    target = [w for w in words if ":=" not in w]
    args = [w for w in words if ":=" in w]
    return target, args


def launch_file_path(target: list[str], find: PackageFinder) -> Path:
    """The launch file `target` names: an existing PATH, or PKG FILE.launch
    found in the package (launch/FILE first, else the only match)."""
    from catkinpy.launch.package_files import find_launch_file, launch_files

    if len(target) == 1:
        path = Path(target[0])
        if path.is_file():
            return path
        _refuse_non_file(path)
        package = _package_named(target[0], find)
        if package is not None:
            listed = launch_files(package)
            raise LaunchError(
                f"{target[0]} is a package: give the launch file too",
                hint=f"e.g. catkinpy launch {target[0]} {Path(listed[0]).name}" if listed
                else "create one in the package's launch/ folder",
                details=listed or ["(the package has no .launch files)"],
            )
        raise LaunchError(
            f"launch file {path} does not exist",
            hint="give PATH to a .launch file, or PKG FILE.launch",
        )
    if len(target) != 2:
        raise UsageError(
            "give PKG FILE.launch or PATH (then name:=value args)",
            hint="e.g. catkinpy launch tutorial_pkg tutorial_pkg_node.launch --nodes",
        )
    package_name, file_name = target
    return find_launch_file(find(package_name), file_name)


def _refuse_non_file(path: Path) -> None:
    """A PATH that exists but is a folder, a device or a pipe: say so."""
    import stat

    from catkinpy.fsutil import file_kind

    try:
        mode = path.stat().st_mode
    except OSError:
        return
    if not stat.S_ISREG(mode):
        raise LaunchError(
            f"{path} is {file_kind(mode)}, not a launch file",
            hint="give the path of a .launch file, or PKG FILE.launch "
            "(`catkinpy launch PKG` lists a package's launch files)",
        )


def _package_named(word: str, find: PackageFinder) -> Package | None:
    """The package `word` names, when it reads as a package name, not a path."""
    if "/" in word or word.endswith(".launch"):
        return None
    try:
        return find(word)
    except PackageError:
        return None


def package_finder() -> PackageFinder:
    """One package lookup for the whole command (launch files, includes,
    executables), bound to this cwd and environment; cached, as each lookup
    scans the package roots and a launch tree asks often."""
    from catkinpy.workspace.index import find_package

    cwd, env = Path.cwd(), dict(os.environ)
    return cache(lambda name: find_package(name, cwd=cwd, env=env))


def load(words: list[str], find: PackageFinder, run_commands: bool = True) -> LaunchPlan:
    """The plan of the launch `words` name; `run_commands=False` (inspection)
    shows each `<param command=...>` instead of running it."""
    from catkinpy.launch.loader import load_launch

    target, args = split_target(words)
    path = launch_file_path(target, find)
    return load_launch(path, args, lambda name: find(name).path, run_commands=run_commands)


def load_with_warnings(
    words: list[str], find: PackageFinder, run_commands: bool = True
) -> LaunchPlan:
    if not words:
        raise UsageError("give PKG FILE.launch or PATH")
    plan = load(words, find, run_commands)
    for warning in plan.warnings:
        typer.echo(f"catkinpy launch: warning: {warning}", err=True)
    return plan


def _warn_names_running(plan: LaunchPlan) -> None:
    """Warn when nodes of the plan run already (a second launch of a file):
    ROS 2 keeps both, where roslaunch's master replaced the older."""
    from catkinpy.ros.graph.same_names import already_running
    from catkinpy.ros.params.server import NODE_FQN

    names = [*plan.node_names(), *([NODE_FQN] if plan.global_params() else [])]
    running = already_running(names)
    if running:
        typer.echo(
            f"catkinpy launch: warning: {', '.join(running)} already "
            f"{'runs' if len(running) == 1 else 'run'} (another launch of this file?): this "
            "launch starts its own, and ROS 2 keeps both where roslaunch would have shut the "
            "old ones down; stop the other launch first, or give these nodes other names",
            err=True,
        )


def run_launch(
    words: list[str], sigint_timeout: float, sigterm_timeout: float, screen: bool,
    summary: bool = True, verbose: bool = False,
) -> int:  # fmt: skip
    """Start the plan's nodes and supervise them until the launch ends."""
    import dataclasses
    import sys

    from catkinpy.launch.supervisor import SupervisorOptions, console_for_cli, run_plan

    for label, value in (("--sigint-timeout", sigint_timeout),
                         ("--sigterm-timeout", sigterm_timeout)):  # fmt: skip
        if not value >= 0:  # 0: escalate at once
            raise UsageError(f"{label} must be 0 or more seconds, not {value}")
    find = package_finder()
    plan = load_with_warnings(words, find)
    if verbose:
        from catkinpy.launch.dump import verbose_lines

        typer.echo(verbose_lines(plan), nl=False)
    if screen:
        plan.nodes = [dataclasses.replace(node, output="screen") for node in plan.nodes]
    _warn_names_running(plan)
    from catkinpy.ros.daemon.client import start_in_background
    from catkinpy.ros.nodes.environment import check_runtime_environment

    check_runtime_environment()  # what no node could start with: said once, not per node
    # So that the `rosnode list` typed next answers at once; forked now,
    # before the console's threads, but started only once the nodes are:
    # on two cores its start-up would delay theirs (bench_launch_phases.py).
    release_daemon = start_in_background(held=True)
    options = SupervisorOptions(
        sigint_timeout=sigint_timeout, sigterm_timeout=sigterm_timeout, bold=sys.stdout.isatty(),
        find_package=find, own_process=True, watch_types=True, summary=summary,
        after_start=release_daemon,
    )
    try:
        return run_plan(plan, options, console_for_cli())
    finally:
        release_daemon()


def inspect(words: list[str], choice: str, node: str | None) -> None:
    """Print inspection `choice` (a flag of INSPECTIONS) of the launch."""
    from catkinpy.launch import dump, ros2_args

    find = package_finder()
    if choice == "--ros-args":  # reads only the root file's <arg>s, as roslaunch does
        from catkinpy.launch.arg_dump import args_text, load_args

        if not words:
            raise UsageError("give PKG FILE.launch or PATH")
        target, args = split_target(words)
        path = launch_file_path(target, find)
        plan = load_args(path, args, lambda name: find(name).path, os.environ)
        typer.echo(args_text(plan.args), nl=False)
        return
    plan = load_with_warnings(words, find, run_commands=False)  # inspection runs nothing
    if choice == "--nodes":
        output = dump.node_list(plan)
    elif choice == "--args":
        output = dump.node_args(plan, node or "", find, os.environ)
    elif choice == "--find-node":
        output = dump.node_file(plan, node or "", target_words=split_target(words)[0])
    elif choice == "--dump-params":
        output = dump.dump_params(plan)
    elif choice == "--files":
        output = dump.file_list(plan)
    else:
        output = ros2_args.ros2_command_lines(plan)
    typer.echo(output, nl=False)


def _inspection(flags: dict[str, bool]) -> str | None:
    chosen = [flag for flag, given in flags.items() if given]
    if len(chosen) > 1:
        raise UsageError(f"give only one of {INSPECTIONS}")
    return chosen[0] if chosen else None


def register(app: typer.Typer) -> None:
    @app.command("launch", help=HELP)
    def launch_command(
        words: list[str] | None = typer.Argument(  # noqa: B008
            None, metavar="PKG FILE.launch | PATH [name:=value]...", show_default=False
        ),
        nodes: bool = typer.Option(False, "--nodes", help="Print the full name of every node."),
        node_args: str | None = typer.Option(
            None, "--args", metavar="NODE",
            help="Print the command line node NODE is started with.",
        ),
        dump_params: bool = typer.Option(
            False, "--dump-params", help="Print every parameter as YAML (name: value)."
        ),
        find_node: str | None = typer.Option(
            None, "--find-node", metavar="NODE",
            help="Print the launch file that defines node NODE.",
        ),
        files: bool = typer.Option(False, "--files", help="Print every launch file read."),
        ros_args: bool = typer.Option(
            False, "--ros-args",
            help="Print the launch file's args (<arg>), with default and doc, as roslaunch.",
        ),
        ros2_args: bool = typer.Option(
            False, "--ros2-args", help="Print each node's ROS 2 command line (--ros-args ...)."
        ),
        screen: bool = typer.Option(
            False, "--screen", help="Show every node's output on the console (output=screen)."
        ),
        sigint_timeout: float = typer.Option(
            2.0, "--sigint-timeout", metavar="SECONDS",
            help="On stop, how long a node has after SIGINT before SIGTERM.",
        ),
        sigterm_timeout: float = typer.Option(
            1.0, "--sigterm-timeout", metavar="SECONDS",
            help="After SIGTERM, how long before SIGKILL.",
        ),
        no_summary: bool = typer.Option(
            False, "--no-summary", help="Do not print the summary of parameters and nodes."
        ),
        verbose: bool = typer.Option(
            False, "-v", help="Print each file, parameter and node as it is loaded."
        ),
        wait: bool = typer.Option(
            False, "--wait",
            help="Accepted for roslaunch's scripts: ROS 2 has no master to wait for.",
        ),
    ) -> None:
        choice = _inspection({
            "--nodes": nodes, "--args": node_args is not None,
            "--find-node": find_node is not None, "--dump-params": dump_params,
            "--files": files, "--ros-args": ros_args, "--ros2-args": ros2_args,
        })  # fmt: skip
        if choice is not None:
            inspect(list(words or []), choice, node_args if node_args is not None else find_node)
            return
        status = run_launch(
            list(words or []), sigint_timeout, sigterm_timeout, screen,
            summary=not no_summary, verbose=verbose,
        )  # fmt: skip
        raise typer.Exit(status)
