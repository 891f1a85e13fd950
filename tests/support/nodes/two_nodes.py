"""Test node process holding two nodes, /left and /right (one participant).
Prints `ready` once both exist."""

from __future__ import annotations

import sys

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.utilities import try_shutdown


def main() -> None:
    rclpy.init(args=sys.argv)
    left = rclpy.create_node("left")
    right = rclpy.create_node("right")
    executor = SingleThreadedExecutor()
    executor.add_node(left)
    executor.add_node(right)
    print("ready", flush=True)
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        try:  # rclpy's signal handler may be shutting down at this moment
            try_shutdown()
        except RuntimeError:
            pass


if __name__ == "__main__":
    main()
