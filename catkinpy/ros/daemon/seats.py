"""The nodes a graph daemon runs its jobs on ("seats"), kept from one job
to the next with the service clients their jobs made.

A job on a new node of its own paid, for each service it called, a new
client and its matching with the server: discovery between two processes,
10-90 ms on a loaded machine (twice for `param dump`: its names, then its
values), most of what a daemon-served `param get` or `service call` took.
A seat keeps its node, its executor and its clients when its job ends;
whatever else the job made (subscriptions, publishers, timers) is
destroyed then, so a finished or killed `echo` leaves no subscription.

A kept client must not outlive its server: rmw lists a service that has a
client alone (`service list`, here and in every other process), so a
client left behind would keep a stopped node's service listed, and a call
of it would wait for a server instead of saying at once that no such
service runs. A client is destroyed once no live server is matched:
checked when a job takes its seat, before the daemon answers a graph
request, and every REAP_PERIOD while any seat holds clients; a server
whose process was killed is gone at once (its endpoints stay known until
its lease ends). A client with a request still unanswered (a call that
timed out, or was interrupted) is not kept; nor one unused for CLIENT_TTL,
nor more than MAX_CLIENTS a seat. A node restarted under the same name is
a new server that the kept client matches (or a new client, once the old
one was dropped): either way the answer is the new node's.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

from catkinpy.ros.dds.guid import GuidPrefix
from catkinpy.ros.graph.live import POLL, Graph, Snapshot

REAP_PERIOD = 0.5
CLIENT_TTL = 120.0
MAX_CLIENTS = 64
# Seats kept while no job runs (more run at once only when clients ask at once).
MAX_IDLE_SEATS = 2
SEAT_PREFIX = "_catkinpy_daemon_"


class Memo(Protocol):
    """Where the daemon keeps the key of the last settled graph it saw."""

    last_key: tuple[object, ...] | None


class Watched(Protocol):
    """A job's connection, looked at whenever the job waits (session.Channel)."""

    def check(self) -> None: ...


@dataclass
class _Kept:
    client: Any
    used: float


def _unanswered(client: Any) -> bool:
    """Whether `client` still waits for a response. rclpy keeps the pending
    futures in a private dict (without it, assume one waits); an answered
    one leaves it only when the executor next runs its done callback."""
    pending = getattr(client, "_pending_requests", None)
    return pending is None or any(not future.done() for future in list(pending.values()))


class SessionGraph(Graph):
    """A node of the daemon's own for one job at a time: the daemon's
    participant (its discovery long done), its own executor, the client of
    the current job watched whenever the job waits, and the service clients
    kept from earlier jobs."""

    def __init__(self, daemon_graph: Graph, name: str, memo: Memo) -> None:
        super().__init__("daemon", context=daemon_graph.context, name=name,
                         joined=daemon_graph.started)  # fmt: skip
        self.in_daemon = True
        self.memo = memo
        self.channel: Watched | None = None
        self.kept: dict[tuple[str, Any], _Kept] = {}
        self.lent: set[tuple[str, Any]] = set()  # the clients the current job was given
        self.pruned = 0.0
        self.own_entities = self._entities()

    def _entities(self) -> set[int]:
        node = self.node
        groups = (node.publishers, node.subscriptions, node.clients, node.services,
                  node.timers, node.guards, node.waitables)  # fmt: skip
        return {id(entity) for group in groups for entity in group}

    # ------------------------------------------------------------ a job's life

    def begin(self, channel: Watched) -> None:
        self.channel = channel
        self.command_started = time.monotonic()
        self.ended = set()
        self.missing = False
        self.lent = set()
        self.prune()

    def finish(self) -> bool:
        """End the job: destroy what it made but the clients worth keeping.
        False when something of it could not be told apart (close the seat)."""
        self.channel = None
        self.lent = set()
        for key in [k for k, kept in self.kept.items() if _unanswered(kept.client)]:
            self._drop(key)
        by_age = sorted(self.kept, key=lambda k: self.kept[k].used)
        for key in by_age[: max(0, len(self.kept) - MAX_CLIENTS)]:
            self._drop(key)
        keep = self.own_entities | {id(kept.client) for kept in self.kept.values()}
        node = self.node
        for entities, destroy in (
            (node.clients, node.destroy_client), (node.subscriptions, node.destroy_subscription),
            (node.publishers, node.destroy_publisher), (node.timers, node.destroy_timer),
            (node.guards, node.destroy_guard_condition), (node.services, node.destroy_service),
        ):  # fmt: skip
            for entity in [e for e in entities if id(e) not in keep]:
                destroy(entity)
        return self._entities() <= keep

    def prune(self, now: float | None = None) -> None:
        """Drop the kept clients whose server left (or that went unused),
        but those the current job holds."""
        now = time.monotonic() if now is None else now
        self.pruned = now
        for key, kept in list(self.kept.items()):
            if key in self.lent:
                continue
            if now - kept.used > CLIENT_TTL or self._server_gone(key[0], kept.client):
                self._drop(key)

    def _server_gone(self, service: str, client: Any) -> bool:
        if not client.service_is_ready():
            return True
        # The server's response writer (rmw's name for it): its participant
        # tells whether its process still runs. None found: not kept.
        infos = self.node.get_publishers_info_by_topic(f"rr{service}Reply", no_mangle=True)
        writers = {GuidPrefix.of_gid(info.endpoint_gid) for info in infos}
        return not writers - self._ended_participants(writers)

    def _drop(self, key: tuple[str, Any]) -> None:
        self.node.destroy_client(self.kept.pop(key).client)

    # ------------------------------------------------------------ Graph

    def service_client(self, srv_type: Any, service: str) -> Any:
        key = (service, srv_type)
        kept = self.kept.get(key)
        if kept is None:
            kept = self.kept[key] = _Kept(self.node.create_client(srv_type, service), 0.0)
        kept.used = time.monotonic()
        self.lent.add(key)
        return kept.client

    def release_client(self, client: Any) -> None:
        """Kept: finish() decides at the end of the job."""

    def checkpoint(self) -> None:
        if self.channel is not None:
            self.channel.check()
        now = time.monotonic()
        if now - self.pruned >= REAP_PERIOD:  # a long job (echo) keeps no stale client either
            self.prune(now)

    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while True:
            self.checkpoint()
            left = end - time.monotonic()
            self.executor.spin_once(timeout_sec=max(0.0, min(POLL, left)))
            if left <= 0:
                return

    def wait_until(self, condition: Callable[[], object], timeout: float | None) -> bool:
        def checked() -> object:
            self.checkpoint()
            return condition()

        return super().wait_until(checked, timeout)

    def settle(self, quiet: float | None = None, minimum: float | None = None,
               deadline: float | None = None, asked: float | None = None,
               until: Callable[[], object] | None = None) -> Snapshot:
        """The daemon's graph at once when it is complete and what the
        daemon last saw settle; else settled as a CLI would (counted from
        now, not from when the daemon joined)."""
        complete = self.names_complete()
        snapshot = self.snapshot()
        if complete and snapshot.key() == self.memo.last_key:
            return snapshot
        options = {key: value for key, value in
                   (("quiet", quiet), ("minimum", minimum), ("deadline", deadline))
                   if value is not None}  # fmt: skip
        settled = super().settle(**options, asked=time.monotonic() if asked is None else asked,
                                 until=until)
        self.memo.last_key = settled.key()
        return settled


class Seats:
    """A daemon's idle seats, and the thread that prunes their clients.
    `lock` is the one under which the daemon creates and destroys nodes."""

    def __init__(self, lock: threading.Lock, memo: Memo) -> None:
        self.lock = lock
        self.memo = memo
        self.idle: list[SessionGraph] = []
        self.made = 0
        self.reaping = False

    def take(self, daemon_graph: Graph, channel: Watched) -> SessionGraph:
        with self.lock:
            seat = self.idle.pop() if self.idle else None
            if seat is None:
                self.made += 1
                seat = SessionGraph(daemon_graph, f"{SEAT_PREFIX}{os.getpid()}_{self.made}",
                                    self.memo)  # fmt: skip
            seat.begin(channel)
            return seat

    def give_back(self, seat: SessionGraph) -> None:
        with self.lock:
            fit = False
            try:
                fit = seat.finish()
            finally:
                if fit and len(self.idle) < MAX_IDLE_SEATS:
                    self.idle.append(seat)
                    self._reap_later()
                else:
                    seat.close()

    def prune(self) -> None:
        """Drop at once the kept clients whose server left (before a graph
        is answered: our own clients must not list a service)."""
        with self.lock:
            for seat in self.idle:
                seat.prune()

    def close(self) -> None:
        with self.lock:
            while self.idle:
                self.idle.pop().close()

    def _reap_later(self) -> None:
        if not self.reaping and any(seat.kept for seat in self.idle):
            self.reaping = True
            threading.Thread(target=self._reap, name="reaper", daemon=True).start()

    def _reap(self) -> None:
        while True:
            time.sleep(REAP_PERIOD)
            with self.lock:
                for seat in self.idle:
                    seat.prune()
                if not any(seat.kept for seat in self.idle):
                    self.reaping = False
                    return
