"""The ROS 1 command names as programs of catkinpy's installation.

`rostopic`, `rosrun`, `catkin_make`, ... are console scripts (pyproject's
[project.scripts]) that all run `main` here: the name the program was started
under picks the catkinpy command (`rostopic echo X` runs `catkinpy topic echo
X`). Being programs, not only shell functions, they work where functions do
not: `timeout 6 rostopic hz T`, `xargs`, scripts, `sh -c`, other shells.
`roscd` changes the shell's folder and stays a shell function.

`shell-init` puts a folder holding only these programs (and `catkinpy`) first
on PATH: links to the installation's scripts, in catkinpy's cache folder, so
that the installation's other programs (its python3, pip) do not come first
with them.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import NoReturn

from catkinpy.shell_functions import SHELL_FUNCTIONS, ShellFunction

ROSCORE_TEXT = "roscore: nothing to start: ROS 2 nodes find each other without a master"
# rqt_graph writes a picture with -o; else it is the live page.
_OUTPUT_OPTIONS = ("-o", "--output")


def program_names() -> list[str]:
    """Every ROS 1 name that is a program (all but the shell-changing ones)."""
    return [function.name for function in SHELL_FUNCTIONS if function.program]


def _function(name: str) -> ShellFunction | None:
    for function in SHELL_FUNCTIONS:
        if function.name == name and function.program:
            return function
    return None


def catkinpy_argv(program: str, args: list[str]) -> list[str] | None:
    """The catkinpy command line that program `program` given `args` runs
    (None: no such program, or roscore, which runs nothing)."""
    function = _function(program)
    if function is None or not function.command:
        return None
    if program == "rqt_graph":
        writes = any(arg in _OUTPUT_OPTIONS or arg.startswith(("-o", "--output=")) for arg in args)
        return ["graph", *args] if writes else ["graph", "--serve", *args]
    return [*function.command, *args]


def main() -> NoReturn:
    """The console script of every ROS 1 program name."""
    from catkinpy.__main__ import exit_process

    program = Path(sys.argv[0]).name
    if program == "roscore":
        print(ROSCORE_TEXT)
        exit_process(0)
    argv = catkinpy_argv(program, sys.argv[1:])
    if argv is None:
        names = ", ".join(program_names())
        print(f"catkinpy: error: {program!r} is not one of catkinpy's programs", file=sys.stderr)
        print(f"hint: run one of: {names}", file=sys.stderr)
        exit_process(2)
    from catkinpy.cli.run_direct import run_argv

    exit_process(run_argv(argv))  # `rosrun PKG EXE ...`: the node, without typer


def scripts_dir() -> Path:
    """The folder of this installation's console scripts (a venv's bin/)."""
    return Path(sys.executable).parent


def installed_in(folder: Path) -> bool:
    """Whether `folder` holds catkinpy's console scripts, these programs too
    (an installation of an older catkinpy has only `catkinpy`)."""
    return all(os.access(folder / name, os.X_OK) for name in ("catkinpy", *program_names()))


def _cache_home() -> Path:
    cache = os.environ.get("XDG_CACHE_HOME", "")
    return Path(cache) if os.path.isabs(cache) else Path.home() / ".cache"


def programs_dir() -> Path | None:
    """A folder holding only the programs and `catkinpy`, as links to this
    installation's scripts (made or repaired here, each link replaced
    atomically); None when the scripts are not installed or the folder cannot
    be written (shell-init then defines shell functions instead)."""
    import hashlib  # here: the programs themselves never need it

    scripts = scripts_dir()
    if not installed_in(scripts):
        return None
    digest = hashlib.sha256(os.fsencode(scripts)).hexdigest()[:16]
    folder = _cache_home() / "catkinpy" / f"bin-{digest}"
    names = ["catkinpy", *program_names()]
    try:
        folder.mkdir(parents=True, exist_ok=True)
        for name in names:
            link, target = folder / name, str(scripts / name)
            if os.path.islink(link) and os.readlink(link) == target:
                continue
            temporary = folder / f".{name}.{os.getpid()}"
            temporary.unlink(missing_ok=True)
            temporary.symlink_to(target)
            os.replace(temporary, link)
    except OSError:
        return None
    return folder
