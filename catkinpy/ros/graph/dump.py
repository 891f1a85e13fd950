"""One settled look at the graph as plain data: what the read-only verbs
(node list/info, topic list/info/type/find, service list/type/info, graph)
answer from, whether it was taken by this process or by the graph daemon
and sent over its socket as JSON.

Importing this module does not import rclpy; only `dump_graph` touches a
live Graph.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from catkinpy.ros.graph.live import Graph, NodeInterfaces, Snapshot


@dataclass(frozen=True)
class GraphDump:
    """Nodes (fully qualified), topics and services (ROS 2 type names), what
    each node offers (ROS 1 type names), each topic's publisher and
    subscriber nodes, each node's participant GUID prefix (hex; the pid is in
    it), the host id in the prefix of the participant that took it (hex;
    nodes with another one run elsewhere), whether discovery was complete
    when it was taken, and the topics with a publisher (hidden nodes', such
    as a `topic pub` command's, counted: `endpoints` leaves them out)."""

    snapshot: Snapshot
    interfaces: dict[str, NodeInterfaces]
    endpoints: dict[str, tuple[list[str], list[str]]]
    prefixes: dict[str, str]
    host: str
    complete: bool
    published: frozenset[str] = frozenset()

    def to_json(self) -> dict[str, Any]:
        return {
            "nodes": list(self.snapshot.nodes),
            "topics": self.snapshot.topics,
            "services": self.snapshot.services,
            "interfaces": {
                name: [found.publications, found.subscriptions, found.services, found.clients]
                for name, found in self.interfaces.items()
            },
            "endpoints": {topic: [pubs, subs] for topic, (pubs, subs) in self.endpoints.items()},
            "prefixes": self.prefixes,
            "host": self.host,
            "complete": self.complete,
            "published": sorted(self.published),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> GraphDump:
        """The dump `to_json` made; KeyError/TypeError/ValueError when `data` is not one."""
        snapshot = Snapshot(
            tuple(str(n) for n in data["nodes"]),
            {str(k): [str(t) for t in v] for k, v in data["topics"].items()},
            {str(k): [str(t) for t in v] for k, v in data["services"].items()},
        )
        interfaces = {
            str(name): NodeInterfaces(str(name), dict(pubs), dict(subs), dict(srvs), dict(clients))
            for name, (pubs, subs, srvs, clients) in data["interfaces"].items()
        }
        endpoints = {
            str(topic): (list(pubs), list(subs))
            for topic, (pubs, subs) in data["endpoints"].items()
        }
        prefixes = {str(k): str(v) for k, v in data["prefixes"].items()}
        return cls(snapshot, interfaces, endpoints, prefixes, str(data["host"]),
                   bool(data["complete"]), frozenset(str(t) for t in data["published"]))


def dump_graph(graph: Graph, snapshot: Snapshot) -> GraphDump:
    """Everything the read-only verbs need, asked of `graph` right after it
    settled on `snapshot`."""
    interfaces = {node: graph.node_interfaces(node) for node in snapshot.nodes}
    endpoints = {topic: graph.topic_endpoints(topic) for topic in snapshot.topics}
    found = graph.node_prefixes()
    prefixes = {node: prefix.hex() for node, prefix in found.items()}
    # Our own node publishes /parameter_events too: its prefix holds this host's id.
    own = found.get(graph.own_name)
    host = own.host.hex() if own is not None else ""
    published = frozenset(t for t in snapshot.topics if graph.node.count_publishers(t))
    return GraphDump(snapshot, interfaces, endpoints, prefixes, host, graph.names_complete(),
                     published)
