"""The child processes of bench_nodes.py: the image receiver (latency,
losses) and the graph probe timing `catkinpy run`. They import rclpy; the
benchmark process never does. Run as `python nodes_roles.py ROLE ARG`.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.results import catkinpy_argv  # noqa: E402
from catkinpy.bundled.camera_frames import MOVING_CYCLE  # noqa: E402

TOPIC = "/camera/rgb/image_raw"
ROW = 640 * 3  # bytes of an image row, 640 px rgb8


def receiver(seconds: float) -> None:
    """Subscribe like the tutorial's node; after 2 s of warm-up print "window"
    (the parent samples CPU then) and record `seconds` of frames. Each frame
    of the moving pattern is told apart by its first row (frame k mod 120),
    so a frame lost between the processes shows as a skipped k."""
    import rclpy
    from rclpy.node import Node
    from rclpy.time import Time
    from rclpy.utilities import try_shutdown
    from sensor_msgs.msg import Image

    rclpy.init()
    node = Node("bench_receiver")
    latencies: list[float] = []
    stamps: list[float] = []
    first_rows: list[bytes] = []
    recording = [False]

    def receive(message: Image) -> None:
        now = node.get_clock().now()
        if recording[0]:
            stamp = Time.from_msg(message.header.stamp)
            latencies.append((now - stamp).nanoseconds / 1e6)
            stamps.append(stamp.nanoseconds / 1e9)
            first_rows.append(bytes(message.data[:ROW]))

    node.create_subscription(Image, TOPIC, receive, 10)
    warmup_end = time.monotonic() + 2.0
    while time.monotonic() < warmup_end:
        rclpy.spin_once(node, timeout_sec=0.05)
    recording[0] = True
    print("window", flush=True)
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    lost = frames_skipped(first_rows)
    print(json.dumps({"latency_ms": latencies, "stamps": stamps, "lost": lost}), flush=True)
    try_shutdown()


def frames_skipped(first_rows: Sequence[bytes]) -> int:
    """How many frames of the moving pattern are missing from a run of
    received ones, told by their first rows: frame k + 1 follows frame k,
    anything else means frames were lost on the way."""
    from catkinpy.bundled.camera_frames import CameraConfig, FrameSource

    source = FrameSource(CameraConfig())
    rows = [source.frame(k)[:ROW] for k in range(MOVING_CYCLE)]
    # Two frames of a cycle can share a first row: count from each candidate
    # start and keep the fewest losses.
    starts = [k for k in range(MOVING_CYCLE) if first_rows and rows[k] == first_rows[0]]
    return min((_skipped_from(start, rows, first_rows) for start in starts), default=0)


def _skipped_from(k: int, rows: Sequence[bytes], first_rows: Sequence[bytes]) -> int:
    lost = 0
    for row in first_rows[1:]:
        skip = next((d for d in range(1, MOVING_CYCLE + 1) if rows[(k + d) % MOVING_CYCLE] == row),
                    None)
        if skip is None:
            raise RuntimeError("a frame that is not the moving pattern's arrived")
        lost += skip - 1
        k = (k + skip) % MOVING_CYCLE
    return lost


def run_to_graph(repeat: int) -> None:
    """From a running graph probe: spawn `catkinpy run astra_launch camera`,
    time until /camera is in the graph, then SIGINT it and time its exit."""
    import rclpy
    from rclpy.node import Node
    from rclpy.utilities import try_shutdown

    rclpy.init()
    probe = Node("bench_probe")
    visible: list[float] = []
    exits: list[float] = []
    for _ in range(repeat):
        started = time.monotonic()
        proc = subprocess.Popen(
            [*catkinpy_argv(), "run", "astra_launch", "camera"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )
        deadline = started + 15
        while "camera" not in probe.get_node_names() and time.monotonic() < deadline:
            rclpy.spin_once(probe, timeout_sec=0.005)
        visible.append(time.monotonic() - started)
        stop = time.monotonic()
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=10)
        exits.append(time.monotonic() - stop)
        # Let the graph forget this camera before the next try.
        gone_by = time.monotonic() + 10
        while "camera" in probe.get_node_names() and time.monotonic() < gone_by:
            rclpy.spin_once(probe, timeout_sec=0.05)
    print(json.dumps({"visible": visible, "exit": exits}), flush=True)
    try_shutdown()


def main(argv: Sequence[str]) -> int:
    role, arg = argv
    if role == "receiver":
        receiver(float(arg))
    elif role == "run_to_graph":
        run_to_graph(int(arg))
    else:
        print(f"unknown role {role!r}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
