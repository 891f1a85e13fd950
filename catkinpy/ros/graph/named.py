"""Which participants have told us their node names.

A participant's endpoints arrive first (Fast DDS endpoint discovery), its
node names later, in its `ros_discovery_info` message: measured here 10 to
350 ms later on an idle machine. Until the names arrive, rmw_dds_common's
graph cache gives the participant's endpoints the node name UNKNOWN_NAME;
once they have, each endpoint carries its node's name. So whether a given
participant is named is asked of its endpoints, participant by participant.

Counting node names against participants cannot tell: a participant with
two nodes (the graph daemon's while it runs a job: its own node and the
job's) made up for another participant whose names were still on the way,
and a command answered without that participant's nodes.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from catkinpy.ros.dds.guid import GuidPrefix

UNKNOWN_NAME = "_NODE_NAME_UNKNOWN_"
DISCOVERY_TOPIC = "ros_discovery_info"
# Every rclpy and rclcpp node publishes on one of these at least (as ROS names).
NAMED_TOPICS = ("/parameter_events", "/rosout")


def named_participants(node: Any, wanted: set[GuidPrefix]) -> set[GuidPrefix]:
    """Those of `wanted` (participant GUID prefixes) that have an endpoint
    carrying a node name, as rclpy node `node` sees the graph."""
    named: set[GuidPrefix] = set()
    seen: set[GuidPrefix] = set()
    for topic in NAMED_TOPICS:
        for info in node.get_publishers_info_by_topic(topic):
            prefix = GuidPrefix.of_gid(info.endpoint_gid)
            seen.add(prefix)
            if info.node_name != UNKNOWN_NAME:
                named.add(prefix)
        if wanted <= named:
            return set(wanted)
    # A participant with neither publisher (no node, or nodes rclcpp let go
    # without both): any endpoint of it will do. Looking at every topic costs
    # a few ms, paid only for such participants; one whose publishers are
    # there unnamed is only waiting for its names.
    bare = wanted - seen
    if bare:
        named |= _named_by_any_endpoint(node, bare)
    return named & wanted


def _named_by_any_endpoint(node: Any, wanted: set[GuidPrefix]) -> set[GuidPrefix]:
    named: set[GuidPrefix] = set()

    def take(infos: Iterable[Any]) -> bool:
        for info in infos:
            if info.node_name != UNKNOWN_NAME:
                named.add(GuidPrefix.of_gid(info.endpoint_gid))
        return wanted <= named

    for topic, _types in node.get_topic_names_and_types(no_demangle=True):
        if topic == DISCOVERY_TOPIC:
            continue  # a participant's own endpoints: never a node's
        if take(node.get_publishers_info_by_topic(topic, no_mangle=True)) or take(
            node.get_subscriptions_info_by_topic(topic, no_mangle=True)
        ):
            break
    return named & wanted
