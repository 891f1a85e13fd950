"""A command that looks at the graph itself (no daemon) says that a topic or
service is not there once its own view of the graph is complete, not after
the settling deadline (1.5 s): `topic echo` of a missing topic warned, and
`service call` of a missing service failed, 1.7 s after the start where the
settled graph was known at 0.6 s."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest

from catkinpy.errors import RosError
from catkinpy.ros.graph.live import NodeInterfaces, Snapshot
from catkinpy.ros.services import call
from catkinpy.ros.topics import subscribe

SNAPSHOT = Snapshot(
    ("/camera",),
    {"/camera/rgb/image_raw": ["sensor_msgs/msg/Image"]},
    {"/camera/get_parameters": ["rcl_interfaces/srv/GetParameters"]},
)


class _Node:
    def get_service_names_and_types(self) -> list[tuple[str, list[str]]]:
        return list(SNAPSHOT.services.items())

    def get_publishers_info_by_topic(self, topic: str) -> list[object]:
        return []  # nothing of what the tests ask for is published

    def count_publishers(self, topic: str) -> int:
        return 1


class _Graph:
    """A settled, complete graph that records the waits asked of it."""

    in_daemon = False
    own_name = "/_catkinpy_test"

    def __init__(self) -> None:
        self.node = _Node()
        self.events: list[str] = []

    def settle(self, **options: Any) -> Snapshot:
        self.events.append("settle")
        return SNAPSHOT

    def wait_until(self, condition: Callable[[], object], timeout: float | None) -> bool:
        self.events.append(f"wait {timeout}")
        return bool(condition())

    def snapshot(self) -> Snapshot:
        return SNAPSHOT

    def names_complete(self) -> bool:
        return True

    def node_interfaces(self, fqn: str) -> NodeInterfaces:
        return NodeInterfaces(fqn, {"/camera/rgb/image_raw": ["sensor_msgs/Image"]}, {}, {})

    def topic_endpoints(self, topic: str) -> tuple[list[str], list[str]]:
        return (["/camera"], []) if topic in SNAPSHOT.topics else ([], [])

    def node_prefixes(self) -> dict[str, Any]:
        return {}

    def age(self) -> float:
        return 0.2

    def command_age(self) -> float:
        return 0.2


@pytest.fixture(autouse=True)
def localhost(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    monkeypatch.setattr(subscribe, "daemon_graph", lambda: None)


def test_a_missing_topic_is_told_once_the_own_view_is_settled() -> None:
    graph = _Graph()
    said: list[str] = []

    def on_waiting(line: str) -> None:
        graph.events.append("told")
        said.append(line)

    found = subscribe.wait_or_warn(
        graph, "/camera/rgb/image_rw", lambda: False, None, on_waiting  # type: ignore[arg-type]
    )
    assert found is False
    assert said == [
        "WARNING: topic [/camera/rgb/image_rw] does not appear to be published yet",
        "hint: did you mean /camera/rgb/image_raw?",
    ]
    # Told after one settle, without a wait for the topic first; then waiting on (no timeout).
    assert graph.events == ["settle", "told", "told", "wait None"]


def test_a_missing_service_fails_once_the_own_view_is_settled() -> None:
    graph = _Graph()
    with pytest.raises(RosError, match=r"unknown service \[/camera/nope\]"):
        call._service_type(graph, "/camera/nope")  # type: ignore[arg-type]
    assert graph.events == ["settle"]


def test_a_known_service_needs_no_more_than_its_type() -> None:
    graph = _Graph()
    assert call._service_type(graph, "/camera/get_parameters") == (  # type: ignore[arg-type]
        "/camera/get_parameters", "rcl_interfaces/srv/GetParameters",
    )
    assert graph.events == ["settle"]
