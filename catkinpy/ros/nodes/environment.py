"""The runtime environment of node processes.

The ros-jazzy wheels install a `.pth` bootstrapper that re-executes every
Python process once with LD_LIBRARY_PATH set, unless
`_ROS_WHEELS_BOOTSTRAP_COMPLETE=1`. A child that inherits that variable
without the matching LD_LIBRARY_PATH cannot load rclpy, so every node is
spawned with both set explicitly (which also saves the re-exec).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping, Sequence
from functools import cache
from pathlib import Path

from catkinpy.errors import RosError
from catkinpy.resources import fastdds_profile
from catkinpy.ros.dds.profile import PROFILE_VARS as PROFILE_VARS

BOOTSTRAP_VAR = "_ROS_WHEELS_BOOTSTRAP_COMPLETE"
# The RMW the wheels install (and rcl loads when RMW_IMPLEMENTATION is unset).
DEFAULT_RMW = "rmw_fastrtps_cpp"
TUNABLES_VAR = "GLIBC_TUNABLES"
# A 640x480 rgb8 frame is 0.9 MB: with glibc's defaults every copy of it (the
# C message, the CDR buffer) is a fresh mmap whose pages fault in, and is
# unmapped again when freed: publishing one frame took 0.86 ms in rclpy's
# conversion and serialisation, 0.15 ms with these (benchmarks/bench_waits.py
# latency budget; camera -> node p99 in bench_nodes fell from 26-200 ms to
# 4-66 ms on a loaded machine). Buffers under 4 MB come from the heap, which
# keeps up to 16 MB free for the next frame instead of trimming it.
MALLOC_TUNABLES = {"glibc.malloc.mmap_threshold": "4194304",
                   "glibc.malloc.trim_threshold": "16777216"}  # fmt: skip


@cache
def ros_library_dirs() -> tuple[str, ...]:
    """The folders holding the wheels' shared libraries, as the bootstrapper
    computes them: `<prefix>/lib` and every `site-packages/ros_*.libs`."""
    version = f"{sys.version_info.major}.{sys.version_info.minor}"
    site = Path(sys.prefix) / "lib" / f"python{version}" / "site-packages"
    dirs = [str(Path(sys.prefix) / "lib")]
    if site.is_dir():
        dirs.extend(sorted(str(p.resolve()) for p in site.glob("ros_*.libs") if p.is_dir()))
    return tuple(dirs)


def node_environment(base: Mapping[str, str] | None = None) -> dict[str, str]:
    """The environment for a node process (or any Python child that imports
    rclpy), derived from `base` (default: os.environ)."""
    env = dict(os.environ if base is None else base)
    parts = [p for p in env.get("LD_LIBRARY_PATH", "").split(os.pathsep) if p]
    for lib in reversed(ros_library_dirs()):
        if lib not in parts:
            parts.insert(0, lib)
    env["LD_LIBRARY_PATH"] = os.pathsep.join(parts)
    env[BOOTSTRAP_VAR] = "1"
    env.setdefault("PYTHONUNBUFFERED", "1")
    env[TUNABLES_VAR] = with_malloc_tunables(env.get(TUNABLES_VAR, ""))
    if not any(env.get(var) for var in PROFILE_VARS):
        profile = fastdds_profile()
        if profile.is_file():
            env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(profile)
    return env


def with_malloc_tunables(tunables: str) -> str:
    """`tunables` (a GLIBC_TUNABLES value) plus MALLOC_TUNABLES, except those
    the user set already: theirs win."""
    own = [t for t in tunables.split(":") if t]
    named = {t.partition("=")[0] for t in own}
    return ":".join(own + [f"{k}={v}" for k, v in MALLOC_TUNABLES.items() if k not in named])


def with_runtime_hints(env: Mapping[str, str]) -> dict[str, str]:
    """`env` for a Python node whose mistakes get a hint after their traceback:
    the folder of site/sitecustomize.py first on PYTHONPATH (it takes itself
    off again inside the node; see there)."""
    hooked = dict(env)
    folder = str(Path(__file__).resolve().parent / "site")
    parts = [p for p in hooked.get("PYTHONPATH", "").split(os.pathsep) if p and p != folder]
    hooked["PYTHONPATH"] = os.pathsep.join([folder, *parts])
    return hooked


def workspace_node_environment(
    base: Mapping[str, str] | None = None,
    *,
    cwd: Path | None = None,
    starts: Sequence[Path] = (),
) -> dict[str, str]:
    """node_environment(base), with the custom messages, services and actions
    built into the devel spaces the node may use (catkinpy/interfaces/devels.py:
    the workspace of `cwd` or of `starts`, those of a sourced setup file) on
    its LD_LIBRARY_PATH, PYTHONPATH and AMENT_PREFIX_PATH: the typesupport
    libraries are looked up by bare name at run time, so the learner need
    not source setup.sh for `run` or `launch` to work. The interfaces
    catkinpy builds into its cache (tf2_msgs: interfaces/bundled_cache.py)
    come last, when built and not built by a workspace too."""
    from catkinpy.interfaces.bundled_cache import cached_devels
    from catkinpy.interfaces.devels import interface_devels

    env = node_environment(base)
    devels = interface_devels(cwd, env, starts)
    devels += cached_devels(devels, env)
    if not devels:
        return env
    from catkinpy.interfaces.layout import runtime_environment

    return runtime_environment(devels, env)


def python_executable() -> str:
    """The interpreter nodes run with: the one catkinpy itself runs in."""
    return sys.executable


def node_command(source: str | os.PathLike[str], args: Sequence[str] = ()) -> list[str]:
    """The argv that starts node `source` with ROS 1 arguments `args`
    translated, for launch and supervisors that spawn (with
    `node_environment()`) instead of exec'ing."""
    from catkinpy.ros.nodes.ros1_args import translate_ros1_args

    return [python_executable(), os.fspath(source), *translate_ros1_args(args)]


def rmw_problem(env: Mapping[str, str] | None = None) -> RosError | None:
    """Why RMW_IMPLEMENTATION in `env` (default: os.environ) names an RMW
    that is not installed, or None. rcl ends the process that imports rclpy
    then (exit 102, "Expected RMW implementation identifier ..."), so this
    is asked first."""
    env = os.environ if env is None else env
    name = env.get("RMW_IMPLEMENTATION", "")
    if not name or name == DEFAULT_RMW:
        return None
    folders = [*ros_library_dirs(), *env.get("LD_LIBRARY_PATH", "").split(os.pathsep)]
    if any(folder and (Path(folder) / f"lib{name}.so").is_file() for folder in folders):
        return None
    return RosError(
        f"RMW_IMPLEMENTATION={name} is not installed here: rclpy would stop every node "
        "and command at once",
        hint=f"unset RMW_IMPLEMENTATION (catkinpy runs {DEFAULT_RMW}, Fast DDS, which "
        "also talks to the other DDS implementations of a robot)",
    )


def check_runtime_environment(env: Mapping[str, str] | None = None) -> None:
    """Raise RosError, before rclpy is loaded, when no node could start with
    `env` (default: os.environ): an RMW that is not installed, a
    ROS_DOMAIN_ID rcl refuses. rcl would say it with a traceback, or end
    the process."""
    from catkinpy.ros.dds.discovery import check_environment

    problem = rmw_problem(env)
    if problem is not None:
        raise problem
    check_environment(env)


def prepare_cli_environment() -> None:
    """Give this (CLI) process the Fast DDS profile nodes get, before rclpy
    is imported: Fast DDS reads the variable when the first participant is
    created. LD_LIBRARY_PATH is already right here (the wheels' re-exec).
    RosError when no participant could start (check_runtime_environment)."""
    check_runtime_environment()
    if not any(os.environ.get(var) for var in PROFILE_VARS):
        profile = fastdds_profile()
        if profile.is_file():
            os.environ["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(profile)
