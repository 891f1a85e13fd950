"""Which participants have told their node names (catkinpy/ros/graph/named.py):
asked of each participant's endpoints, so a participant of two nodes cannot
make up for another whose names are still on the way."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

from catkinpy.ros.dds.guid import GuidPrefix
from catkinpy.ros.graph.named import DISCOVERY_TOPIC, UNKNOWN_NAME, named_participants

DAEMON, PROBE, BARE = (GuidPrefix(bytes([1, 15, 0, 0, n, 0, 0, 0, 0, 0, 0, 0])) for n in (1, 2, 3))


def _info(prefix: GuidPrefix, node: str, entity: int) -> SimpleNamespace:
    return SimpleNamespace(node_name=node, endpoint_gid=list(prefix.raw) + [0, 0, entity, 3])


class FakeGraphCache:
    """rclpy's by-topic queries over {(DDS topic, 'pub'|'sub'): endpoints}."""

    def __init__(self, endpoints: dict[tuple[str, str], list[SimpleNamespace]]) -> None:
        self.endpoints = endpoints
        self.topic_listings = 0

    def _ros(self, topic: str, no_mangle: bool) -> str:
        return topic if no_mangle else "rt" + topic

    def get_publishers_info_by_topic(self, topic: str, no_mangle: bool = False) -> list[Any]:
        return self.endpoints.get((self._ros(topic, no_mangle), "pub"), [])

    def get_subscriptions_info_by_topic(self, topic: str, no_mangle: bool = False) -> list[Any]:
        return self.endpoints.get((self._ros(topic, no_mangle), "sub"), [])

    def get_topic_names_and_types(self, no_demangle: bool = False) -> list[Any]:
        assert no_demangle
        self.topic_listings += 1
        return [(topic, ["t"]) for topic in sorted({t for t, _ in self.endpoints})]


def test_two_nodes_of_one_participant_do_not_name_another() -> None:
    cache = FakeGraphCache({
        ("rt/parameter_events", "pub"): [
            _info(DAEMON, "_catkinpy_daemon_1", 1), _info(DAEMON, "_catkinpy_daemon_1_1", 2),
            _info(PROBE, UNKNOWN_NAME, 1),  # its endpoints are known, its names not yet
        ],
        ("rt/rosout", "pub"): [_info(PROBE, UNKNOWN_NAME, 2)],
        (DISCOVERY_TOPIC, "pub"): [_info(DAEMON, UNKNOWN_NAME, 9), _info(PROBE, UNKNOWN_NAME, 9)],
    })  # fmt: skip
    assert named_participants(cache, {DAEMON, PROBE}) == {DAEMON}
    assert cache.topic_listings == 0  # the probe is only waiting for its names
    cache.endpoints[("rt/rosout", "pub")] = [_info(PROBE, "test_probe", 2)]
    assert named_participants(cache, {DAEMON, PROBE}) == {DAEMON, PROBE}


def test_a_participant_without_those_publishers_is_named_by_any_endpoint() -> None:
    cache = FakeGraphCache({
        ("rt/parameter_events", "pub"): [_info(DAEMON, "_catkinpy_daemon_1", 1)],
        (DISCOVERY_TOPIC, "pub"): [_info(BARE, UNKNOWN_NAME, 9)],
        ("rq/bare/doRequest", "sub"): [_info(BARE, UNKNOWN_NAME, 4)],
    })  # fmt: skip
    assert named_participants(cache, {DAEMON, BARE}) == {DAEMON}
    cache.endpoints[("rq/bare/doRequest", "sub")] = [_info(BARE, "bare", 4)]
    assert named_participants(cache, {DAEMON, BARE}) == {DAEMON, BARE}
    assert cache.topic_listings == 2
