"""Run a LaunchPlan as roslaunch runs one: start every node in document
order, each in its own process group; stream or log its output; respawn,
end the launch on a `required` node's death or when every node has exited;
on Ctrl-C / SIGTERM stop everything (SIGINT, then SIGTERM, then SIGKILL).

`run_plan(plan, options, console) -> exit status` is the entry point; the
console lines are roslaunch's (pmon.py, nodeprocess.py, launch.py). The
supervised loop itself is `Supervisor` (supervised.py), which also runs
plain ProcessSpecs (unit tests, other runners).

Exit status: 0 when every node ended cleanly: exit 0 by itself, or ended
(with any status) once our SIGINT/SIGTERM asked it to; 1 when a node could
not be started, a required node died, a node died by itself with another
status (unless it respawns), or a node needed SIGKILL.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from catkinpy.errors import CatkinpyError, LaunchError
from catkinpy.fsutil import atomic_write
from catkinpy.launch.console import Console
from catkinpy.launch.log_files import (
    RunFiles,
    create_run_files,
    log_usage_warning,
    process_name,
)
from catkinpy.launch.param_files import global_params_file, node_params_file
from catkinpy.launch.plan import LaunchPlan, Node
from catkinpy.launch.rosparam_commands import apply_rosparam_commands
from catkinpy.launch.spawn import PackageFinder, ProcessSpec, node_spec, param_server_spec
from catkinpy.launch.summary import summary_text
from catkinpy.launch.supervised import Supervisor

if TYPE_CHECKING:
    from catkinpy.ros.graph.mismatch_watch import MismatchWatch

__all__ = ["Console", "SupervisorOptions", "console_for_cli", "run_plan"]

DEFAULT_SIGINT_TIMEOUT = 2.0
DEFAULT_SIGTERM_TIMEOUT = 1.0


@dataclass
class SupervisorOptions:
    sigint_timeout: float = DEFAULT_SIGINT_TIMEOUT
    sigterm_timeout: float = DEFAULT_SIGTERM_TIMEOUT
    environ: Mapping[str, str] | None = None  # default: os.environ
    cwd: Path | None = None  # default: the current folder
    run_id: str | None = None  # default: a new UUID
    bold: bool = False  # roslaunch's bold lines (for a terminal)
    handle_signals: bool = True  # SIGINT/SIGTERM/SIGHUP stop the launch (main thread only)
    find_package: PackageFinder | None = None  # default: workspace/index.py find_package
    # Polled every 50 ms; returning True stops the launch as Ctrl-C does.
    should_stop: Callable[[], bool] | None = None
    # The launch owns this process (the CLI): orphans of the nodes' trees
    # become its children, to be stopped with the launch (tree_guard.py).
    own_process: bool = False
    # A watchdog process ends the nodes' trees if the supervisor is killed.
    watchdog: bool = True
    # Warn of a node of the launch whose topic or service type is not the
    # graph's (ros/graph/mismatch_watch.py; asks the graph daemon of the
    # process's own environment, so only for a launch run with os.environ).
    watch_types: bool = False
    summary: bool = True  # roslaunch's summary of parameters and nodes (--no-summary: off)
    # Called once every node is started (see Supervisor.after_start).
    after_start: Callable[[], None] | None = None


def run_plan(plan: LaunchPlan, options: SupervisorOptions, console: Console) -> int:
    """Run `plan` until it ends or is interrupted; returns the exit status.
    Raises LaunchError only before anything was started (no log folder)."""
    environ = dict(os.environ if options.environ is None else options.environ)
    cwd = options.cwd or Path.cwd()
    try:
        files = create_run_files(environ, options.run_id)
    except OSError as error:
        raise LaunchError(
            f"cannot create the launch's log folder: {error}",
            hint="set ROS_LOG_DIR (or ROS_HOME) to a writable folder",
        ) from None
    with open(files.supervisor_log, "a", encoding="utf-8") as log:
        def tee(text: str) -> None:
            log.write(text)
            log.flush()

        console.log.append(tee)
        try:
            return _run(plan, options, console, files, environ, cwd)
        finally:
            if console.close is not None:
                console.close()  # what a stalled reader never took goes to the log
            console.log.remove(tee)


def _run(
    plan: LaunchPlan,
    options: SupervisorOptions,
    console: Console,
    files: RunFiles,
    environ: dict[str, str],
    cwd: Path,
) -> int:
    supervisor = Supervisor(options.sigint_timeout, options.sigterm_timeout, console, files)
    supervisor.bold = options.bold
    supervisor.should_stop = options.should_stop
    supervisor.after_start = options.after_start
    supervisor.guard.adopt_orphans = options.own_process
    supervisor.guard.use_watchdog = options.watchdog
    warning = log_usage_warning(files.folder.parent)
    if warning:
        supervisor.err(warning)
    supervisor.out(f"... logging to {files.supervisor_log}")
    supervisor.out("Press Ctrl-C to interrupt")
    if options.summary:
        supervisor.out(summary_text(plan))
    plan, notes = apply_rosparam_commands(plan, cwd)
    for note in notes:
        supervisor.out(note)
    core = _param_server(plan, files, environ, supervisor)
    finder = options.find_package or _default_finder(cwd, environ)

    def node_specs() -> Iterator[ProcessSpec]:
        # Resolved one at a time, as roslaunch does: an error shows where it happens.
        for counter, node in enumerate(plan.nodes, start=1):
            name = process_name(node, counter)
            try:
                yield _node_spec(plan, node, name, finder, environ, cwd, files, supervisor)
            except CatkinpyError as error:
                supervisor.start_failed(
                    name,
                    f"cannot launch node of type [{node.package}/{node.executable}]: "
                    f"{error.message}",
                    error.hint,
                )

    watch = _mismatch_watch(plan, options, environ)
    if watch is not None:
        supervisor.notices = watch.notices
        watch.start()
    try:
        return supervisor.run(core, node_specs(), handle_signals=options.handle_signals)
    finally:
        if watch is not None:
            watch.stop()


def _mismatch_watch(
    plan: LaunchPlan, options: SupervisorOptions, environ: dict[str, str]
) -> MismatchWatch | None:
    if not options.watch_types or not plan.nodes:
        return None
    from catkinpy.ros.graph.mismatch_watch import MismatchWatch

    if not MismatchWatch.wanted(environ):
        return None
    return MismatchWatch({node.namespace.rstrip("/") + "/" + node.name for node in plan.nodes},
                         environ)


def _default_finder(cwd: Path, environ: Mapping[str, str]) -> PackageFinder:
    from catkinpy.workspace.index import find_package

    return lambda name: find_package(name, cwd=cwd, env=environ)


def _param_server(
    plan: LaunchPlan, files: RunFiles, environ: Mapping[str, str], supervisor: Supervisor
) -> ProcessSpec | None:
    params = global_params_file(plan, {"/run_id": files.run_id})
    if params is None:
        return None
    for warning in params.warnings:
        supervisor.err(f"warning: {warning}")
    path = files.params_file("catkinpy_param_server")
    atomic_write(path, params.text)
    spec = param_server_spec(path, environ, files)
    spec.notes.append(f"setting /run_id to {files.run_id}")
    return spec


def _node_spec(
    plan: LaunchPlan,
    node: Node,
    name: str,
    finder: PackageFinder,
    environ: Mapping[str, str],
    cwd: Path,
    files: RunFiles,
    supervisor: Supervisor,
) -> ProcessSpec:
    from catkinpy.launch.spawn import program_argv

    if node.machine not in (None, "", "localhost"):
        supervisor.err(f"warning: [{name}] machine {node.machine!r}: started on this machine")
    program = program_argv(node, finder)
    params = node_params_file(plan, node)
    params_path = None
    if params is not None:
        for warning in params.warnings:
            supervisor.err(f"warning: {warning}")
        params_path = files.params_file(name)
        atomic_write(params_path, params.text)
    # rcl's log files of the run's nodes go with the run's other logs, as
    # roslaunch's do (not one more <exe>_<pid>_<time>.log in ~/.ros/log).
    environ = {**environ, "ROS_LOG_DIR": str(files.folder)}
    return node_spec(plan, node, name, program, environ, cwd, params_path)


def console_for_cli() -> Console:
    """The console the CLI gives: this process's stdout and stderr, never
    blocking the supervisor when their reader stalls (console_streams.py)."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    try:
        return Console.file_descriptors(sys.stdout.fileno(), sys.stderr.fileno())
    except (OSError, ValueError):  # no file descriptors (an embedding tool)
        return Console.streams(sys.stdout, sys.stderr)
