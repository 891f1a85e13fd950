"""The child processes of bench_transport.py's discovery figures: a
publisher and a fresh discovering process (the images have
benchmarks/image_roles.py). They import rclpy; the
benchmark process never does. Run as `python transport_roles.py ROLE ...`.
"""

from __future__ import annotations

import json
import sys
import time


def publisher(kind: str, rate: float) -> None:
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.node import Node
    from rclpy.utilities import try_shutdown
    from std_msgs.msg import Header

    rclpy.init()
    node = Node("bench_publisher")
    msg = Header()
    pub = node.create_publisher(Header, "bench_small", 10)

    def tick() -> None:
        msg.stamp = node.get_clock().now().to_msg()
        pub.publish(msg)

    node.create_timer(1.0 / rate, tick)
    print("ready", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:  # a publish racing the shutdown that the benchmark's SIGTERM began
        if node.context.ok():
            raise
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


def main(argv: list[str]) -> int:
    role, *rest = argv
    if role == "publisher":
        publisher(rest[0], float(rest[1]))
    elif role == "discover":
        discover()
    else:
        print(f"unknown role {role!r}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
