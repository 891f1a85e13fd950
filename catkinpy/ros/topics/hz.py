"""`topic hz` and `topic bw`: rate and bandwidth statistics like rostopic's.

Both subscribe with `raw=True`, so a 900 KB image is never deserialized in
Python, and time messages by the middleware's receive timestamp (not by when
Python got around to the callback), which keeps 30 Hz right on a busy host.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from catkinpy.ros.graph.live import Graph, resolve_name
from catkinpy.ros.messages.catalog import message_class
from catkinpy.ros.topics.subscribe import subscription_qos, wait_for_publisher

REPORT_PERIOD = 1.0


@dataclass
class HzStats:
    """rostopic's ROSTopicHz: intervals between messages over a window."""

    window: int = 50000
    intervals: list[float] = field(default_factory=list)
    last: float | None = None
    last_printed: float | None = None

    def add(self, stamp: float) -> None:
        if self.last is not None and stamp >= self.last:
            self.intervals.append(stamp - self.last)
            if len(self.intervals) > self.window - 1:
                del self.intervals[0]
        self.last = stamp

    def report(self) -> str:
        if not self.intervals or self.last == self.last_printed:
            return "no new messages"
        n = len(self.intervals)
        mean = sum(self.intervals) / n
        rate = 1.0 / mean if mean > 0 else 0.0
        std_dev = math.sqrt(sum((x - mean) ** 2 for x in self.intervals) / n)
        self.last_printed = self.last
        return (
            f"average rate: {rate:.3f}\n\tmin: {min(self.intervals):.3f}s "
            f"max: {max(self.intervals):.3f}s std dev: {std_dev:.5f}s window: {n + 1}"
        )

    def rate(self) -> float:
        mean = sum(self.intervals) / len(self.intervals) if self.intervals else 0.0
        return 1.0 / mean if mean > 0 else 0.0


def _size_text(value: float, unit: str) -> str:
    scale = {"B": 1.0, "KB": 1e3, "MB": 1e6}[unit]
    return f"{value / scale:.2f}{unit}"


@dataclass
class BwStats:
    """rostopic's ROSTopicBandwidth: sizes over the last `window` messages."""

    window: int = 100
    times: list[float] = field(default_factory=list)
    sizes: list[int] = field(default_factory=list)

    def add(self, stamp: float, size: int) -> None:
        self.times.append(stamp)
        self.sizes.append(size)
        if len(self.times) > self.window:
            del self.times[0]
            del self.sizes[0]

    def report(self, now: float) -> str | None:
        if len(self.times) < 2:
            return None
        n = len(self.times)
        total = sum(self.sizes)
        per_second = total / (now - self.times[0]) if now > self.times[0] else 0.0
        unit = "B" if per_second < 1000 else "KB" if per_second < 1000000 else "MB"
        bw, mean, low, high = (
            _size_text(v, unit) for v in (per_second, total / n, min(self.sizes), max(self.sizes))
        )
        return f"average: {bw}/s\n\tmean: {mean} min: {low} max: {high} window: {n}"


def subscribe_raw(
    graph: Graph, name: str, timeout: float | None, on_waiting: Callable[[str], None],
    callback: Callable[[bytes, float], None], *, filter_expr: str | None = None,
    wall_time: bool = False,
) -> str:
    """Subscribe to `name` without deserializing; `callback(data, time)`.
    With `filter_expr` (--filter), each message is deserialized for the
    expression and only those it keeps are passed on; with `wall_time`
    (--wall-time) a message's time is the wall clock when it is handled,
    as rostopic's time.time(), instead of the middleware's receive stamp."""
    from catkinpy.ros.topics.message_filter import MessageFilter

    topic, ros2_type = wait_for_publisher(graph, name, timeout, on_waiting)
    msg_class = message_class(ros2_type)
    keep = MessageFilter(filter_expr, resolve_name(name)) if filter_expr else None

    def received(data: bytes, info: Any) -> None:
        if keep is not None:
            from rclpy.serialization import deserialize_message

            if not keep.passes(deserialize_message(data, msg_class)):
                return
        stamp = info.get("received_timestamp") if isinstance(info, dict) else None
        callback(data, stamp / 1e9 if stamp and not wall_time else time.time())

    graph.node.create_subscription(
        msg_class, topic, received, subscription_qos(graph, topic, depth=100),
        raw=True,
    )
    return topic


def reports(graph: Graph, produce: Callable[[], str | None]) -> Iterator[str]:
    """Spin `graph` and yield what `produce` says once a REPORT_PERIOD (None:
    nothing to say yet); the report loop of hz, bw and delay."""
    next_report = time.monotonic() + REPORT_PERIOD
    while True:
        graph.spin(max(0.0, min(0.05, next_report - time.monotonic())))
        if time.monotonic() >= next_report:
            next_report += REPORT_PERIOD
            text = produce()
            if text is not None:
                yield text


def hz(
    graph: Graph, name: str, *, window: int = -1, timeout: float | None = 10.0,
    on_waiting: Callable[[str], None] = lambda text: None,
    on_subscribed: Callable[[str], None] = lambda text: None,
    stats: HzStats | None = None, filter_expr: str | None = None, wall_time: bool = False,
) -> Iterator[str]:
    """Yield rostopic's rate block every second, forever; --filter and
    --wall-time as in subscribe_raw."""
    stats = stats or HzStats(window if window > 0 else 50000)
    kept = stats
    topic = subscribe_raw(graph, name, timeout, on_waiting, lambda _d, t: kept.add(t),
                           filter_expr=filter_expr, wall_time=wall_time)  # fmt: skip
    on_subscribed(f"subscribed to [{topic}]")
    yield from reports(graph, stats.report)


def bw(
    graph: Graph, name: str, *, window: int = 100, timeout: float | None = 10.0,
    on_waiting: Callable[[str], None] = lambda text: None,
    on_subscribed: Callable[[str], None] = lambda text: None,
) -> Iterator[str]:
    """Yield rostopic's bandwidth block every second, forever."""
    stats = BwStats(window if window > 0 else 100)
    topic = subscribe_raw(graph, name, timeout, on_waiting, lambda d, t: stats.add(t, len(d)))
    on_subscribed(f"subscribed to [{topic}]")
    yield from reports(graph, lambda: stats.report(time.time()))
