"""Talking to the graph daemon (catkinpy/ros/graph_daemon.py) without rclpy.

A CLI process that joins the graph pays for it every time: importing rclpy,
creating a participant, waiting for discovery (0.5-1.5 s, seldom the same
twice). The daemon joins once and stays, like ros2cli's `ros2 daemon`, so a
`node list` asks it over a Unix socket and answers in ~0.1 s.

One daemon per user and graph: the socket's name (Linux's abstract
namespace, so no file is left behind, and binding it is the lock that keeps
a second daemon out) holds the uid, the ROS_DOMAIN_ID and a digest of every
setting that changes what discovery finds. Requests and replies are one
JSON line each.
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import subprocess
import sys
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

PROTOCOL = 1
PREFIX = "catkinpy-graph-"
# Stays this long after its last request (ros2cli's daemon: 2 h)...
IDLE_TIMEOUT = 3600.0
# ... or after the last other participant left the graph.
ALONE_TIMEOUT = 60.0
NO_DAEMON_VAR = "CATKINPY_NO_DAEMON"
DISCOVERY_VARS = (
    "ROS_AUTOMATIC_DISCOVERY_RANGE",
    "ROS_STATIC_PEERS",
    "ROS_LOCALHOST_ONLY",
    "RMW_IMPLEMENTATION",
    "FASTRTPS_DEFAULT_PROFILES_FILE",
    "FASTDDS_DEFAULT_PROFILES_FILE",
)
# A settle takes at most ~1.5 s; a daemon slower than this is treated as gone.
REPLY_TIMEOUT = 10.0
START_TIMEOUT = 10.0


class DaemonGone(Exception):
    """The daemon did not answer (none runs, or it ended mid-request)."""


def daemon_address(env: Mapping[str, str] | None = None) -> str:
    """The abstract socket name of the daemon for the graph `env` (default:
    os.environ) sees."""
    env = os.environ if env is None else env
    settings = [PROTOCOL, str(Path(__file__).resolve().parent)]
    settings += [env.get(var, "") for var in DISCOVERY_VARS]
    digest = hashlib.sha256(json.dumps(settings).encode()).hexdigest()[:12]
    domain = (env.get("ROS_DOMAIN_ID") or "0").strip()
    return f"{PREFIX}{os.getuid()}-{domain}-{digest}"


def address_domain(address: str) -> str:
    """The ROS_DOMAIN_ID part of a daemon address."""
    return address[len(PREFIX):].split("-")[1]


def daemon_disabled(env: Mapping[str, str] | None = None) -> bool:
    env = os.environ if env is None else env
    return env.get(NO_DAEMON_VAR, "").lower() not in ("", "0", "false", "no")


def request(
    address: str, message: dict[str, Any], timeout: float = REPLY_TIMEOUT
) -> dict[str, Any]:
    """Send one request and return the reply; DaemonGone when no daemon
    listens at `address` or it does not answer within `timeout` seconds."""
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
        sock.settimeout(timeout)
        try:
            sock.connect("\0" + address)
            sock.sendall(json.dumps(message).encode() + b"\n")
            data = b""
            while not data.endswith(b"\n"):
                chunk = sock.recv(1 << 16)
                if not chunk:
                    break
                data += chunk
        except OSError as error:
            raise DaemonGone(str(error)) from error
    try:
        reply = json.loads(data)
    except ValueError as error:
        raise DaemonGone("no reply") from error
    if not isinstance(reply, dict):
        raise DaemonGone("a reply that is not an object")
    return reply


def log_path(env: Mapping[str, str]) -> Path:
    """Where the daemon writes what goes wrong: the ROS log folder
    ($ROS_LOG_DIR, else $ROS_HOME/log, else ~/.ros/log)."""
    if env.get("ROS_LOG_DIR"):
        base = Path(env["ROS_LOG_DIR"])
    else:
        base = Path(env.get("ROS_HOME") or Path.home() / ".ros") / "log"
    domain = (env.get("ROS_DOMAIN_ID") or "0").strip()
    return base / f"catkinpy_graph_daemon-{domain}.log"


def start_daemon(address: str, idle_timeout: float = IDLE_TIMEOUT) -> None:
    """Start the daemon for `address` in the background (a no-op when one
    already runs there); returns once it listens. DaemonGone if it could not
    be started."""
    from catkinpy.ros.process import node_environment

    env = node_environment()
    argv = [sys.executable, "-m", "catkinpy.ros.graph_daemon", "--address", address,
            "--idle-timeout", str(idle_timeout), "--log", str(log_path(os.environ))]
    try:
        # The daemon detaches itself and its first process exits once the socket listens.
        done = subprocess.run(argv, env=env, cwd="/", stdin=subprocess.DEVNULL,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              timeout=START_TIMEOUT, check=False)
    except (OSError, subprocess.TimeoutExpired) as error:
        raise DaemonGone(f"could not start the graph daemon: {error}") from error
    if done.returncode != 0:
        detail = done.stderr.decode(errors="replace").strip().splitlines()[-1:] or ["no output"]
        raise DaemonGone(f"the graph daemon did not start: {detail[0]}")


def start_in_background() -> None:
    """Have the daemon of this graph start without waiting for it, so that
    the `node list` a user types after `run` or `launch` finds it settled.
    A double fork: the starter is nobody's child (no zombie, even under a
    process that execs a node next) and holds none of our files."""
    if daemon_disabled():
        return
    address = daemon_address()
    try:
        request(address, {"op": "status"}, timeout=0.5)
        return  # one runs
    except DaemonGone:
        pass
    sys.stdout.flush()
    sys.stderr.flush()
    child = os.fork()
    if child == 0:  # pragma: no cover - runs in the forked processes
        try:
            if os.fork() == 0:
                null = os.open(os.devnull, os.O_RDWR)
                for fd in (0, 1, 2):
                    os.dup2(null, fd)
                try:
                    start_daemon(address)
                except DaemonGone:
                    pass  # the command the user types next starts it, or joins itself
        finally:
            os._exit(0)
    os.waitpid(child, 0)


def graph_reply(address: str, start: bool = True) -> dict[str, Any]:
    """The daemon's settled graph (the JSON of a GraphDump), starting the
    daemon first when none runs and `start` is true; DaemonGone otherwise."""
    try:
        reply = request(address, {"op": "graph"})
    except DaemonGone:
        if not start:
            raise
        start_daemon(address)
        reply = request(address, {"op": "graph"})
    if not reply.get("ok") or not isinstance(reply.get("graph"), dict):
        raise DaemonGone(str(reply.get("error") or "a reply without a graph"))
    graph: dict[str, Any] = reply["graph"]
    return graph


def daemon_status(address: str) -> dict[str, Any] | None:
    """The running daemon's status (pid, domain, since, requests), or None."""
    try:
        return request(address, {"op": "status"}, timeout=2.0)
    except DaemonGone:
        return None


def stop_daemon(address: str, timeout: float = 5.0) -> int | None:
    """Stop the daemon at `address` and wait until its process ended (killing
    it after `timeout` seconds); its pid, or None when none ran."""
    status = daemon_status(address)
    if status is None or not isinstance(status.get("pid"), int):
        return None
    pid: int = status["pid"]
    try:
        request(address, {"op": "stop"}, timeout=2.0)
    except DaemonGone:
        pass
    end = time.monotonic() + timeout
    while _running(pid):
        if time.monotonic() > end:
            try:
                os.kill(pid, 9)
            except ProcessLookupError:
                pass
            break
        time.sleep(0.01)
    return pid


def _running(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_bytes()
    except OSError:
        return False
    return stat.rsplit(b")", 1)[-1].split()[:1] not in ([b"Z"], [b"X"])


def running_addresses() -> list[str]:
    """Addresses of this user's graph daemons on this machine (from /proc/net/unix)."""
    mine = f"@{PREFIX}{os.getuid()}-"
    try:
        lines = Path("/proc/net/unix").read_text(errors="replace").splitlines()[1:]
    except OSError:
        return []
    found = {line.split()[-1][1:] for line in lines if line.split()[-1:] and
             line.split()[-1].startswith(mine)}
    return sorted(found)
