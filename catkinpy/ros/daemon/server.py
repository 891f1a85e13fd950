"""The graph daemon: one process that stays in the graph and answers the
read-only verbs' questions over a Unix socket (see client.py).

    python -m catkinpy.ros.daemon.server --address NAME [--idle-timeout S] [--log FILE]

It detaches itself (its first process exits once the socket listens, so the
starter needs no polling), takes the lock of the socket path NAME (held:
another daemon serves this graph, so it exits 0; see address.py for the
folder it lives in), binds the socket, joins the graph as a hidden node
(`_catkinpy_daemon_<pid>`) and serves until `stop`, SIGTERM/SIGINT/SIGHUP,
`--idle-timeout` seconds without a request, or `--alone-timeout` seconds
with no other participant in the graph (the nodes ended: nobody is left to
ask about, and a daemon that `run` started for a short-lived node does not
linger for an hour). Only processes of its own user are answered.

Requests (one JSON line): {"op": "graph"} -> the settled graph as a
GraphDump; {"op": "status"}; {"op": "stop"}; {"op": "run", ...} -> a job
run for the client, its output streamed back (session.py). A request is
read within REQUEST_TIMEOUT and at most MAX_REQUEST bytes (a parameter
file's text); a client that sends less, slower, or more is dropped.
"""

from __future__ import annotations

import argparse
import fcntl
import json
import os
import select
import signal
import socket
import sys
import threading
import time
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Any

from catkinpy.ros.daemon.address import PROTOCOL, DaemonGone, check_folder, lock_path
from catkinpy.ros.daemon.client import ALONE_TIMEOUT, IDLE_TIMEOUT, FrameReader
from catkinpy.ros.daemon.session import JOIN_WAIT, Sessions, log
from catkinpy.ros.dds.procfs import peer_credentials
from catkinpy.ros.dds.shm import remove_ownerless
from catkinpy.ros.graph.named import DISCOVERY_TOPIC

if TYPE_CHECKING:
    from catkinpy.ros.graph.live import Graph

# How often an idle daemon looks whether it is alone in the graph.
ALONE_CHECK = 5.0
# Graph("daemon") names its hidden node _catkinpy_daemon_<pid> (and a job's
# node _catkinpy_daemon_<pid>_<n>).
DAEMON_NODE_PREFIX = "_catkinpy_daemon_"
REQUEST_TIMEOUT = 5.0
# How long a stopping daemon waits for its jobs to end (each looks every 20 ms).
JOBS_STOP_WAIT = 1.0
# `param load` sends its file's text: at most 16 MiB (cli/param_cmds.py), JSON-escaped.
MAX_REQUEST = 40 << 20


class Stop(Exception):
    """A signal or a stop request ends the daemon."""


def _detach() -> int:
    """Fork; the parent waits for the child's word that it listens, then
    exits. Returns the write end of that pipe, in the child."""
    read_end, write_end = os.pipe()
    if os.fork() > 0:
        os.close(write_end)
        os.read(read_end, 1)  # b"1" listening, or EOF: the child ended (another daemon runs)
        os._exit(0)
    os.close(read_end)
    os.setsid()
    return write_end


class Listener:
    """The socket of a daemon and the lock that makes it the only one at
    its path: taken before binding, released after the socket file is gone
    (a daemon that finds the lock free removes a killed one's stale file)."""

    def __init__(self, sock: socket.socket, address: str, lock_fd: int) -> None:
        self.sock = sock
        self.address = address
        self.lock_fd = lock_fd

    def close(self) -> None:
        if self.lock_fd < 0:
            return
        self.sock.close()
        for path in (self.address, lock_path(self.address)):
            try:
                os.unlink(path)
            except OSError:
                pass
        os.close(self.lock_fd)
        self.lock_fd = -1


def _take_lock(path: str) -> int | None:
    """The fd of `path` locked by us; None when another daemon holds it.
    The lock file is checked to be the one at `path` after locking (a
    daemon that ended unlinks it: a lock on the unlinked file is no lock)."""
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC | os.O_NOFOLLOW, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            return None
        try:
            same = os.stat(path).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            return fd
        os.close(fd)


def _listen(address: str) -> Listener | None:
    """None when another daemon serves `address`. DaemonGone when its
    folder is not ours (address.py)."""
    check_folder(Path(address).parent, create=True)
    lock_fd = _take_lock(lock_path(address))
    if lock_fd is None:
        return None
    try:
        os.unlink(address)  # a killed daemon's (we hold the lock: no live one is there)
    except FileNotFoundError:
        pass
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.bind(address)
        os.chmod(address, 0o600)
    except OSError as error:
        sock.close()
        os.close(lock_fd)
        raise DaemonGone(f"cannot listen at {address}: {error}") from error
    sock.listen(64)
    sock.setblocking(False)  # accepted only when select says a client waits
    return Listener(sock, address, lock_fd)


def _redirect_output(log: str | None) -> None:
    null = os.open(os.devnull, os.O_RDWR)
    os.dup2(null, 0)
    target = null
    if log:
        try:
            os.makedirs(os.path.dirname(log) or ".", exist_ok=True)
            target = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        except OSError:
            target = null
    os.dup2(target, 1)
    os.dup2(target, 2)
    for fd in {null, target}:
        os.close(fd)


class Daemon:
    """Serves requests, each in a thread of its own, so `status` and `stop`
    are answered at once even while the graph is being joined or settled;
    work on the graph happens under one lock (rclpy's node and executor are
    not shared across threads). A job runs on a node and executor of its
    own (session.py)."""

    def __init__(
        self, sock: socket.socket, address: str, idle_timeout: float, alone_timeout: float
    ) -> None:
        self.sock = sock
        self.sessions = Sessions(self)
        self.address = address
        self.idle_timeout = idle_timeout
        self.alone_timeout = alone_timeout
        self.since = time.time()
        self.requests = 0
        self.last_key: tuple[object, ...] | None = None
        self.last_request = time.monotonic()
        self.lock = threading.Lock()
        self.graph: Graph | None = None
        self.joined = threading.Event()
        self.failure: BaseException | None = None
        self.stopping = False
        # A stop request (answered in its own thread) wakes the main loop's
        # wait through this pipe.
        self.wake_read, self.wake_write = os.pipe()

    def join(self) -> None:
        """Join the graph (in a thread: requests queue meanwhile)."""
        from catkinpy.ros.graph.live import Graph

        try:
            with self.lock:
                self.graph = Graph("daemon")
        except BaseException as error:  # noqa: BLE001 - reported in the log, then exit
            self.failure = error
        finally:
            self.joined.set()

    def serve(self) -> None:
        threading.Thread(target=self.join, name="join", daemon=True).start()
        alone_since: float | None = None
        while not self.stopping:
            if self.failure is not None:
                raise self.failure
            now = time.monotonic()
            if self.sessions.active:
                self.last_request = now  # a job runs: its client is still there
            left = self.idle_timeout - (now - self.last_request)
            if self._alone() and not self.sessions.active:
                alone_since = now if alone_since is None else alone_since
                left = min(left, self.alone_timeout - (now - alone_since))
            else:
                alone_since = None
            if left <= 0:
                alone = alone_since is not None and now - alone_since >= self.alone_timeout
                log(f"ends: {'alone in the graph' if alone else 'no request'} for "
                    f"{self.alone_timeout if alone else self.idle_timeout:g} s")  # fmt: skip
                return
            watched = [self.sock.fileno(), self.wake_read]
            ready, _, _ = select.select(watched, [], [], min(left, ALONE_CHECK))
            if self.wake_read in ready or self.sock.fileno() not in ready:
                continue
            try:
                conn, _ = self.sock.accept()
            except BlockingIOError:
                continue  # the client gave up between select and accept
            self.last_request = time.monotonic()
            threading.Thread(target=self._handle, args=(conn,), daemon=True).start()

    def _alone(self) -> bool:
        """Whether nobody but graph daemons is in the graph (no node, no
        command): daemons of other installations or discovery settings on
        the same domain must not keep each other alive."""
        if not self.joined.is_set() or self.graph is None:
            return False
        with self.lock:
            node = self.graph.node
            participants = len(node.get_publishers_info_by_topic(DISCOVERY_TOPIC, no_mangle=True))
            names = [name for name, _ in node.get_node_names_and_namespaces()]
        daemons = sum(1 for name in names if name.startswith(DAEMON_NODE_PREFIX))
        return daemons == len(names) and participants <= daemons

    def _handle(self, conn: socket.socket) -> None:
        """Answer one request (or run one job)."""
        with conn:
            try:
                peer, uid = peer_credentials(conn)
                if uid != os.getuid():
                    return
                # A client that sends nothing, or too much, must not hold on.
                message = FrameReader(conn, MAX_REQUEST).next(time.monotonic() + REQUEST_TIMEOUT)
                op = message.get("op")
                if op == "run":
                    self.requests += 1
                    self.sessions.serve(conn, message, self._joined_graph)
                    return
                conn.settimeout(REQUEST_TIMEOUT)
                reply = self._answer(op)
                conn.sendall(json.dumps(reply).encode() + b"\n")
            except (OSError, ValueError, DaemonGone):
                return  # the client went away or sent garbage: its problem
        if op == "stop":
            log(f"ends: asked to stop (by process {peer})")
            self.stopping = True
            os.write(self.wake_write, b"1")

    def _joined_graph(self) -> Graph | None:
        self.joined.wait(JOIN_WAIT)
        return self.graph

    def _answer(self, op: object) -> dict[str, Any]:
        if op == "graph":
            self.joined.wait()
            if self.graph is None:
                return {"ok": False, "error": f"the daemon could not join: {self.failure!r}"}
            self.sessions.seats.prune()  # no client kept for a job may list a service
            with self.lock:
                self.requests += 1
                return {"ok": True, "graph": self._graph(self.graph)}
        if op in ("status", "stop"):
            return {
                "ok": True, "pid": os.getpid(), "address": self.address,
                "domain": self.graph.domain_id if self.graph else None,
                "node": self.graph.own_name if self.graph else None,
                "since": self.since, "requests": self.requests, "protocol": PROTOCOL,
                "idle_timeout": self.idle_timeout, "alone_timeout": self.alone_timeout,
                "joined": self.graph is not None, "jobs": self.sessions.active,
                "jobs_started": self.sessions.started, "jobs_served": self.sessions.served,
            }
        return {"ok": False, "error": f"unknown request {op!r}"}

    def _graph(self, graph: Graph) -> dict[str, Any]:
        from catkinpy.ros.graph.dump import dump_graph

        asked = time.monotonic()
        snapshot = graph.snapshot()
        # Unchanged since the last answer and every local participant known:
        # nothing to wait for. Otherwise wait for it to settle, as a CLI would.
        if not (graph.names_complete() and snapshot.key() == self.last_key):
            snapshot = graph.settle(asked=asked)
        self.last_key = snapshot.key()
        return dump_graph(graph, snapshot).to_json()

    def close(self) -> None:
        os.close(self.wake_read)
        os.close(self.wake_write)
        # The jobs end first, each telling its client why: their nodes are
        # about to go, and a job using one then failed as an internal error.
        self.sessions.stop(JOBS_STOP_WAIT)
        self.sessions.seats.close()
        # Leave the graph in one piece: wait (bounded) for a request in progress.
        if self.lock.acquire(timeout=3.0) and self.graph is not None:
            self.graph.close()


def _on_signal(signum: int, frame: FrameType | None) -> None:
    raise Stop(signal.Signals(signum).name)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="catkinpy-graph-daemon")
    parser.add_argument("--address", required=True)
    parser.add_argument("--idle-timeout", type=float, default=IDLE_TIMEOUT)
    parser.add_argument("--alone-timeout", type=float, default=ALONE_TIMEOUT)
    parser.add_argument("--log", default=None)
    parser.add_argument("--foreground", action="store_true", help="do not detach")
    args = parser.parse_args(argv)
    ready = None if args.foreground else _detach()
    try:
        listener = _listen(args.address)
    except DaemonGone as error:
        print(f"catkinpy graph daemon: {error}", file=sys.stderr)
        return 1
    if listener is None:
        return 0  # another daemon serves this graph
    daemon = None
    try:
        for signum in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            signal.signal(signum, _on_signal)
        if ready is not None:
            os.write(ready, b"1")
            os.close(ready)
            _redirect_output(args.log)
        # What killed participants (an earlier daemon's too) left; aside, as
        # reading every process's maps must not delay the first answer.
        threading.Thread(target=remove_ownerless, daemon=True).start()
        daemon = Daemon(listener.sock, args.address, args.idle_timeout, args.alone_timeout)
        daemon.serve()
    except Stop as stop:
        log(f"ends: {stop}")
    except Exception as error:  # logged for the user's bug report; clients fall back
        log(f"catkinpy graph daemon ({args.address}): {error!r}")
        return 1
    finally:
        for signum in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            signal.signal(signum, signal.SIG_IGN)  # leave the graph in one piece
        if daemon is not None:
            try:
                daemon.close()
            except Exception:
                pass
        listener.close()
    return 0


if __name__ == "__main__":
    code = main()
    sys.stdout.flush()
    # Skip the interpreter's own teardown of Fast DDS (~0.3 s; the graph is closed).
    os._exit(code)
