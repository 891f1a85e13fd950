"""Interface packages catkinpy ships as definitions and builds on first need:
tf2_msgs (the TFMessage of /tf and /tf_static), which the ROS 2 wheels lack.

Where the built package lives: a per-user cache, not a workspace, so the
simulated ROSbot, `catkinpy topic echo /tf`, `topic info` and the web view
find it whatever folder they start in and without the learner adding
tf2_msgs to a workspace:

    ${XDG_CACHE_HOME:-~/.cache}/catkinpy/interfaces/<key>/    a devel layout (layout.py)

($CATKINPY_CACHE_DIR/interfaces/<key>/ when that is set.)

`<key>` is catkinpy's version, the Python version and a checksum of the
venv's prefix and of the bundled definitions: the libraries link against
this venv's geometry_msgs and this Python's ABI, so another venv, Python or
definition builds its own copy, never a wrong one.

Building is `catkinpy make`'s own code (package_build.py: read, generate,
compile, install) from catkinpy/bundled/<pkg>/, under a lock (two
simulations starting at once build once; the second waits), into a
temporary folder renamed into place at the end: the folder with the key
exists only complete, so a killed build leaves nothing to half-load (its
leftover is removed by the next build, under the lock). The libraries find
each other by $ORIGIN, so the rename does not break them.

Who builds: the simulated ROSbot, when it starts and the folder is missing
(it is the first that needs /tf; see bundled/rosbot/transforms.py).
Who reads: `cached_devels()` is a few stat calls, no parsing (run, launch
and every inspection verb ask, through devels.py's callers), and counts a
bundled package only when no workspace devel space already built one of
the same name (a learner's own tf2_msgs wins, never two copies at once).

Nothing here imports rclpy or the generators at import time.
"""

from __future__ import annotations

import os
import shutil
import sys
import zlib
from collections.abc import Callable, Iterable, Mapping
from functools import cache
from pathlib import Path

from catkinpy import __version__
from catkinpy.errors import BuildError
from catkinpy.interfaces.layout import DevelLayout, packages_in
from catkinpy.resources import bundled_dir

# The bundled interface packages, in build order (a later one may use an earlier one).
BUNDLED_INTERFACES = ("tf2_msgs",)
_DEFINITION_FILES = ("package.xml", "CMakeLists.txt")
CACHE_VAR = "CATKINPY_CACHE_DIR"  # the tests share one folder across their fresh HOMEs


def cache_home(env: Mapping[str, str] | None = None) -> Path:
    """catkinpy's per-user cache folder: $CATKINPY_CACHE_DIR, else under
    XDG_CACHE_HOME (as pip's), else ~/.cache/catkinpy."""
    env = os.environ if env is None else env
    own = env.get(CACHE_VAR, "").strip()
    if own and os.path.isabs(own):
        return Path(own)
    base = env.get("XDG_CACHE_HOME", "").strip()
    home = env.get("HOME", "").strip()
    root = Path(base) if base and os.path.isabs(base) else (
        Path(home) if home else Path.home()) / ".cache"  # fmt: skip
    return root / "catkinpy"


def definition_folder(package: str) -> Path:
    return bundled_dir() / package


def _definition_bytes(package: str) -> bytes:
    folder = definition_folder(package)
    paths = [folder / name for name in _DEFINITION_FILES]
    paths += sorted((folder / "msg").glob("*.msg"))
    return b"\0".join(path.name.encode() + b"\0" + path.read_bytes() for path in paths)


@cache
def cache_key() -> str:
    """What the built libraries depend on, as a folder name (once a process)."""
    checksum = zlib.crc32(os.path.realpath(sys.prefix).encode("utf-8", "surrogateescape"))
    for package in BUNDLED_INTERFACES:
        checksum = zlib.crc32(_definition_bytes(package), checksum)
    python = f"py{sys.version_info.major}{sys.version_info.minor}"
    return f"{__version__}-{python}-{checksum:08x}"


def bundled_devel(env: Mapping[str, str] | None = None) -> Path:
    """Where the bundled interfaces are (or will be) built."""
    return cache_home(env) / "interfaces" / cache_key()


def built_devel(env: Mapping[str, str] | None = None) -> Path | None:
    """The cache's devel space when it is built, else None."""
    devel = bundled_devel(env)
    return devel if packages_in(DevelLayout(devel)) else None


def cached_devels(
    workspace_devels: Iterable[Path], env: Mapping[str, str] | None = None
) -> list[Path]:
    """The cache's devel space, as an underlay of `workspace_devels`, when it
    is built and adds a package none of them has (else an empty list)."""
    devel = built_devel(env)
    if devel is None:
        return []
    theirs = {name for other in workspace_devels for name in packages_in(DevelLayout(other))}
    return [devel] if set(packages_in(DevelLayout(devel))) - theirs else []


def build_command() -> str:
    """What a learner runs for the bundled interfaces to be built: the
    simulation builds them when it starts."""
    return "catkinpy launch rosbot_description rosbot.launch"


def build_bundled_interfaces(
    env: Mapping[str, str] | None = None,
    jobs: int = 2,
    progress: Callable[[str], None] | None = None,
) -> Path:
    """Build every bundled interface package into the cache unless it is
    there; returns its devel space. Raises BuildError (no compiler: with the
    same hint as make's; the cache not writable) or PackageError."""
    devel = bundled_devel(env)
    if built_devel(env) is not None:
        return devel
    try:
        return _build_locked(devel, env, jobs, progress)
    except OSError as error:
        raise BuildError(
            f"cannot build {', '.join(BUNDLED_INTERFACES)} into {devel}: "
            f"{error.strerror or error}",
            hint="make the folder writable, or set XDG_CACHE_HOME to a writable folder",
        ) from error


def _build_locked(
    devel: Path,
    env: Mapping[str, str] | None,
    jobs: int,
    progress: Callable[[str], None] | None,
) -> Path:
    import fcntl

    devel.parent.mkdir(parents=True, exist_ok=True)
    with open(devel.parent / f".{devel.name}.lock", "w", encoding="utf-8") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if built_devel(env) is not None:
            return devel  # another process built it while this one waited
        for leftover in devel.parent.glob(f".{devel.name}.build-*"):
            shutil.rmtree(leftover, ignore_errors=True)  # a killed build's
        work = devel.parent / f".{devel.name}.build-{os.getpid()}"
        try:
            _build_into(work, jobs, progress)
            os.rename(work / "devel", devel)
        finally:
            shutil.rmtree(work, ignore_errors=True)
    return devel


def _build_into(work: Path, jobs: int, progress: Callable[[str], None] | None) -> None:
    from catkinpy.interfaces.catalog import catalog
    from catkinpy.interfaces.finding import interface_files
    from catkinpy.interfaces.package_build import build_package_interfaces, staging_folder
    from catkinpy.workspace.package_xml import parse_package_xml

    layout = DevelLayout(work / "devel")
    listed = [interface_files(definition_folder(name), name) for name in BUNDLED_INTERFACES]
    known = catalog(listed, layout)
    for files in listed:
        manifest = parse_package_xml(files.folder / "package.xml")
        build_package_interfaces(
            files, known, layout, staging_folder(work / "build", files.package),
            declared=manifest.depend_names(), jobs=jobs, progress=progress,
        )  # fmt: skip


def main() -> int:
    """`python -m catkinpy.interfaces.bundled_cache`: build into the cache
    (the simulation runs this as a child, so the parsing and generating
    never hold its interpreter); a failure is one line on stderr, status 1."""
    from catkinpy.errors import CatkinpyError

    try:
        print(build_bundled_interfaces(jobs=1))
    except CatkinpyError as error:
        hint = f" ({error.hint})" if error.hint else ""
        print(f"{error.message}{hint}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
