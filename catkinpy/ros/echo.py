"""`topic echo`: messages of a topic as rostopic prints them (YAML documents
each followed by a `---` line)."""

from __future__ import annotations

import collections
import time
from collections.abc import Callable, Iterator
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.convert import format_message
from catkinpy.ros.graph import Graph
from catkinpy.ros.interfaces import message_class, ros1_name
from catkinpy.ros.subscribe import subscription_qos, wait_for_publisher


def echo(
    graph: Graph,
    name: str,
    *,
    count: int | None = None,
    timeout: float | None = 10.0,
    noarr: bool = False,
    on_waiting: Callable[[str], None] = lambda text: None,
) -> Iterator[str]:
    """Yield each message of topic `name` as text (without the `---`), at most
    `count` of them. Waits up to `timeout` seconds for a publisher and for the
    first message (None: forever); RosError when nothing came."""
    topic, ros2_type = wait_for_publisher(graph, name, timeout, on_waiting)
    msg_class = message_class(ros2_type)
    received: collections.deque[Any] = collections.deque()
    graph.node.create_subscription(
        msg_class, topic, lambda msg: received.append(msg), subscription_qos(graph, topic)
    )
    first_deadline = None if timeout is None else time.monotonic() + timeout
    shown = 0
    while count is None or shown < count:
        if not received:
            if shown == 0 and first_deadline is not None and time.monotonic() > first_deadline:
                raise RosError(
                    f"no messages received on [{topic}] ({ros1_name(ros2_type)}) "
                    f"within {timeout:.1f} s",
                    hint="check that its publisher is running: catkinpy topic info " + topic,
                )
            graph.spin(0.02)
            continue
        yield format_message(received.popleft(), noarr=noarr)
        shown += 1
