"""The graph daemon running a job for a client: `topic echo`, `topic pub`,
`service call`, `param ...`, `node ping`, `topic hz/bw` (verbs/jobs.py),
with the same code, the same text and the same errors as the client would
have had joining the graph itself, minus the joining.

Protocol (one connection per job; every message one JSON line):

    client -> daemon  {"op": "run", "protocol": 3, "verb": "topic_echo", "args": {...}}
    daemon -> client  {"accepted": true}          the job starts
                      {"out": "text"}             stdout, verbatim (newlines included)
                      {"err": "text"}             stderr, verbatim
                      {"beat": 1}                 nothing else for HEARTBEAT s
                      {"end": "ok"}               done: exit 0
                      {"end": "error", "error": {"kind", "message", "hint", "details",
                                                 "exit_code"}}
                      {"end": "interrupted"}      ended by the client's interrupt (exit 130)
                      {"end": "fallback", "reason": "..."}   not served here: the
                          client runs the verb itself (only before anything was done
                          on the graph: a type this daemon must not load, a protocol
                          or verb it does not know, no room for another session)
    client -> daemon  {"op": "interrupt"}         the user pressed Ctrl-C: the job gets
                                                  a KeyboardInterrupt where a CLI would
                      (end of file)               the client is gone: the job ends

Streaming and backpressure. A job runs in the connection's thread on a
node of its own while it runs (a seat, seats.py: kept for the next job
with its service clients), in the daemon's participant (already in the
graph, its discovery done), with an executor of its own: a slow job never
delays another. Its output is sent as it comes, split into frames of at most
CHUNK characters, with blocking writes: while a client reads slowly, the
job's thread waits in the write, spins nothing and takes no message off
its subscription, whose middleware queue (KEEP_LAST, the depth the verb
asked for) drops the oldest messages: what a slow client costs the daemon
is bounded (one node, its subscription's queue, a socket buffer), never a
growing backlog. Between its own waits the job looks at the connection
every POLL (20 ms): end of file or an error ends it and what it made on
its node (subscriptions, publishers; clients but those seats.py keeps) is
destroyed, so a killed client leaves nothing behind; an interrupt becomes a KeyboardInterrupt. The
heartbeat lets the client tell a daemon that waits (a quiet topic) from a
hung one.

Types. A job only uses message types installed with catkinpy (the
wheels): a workspace's own types are known to the client's environment,
not necessarily to the daemon's, and a rebuilt one cannot be reloaded in
a running process; those jobs fall back to the client (catalog.py's
installed_types_only, where every type lookup passes).
"""

from __future__ import annotations

import json
import os
import select
import socket
import sys
import threading
import time
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.ros.daemon.address import PROTOCOL
from catkinpy.ros.daemon.seats import Memo, Seats
from catkinpy.ros.graph.live import Graph

if TYPE_CHECKING:
    from catkinpy.errors import CatkinpyError

HEARTBEAT = 1.0
# Characters of output per frame: JSON escapes at most 12 bytes a character.
CHUNK = 1 << 16
MAX_SESSIONS = 32
JOIN_WAIT = 10.0


def log(text: str) -> None:
    """A line in the daemon's log (its stderr, which server.py points at
    the log file): what a bug report needs to tell a lost job from a bug."""
    stamp = time.strftime("%Y-%m-%d %H:%M:%S")
    print(f"{stamp} [{os.getpid()}] {text}", file=sys.stderr, flush=True)


class ClientGone(Exception):
    """The client closed its end (it ended, or was killed)."""


class DaemonStopping(Exception):
    """The daemon is ending (a stop request, a signal): each job ends at
    its next look at its connection, before the daemon's nodes go."""


class Channel:
    """The daemon's end of one job's connection: frames out, the client's
    interrupt or departure in."""

    def __init__(self, conn: socket.socket, stopping: threading.Event | None = None) -> None:
        self.conn = conn
        self.stopping = stopping or threading.Event()
        conn.settimeout(None)  # blocking writes: a slow reader holds the job, see above
        self.poller = select.poll()
        self.poller.register(conn.fileno(), select.POLLIN | select.POLLHUP | select.POLLERR)
        self.incoming = b""
        self.interrupts = 0
        self.last_sent = time.monotonic()

    def send(self, frame: Mapping[str, Any]) -> None:
        try:
            self.conn.sendall(json.dumps(frame).encode() + b"\n")
        except OSError as error:
            raise ClientGone(str(error)) from error
        self.last_sent = time.monotonic()

    def out(self, text: str) -> None:
        for start in range(0, max(len(text), 1), CHUNK):
            self.send({"out": text[start : start + CHUNK]})

    def err(self, text: str) -> None:
        for start in range(0, max(len(text), 1), CHUNK):
            self.send({"err": text[start : start + CHUNK]})

    def check(self) -> None:
        """ClientGone when the client left; KeyboardInterrupt (once per
        interrupt) when it asked for one; DaemonStopping when the daemon
        ends; a heartbeat when one is due."""
        if self.stopping.is_set():
            raise DaemonStopping
        for _fd, events in self.poller.poll(0):
            if events & select.POLLIN:
                try:
                    data = self.conn.recv(4096, socket.MSG_DONTWAIT)
                except BlockingIOError:
                    data = None
                except OSError as error:
                    raise ClientGone(str(error)) from error
                if data == b"":
                    raise ClientGone("end of file")
                self._read(data or b"")
            elif events & (select.POLLHUP | select.POLLERR):
                raise ClientGone("hung up")
        if self.interrupts:
            self.interrupts -= 1
            raise KeyboardInterrupt
        if time.monotonic() - self.last_sent >= HEARTBEAT:
            self.send({"beat": 1})

    def _read(self, data: bytes) -> None:
        self.incoming = (self.incoming + data)[-65536:]
        *lines, self.incoming = self.incoming.split(b"\n")
        for line in lines:
            try:
                message = json.loads(line)
            except ValueError:
                continue
            if isinstance(message, dict) and message.get("op") == "interrupt":
                self.interrupts += 1

    def end(self, frame: Mapping[str, Any]) -> None:
        """The last frame (the client may be gone already: nothing to tell)."""
        try:
            self.send(frame)
        except ClientGone:
            pass


def error_frame(error: CatkinpyError) -> dict[str, Any]:
    return {"end": "error", "error": {
        "kind": type(error).__name__, "message": error.message, "hint": error.hint,
        "details": list(error.details), "exit_code": error.exit_code,
    }}  # fmt: skip


class Sessions:
    """The jobs a daemon runs, each in its connection's thread."""

    def __init__(self, memo: Memo) -> None:
        self.memo = memo
        self.lock = threading.Lock()  # the count, and creating or destroying nodes
        self.active = 0
        self.started = 0
        self.served = 0  # jobs that ran here to their end (not left to their client)
        self.seats = Seats(self.lock, memo)
        self.stopping = threading.Event()

    def stop(self, timeout: float) -> None:
        """End the running jobs (each tells its client why), waiting up to
        `timeout` seconds for them; new ones are left to their clients."""
        self.stopping.set()
        deadline = time.monotonic() + timeout
        while self.active and time.monotonic() < deadline:
            time.sleep(0.01)

    def serve(self, conn: socket.socket, message: Mapping[str, Any],
              graph: Callable[[], Graph | None]) -> None:  # fmt: skip
        """Run the job `message` asks for, answering on `conn`. `graph`
        waits for the daemon's own graph (None: it could not join)."""
        from catkinpy.errors import CatkinpyError
        from catkinpy.ros.messages.catalog import TypeNotInstalled, installed_types_only
        from catkinpy.ros.verbs.jobs import NOTHING, UnknownJob, job

        channel = Channel(conn, self.stopping)
        args = message.get("args")
        if self.stopping.is_set():
            channel.end({"end": "fallback", "reason": "the daemon is stopping"})
            return
        if message.get("protocol") != PROTOCOL or not isinstance(args, dict):
            channel.end({"end": "fallback", "reason": f"this daemon speaks protocol {PROTOCOL}"})
            return
        try:
            prepare, run = job(str(message.get("verb")))
        except UnknownJob as unknown:
            channel.end({"end": "fallback", "reason": f"no job {unknown}"})
            return
        daemon_graph = graph()
        if daemon_graph is None:
            channel.end({"end": "fallback", "reason": "the daemon is not in the graph"})
            return
        with self.lock:
            if self.active >= MAX_SESSIONS:
                channel.end({"end": "fallback", "reason": f"{MAX_SESSIONS} jobs run already"})
                return
            self.active += 1
            self.started += 1
        try:
            channel.send({"accepted": True})
            with installed_types_only():
                plan = prepare(args, channel)
                if plan is not NOTHING:
                    self._run(daemon_graph, channel, run, plan)
            self.served += 1
            channel.end({"end": "ok"})
        except ClientGone as gone:
            log(f"job {message.get('verb')}: its client left ({gone})")
        except DaemonStopping:
            from catkinpy.errors import RosError

            stopped = RosError("the graph daemon was stopped while this command ran",
                               hint="run it again: it starts a new daemon, or joins the graph "
                               "itself")  # fmt: skip
            channel.end(error_frame(stopped))
        except TypeNotInstalled as error:
            channel.end({"end": "fallback", "reason": str(error)})
        except KeyboardInterrupt:
            self.served += 1
            channel.end({"end": "interrupted"})
        except CatkinpyError as error:
            self.served += 1
            channel.end(error_frame(error))
        except Exception as error:  # a bug of ours: in the log, and the client's internal error
            self.served += 1
            log(f"job {message.get('verb')}: {error!r}")
            channel.end({"end": "error", "error": {
                "kind": "internal", "message": f"{type(error).__name__}: {error}"}})
        finally:
            with self.lock:
                self.active -= 1

    def _run(self, daemon_graph: Graph, channel: Channel,
             run: Callable[[Graph, Any, Any], None], plan: Any) -> None:  # fmt: skip
        seat = self.seats.take(daemon_graph, channel)
        try:
            run(seat, plan, channel)
        finally:
            self.seats.give_back(seat)
