"""`catkinpy run PKG EXECUTABLE [ARGS ...]`: finding the node and exec-ing it,
and the path that does so without loading typer.

`run` is the command whose start-up the learner waits for before anything
appears in the graph: typer and the command tree take ~35 ms of the ~70 ms
catkinpy spends before the exec (benchmarks/bench_waits.py, `rosrun
astra_launch camera`). The plain form, no option before PKG, is therefore
run here straight from the entry points (`catkinpy` and the `rosrun`
program); everything else (`run --prefix ...`, `run --help`, a missing
argument, `catkinpy --debug run ...`) goes through typer as before. Both
end in run_node, and an error prints the same two lines either way.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence


def run_node(
    package_name: str, executable: str, args: list[str], prefix: str = "", debug: bool = False
) -> None:
    """Find the node and exec it; returns only by raising CatkinpyError."""
    import os
    import shlex

    from catkinpy.errors import UsageError
    from catkinpy.ros.nodes.start import exec_node
    from catkinpy.workspace.index import find_package
    from catkinpy.workspace.node_lookup import find_node

    try:
        prefix_words = shlex.split(prefix)
    except ValueError as error:
        raise UsageError(
            f"--prefix {prefix!r}: {error}",
            hint="quote the prefix as one word: --prefix 'gdb -ex run --args'",
        ) from None
    package = find_package(package_name)
    if debug:
        print(f"[rosrun] Looking in package dir: {package.path}")
    target = find_node(package, executable)
    if prefix_words and not os.path.basename(prefix_words[0]).startswith("python"):
        from catkinpy.ros.nodes.start import prefix_program

        prefix_program(prefix_words[0], os.environ)  # its error before anything starts
    from catkinpy.ros.daemon.client import start_in_background

    start_in_background()  # so the `rosnode list` typed next answers at once
    exec_node(
        str(target.path), args, python=target.python, who="catkinpy run",
        package_folder=package.path, prefix=prefix_words, debug=debug,
    )  # fmt: skip


def plain_run(argv: Sequence[str]) -> tuple[str, str, list[str]] | None:
    """(PKG, EXECUTABLE, ARGS) when `argv` is `run PKG EXECUTABLE [ARGS ...]`
    with no option before EXECUTABLE; None for any other command line.
    What follows EXECUTABLE is the node's, as typer's `run` has it
    (allow_interspersed_args=False: even `--help` and `--`)."""
    if len(argv) < 3 or argv[0] != "run" or argv[1].startswith("-") or argv[2].startswith("-"):
        return None
    return argv[1], argv[2], list(argv[3:])


def run_without_typer(argv: Sequence[str]) -> int | None:
    """Run `argv` if it is a plain `run` (plain_run); the exit status of its
    error, or None when `argv` is for typer. On success the node replaces
    this process, so nothing returns."""
    plain = plain_run(argv)
    if plain is None:
        return None
    from catkinpy.errors import CatkinpyError, error_lines

    try:
        run_node(*plain)
    except CatkinpyError as error:
        for line in error_lines("run", error):
            print(line, file=sys.stderr)
        return error.exit_code
    except KeyboardInterrupt:
        return 130
    except Exception:  # noqa: BLE001 - a bug of catkinpy's: typer's path reports it as such
        return None
    raise AssertionError("run_node returned without exec")  # pragma: no cover


def run_argv(argv: Sequence[str]) -> int:
    """The CLI on `argv` for the entry points: a plain `run` without typer,
    anything else through typer (app.run); the exit code."""
    code = run_without_typer(argv)
    if code is None:
        from catkinpy.cli.app import run

        code = run(argv)
    return code
