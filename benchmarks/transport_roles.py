"""The child processes of bench_transport.py: a publisher, a fresh
discovering process and an image receiver. They import rclpy; the
benchmark process never does. Run as `python transport_roles.py ROLE ...`.
"""

from __future__ import annotations

import json
import sys
import time
from typing import Any


def publisher(kind: str, rate: float) -> None:
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.node import Node
    from rclpy.utilities import try_shutdown

    rclpy.init()
    node = Node("bench_publisher")
    msg: Any
    if kind == "image":
        from sensor_msgs.msg import Image

        msg = Image(height=480, width=640, encoding="rgb8", step=640 * 3)
        msg.data = bytes(640 * 480 * 3)
        pub = node.create_publisher(Image, "bench_image", 5)
    else:
        from std_msgs.msg import Header

        msg = Header()
        pub = node.create_publisher(Header, "bench_small", 10)

    def tick() -> None:
        if kind == "image":
            msg.header.stamp = node.get_clock().now().to_msg()
        else:
            msg.stamp = node.get_clock().now().to_msg()
        pub.publish(msg)

    node.create_timer(1.0 / rate, tick)
    print("ready", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        try_shutdown()


def discover() -> None:
    """Fresh process: time to see /bench_publisher and its first message."""
    import rclpy
    from rclpy.node import Node
    from rclpy.utilities import try_shutdown
    from std_msgs.msg import Header

    rclpy.init()
    node = Node("bench_discoverer")
    got: list[float] = []
    node.create_subscription(Header, "bench_small", lambda _m: got.append(time.monotonic()), 10)
    start = time.monotonic()
    seen_at: float | None = None
    deadline = start + 10.0
    while time.monotonic() < deadline and (seen_at is None or not got):
        rclpy.spin_once(node, timeout_sec=0.005)
        if seen_at is None and "bench_publisher" in node.get_node_names():
            seen_at = time.monotonic()
    node_s = (seen_at - start) if seen_at is not None else None
    msg_s = (got[0] - start) if got else None
    print(json.dumps({"node": node_s, "message": msg_s}), flush=True)
    try_shutdown()


def latency(frames: int) -> None:
    import rclpy
    from rclpy.node import Node
    from rclpy.time import Time
    from rclpy.utilities import try_shutdown
    from sensor_msgs.msg import Image

    rclpy.init()
    node = Node("bench_receiver")
    lat: list[float] = []
    skip = [15]  # the first frames include discovery and allocation

    def receive(msg: Image) -> None:
        now = node.get_clock().now()
        if skip[0] > 0:
            skip[0] -= 1
            return
        lat.append((now - Time.from_msg(msg.header.stamp)).nanoseconds / 1e6)

    node.create_subscription(Image, "bench_image", receive, 5)
    deadline = time.monotonic() + 30.0
    while len(lat) < frames and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    print(json.dumps({"latency_ms": lat}), flush=True)
    try_shutdown()


def main(argv: list[str]) -> int:
    role, *rest = argv
    if role == "publisher":
        publisher(rest[0], float(rest[1]))
    elif role == "discover":
        discover()
    elif role == "latency":
        latency(int(rest[0]))
    else:
        print(f"unknown role {role!r}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
