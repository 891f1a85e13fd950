"""`topic delay` (rostopic delay): how old a topic's messages are when they
arrive, `receive time - header.stamp`, in rostopic's block every second.

The receive time is the middleware's timestamp (wall clock, as in hz.py):
catkinpy runs no simulated clock. A message whose first field is its
std_msgs/Header (Image, CameraInfo, nearly every stamped message) is not
deserialized: the stamp is read from the CDR bytes right after the 4-byte
encapsulation header; another is deserialized to reach `header.stamp`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.graph.live import Graph
from catkinpy.ros.messages.catalog import message_class, ros1_type_name
from catkinpy.ros.messages.cdr_header import header_stamp
from catkinpy.ros.topics.hz import reports, subscribe_raw

HEADER_TYPE = "std_msgs/Header"


@dataclass
class DelayStats:
    """rostopic's ROSTopicDelay: delays over the last `window` messages."""

    window: int = 50000
    delays: list[float] = field(default_factory=list)
    received: int = 0
    last_printed: int = 0

    def add(self, delay: float) -> None:
        self.delays.append(delay)
        self.received += 1
        if len(self.delays) > self.window - 1:
            del self.delays[0]

    def report(self) -> str | None:
        if not self.delays:
            return None
        if self.received == self.last_printed:
            return "no new messages"
        n = len(self.delays)
        mean = sum(self.delays) / n
        std_dev = math.sqrt(sum((x - mean) ** 2 for x in self.delays) / n)
        self.last_printed = self.received
        return (
            f"average delay: {mean:.3f}\n\tmin: {min(self.delays):.3f}s "
            f"max: {max(self.delays):.3f}s std dev: {std_dev:.5f}s window: {n + 1}"
        )


def stamp_reader(cls: Any, ros2_type: str) -> Callable[[bytes], float]:
    """A function giving a serialized message's header stamp in seconds;
    RosError when the type has no header."""
    fields = cls.get_fields_and_field_types()
    if fields.get("header") != HEADER_TYPE:
        raise RosError(
            f"messages of type {ros1_type_name(ros2_type)} have no header: "
            "delay is the time since header.stamp",
            hint="`catkinpy topic hz` measures the rate of any topic",
        )
    if next(iter(fields)) == "header":
        def from_bytes(data: bytes) -> float:
            sec, nanosec = header_stamp(data)
            return float(sec + nanosec / 1e9)

        return from_bytes
    from rclpy.serialization import deserialize_message

    def from_message(data: bytes) -> float:
        stamp = deserialize_message(data, cls).header.stamp
        return float(stamp.sec + stamp.nanosec / 1e9)

    return from_message


def delay(
    graph: Graph, name: str, *, window: int = -1, timeout: float | None = 10.0,
    on_waiting: Callable[[str], None] = lambda text: None,
    on_subscribed: Callable[[str], None] = lambda text: None,
) -> Iterator[str]:
    """Yield rostopic's delay block every second, forever."""
    from catkinpy.ros.topics.subscribe import wait_for_publisher

    _, ros2_type = wait_for_publisher(graph, name, timeout, on_waiting)
    read_stamp = stamp_reader(message_class(ros2_type), ros2_type)
    stats = DelayStats(window if window > 0 else 50000)
    topic = subscribe_raw(
        graph, name, timeout, on_waiting, lambda data, now: stats.add(now - read_stamp(data))
    )
    on_subscribed(f"subscribed to [{topic}]")
    yield from reports(graph, stats.report)
