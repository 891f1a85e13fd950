"""The tutorial's node and the bundled camera under load.

(a) brightness of one 640x480 rgb8 frame: the templates' numpy mean next to
    the tutorial's loop written in plain Python (target < 1 ms).
(b) camera -> node across processes at 30 Hz for BENCH_NODES_SECONDS (10 s by
    default; 30 for the full figure): latency (receive time - header stamp;
    median < 5 ms, p99 < 20 ms), frames lost (gaps in the stamps), and the CPU
    of the camera (< 10% of one core) and of the final stage's node (from
    /proc/PID/stat utime + stime over the window).
(c) `catkinpy run astra_launch camera` -> /camera visible in the graph
    (< 1 s), and SIGINT -> exit (< 1 s).

Run: `.venv/bin/python -m benchmarks nodes` (or this file). The parent never
starts no node: the graph-side measurements run in child processes of
this file (`--role ...`); (a) needs only numpy and the Image message class.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.results import Result, baseline, catkinpy_argv, repeat_count  # noqa: E402
from catkinpy.bundled.camera_frames import MOVING_CYCLE  # noqa: E402
from catkinpy.ros.process import node_environment  # noqa: E402

BENCH_DOMAIN = "102"  # outside the tests' domains (1..100) and bench_transport's 101
SELF = str(Path(__file__).resolve())
CAMERA = REPO / "catkinpy" / "bundled" / "astra_launch" / "nodes" / "camera.py"
TOPIC = "/camera/rgb/image_raw"
RATE = 30.0
ROW = 640 * 3  # bytes of an image row, 640 px rgb8


def window_seconds() -> float:
    return float(os.environ.get("BENCH_NODES_SECONDS", "10"))


# --- (a) brightness, in this process (numpy and a message class, no graph) ----


def measure_brightness(repeat: int) -> tuple[float, float]:
    """Median seconds per frame: (numpy mean as in the templates, Python loop)."""
    import numpy
    from sensor_msgs.msg import Image

    message = Image()
    pixels = numpy.random.default_rng(1).integers(0, 256, 640 * 480 * 3, numpy.uint8)
    message.data = pixels.tobytes()

    def with_numpy() -> int:
        data = numpy.frombuffer(message.data, dtype=numpy.uint8)
        return int(data.mean()) if data.size else 0

    def tutorial_loop() -> int:
        total = 0
        for value in message.data:
            total += value
        return total // len(message.data)

    assert with_numpy() == tutorial_loop()
    fast = _median_time(with_numpy, repeat * 10)
    slow = _median_time(tutorial_loop, max(3, repeat // 3))
    return fast, slow


def _median_time(action: object, repeat: int) -> float:
    assert callable(action)
    times = []
    for _ in range(repeat + 1):
        started = time.perf_counter()
        action()
        times.append(time.perf_counter() - started)
    return statistics.median(times[1:])


# --- (b) camera -> node ---------------------------------------------------------


def _role_receiver(seconds: float) -> None:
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


def _cpu_seconds(pid: int) -> float:
    """utime + stime of `pid` (fields 14 and 15 of /proc/PID/stat)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _stop(proc: subprocess.Popen[str]) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _percentile(values: Sequence[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))]


def measure_pipeline(seconds: float, with_node: bool = True) -> dict[str, float]:
    """The camera, the receiver and (`with_node`) the tutorial's final node,
    also subscribed, whose CPU is measured."""
    from catkinpy.stages import STAGES, node_template
    from catkinpy.templating import render

    env = node_environment({**os.environ, "ROS_DOMAIN_ID": BENCH_DOMAIN,
                            "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"})
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-nodes-") as tmp:
        node_file = Path(tmp) / "tutorial_pkg_node.py"
        node_file.write_text(
            render(node_template(STAGES[-1]), node_name="example_node", package="bench")
        )
        quiet = subprocess.DEVNULL
        camera = subprocess.Popen(
            [sys.executable, str(CAMERA), "--ros-args", "-p", f"rate:={RATE}",
             "-p", "pattern:=moving"],
            env=env, stdout=quiet, stderr=quiet, text=True,
        )
        tutorial = [sys.executable, str(node_file)] if with_node else [sys.executable, "-c", ""]
        node = subprocess.Popen(tutorial, env=env, stdout=quiet, stderr=quiet, text=True)
        receiver = subprocess.Popen(
            [sys.executable, SELF, "--role", "receiver", str(seconds)],
            env=env, stdout=subprocess.PIPE, text=True,
        )
        try:
            assert receiver.stdout is not None
            if receiver.stdout.readline().strip() != "window":
                raise RuntimeError("the receiver did not start")
            started = time.monotonic()
            cpu_start = _cpu_seconds(camera.pid), _cpu_seconds(node.pid) if with_node else 0.0
            out, _ = receiver.communicate(timeout=seconds + 30)
            elapsed = time.monotonic() - started
            cpu_end = _cpu_seconds(camera.pid), _cpu_seconds(node.pid) if with_node else 0.0
        finally:
            for proc in (receiver, node, camera):
                _stop(proc)
    data = json.loads(out.strip().splitlines()[-1])
    latencies, stamps = data["latency_ms"], data["stamps"]
    if len(latencies) < 2:
        raise RuntimeError(f"only {len(latencies)} frames arrived in {seconds:g} s")
    lost = data["lost"]
    # Periods the camera's timer skipped (it was late): not losses, but fewer frames.
    period = 1.0 / RATE
    gaps = (b - a for a, b in zip(stamps, stamps[1:], strict=False))
    late = sum(max(0, round(gap / period) - 1) for gap in gaps)
    return {
        "frames": len(latencies),
        "lost": lost,
        "late": late,
        "median_ms": statistics.median(latencies),
        "p99_ms": _percentile(latencies, 0.99),
        "max_ms": max(latencies),
        "camera_cpu": (cpu_end[0] - cpu_start[0]) / elapsed,
        "node_cpu": (cpu_end[1] - cpu_start[1]) / elapsed,
        "seconds": elapsed,
    }


# --- (c) catkinpy run -> visible, SIGINT -> gone ------------------------------------


def _role_run_to_graph(repeat: int) -> None:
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


def measure_run_to_graph(repeat: int) -> dict[str, list[float]]:
    env = node_environment({**os.environ, "ROS_DOMAIN_ID": BENCH_DOMAIN,
                            "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"})
    out = subprocess.run(
        [sys.executable, SELF, "--role", "run_to_graph", str(repeat)],
        env=env, capture_output=True, text=True, timeout=60 + 30 * repeat, check=True,
    )
    figures: dict[str, list[float]] = json.loads(out.stdout.strip().splitlines()[-1])
    return figures


# --- figures ----------------------------------------------------------------------


def run() -> list[Result]:
    results: list[Result] = []
    fast, slow = measure_brightness(repeat_count(30))
    results.append(Result(
        "brightness of a 640x480 frame (numpy)", fast, limit=0.001,
        note=f"tutorial's loop in Python {slow * 1000:.1f} ms, {slow / fast:.0f}x slower",
    ))
    seconds = window_seconds()
    alone = measure_pipeline(seconds, with_node=False)
    pipe = measure_pipeline(seconds)
    window = f"{alone['frames']:.0f} frames in {alone['seconds']:.0f} s"
    results.append(Result(
        "camera -> node latency, median", alone["median_ms"] / 1000, limit=0.005,
        note=f"{window}, max {alone['max_ms']:.1f} ms; with the tutorial's node also "
        f"subscribed: {pipe['median_ms']:.1f} ms",
    ))
    results.append(Result(
        "camera -> node latency, p99", alone["p99_ms"] / 1000, limit=0.020,
        note=f"with the tutorial's node also subscribed: {pipe['p99_ms']:.1f} ms",
    ))
    results.append(Result(
        "frames lost (a count)", float(alone["lost"] + pipe["lost"]), limit=0.0,
        note=f"a count, not ms; the camera's timer skipped {alone['late'] + pipe['late']:.0f}"
        " periods (load)",
    ))
    results.append(Result(
        "camera CPU s per s (30 Hz)", pipe["camera_cpu"], limit=0.10,
        note=f"{pipe['camera_cpu'] * 100:.1f}% of one core, 2 subscribers",
    ))
    results.append(Result(
        "tutorial node CPU s per s", pipe["node_cpu"],
        note=f"{pipe['node_cpu'] * 100:.1f}% of one core (service_server stage)",
    ))
    run_figures = measure_run_to_graph(repeat_count(5))
    results.append(Result(
        "catkinpy run camera -> in graph", statistics.median(run_figures["visible"]), limit=1.0,
        note=f"max {max(run_figures['visible']):.2f} s of {len(run_figures['visible'])}",
    ))
    results.append(Result(
        "SIGINT -> camera exited", max(run_figures["exit"]), limit=1.0, note="the slowest try",
    ))
    return results


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--role", nargs="+")
    options = parser.parse_args(argv)
    if options.role:
        role, *rest = options.role
        if role == "receiver":
            _role_receiver(float(rest[0]))
        elif role == "run_to_graph":
            _role_run_to_graph(int(rest[0]))
        return 0
    from benchmarks.__main__ import report

    return 0 if report(run(), baseline()) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
