"""Subscribing to a topic someone else publishes: wait for its publisher
(saying so, like rostopic) and pick a QoS every publisher can serve."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.graph.dump import GraphDump, dump_graph
from catkinpy.ros.graph.live import (
    SETTLE_DEADLINE,
    Graph,
    resolve_name,
)
from catkinpy.ros.graph.unknown import not_found, private_name_hint
from catkinpy.suggest import suggestion


def wait_for_publisher(
    graph: Graph, name: str, timeout: float | None, on_waiting: Callable[[str], None]
) -> tuple[str, str]:
    """(topic, ROS 2 type) once `name` has a publisher, telling `on_waiting`
    once if it has none yet (like rostopic, with a hint when the graph has
    no such topic); RosError after `timeout`."""
    topic = resolve_name(name)

    def published() -> bool:
        return bool(graph.node.get_publishers_info_by_topic(topic))

    if not wait_or_warn(graph, topic, published, timeout, on_waiting):
        raise nothing_published(graph, topic, timeout)
    infos = graph.node.get_publishers_info_by_topic(topic)
    return topic, str(infos[0].topic_type)


def published_in(topic: str) -> Callable[[GraphDump], bool]:
    return lambda dump: topic in dump.published


def wait_or_warn(
    graph: Graph,
    topic: str,
    ready: Callable[[], bool],
    timeout: float | None,
    on_waiting: Callable[[str], None],
    shown: Callable[[GraphDump], bool] | None = None,
) -> bool:
    """Wait until `ready()` (`topic` is published) up to `timeout` seconds;
    False when it never was. Unless it is at once, warn as rostopic does,
    with a hint when the graph has no such topic: as soon as the graph
    daemon (in the graph all along) does not show it (`shown`, default: a
    publisher of `topic`), else once this process's own look has settled
    without it (within SETTLE_DEADLINE)."""
    if ready():
        return True
    asked = time.monotonic()
    wait = min(timeout or SETTLE_DEADLINE, SETTLE_DEADLINE)
    known = own_knowledge(graph) if graph.in_daemon else daemon_graph()
    if known is None:
        # No complete view to ask: this process's own look, settled (or
        # until `ready`), tells as soon as the graph is known, not at `wait`.
        known = dump_graph(graph, graph.settle(deadline=wait, asked=asked, until=ready))
        if ready():
            return True
    if not known.complete or (shown or published_in(topic))(known):
        if graph.wait_until(ready, max(0.0, asked + wait - time.monotonic())):
            return True
        snapshot = graph.snapshot()
        hint = unpublished_hint(topic, snapshot.topics, snapshot.nodes, graph.topic_endpoints)
    else:
        hint = unpublished_hint(
            topic, known.snapshot.topics, known.snapshot.nodes,
            lambda name: known.endpoints.get(name, ([], [])),
        )  # fmt: skip
    on_waiting(f"WARNING: topic [{topic}] does not appear to be published yet")
    if hint:
        on_waiting(f"hint: {hint}")
    left = None if timeout is None else max(0.0, timeout - graph.command_age())
    return graph.wait_until(ready, left)


def own_knowledge(graph: Graph) -> GraphDump | None:
    """What a graph that has been in the graph all along (the daemon's)
    knows at once: its settled graph, when discovery is complete."""
    dump = dump_graph(graph, graph.settle())
    return dump if dump.complete else None


def daemon_graph() -> GraphDump | None:
    """The graph daemon's settled graph when one is running (never starting
    one: it would take longer than looking ourselves), else None."""
    from catkinpy.ros.daemon import client
    from catkinpy.ros.daemon.address import daemon_address, daemon_disabled
    from catkinpy.ros.graph.view import DECODE_ERRORS

    if daemon_disabled():
        return None
    try:
        return GraphDump.from_json(client.graph_reply(daemon_address(), start=False))
    except (client.DaemonGone, *DECODE_ERRORS):
        return None


def unpublished_hint(
    topic: str,
    topics: Mapping[str, list[str]],
    nodes: Sequence[str],
    endpoints: Callable[[str], tuple[list[str], list[str]]],
) -> str | None:
    """What to tell about `topic` that the graph (`topics`, `nodes`, and
    each topic's (publishers, subscribers)) does not have: the public or
    private name of it that is published (`brightness` vs `~/brightness`),
    else close names. None when the topic is known (only unpublished)."""
    if topic in topics:
        return None
    published = {name for name in topics if endpoints(name)[0]}
    return private_name_hint(topic, published, nodes, lambda name: endpoints(name)[0],
                             "publishes") or suggestion(topic, published, paths=True)  # fmt: skip


def nothing_published(graph: Graph, topic: str, timeout: float | None) -> RosError:
    """The error for a topic nobody published within `timeout` seconds
    (known but unpublished, or unknown with close matches)."""
    known = graph.snapshot().topics
    waited = f"within {timeout:.1f} s" if timeout is not None else ""
    if topic in known:
        return RosError(
            f"no publisher on [{topic}] {waited}",
            hint="start the node that publishes it, or give --timeout more seconds",
        )
    def private(name: str, present: set[str]) -> str | None:
        published = {t for t in present if graph.topic_endpoints(t)[0]}
        return private_name_hint(
            name, published, graph.snapshot().nodes, lambda t: graph.topic_endpoints(t)[0],
            "publishes",
        )  # fmt: skip

    error = not_found("topic", topic, known, "start the node that publishes it", private)
    error.message += f": nothing published it {waited}"
    return error


def subscription_qos(graph: Graph, topic: str, depth: int = 10) -> Any:
    """A QoS that matches every current publisher of `topic`: reliable and
    transient-local only when all of them are (so latched data arrives)."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    infos = graph.node.get_publishers_info_by_topic(topic)
    reliable = bool(infos) and all(
        i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in infos
    )
    latched = bool(infos) and all(
        i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos
    )
    make: Any = QoSProfile
    return make(
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )
