"""The read-only verbs' view of the graph: lookups over a GraphDump, taken
either by the graph daemon (fast: it has been in the graph all along) or by
this process joining the graph itself (`--no-daemon`, or no daemon could be
started). Same answers, same errors, either way.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from types import TracebackType
from typing import TYPE_CHECKING

from catkinpy.ros.daemon import client as daemon_client
from catkinpy.ros.daemon.address import daemon_address, daemon_disabled
from catkinpy.ros.dds.participants import localhost_only
from catkinpy.ros.graph.dump import GraphDump
from catkinpy.ros.graph.live import (
    Graph,
    NodeInterfaces,
    Snapshot,
    resolve_name,
)
from catkinpy.ros.graph.unknown import not_found, private_name_hint

if TYPE_CHECKING:
    from catkinpy.ros.graph.mismatch import Mismatch

# Between two looks at a graph that may still be growing (names asked for that
# are not there yet, off localhost-only discovery).
RECHECK = 0.05


class GraphView:
    """Answers from the latest dump `fetch` returned (fetching on first use)."""

    def __init__(self, fetch: Callable[[], GraphDump], close: Callable[[], None]) -> None:
        self._fetch = fetch
        self._close = close
        self._dump: GraphDump | None = None

    def __enter__(self) -> GraphView:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def close(self) -> None:
        self._close()

    def refresh(self) -> GraphDump:
        self._dump = self._fetch()
        return self._dump

    @property
    def dump(self) -> GraphDump:
        return self._dump if self._dump is not None else self.refresh()

    def settle(self) -> Snapshot:
        """The settled graph (asked anew)."""
        return self.refresh().snapshot

    def snapshot(self) -> Snapshot:
        return self.dump.snapshot

    def node_interfaces(self, fqn: str) -> NodeInterfaces:
        return self.dump.interfaces.get(fqn) or NodeInterfaces(fqn, {}, {}, {})

    def topic_endpoints(self, topic: str) -> tuple[list[str], list[str]]:
        """(publisher nodes, subscriber nodes) of a topic, sorted."""
        return self.dump.endpoints.get(topic, ([], []))

    def mismatches(self, name: str | None = None) -> list[Mismatch]:
        """The type mismatches on `name` (a topic or service), or all of them."""
        from catkinpy.ros.graph.mismatch import find_mismatches

        found = find_mismatches(self.dump.interfaces.values())
        if name is not None:
            return found.get(name, [])
        return [m for items in found.values() for m in items]

    def service_nodes(self, service: str) -> list[str]:
        """The nodes that serve `service`."""
        return [
            n for n in self.dump.snapshot.nodes if service in self.node_interfaces(n).services
        ]

    def pid(self, fqn: str) -> int | None:
        """The pid of a node's process when it runs on this machine and can
        be told (from its participant's GUID prefix, see nodes/kill.py)."""
        from catkinpy.ros.dds.guid import GuidPrefix
        from catkinpy.ros.nodes.kill import local_pid

        found = self.dump.prefixes.get(fqn)
        if not found or not self.dump.host:
            return None
        domain = os.environ.get("ROS_DOMAIN_ID") or "0"
        return local_pid(GuidPrefix.from_hex(found), bytes.fromhex(self.dump.host), domain)

    # ------------------------------------------------------------ lookups

    def _wait_for_name(self, present: Callable[[Snapshot], bool], timeout: float) -> bool:
        """Whether `present` holds once the graph settled; off localhost-only
        discovery (where remote participants cannot be counted) keep looking
        for up to `timeout` seconds."""
        asked = time.monotonic()
        if present(self.settle()):
            return True
        if localhost_only() and self.dump.complete:
            return False
        while time.monotonic() - asked < timeout:
            time.sleep(RECHECK)
            if present(self.settle()):
                return True
        return False

    def find_node(self, name: str, timeout: float = 3.0) -> str:
        """The fully qualified name of a running node; RosError with close
        matches when there is none."""
        fqn = resolve_name(name)
        if self._wait_for_name(lambda snap: fqn in snap.nodes, timeout):
            return fqn
        raise not_found("node", fqn, self.snapshot().nodes, "list the nodes: catkinpy node list")

    def find_topic(self, name: str, timeout: float = 3.0) -> tuple[str, str]:
        """(topic, ROS 2 type name) of a topic known to the graph."""
        topic = resolve_name(name)
        if self._wait_for_name(lambda snap: topic in snap.topics, timeout):
            return topic, self.snapshot().topics[topic][0]
        def private(name: str, known: set[str]) -> str | None:
            published = {t for t in known if self.topic_endpoints(t)[0]}
            nodes = self.snapshot().nodes
            return private_name_hint(
                name, published, nodes, lambda t: self.topic_endpoints(t)[0], "publishes"
            )

        raise not_found(
            "topic", topic, self.snapshot().topics, "list the topics: catkinpy topic list", private
        )

    def find_service(self, name: str, timeout: float = 3.0) -> tuple[str, str]:
        """(service, ROS 2 type name) of a service known to the graph."""
        service = resolve_name(name)
        if self._wait_for_name(lambda snap: service in snap.services, timeout):
            return service, self.snapshot().services[service][0]
        def private(name: str, known: set[str]) -> str | None:
            served = {s for s in known if self.service_nodes(s)}
            nodes = self.snapshot().nodes
            return private_name_hint(name, served, nodes, self.service_nodes, "serves")

        listing = "list the services: catkinpy service list"
        raise not_found("service", service, self.snapshot().services, listing, private)


def view_of(graph: Graph, close: bool = False, settled: Snapshot | None = None) -> GraphView:
    """A view of `graph`, this process's own look at the graph (closing the
    view closes the graph when `close`); its first look is `settled` when
    the caller has just settled the graph."""
    from catkinpy.ros.graph.dump import dump_graph

    first = [settled] if settled is not None else []

    def fetch() -> GraphDump:
        return dump_graph(graph, first.pop() if first else graph.settle())

    return GraphView(fetch, graph.close if close else lambda: None)


def direct_view(verb: str) -> GraphView:
    """A view from this process joining the graph itself (imports rclpy)."""
    from catkinpy.ros.graph.live import Graph

    return view_of(Graph(verb), close=True)


# What a dump from a daemon of another catkinpy version could fail with.
DECODE_ERRORS = (KeyError, TypeError, ValueError, AttributeError)


def open_view(
    verb: str, no_daemon: bool = False,
    on_squat: Callable[[daemon_client.DaemonSquatted], None] | None = None,
) -> GraphView:
    """The graph for a read-only verb: from the graph daemon (started when
    none runs), or joined by this process with --no-daemon,
    CATKINPY_NO_DAEMON=1, or whenever the daemon cannot be had (none could
    be started, it hangs, it ended mid-command, its answer is not a dump,
    its folder is another user's: `on_squat` is told): the same answers
    either way."""
    if no_daemon or daemon_disabled():
        return direct_view(verb)
    address = daemon_address()
    try:
        first = GraphDump.from_json(daemon_client.graph_reply(address))
    except daemon_client.DaemonSquatted as squat:
        if on_squat is not None:
            on_squat(squat)
        return direct_view(verb)
    except (daemon_client.DaemonGone, *DECODE_ERRORS):
        return direct_view(verb)
    pending = [first]
    direct: list[GraphView] = []

    def fetch() -> GraphDump:
        if pending:
            return pending.pop()
        if not direct:
            try:
                return GraphDump.from_json(daemon_client.graph_reply(address, start=False))
            except (daemon_client.DaemonGone, *DECODE_ERRORS):
                direct.append(direct_view(verb))
        return direct[0].refresh()

    def close() -> None:
        for view in direct:
            view.close()

    return GraphView(fetch, close)
