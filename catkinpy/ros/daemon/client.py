"""Talking to the graph daemon (catkinpy/ros/daemon/server.py) without rclpy.

A CLI process that joins the graph pays for it every time: importing rclpy,
creating a participant, waiting for discovery (0.5-1.5 s, seldom the same
twice). The daemon joins once and stays, like ros2cli's `ros2 daemon`, so a
`node list` asks it over a Unix socket (address.py) and answers in ~0.1 s.
Requests and replies are JSON lines; a job (`topic echo`, `service call`,
...) is answered by a stream of them (session.py has the protocol).

Who answers is checked twice: the socket lives in a folder only this user
can enter (address.py), and the kernel names the process at the other end
(SO_PEERCRED): a socket of another user is never believed, and the pid that
`stop` may signal is the one the kernel names, never one read from a reply.
What a reply may cost is bounded: its size, and the time it takes as a
whole (not per read: a daemon trickling a byte at a time cannot hold a
command for longer than the reply's deadline).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from catkinpy.ros.daemon.address import (
    DaemonGone,
    DaemonHung,
    DaemonSquatted,
    check_folder,
    daemon_address,
    daemon_disabled,
    log_path,
)
from catkinpy.ros.dds.procfs import alive, peer_credentials

# Stays this long after its last request (ros2cli's daemon: 2 h)...
IDLE_TIMEOUT = 3600.0
# ... or after the last other participant left the graph.
ALONE_TIMEOUT = 60.0
# A settle takes at most ~1.5 s (plus the daemon's start); slower is a hung daemon.
REPLY_TIMEOUT = 4.0
START_TIMEOUT = 10.0
# A graph reply is ~2 KB a node: a few hundred KB for hundreds; more is no daemon of ours.
MAX_REPLY = 8 << 20
DAEMON_MODULE = "catkinpy.ros.daemon.server"

__all__ = ["DaemonGone", "DaemonHung", "DaemonSquatted", "FrameReader"]


class FrameReader:
    """JSON lines from a socket, each at most `limit` bytes and complete by
    the deadline given for it."""

    def __init__(self, sock: socket.socket, limit: int) -> None:
        self.sock = sock
        self.limit = limit
        self.buffer = bytearray()

    def next(self, deadline: float) -> dict[str, Any]:
        """The next line as an object; DaemonHung past `deadline` (a
        monotonic time), DaemonGone when the socket ends or the line is too
        long or no JSON object."""
        searched = 0
        while True:
            end = self.buffer.find(b"\n", searched)
            if end >= 0:
                line = bytes(self.buffer[:end])
                del self.buffer[: end + 1]
                return _decode(line)
            searched = len(self.buffer)
            if len(self.buffer) > self.limit:
                raise DaemonGone(f"a reply longer than {self.limit:,} bytes")
            left = deadline - time.monotonic()
            if left <= 0:
                raise DaemonHung("the reply did not come in time")
            self.sock.settimeout(left)
            try:
                chunk = self.sock.recv(1 << 16)
            except TimeoutError as error:
                raise DaemonHung("the reply did not come in time") from error
            except OSError as error:
                raise DaemonGone(str(error)) from error
            if not chunk:
                raise DaemonGone("the daemon closed the connection")
            self.buffer += chunk


def _decode(line: bytes) -> dict[str, Any]:
    try:
        reply = json.loads(line)
    except ValueError as error:
        raise DaemonGone("a reply that is no JSON") from error
    if not isinstance(reply, dict):
        raise DaemonGone("a reply that is not an object")
    return reply


def connect(address: str, timeout: float) -> tuple[socket.socket, int]:
    """A socket connected to our daemon at `address` and the daemon's pid (0
    when it is outside our pid namespace). DaemonSquatted when the
    daemon's folder is not ours, DaemonGone when no daemon of ours listens."""
    if not check_folder(Path(address).parent):
        raise DaemonGone("no daemon has run here yet")
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.settimeout(timeout)
    try:
        sock.connect(address)
        pid, uid = peer_credentials(sock)
    except OSError as error:
        sock.close()
        raise DaemonGone(str(error)) from error
    if uid != os.getuid():
        sock.close()
        raise DaemonGone(f"the address {address} is held by another user's process")
    return sock, pid


def request(
    address: str, message: dict[str, Any], timeout: float = REPLY_TIMEOUT
) -> dict[str, Any]:
    """Send one request and return the reply; DaemonGone when no daemon of
    ours listens at `address`, DaemonHung when its whole reply has not come
    within `timeout` seconds."""
    deadline = time.monotonic() + timeout
    sock, _ = connect(address, timeout)
    with sock:
        try:
            sock.sendall(json.dumps(message).encode() + b"\n")
        except TimeoutError as error:
            raise DaemonHung(f"no answer within {timeout:.1f} s") from error
        except OSError as error:
            raise DaemonGone(str(error)) from error
        try:
            return FrameReader(sock, MAX_REPLY).next(deadline)
        except DaemonHung as error:
            raise DaemonHung(f"no answer within {timeout:.1f} s") from error


def daemon_pid(address: str) -> int | None:
    """The pid of our daemon listening at `address` (it need not answer), or
    None when none listens (or it is outside our pid namespace)."""
    try:
        sock, pid = connect(address, 1.0)
    except DaemonGone:
        return None
    sock.close()
    return pid or None


def start_daemon(address: str, idle_timeout: float = IDLE_TIMEOUT) -> None:
    """Start the daemon for `address` in the background (a no-op when one
    already runs there); returns once it listens. DaemonGone if it could not
    be started, DaemonSquatted when its folder is not ours."""
    from catkinpy.ros.nodes.environment import node_environment

    check_folder(Path(address).parent, create=True)
    env = node_environment()
    argv = [sys.executable, "-m", DAEMON_MODULE, "--address", address,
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


def start_in_background(held: bool = False) -> Callable[[], None]:
    """Have the daemon of this graph start without waiting for it, so that
    the `node list` a user types after `run` or `launch` finds it settled.
    A double fork: the starter is nobody's child (no zombie, even under a
    process that execs a node next) and holds none of the caller's files.
    `held`: the starter waits until the returned release() is called (or
    this process ends), so that a launch forks it before its threads exist
    but lets it compete for the cores only once its nodes are started."""
    if daemon_disabled():
        return _nothing
    address = daemon_address()
    try:
        if daemon_pid(address) is not None:
            return _nothing  # one runs (busy or not: connecting does not wait for it)
    except DaemonSquatted:
        return _nothing  # the verbs say so when they are used
    sys.stdout.flush()
    sys.stderr.flush()
    gate, release_end = os.pipe() if held else (-1, -1)
    child = os.fork()
    if child == 0:  # pragma: no cover - runs in the forked processes
        try:
            if os.fork() == 0:
                null = os.open(os.devnull, os.O_RDWR)
                for fd in (0, 1, 2):
                    os.dup2(null, fd)
                if held:
                    os.dup2(gate, 3)  # none of the caller's pipes and files but the gate
                os.closerange(4 if held else 3, _max_fd())
                try:
                    if held:
                        os.read(3, 1)  # EOF: released, or the caller is gone
                        os.close(3)
                    start_daemon(address)
                except (DaemonGone, OSError):
                    pass  # the command the user types next starts it, or joins itself
        finally:
            os._exit(0)
    os.waitpid(child, 0)
    if not held:
        return _nothing
    os.close(gate)
    still_held = [release_end]

    def release() -> None:
        while still_held:  # once: a second close could close a reused descriptor
            os.close(still_held.pop())

    return release


def _nothing() -> None:
    return None


def graph_reply(address: str, start: bool = True) -> dict[str, Any]:
    """The daemon's settled graph (the JSON of a GraphDump), starting the
    daemon first when none runs and `start` is true; DaemonGone otherwise
    (DaemonSquatted: the daemon's folder is another user's)."""
    try:
        reply = request(address, {"op": "graph"})
    except (DaemonHung, DaemonSquatted):
        raise  # a daemon holds the address: starting another would not help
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
    """Our daemon's status (pid, domain, since, requests, answering), or None
    when none listens at `address`."""
    pid = daemon_pid(address)
    if pid is None:
        return None
    try:
        status = request(address, {"op": "status"}, timeout=2.0)
    except DaemonHung:
        return {"pid": pid, "answering": False}
    except DaemonGone:
        return None
    return {**status, "pid": pid, "answering": True}


def is_daemon_process(pid: int) -> bool:
    """Whether `pid` is a graph daemon of ours (checked before signalling it)."""
    try:
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        owner = Path(f"/proc/{pid}").stat().st_uid
    except OSError:
        return False
    return owner == os.getuid() and DAEMON_MODULE.encode() in cmdline


def stop_daemon(address: str, timeout: float = 5.0) -> int | None:
    """Stop our daemon at `address` and wait until its process ended (a stop
    request; SIGTERM, then SIGKILL when it does not answer or end); its pid,
    or None when none listened."""
    pid = daemon_pid(address)
    if pid is None:
        return None
    try:
        request(address, {"op": "stop"}, timeout=1.0)
    except DaemonGone:
        if is_daemon_process(pid):
            os.kill(pid, signal.SIGTERM)
    end = time.monotonic() + timeout
    while alive(pid):
        if time.monotonic() > end:
            if is_daemon_process(pid):
                os.kill(pid, signal.SIGKILL)
            break
        time.sleep(0.01)
    return pid


def _max_fd() -> int:
    try:
        return int(os.sysconf("SC_OPEN_MAX"))
    except (OSError, ValueError):
        return 1024
