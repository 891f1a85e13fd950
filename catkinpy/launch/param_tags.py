"""The values of `<param>` and `<rosparam>` tags, from their resolved
attributes: typing, textfile/binfile/command, YAML loading and unrolling."""

from __future__ import annotations

import shlex
import subprocess
from collections.abc import Mapping
from pathlib import Path

import yaml

from catkinpy.launch.graph_names import canonicalize_name, ns_join
from catkinpy.launch.params import ParamValue, convert_value, flatten

COMMAND_TIMEOUT = 60.0
MAX_FILE_BYTES = 16 * 1024 * 1024


def param_value(
    name: str,
    type_: str,
    value: str | None,
    textfile: str | None,
    binfile: str | None,
    command: str | None,
    environ: Mapping[str, str],
) -> ParamValue:
    """The value of one `<param>`; exactly one source must be given."""
    given = [v for v in (value, textfile, binfile, command) if v is not None]
    if len(given) != 1:
        raise ValueError("<param> needs exactly one of value, textfile, binfile, command")
    if value is not None:
        return _typed(value.strip(), type_)
    if textfile is not None:
        return _typed(_read(textfile).decode("utf-8", errors="replace"), type_)
    if binfile is not None:
        return _read(binfile)
    assert command is not None
    return _typed(_run(name, command, environ), type_)


def _typed(text: str, type_: str) -> ParamValue:
    try:
        return convert_value(text, type_)
    except ValueError as error:
        raise ValueError(f"value '{_short(text)}' is not of type {type_}: {error}") from None


def _read(path_text: str) -> bytes:
    path = Path(path_text)
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ValueError(f"file {path} is larger than {MAX_FILE_BYTES} bytes")
        return path.read_bytes()
    except OSError as error:
        raise ValueError(f"cannot read {path}: {error.strerror or error}") from None


def _run(name: str, command: str, environ: Mapping[str, str]) -> str:
    """A command parameter's value: the command's standard output. roslaunch
    runs these while loading (e.g. xacro), so catkinpy does too."""
    try:
        argv = shlex.split(command)
    except ValueError as error:
        raise ValueError(f"cannot split command [{command}]: {error}") from None
    if not argv:
        raise ValueError(f"empty command for parameter [{name}]")
    try:
        done = subprocess.run(
            argv,
            stdout=subprocess.PIPE,
            stdin=subprocess.DEVNULL,
            env=dict(environ),
            timeout=COMMAND_TIMEOUT,
            check=False,
        )
    except FileNotFoundError:
        raise ValueError(
            f"cannot load command parameter [{name}]: no such command [{argv[0]}]"
        ) from None
    except (OSError, subprocess.TimeoutExpired) as error:
        raise ValueError(f"cannot load command parameter [{name}]: {error}") from None
    if done.returncode != 0:
        raise ValueError(
            f"cannot load command parameter [{name}]: command [{command}] "
            f"returned with code [{done.returncode}]"
        )
    return done.stdout.decode("utf-8", errors="replace")


def rosparam_values(
    scope_ns: str, param: str, text: str, source: str | None
) -> dict[str, ParamValue]:
    """The parameters a `<rosparam command="load">` sets, full name → value.
    `param` is the joined ns/param attribute ('' when absent)."""
    where = f"file {source}" if source else "YAML block"
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise ValueError(f"{where} is not valid YAML: {' '.join(str(error).split())}") from None
    except RecursionError:
        raise ValueError(f"{where} is nested too deeply") from None
    if data is None:
        data = {}
    if not param and not isinstance(data, dict):
        raise ValueError("'param' attribute must be set for non-dictionary values")
    full = ns_join(scope_ns, param) if param else scope_ns
    if full == "/" and not isinstance(data, dict):
        raise ValueError("cannot load non-dictionary values into the global namespace '/'")
    out: dict[str, ParamValue] = {}
    flatten(full, data, out)
    return {canonicalize_name(key): value for key, value in out.items()}


def read_rosparam_file(path_text: str) -> str:
    return _read(path_text).decode("utf-8", errors="replace")


def _short(text: str) -> str:
    return text if len(text) <= 60 else text[:57] + "..."
