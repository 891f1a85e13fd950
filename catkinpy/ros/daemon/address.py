"""Which graph daemon serves a terminal: the path of its socket.

One daemon per user and graph. Its socket is a file in a folder only its
user can enter (`$XDG_RUNTIME_DIR/catkinpy` when that runtime folder is the
user's own and private, else `/tmp/catkinpy-<uid>`, created 0700): another
local user can neither connect to it (flood it, read the graph through it)
nor bind the name first (squat it), as they could an abstract socket whose
name is predictable. A folder there that is not ours (a symlink, or another
user's folder made before ours) is reported as what it is: `DaemonSquatted`
naming its owner. Next to each socket, a lock file that the daemon holds
(flock) while it serves: binding alone is no lock for a socket file, whose
path outlives a killed daemon.

The socket's name holds the ROS_DOMAIN_ID and a digest of everything that
changes what discovery finds (the environment, and the network namespace:
processes of two namespaces share the folder but not the graph), of the
protocol version and of the code the daemon runs (an upgraded catkinpy
never asks an old daemon).
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
from collections.abc import Mapping
from functools import cache
from pathlib import Path

PROTOCOL = 3
NAME_PREFIX = "graph-"
SOCKET_SUFFIX = ".sock"
LOCK_SUFFIX = ".lock"
NO_DAEMON_VAR = "CATKINPY_NO_DAEMON"
# A Unix socket path must fit sockaddr_un's sun_path (108 bytes with its NUL).
MAX_SOCKET_PATH = 107
# What changes the graph a participant sees (discovery, transports, security, the RMW).
DISCOVERY_VARS = (
    "ROS_AUTOMATIC_DISCOVERY_RANGE",
    "ROS_STATIC_PEERS",
    "ROS_LOCALHOST_ONLY",
    "ROS_DISCOVERY_SERVER",
    "ROS_SUPER_CLIENT",
    "RMW_IMPLEMENTATION",
    "FASTRTPS_DEFAULT_PROFILES_FILE",
    "FASTDDS_DEFAULT_PROFILES_FILE",
    "FASTDDS_ENVIRONMENT_FILE",
    "FASTDDS_BUILTIN_TRANSPORTS",
    "ROS_SECURITY_ENABLE",
    "ROS_SECURITY_STRATEGY",
    "ROS_SECURITY_KEYSTORE",
    "ROS_SECURITY_ENCLAVE_OVERRIDE",
    "CYCLONEDDS_URI",
    "ZENOH_ROUTER_CONFIG_URI",
    "ZENOH_SESSION_CONFIG_URI",
)
# The sub-packages of catkinpy/ros whose code decides what a daemon answers
# (the graph, and the verbs it runs for its clients).
DAEMON_SOURCES = ("daemon", "graph", "dds", "verbs", "topics", "services", "params", "messages")


class DaemonGone(Exception):
    """No daemon of ours answers at the address (none runs, or it ended)."""


class DaemonHung(DaemonGone):
    """A daemon of ours listens but did not answer in time."""


class DaemonSquatted(DaemonGone):
    """The daemon's folder exists but is not this user's private folder:
    no daemon can serve this user there (the message says whose it is)."""


@cache
def _code_digest() -> str:
    ros = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256(str(ros).encode())
    for folder in DAEMON_SOURCES:
        for path in sorted((ros / folder).glob("*.py")):
            digest.update(path.name.encode())
            try:
                digest.update(path.read_bytes())
            except OSError:
                pass
    return digest.hexdigest()


def network_namespace() -> str:
    """This process's network namespace (`net:[4026531840]`): the graph a
    participant discovers is that namespace's, while a socket file is seen
    from every namespace that shares the filesystem (`ip netns exec`)."""
    try:
        return os.readlink("/proc/self/ns/net")
    except OSError:
        return ""


def _private_base(env: Mapping[str, str]) -> Path | None:
    """$XDG_RUNTIME_DIR when it is ours and closed to others (as the XDG
    spec wants it), else None."""
    value = env.get("XDG_RUNTIME_DIR", "")
    if not value.startswith("/"):
        return None
    try:
        info = os.stat(value)
    except OSError:
        return None
    if not stat.S_ISDIR(info.st_mode) or info.st_uid != os.getuid() or info.st_mode & 0o077:
        return None
    return Path(value)


def runtime_folder(env: Mapping[str, str] | None = None) -> Path:
    """The folder of this user's daemon sockets (not created here)."""
    env = os.environ if env is None else env
    base = _private_base(env)
    # "/catkinpy/graph-<domain>-<digest>.sock" takes at most 40 characters.
    if base is not None and len(str(base)) + 40 <= MAX_SOCKET_PATH:
        return base / "catkinpy"
    return Path(f"/tmp/catkinpy-{os.getuid()}")


def _owner_text(uid: int) -> str:
    try:
        import pwd

        return f"user {pwd.getpwuid(uid).pw_name} (uid {uid})"
    except (ImportError, KeyError):
        return f"uid {uid}"


def check_folder(folder: Path, create: bool = False) -> bool:
    """Whether `folder` is this user's private folder (made 0700 first when
    `create`; False when it does not exist). DaemonSquatted when it exists
    as something else: a symlink, not a folder, another user's."""
    if create:
        try:
            os.mkdir(folder, 0o700)
        except FileExistsError:
            pass
        except OSError as error:
            raise DaemonSquatted(f"cannot create {folder}: {error.strerror}") from None
    try:
        info = os.lstat(folder)
    except FileNotFoundError:
        return False
    except OSError as error:
        raise DaemonSquatted(f"cannot look at {folder}: {error.strerror}") from None
    if stat.S_ISLNK(info.st_mode) or not stat.S_ISDIR(info.st_mode):
        raise DaemonSquatted(
            f"{folder} is {'a symlink' if stat.S_ISLNK(info.st_mode) else 'not a folder'}"
            f" (owned by {_owner_text(info.st_uid)}), not the graph daemon's private folder")
    if info.st_uid != os.getuid():
        raise DaemonSquatted(
            f"{folder} belongs to {_owner_text(info.st_uid)}, not to you: another user made"
            " the graph daemon's folder first")
    if info.st_mode & 0o077:
        os.chmod(folder, 0o700)  # ours: close it (a umask or a chmod opened it)
    return True


def daemon_address(env: Mapping[str, str] | None = None) -> str:
    """The socket path of the daemon for the graph `env` (default:
    os.environ) sees."""
    env = os.environ if env is None else env
    settings = [PROTOCOL, _code_digest(), network_namespace(),
                *(env.get(var, "") for var in DISCOVERY_VARS)]  # fmt: skip
    digest = hashlib.sha256(json.dumps(settings).encode()).hexdigest()[:12]
    domain = (env.get("ROS_DOMAIN_ID") or "0").strip()
    return str(runtime_folder(env) / f"{NAME_PREFIX}{domain}-{digest}{SOCKET_SUFFIX}")


def lock_path(address: str) -> str:
    """The lock file a daemon at `address` holds while it serves."""
    return address.removesuffix(SOCKET_SUFFIX) + LOCK_SUFFIX


def address_domain(address: str) -> str:
    """The ROS_DOMAIN_ID part of a daemon address."""
    return Path(address).name[len(NAME_PREFIX):].split("-")[0]


def daemon_disabled(env: Mapping[str, str] | None = None) -> bool:
    env = os.environ if env is None else env
    return env.get(NO_DAEMON_VAR, "").lower() not in ("", "0", "false", "no")


def running_addresses(env: Mapping[str, str] | None = None) -> list[str]:
    """Addresses of this user's listening graph daemons on this machine
    (from /proc/net/unix; those of this user's runtime folder)."""
    folder = str(runtime_folder(env)) + "/" + NAME_PREFIX
    try:
        lines = Path("/proc/net/unix").read_text(errors="replace").splitlines()[1:]
    except OSError:
        return []
    names = (line.split()[-1] for line in lines if len(line.split()) > 7)
    return sorted({name for name in names if name.startswith(folder)})


def log_path(env: Mapping[str, str]) -> Path:
    """Where the daemon writes what goes wrong: the ROS log folder
    ($ROS_LOG_DIR, else $ROS_HOME/log, else ~/.ros/log)."""
    from catkinpy.ros.ros_paths import log_base

    domain = (env.get("ROS_DOMAIN_ID") or "0").strip()
    return log_base(env) / f"catkinpy_graph_daemon-{domain}.log"
