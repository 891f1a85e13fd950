"""A CLI process's view of the live ROS 2 graph.

Each command joins the graph with its own context and a hidden node
(`_catkinpy_<verb>_<pid>`: a leading underscore hides it from listings, as
ros2cli's daemon does), waits until discovery has settled, and answers.

Discovery has no "done" signal: rclpy exposes no graph guard condition, and
a participant that was found late simply appears later. So `settle` polls
the graph and answers once (1) every participant whose endpoints are known
has told its node names (each has one `ros_discovery_info` writer; node
names arrive on that topic, ~0.1 s after the endpoints), (2) nothing changed
for a quiet period and (3) a minimum time has passed: a participant that
missed our first announcements is only found at its next periodic
announcement, every 0.5 s with the Fast DDS profile catkinpy ships (3 s
without it), so before that a fresh process's view can be complete-looking
and still miss a node. All bounded by a deadline.

On one host there is a better signal (dds/participants.py): the count of
participants of our domain alive on this machine. `settle` waits until
discovery has found that many; with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
that is the whole graph, so it answers as soon as the numbers match.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from types import TracebackType
from typing import Any

from catkinpy.ros.dds.guid import GuidPrefix
from catkinpy.ros.dds.participants import local_participants, localhost_only
from catkinpy.ros.graph.completeness import Found, judge
from catkinpy.ros.graph.ghosts import GhostFilter
from catkinpy.ros.graph.named import DISCOVERY_TOPIC, named_participants
from catkinpy.ros.messages.catalog import ros1_type_name

POLL = 0.02
SETTLE_MIN = 0.6
SETTLE_QUIET = 0.1
SETTLE_DEADLINE = 1.5
FRESH_AGE = 3.0
FRESH_QUIET = 0.25
MISSING_GRACE = 2.5
# catkinpy's own processes (these commands, the daemon, the param server, the
# tutorial probe) log nothing through rcl: without this each left an empty
# ~/.ros/log/python_<pid>_<time>.log (66 after one run through the tutorial).
NO_LOG_FILE = ("--disable-external-lib-logs",)
# Every node publishes these, so their endpoints carry each node's participant GUID.
GUID_TOPICS = ("/rosout", "/parameter_events")


def _fqn(name: str, namespace: str) -> str:
    return namespace.rstrip("/") + "/" + name


def _prefix(info: Any) -> GuidPrefix:
    """The participant GUID prefix of an endpoint."""
    return GuidPrefix.of_gid(info.endpoint_gid)


def resolve_name(name: str) -> str:
    """A graph name as the user typed it, made absolute (`talker` -> `/talker`)."""
    name = name.strip()
    if not name.startswith("/"):
        name = "/" + name
    return name.rstrip("/") or "/"


def is_hidden(name: str) -> bool:
    return any(part.startswith("_") for part in name.split("/") if part)


@dataclass(frozen=True)
class Snapshot:
    """Nodes (fully qualified), topics and services with their ROS 2 type names."""

    nodes: tuple[str, ...] = ()
    topics: dict[str, list[str]] = field(default_factory=dict)
    services: dict[str, list[str]] = field(default_factory=dict)

    def key(self) -> tuple[object, ...]:
        return (
            self.nodes,
            tuple(sorted((k, tuple(v)) for k, v in self.topics.items())),
            tuple(sorted((k, tuple(v)) for k, v in self.services.items())),
        )


@dataclass(frozen=True)
class NodeInterfaces:
    """What one node offers and uses: topic/service name -> ROS 1 type names."""

    name: str
    publications: dict[str, list[str]]
    subscriptions: dict[str, list[str]]
    services: dict[str, list[str]]
    clients: dict[str, list[str]] = field(default_factory=dict)


class Graph:
    """Joins the graph on the current ROS_DOMAIN_ID for one command."""

    def __init__(
        self, verb: str, context: Any = None, name: str | None = None,
        joined: float | None = None,
    ) -> None:
        """Join the graph with a context of our own, or add a node to an
        existing `context` (the graph daemon's: its participant has been in
        the graph since `joined`); `name` replaces the hidden node name."""
        from catkinpy.ros.nodes.environment import prepare_cli_environment

        prepare_cli_environment()  # before rclpy is imported (a no-op afterwards)
        import rclpy

        self.owns_context = context is None
        if context is None:
            from rclpy.context import Context
            from rclpy.signals import SignalHandlerOptions

            context = Context()
            # Our own SIGINT handling: Ctrl-C is a KeyboardInterrupt the CLI turns into exit
            # 130. No type description service for our node: ~100 ms less CPU per command.
            rclpy.init(
                args=["--ros-args", "-p", "start_type_description_service:=false", *NO_LOG_FILE],
                context=context,
                signal_handler_options=SignalHandlerOptions.NO,
            )
        self.context = context
        safe_verb = "".join(c if c.isalnum() else "_" for c in verb)
        try:
            self.node: Any = rclpy.create_node(
                name or f"_catkinpy_{safe_verb}_{os.getpid()}",
                context=self.context,
                start_parameter_services=False,
                enable_rosout=False,
            )
        except Exception as error:  # rclpy's RCLError: its participant could not be made
            from rclpy.utilities import try_shutdown

            from catkinpy.ros.dds.discovery import participant_error

            if self.owns_context:  # never the daemon's
                try_shutdown(context=self.context)
            raise participant_error(error) from error
        from rclpy.executors import SingleThreadedExecutor

        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.own_name = _fqn(self.node.get_name(), self.node.get_namespace())
        # When the participant joined (discovery's age), and when the command began (timeouts).
        self.command_started = time.monotonic()
        self.started = self.command_started if joined is None else joined
        self.closed = False
        # Participants found whose process was killed (see names_complete).
        self.ended: set[GuidPrefix] = set()
        # Whether the view is known to lack participants or node names.
        self.missing = False
        self.ghosts = GhostFilter(self.node)
        self.domain_id: int = self.context.get_domain_id()
        # A graph of the daemon's, answering for a client (daemon/session.py).
        self.in_daemon = False

    def __enter__(self) -> Graph:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def close(self) -> None:
        """Leave the graph (once; later calls do nothing)."""
        if self.closed:
            return
        self.closed = True
        try:
            self.executor.shutdown(timeout_sec=0.5)
            self.node.destroy_node()
        finally:
            if self.owns_context:
                from rclpy.utilities import try_shutdown

                try_shutdown(context=self.context)
                # Destroy the participant now (not at garbage collection): peers get
                # its goodbye at once, so a quick next command does not count it.
                self.context.destroy()

    # ------------------------------------------------------------ waiting

    def spin(self, seconds: float) -> None:
        """Run callbacks for `seconds` (at least one pass)."""
        end = time.monotonic() + seconds
        while True:
            left = end - time.monotonic()
            self.executor.spin_once(timeout_sec=max(0.0, min(POLL, left)))
            if left <= 0:
                return

    def wait_until(self, condition: Callable[[], object], timeout: float | None) -> bool:
        """Spin until `condition()` is truthy; False when `timeout` passes
        (None: wait until Ctrl-C)."""
        end = None if timeout is None else time.monotonic() + timeout
        while True:
            if condition():
                return True
            left = POLL if end is None else end - time.monotonic()
            if left <= 0:
                return False
            # One pass: returns as soon as a callback ran, so replies are seen at once.
            self.executor.spin_once(timeout_sec=min(POLL, left))

    # ------------------------------------------------------------ queries

    def snapshot(self) -> Snapshot:
        held = self.participants_by_node()
        # Nodes of killed processes (see names_complete) and leftovers (ghosts.py).
        # A name is gone only when every participant holding it has ended: a
        # node restarted under its name after a SIGKILL is the same name in a
        # new participant while the dead one's endpoints wait out their lease.
        gone = {n for n, held_by in held.items() if held_by <= self.ended}
        gone |= self.ghosts.ghosts(self._node_names(), set(held))
        nodes = tuple(
            sorted(
                fqn
                for fqn in self._node_names()
                if fqn != self.own_name and not is_hidden(fqn) and fqn not in gone
            )
        )
        topics = {
            n: list(t) for n, t in self.node.get_topic_names_and_types() if not is_hidden(n)
        }
        services = {
            n: list(t) for n, t in self.node.get_service_names_and_types() if not is_hidden(n)
        }
        return Snapshot(nodes, topics, services)

    def settle(
        self,
        quiet: float = SETTLE_QUIET,
        minimum: float = SETTLE_MIN,
        deadline: float = SETTLE_DEADLINE,
        asked: float | None = None,
        until: Callable[[], object] | None = None,
    ) -> Snapshot:
        """The graph once it stopped changing for `quiet` seconds (and at least
        `minimum` seconds after joining), or as it is `deadline` seconds after
        `asked` (a monotonic time; default: when this process joined); at
        once when `until()` holds (what a command waits for has shown up)."""
        if minimum == SETTLE_MIN and localhost_only() and self.domain_id is not None:
            # The port count covers the whole graph: no need to wait for late announcements.
            minimum = 0.0
        if self.age() < FRESH_AGE:
            # Just joined: the endpoints of the participants found last are
            # still arriving, in bursts with gaps (seen: a subscription 0.1 s
            # after the rest of its node under load).
            quiet = max(quiet, FRESH_QUIET)
        end = (self.started if asked is None else asked) + deadline
        current = self.snapshot()
        changed = time.monotonic()
        while True:
            if until is not None and until():
                return self.snapshot()
            # Completeness first, then the snapshot it vouches for: the other
            # order can answer with a view older than the counts.
            complete = self.names_complete()
            latest = self.snapshot()
            now = time.monotonic()
            if latest.key() != current.key():
                current, changed = latest, now
            if complete and self.age() >= minimum and now - changed >= quiet:
                return current
            # Past the deadline, wait on (bounded) only while something is known
            # to be missing (seen after a participant was SIGKILLed: a peer's
            # node names sent to its successor are lost until resent).
            if now >= end and not (self.missing and now < end + MISSING_GRACE):
                return current
            self.spin(POLL)

    def names_complete(self) -> bool:
        """Whether discovery found every participant running on this host,
        each of them has told us its node names (one node per participant at
        least; ours has our node) and its subscriptions have begun to arrive
        (its ros_discovery_info reader is known: the subscription stream can
        lag behind the publication one)."""
        writers = {_prefix(i) for i in self._discovery_endpoints(publishers=True)}
        expected = local_participants(self.domain_id)
        self.ended = set()
        if expected is not None and localhost_only() and len(writers) > expected:
            # More writers than live participants: one we know of has ended.
            # After a goodbye it leaves at once; a killed one stays until its
            # lease ends. Those whose process is gone are not waited for.
            self.ended = self._ended_participants(writers)
            writers -= self.ended
        # Counted with repeats: two nodes of one name (two launches of a file)
        # are two participants' names, and a set made them one name short for
        # good, so every view waited out its deadline and grace (4 s).
        names = sum(1 for fqn in self._node_names() if fqn not in self.ghosts.last)
        readers = {_prefix(i) for i in self._discovery_endpoints(publishers=False)}
        # Not node_prefixes(): it keys every endpoint whose names have not
        # arrived under one placeholder name, so such a participant looked named.
        named = named_participants(self.node, writers)
        verdict = judge(Found(writers, readers, expected, localhost_only(), names, named))
        # Known to be incomplete: participants run here that discovery has not
        # found, or found ones have not told their node names yet.
        self.missing = verdict.missing
        return verdict.complete

    def _discovery_endpoints(self, publishers: bool) -> list[Any]:
        query = (self.node.get_publishers_info_by_topic if publishers
                 else self.node.get_subscriptions_info_by_topic)
        return list(query(DISCOVERY_TOPIC, no_mangle=True))

    def _ended_participants(self, prefixes: set[GuidPrefix]) -> set[GuidPrefix]:
        """The participants of this host among `prefixes` whose process is gone."""
        from catkinpy.ros.dds.participants import process_gone

        own = self.node_prefixes().get(self.own_name)
        if own is None:
            return set()
        return {p for p in prefixes if p != own and p.same_host(own) and process_gone(p)}

    def _node_names(self) -> list[str]:
        return [_fqn(n, ns) for n, ns in self.node.get_node_names_and_namespaces()]

    def participants_by_node(self) -> dict[str, set[GuidPrefix]]:
        """Each node name's participants (more than one: two nodes of one
        name, or a node restarted while its dead predecessor is still known)."""
        held: dict[str, set[GuidPrefix]] = {}
        for topic in GUID_TOPICS:
            for info in self.node.get_publishers_info_by_topic(topic):
                held.setdefault(_fqn(info.node_name, info.node_namespace), set()).add(_prefix(info))
        return held

    def node_prefixes(self) -> dict[str, GuidPrefix]:
        """Each node's participant GUID prefix, from the /parameter_events and
        /rosout publishers every node has (this process's own node included).
        Of several participants holding a name, one that has not ended (a
        node restarted after a SIGKILL is its new process, not the dead one)."""
        prefixes: dict[str, GuidPrefix] = {}
        for name, held_by in self.participants_by_node().items():
            live = [p for p in held_by if p not in self.ended] or list(held_by)
            prefixes[name] = min(live, key=lambda prefix: prefix.hex())
        return prefixes

    def node_interfaces(self, fqn: str) -> NodeInterfaces:
        namespace, _, name = fqn.rpartition("/")
        namespace = namespace or "/"

        def collect(query: Callable[[str, str], list[tuple[str, list[str]]]]) -> dict[
            str, list[str]
        ]:
            try:
                pairs = query(name, namespace)
            except Exception:  # the node left between listing and asking
                return {}
            return {topic: [ros1_type_name(t) for t in types] for topic, types in sorted(pairs)}

        return NodeInterfaces(
            fqn,
            collect(self.node.get_publisher_names_and_types_by_node),
            collect(self.node.get_subscriber_names_and_types_by_node),
            collect(self.node.get_service_names_and_types_by_node),
            collect(self.node.get_client_names_and_types_by_node),
        )

    def topic_endpoints(self, topic: str) -> tuple[list[str], list[str]]:
        """(publisher nodes, subscriber nodes) of a topic, fully qualified,
        sorted; a name once per participant holding it (two nodes of one
        name are two publishers; two publishers of one node are one)."""

        def names(infos: list[Any]) -> list[str]:
            found = {(_fqn(i.node_name, i.node_namespace), _prefix(i)) for i in infos}
            return sorted(n for n, _ in found if n != self.own_name and not is_hidden(n))

        return (
            names(self.node.get_publishers_info_by_topic(topic)),
            names(self.node.get_subscriptions_info_by_topic(topic)),
        )

    def age(self) -> float:
        """Seconds since this process joined the graph."""
        return time.monotonic() - self.started

    def command_age(self) -> float:
        """Seconds since the command began (what its timeouts count)."""
        return time.monotonic() - self.command_started

    def service_client(self, srv_type: Any, service: str) -> Any:
        """A client of `service` for this command (the graph daemon keeps
        them from one job to the next: daemon/seats.py)."""
        return self.node.create_client(srv_type, service)

    def release_client(self, client: Any) -> None:
        """Done with a client of service_client()."""
        self.node.destroy_client(client)

    def checkpoint(self) -> None:
        """Called by loops that wait without spinning through `spin` or
        `wait_until` (a daemon's graph looks at its client there)."""
