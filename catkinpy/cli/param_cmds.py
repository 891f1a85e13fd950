"""`param list / get / set / dump / load / delete` (rosparam) on live nodes."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from catkinpy.cli.inspect_cmds import NO_DAEMON_HELP, group, talk
from catkinpy.ros.verbs.param_jobs import check_param_name

app = group(
    "param",
    "Get and set the parameters of running nodes, like rosparam.\n\n"
    "Names are ROS 1 style: /NODE/PARAM (nested ROS 2 parameters a.b are /NODE/a/b).\n\n"
    "Example: catkinpy param set /tutorial_pkg_node/print_brightness true",
)

# `param set /x/offset -5`: a negative number is a value, not an option.
MAX_LOAD_BYTES = 16 * 1024 * 1024  # a parameter file larger than this is not one
MAX_BINARY_BYTES = 1024 * 1024  # -b: rclpy sends a byte array as one `bytes` object a byte
_VALUES = {"ignore_unknown_options": True, "help_option_names": ["-h", "--help"]}


def _is_file(arg: str) -> bool:
    return arg == "-" or arg.endswith((".yaml", ".yml")) or not arg.startswith("/")


@app.command("list")
def param_list(
    namespace: str = typer.Argument("/", metavar="[NAMESPACE]", help="Only names under this."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """List every parameter of every running node as /NODE/PARAM.

    Example: catkinpy param list
    """
    talk("param_list", {"namespace": namespace}, no_daemon)


@app.command("get")
def param_get(
    name: str = typer.Argument(..., metavar="NAME", help="/NODE/PARAM, a node or /."),
    pretty: bool = typer.Option(
        False, "-p", help="Pretty-print (indented key: value lines; not YAML-safe)."
    ),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print a parameter's value as YAML (a node's name: all of its parameters).

    Example: catkinpy param get /tutorial_pkg_node/print_brightness
    """
    check_param_name(name, root=True)
    talk("param_get", {"name": name, "pretty": pretty}, no_daemon)


@app.command("set", context_settings=_VALUES)
def param_set(
    name: str = typer.Argument(..., metavar="NAME", help="/NODE/PARAM"),
    value: str | None = typer.Argument(
        None, metavar="VALUE", help="A YAML value: true, 30, 1.5, text.", show_default=False
    ),
    text_file: Path | None = typer.Option(  # noqa: B008
        None, "-t", "--textfile", metavar="FILE", help="Set the text of FILE (no VALUE then).",
        show_default=False,
    ),
    bin_file: Path | None = typer.Option(  # noqa: B008
        None, "-b", "--binfile", metavar="FILE", show_default=False,
        help="Set the bytes of FILE, a byte array (no VALUE then).",
    ),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Set a parameter of a running node; VALUE is read as YAML (true, 30, 1.5, [1, 2]).

    Example: catkinpy param set /tutorial_pkg_node/print_brightness true
    """
    check_param_name(name)
    _one_source(value, text_file, bin_file)
    # Files are the CLI's (the daemon may not see them): their text or bytes go as they are.
    if bin_file is not None:
        import base64

        data = base64.b64encode(_read_binary_file(bin_file)).decode("ascii")
        talk("param_set", {"name": name, "binary": data}, no_daemon)
    elif text_file is not None:
        talk("param_set", {"name": name, "text": _read_text_file(text_file)}, no_daemon)
    else:
        talk("param_set", {"name": name, "value": value}, no_daemon)


@app.command("dump")
def param_dump(
    args: Annotated[
        list[str] | None,
        typer.Argument(metavar="[FILE] [NODE]", help="File to write (default: print) and/or node."),
    ] = None,
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print (or write to FILE.yaml) the parameters of a node, or of all nodes.

    Example: catkinpy param dump /tutorial_pkg_node params.yaml
    """
    from catkinpy.errors import UsageError

    given = list(args or [])
    if len(given) > 2:
        raise UsageError("dump takes at most a FILE and a NODE", hint="catkinpy param dump --help")
    files = [a for a in given if _is_file(a)]
    spaces = [a for a in given if not _is_file(a)]
    if len(files) > 1 or len(spaces) > 1:
        raise UsageError(
            f"cannot tell the file from the node in {' '.join(given)}",
            hint="name the file with .yaml, the node with a leading /: "
            "catkinpy param dump params.yaml /NODE",
        )
    from catkinpy.cli.output_files import check_output_path, write_output

    if "" in files:
        raise UsageError("the FILE name is empty", hint="catkinpy param dump params.yaml /NODE")
    if files and files[0] != "-":
        check_output_path(Path(files[0]))
    if spaces:
        check_param_name(spaces[0], root=True)
    wanted = {"namespace": spaces[0] if spaces else "/"}
    if not files or files[0] == "-":
        talk("param_dump", wanted, no_daemon)
        return
    from catkinpy.cli.inspect_cmds import TerminalOutput
    from catkinpy.ros.verbs.output import CapturedOutput

    captured = CapturedOutput(TerminalOutput())
    talk("param_dump", wanted, no_daemon, captured)
    write_output(Path(files[0]), captured.text())


def _one_source(value: str | None, text_file: Path | None, bin_file: Path | None) -> None:
    from catkinpy.errors import UsageError

    if text_file is not None and bin_file is not None:
        raise UsageError("give only one of -t FILE or -b FILE",
                         hint="-t sets a file's text, -b its bytes")  # fmt: skip
    if (value is None) == (text_file is None and bin_file is None):
        raise UsageError(
            "give VALUE, -t FILE or -b FILE (one of them)",
            hint="e.g. catkinpy param set /node/rate 30, or -t notes.txt /node/notes",
        )


def _read_binary_file(file: Path) -> bytes:
    """The bytes of `rosparam set -b FILE` (a regular file of at most
    MAX_BINARY_BYTES: a parameter travels in one message to its node)."""
    from catkinpy.errors import UsageError
    from catkinpy.fsutil import ReadRefused, read_bounded

    hint = "give the path of a small file"
    try:
        return read_bounded(file, MAX_BINARY_BYTES)
    except ReadRefused as refused:
        raise UsageError(f"cannot read {refused}", hint=hint) from None
    except OSError as error:
        raise UsageError(f"cannot read {file}: {error.strerror or error}", hint=hint) from None


def _read_text_file(file: Path) -> str:
    """The text of `rosparam set -t FILE` (a file, of at most MAX_LOAD_BYTES)."""
    from catkinpy.errors import UsageError

    try:
        with open(file, "rb") as handle:
            data = handle.read(MAX_LOAD_BYTES + 1)
    except OSError as error:
        raise UsageError(f"cannot read {file}: {error.strerror or error}",
                         hint="give the path of a text file") from None  # fmt: skip
    if len(data) > MAX_LOAD_BYTES:
        raise UsageError(f"{file} is larger than {MAX_LOAD_BYTES // 2**20} MB",
                         hint="a parameter holds a small text")  # fmt: skip
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise UsageError(f"{file} is not UTF-8 text",
                         hint="a ROS 2 string parameter holds text") from None  # fmt: skip


def _read_yaml_file(file: Path) -> str:
    """The text of `param load`'s FILE (`-`: stdin), at most MAX_LOAD_BYTES
    of it, counted as read: /dev/zero or a pipe that never ends is refused."""
    import sys

    from catkinpy.errors import RosError
    from catkinpy.fsutil import ReadRefused, read_bounded

    hint = "give a YAML file of parameters (as `catkinpy param dump` writes)"
    try:
        if str(file) == "-":
            data = sys.stdin.buffer.read(MAX_LOAD_BYTES + 1)
            if len(data) > MAX_LOAD_BYTES:
                raise ReadRefused(Path("standard input"), f"larger than {MAX_LOAD_BYTES:,} bytes")
        else:
            data = read_bounded(file, MAX_LOAD_BYTES)
    except ReadRefused as refused:
        raise RosError(str(refused), hint=hint) from None
    except OSError as error:
        raise RosError(f"cannot read {file}: {error.strerror}", hint=hint) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise RosError(
            f"{file} is not UTF-8 text (byte {error.start} is not): a binary file?", hint=hint
        ) from None


@app.command("load")
def param_load(
    file: Annotated[Path, typer.Argument(metavar="FILE", help="YAML file (- reads stdin).")],
    namespace: str = typer.Argument("/", metavar="[NODE]", help="Where the file's names start."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Set parameters from a YAML file (keys under NODE, or /NODE/PARAM trees).

    Example: catkinpy param load params.yaml /tutorial_pkg_node
    """
    text = _read_yaml_file(file)
    talk("param_load", {"file": str(file), "text": text, "namespace": namespace}, no_daemon)


@app.command("delete")
def param_delete(
    name: str = typer.Argument(..., metavar="NAME", help="/NODE/PARAM"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Delete (undeclare) a parameter, where the node allows it.

    Example: catkinpy param delete /my_node/extra
    """
    check_param_name(name)
    talk("param_delete", {"name": name}, no_daemon)


def register(root: typer.Typer) -> None:
    root.add_typer(app, name="param")
