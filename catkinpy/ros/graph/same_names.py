"""Nodes that share a full name. ROS 1's master shut the older of two such
nodes down ("new node registered with same name"); ROS 2 runs both, and
they stand in for each other: a `param set` reaches one of them, `node
info` describes one. Two launches of one file give exactly that (two
/camera, two /catkinpy_param_server), so `launch` warns before it starts a
node whose name runs already, and `node list` and `topic info` say when a
name stands for several nodes.

Importing this module does not import rclpy."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable


def shared(*name_lists: Iterable[str]) -> dict[str, int]:
    """Each name given more than once in one of the lists (nodes, or a
    topic's publishers, or its subscribers), with its highest count, sorted."""
    counts: Counter[str] = Counter()
    for names in name_lists:
        counts |= Counter(names)  # the larger count of each
    return {name: count for name, count in sorted(counts.items()) if count > 1}


def shared_warning(counts: dict[str, int]) -> str:
    """The warning for `counts` (from `shared`, not empty)."""
    listed = ", ".join(f"{name} ({count} nodes)" for name, count in counts.items())
    return (
        f"WARNING: several nodes share a name: {listed}; ROS 2 runs them side by side "
        "(ROS 1 would have shut the older down), and a command naming one reaches any of "
        "them: stop the extra ones, or start them under names of their own (__name:=NAME)"
    )


def already_running(names: Iterable[str]) -> list[str]:
    """Which of `names` (full node names) run already, as the graph daemon
    sees the graph; [] when no daemon answers or it is turned off. Only the
    daemon is asked: joining the graph would delay every launch by a second
    or more, and a second launch of a file finds the daemon that the first
    one started."""
    from catkinpy.ros.daemon import client
    from catkinpy.ros.daemon.address import daemon_address, daemon_disabled
    from catkinpy.ros.graph.dump import GraphDump
    from catkinpy.ros.graph.view import DECODE_ERRORS

    wanted = set(names)
    if not wanted or daemon_disabled():
        return []
    try:
        running = GraphDump.from_json(client.graph_reply(daemon_address(), start=False))
    except (client.DaemonGone, *DECODE_ERRORS):
        return []
    return sorted(wanted & set(running.snapshot.nodes))
