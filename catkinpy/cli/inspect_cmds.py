"""Helpers shared by the graph inspection commands (node, topic, service).

Not a command module itself. Nothing here imports rclpy at import time:
`catkinpy node --help` must stay as fast as `catkinpy --help`.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterable, Iterator, Mapping
from typing import TYPE_CHECKING, Any

import typer

if TYPE_CHECKING:
    from catkinpy.ros.daemon.address import DaemonSquatted
    from catkinpy.ros.graph.live import Graph
    from catkinpy.ros.verbs.output import Output

NO_DAEMON_HELP = "Join the graph from this command instead of asking the graph daemon."


def group(name: str, help_text: str) -> typer.Typer:
    return typer.Typer(
        name=name,
        help=help_text,
        no_args_is_help=True,
        add_completion=False,
        rich_markup_mode=None,
        context_settings={"help_option_names": ["-h", "--help"]},
    )


def open_graph(verb: str) -> Graph:
    from catkinpy.ros.graph.live import Graph

    return Graph(verb)


def warn(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def bound(timeout: float, option: str = "--timeout") -> float | None:
    """--timeout in seconds, 0 meaning wait forever; a usage error for a
    negative one or nan (which no deadline ever passes: it waited forever)."""
    import math

    from catkinpy.errors import UsageError

    if not timeout >= 0 or math.isinf(timeout):
        raise UsageError(
            f"{option} must be a number of seconds, 0 or more, not {timeout:g}",
            hint=f"e.g. {option} 5 (0 waits forever)",
        )
    return timeout if timeout > 0 else None


def positive(value: float, option: str, what: str, example: str) -> float:
    """An option that must be a finite number above 0 (`-r` Hz, a service
    call's --timeout): a usage error otherwise, as rostopic's `rate must be
    greater than zero`."""
    import math

    from catkinpy.errors import UsageError

    if not value > 0 or math.isinf(value):
        raise UsageError(f"{option} must be {what} greater than zero, not {value:g}",
                         hint=f"e.g. {option} {example}")  # fmt: skip
    return value


def stream(chunks: Iterable[str], suffix: str = "") -> None:
    """Print each chunk as it comes (flushed, for pipes); a closed pipe
    (`| head`) ends quietly."""
    try:
        for chunk in chunks:
            sys.stdout.write(chunk + suffix + "\n")
            sys.stdout.flush()
    except BrokenPipeError:
        _quiet_stdout()


def _quiet_stdout() -> None:
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())


class TerminalOutput:
    """A job's text on this process's stdout and stderr, flushed as it comes
    (for pipes); a closed stdout (`| head`) ends the job quietly."""

    def out(self, text: str) -> None:
        from catkinpy.ros.verbs.output import OutputClosed

        try:
            sys.stdout.write(text)
            sys.stdout.flush()
        except BrokenPipeError:
            _quiet_stdout()
            raise OutputClosed from None

    def err(self, text: str) -> None:
        sys.stderr.write(text)
        sys.stderr.flush()


SQUAT_HINT = ("that folder is not yours: have it removed (as root), or set XDG_RUNTIME_DIR "
              "to a private folder of yours")


def squat_warning(command: str, squat: DaemonSquatted) -> None:
    warn(f"catkinpy {command}: warning: {squat}; answering without the graph daemon")
    warn(f"hint: {SQUAT_HINT}")


def squat_notice(command: str) -> Callable[[DaemonSquatted], None]:
    """What a read-only verb says when it cannot ask the daemon for that reason."""
    return lambda squat: squat_warning(command, squat)


def talk(verb: str, args: Mapping[str, Any], no_daemon: bool = False,
         output: Output | None = None) -> None:  # fmt: skip
    """Run a verb that talks to the graph (verbs/jobs.py): by the graph
    daemon when one runs (--no-daemon, CATKINPY_NO_DAEMON=1: never), else
    in this process, which then has a daemon start for the next command.
    Same text, errors and exit status either way."""
    from catkinpy.ros.daemon.address import DaemonGone, DaemonSquatted, daemon_disabled
    from catkinpy.ros.verbs.output import OutputClosed

    shown: Output = output if output is not None else TerminalOutput()
    start_daemon = False
    try:
        if not (no_daemon or daemon_disabled()):
            from catkinpy.ros.daemon.address import daemon_address
            from catkinpy.ros.daemon.job_client import JobFallback, run_job

            try:
                run_job(daemon_address(), verb, args, shown)
                return
            except DaemonSquatted as squat:
                squat_warning(verb.replace("_", " "), squat)
            except JobFallback:
                pass  # this job is for this process (a workspace's own type)
            except DaemonGone as gone:
                from catkinpy.ros.daemon.address import DaemonHung

                start_daemon = not isinstance(gone, DaemonHung)
        from catkinpy.ros.verbs.jobs import run_in_process

        run_in_process(verb, args, shown)
    except OutputClosed:
        pass
    finally:
        if start_daemon:
            from catkinpy.ros.daemon.client import start_in_background

            start_in_background()


def bullet_lines(items: Iterable[str]) -> Iterator[str]:
    for item in items:
        yield f" * {item}"
