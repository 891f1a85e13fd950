"""The `catkinpy` application: the root group, its commands loaded on
demand, and the error contract.

Every command module exposes `register(root)`, adding its commands to a
typer app. Commands import their domain code inside the function body so
that `catkinpy --help` stays fast and never imports rclpy.
"""

from __future__ import annotations

import importlib
import sys
import traceback
from collections.abc import Sequence
from typing import Any

import typer

from catkinpy import __version__
from catkinpy.errors import CatkinpyError, error_lines

_debug = False


def _version(value: bool) -> None:
    if value:
        typer.echo(f"catkinpy {__version__}")
        raise typer.Exit()


def _root(
    debug: bool = typer.Option(False, "--debug", help="Show a traceback on errors."),
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Show the version."
    ),
) -> None:
    global _debug
    _debug = debug


# Every command word, in the order `--help` lists them, and the module of
# catkinpy.cli whose `register(root)` defines it. A command's module is
# imported and built by typer only when that word is used: typer builds every
# parameter of every command it is given (~10 ms for all of them), and
# `catkinpy make` or `topic list --help` need one.
COMMANDS: dict[str, str] = {
    "init_workspace": "workspace_cmds",
    "create_pkg": "workspace_cmds",
    "make": "make_cmd",
    "shell-init": "shell_cmds",
    "run": "run_cmd",
    "launch": "launch_cmd",
    "graph": "graph_cmd",
    "image_view": "web_cmds",
    "plot": "web_cmds",
    "console": "web_cmds",
    "find": "find_cmds",
    "list": "find_cmds",
    "pack": "pack_cmds",
    "ls": "files_cmds",
    "edit": "files_cmds",
    "cp": "files_cmds",
    "node": "node_cmds",
    "topic": "topic_cmds",
    "service": "service_cmds",
    "msg": "msg_cmds",
    "srv": "msg_cmds",
    "param": "param_cmds",
    "bag": "bag_cmds",
    "daemon": "daemon_cmds",
    "doctor": "doctor_cmd",
    "multicast": "doctor_cmd",
    "tutorial": "tutorial_cmds",
}

# Other spellings that run a command, listed nowhere (help, completion, "Did you mean").
ALIASES: dict[str, str] = {
    "init-workspace": "init_workspace",
    "create-pkg": "create_pkg",
    "shell_init": "shell-init",
}

_built: dict[str, typer.core.TyperGroup] = {}  # module name -> its commands, built once


def module_commands(module_name: str) -> typer.core.TyperGroup:
    """The commands that the module `catkinpy.cli.<module_name>` registers,
    built by typer (a group, even for a module with one command)."""
    if module_name not in _built:
        holder = typer.Typer(add_completion=False, rich_markup_mode=None)
        holder.callback()(_no_options)  # typer makes a group only of an app with a callback
        importlib.import_module(f"catkinpy.cli.{module_name}").register(holder)
        group = typer.main.get_command(holder)
        assert isinstance(group, typer.core.TyperGroup)
        _built[module_name] = group
    return _built[module_name]


def _no_options() -> None:
    pass


class CommandsOnDemand(typer.core.TyperGroup):
    """The root group, loading its commands lazily as click documents it
    (list_commands/get_command): a command's module is imported and built
    the first time its word is looked up. It lists no hidden command.
    (`ctx` is typer's click Context, whose class typer keeps in a private
    module: typed Any here.)"""

    def list_commands(self, ctx: Any) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        name = ALIASES.get(cmd_name, cmd_name)
        if name not in self.commands and name in COMMANDS:
            found = module_commands(COMMANDS[name]).get_command(ctx, name)
            if found is not None:
                self.add_command(found, name)
        return self.commands.get(name)

    def resolve_command(self, ctx: Any, args: list[str]) -> Any:
        if args and self.get_command(ctx, args[0]) is None:
            for name in COMMANDS:  # typer's "Did you mean" picks from the loaded commands
                self.get_command(ctx, name)
        return super().resolve_command(ctx, args)


app = typer.Typer(
    name="catkinpy",
    help=(
        "catkin-style workspaces and ROS 1 tools for Python nodes on ROS 2 Jazzy.\n\n"
        "Example: catkinpy init_workspace ~/ros_workspace/src"
    ),
    cls=CommandsOnDemand,
    add_completion=False,
    no_args_is_help=True,
    rich_markup_mode=None,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)
app.callback()(_root)


def root_group() -> CommandsOnDemand:
    """The click group of the whole CLI (its commands load on demand)."""
    group = typer.main.get_command(app)
    assert isinstance(group, CommandsOnDemand)
    return group


def _command_path(group: typer.core.TyperGroup, argv: Sequence[str]) -> str:
    """The command words of `argv` (e.g. `topic echo`), for the error prefix."""
    words: list[str] = []
    current: object = group
    ctx = typer.Context(group, info_name="catkinpy", resilient_parsing=True)
    for token in argv:
        if token.startswith("-"):
            continue
        if not isinstance(current, typer.core.TyperGroup):
            break
        found = current.get_command(ctx, token)
        if found is None:
            break
        words.append(token)
        current = found
    return " ".join(words)


def quiet_stdout() -> None:
    """Send the rest of standard output nowhere (its reader has gone)."""
    import os

    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):  # no file descriptor (a test's captured stdout)
        pass


def report_error(command: str, error: CatkinpyError) -> None:
    for line in error_lines(command, error):
        print(line, file=sys.stderr)


def run(argv: Sequence[str]) -> int:
    """Run the CLI on `argv`; return the exit code."""
    if argv[:1] == ["_complete"]:  # shell completion: not a command of its own
        from catkinpy.cli.complete_cmd import complete_main

        return complete_main(argv[1:])
    command = root_group()
    try:
        result = command.main(args=list(argv), prog_name="catkinpy", standalone_mode=False)
        sys.stdout.flush()  # output stuck in the buffer fails here, within the contract
    except CatkinpyError as error:
        if _debug:
            traceback.print_exc()
        report_error(_command_path(command, argv), error)
        return error.exit_code
    except typer.Exit as done:
        return done.exit_code
    except KeyboardInterrupt:
        return 130
    except typer.Abort:
        print("Aborted.", file=sys.stderr)
        return 1
    except BrokenPipeError:  # `| head` has gone: the rest goes nowhere, quietly
        quiet_stdout()
        return 0
    except Exception as exc:  # click's usage errors: same shape as standalone mode
        show = getattr(exc, "show", None)
        exit_code = getattr(exc, "exit_code", None)
        if callable(show) and isinstance(exit_code, int):
            show()
            return exit_code
        from catkinpy.cli.output_files import stdout_failure

        failure = stdout_failure(exc)
        if failure is not None:  # a full disk under `> file`: the user's to fix
            report_error(_command_path(command, argv), failure)
            return 1
        if _debug:
            raise
        # A bug of catkinpy's, not the user's: still no traceback by default.
        report_error(
            _command_path(command, argv),
            CatkinpyError(
                f"internal error: {type(exc).__name__}: {exc}",
                hint="run the command again with --debug (catkinpy --debug ...) and report "
                "the traceback",
            ),
        )
        return 1
    return result if isinstance(result, int) else 0
