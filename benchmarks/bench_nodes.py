"""The tutorial's node and the bundled camera under load.

(a) brightness of one 640x480 rgb8 frame: the templates' numpy mean next to
    the tutorial's loop written in plain Python (target < 1 ms).
(b) camera -> node across processes at 30 Hz for BENCH_NODES_SECONDS (10 s by
    default; 30 for the full figure): latency (receive time - header stamp;
    median < 5 ms, p99 < 20 ms), frames lost (each frame of the moving pattern
    is told apart by its first row; gaps in the stamps are the camera's own
    lateness), and the CPU
    of the camera (< 10% of one core) and of the final stage's node (from
    /proc/PID/stat utime + stime over the window).
(c) `catkinpy run astra_launch camera` -> /camera visible in the graph
    (median < 0.5 s; rosrun took 0.71 s after roscore on this machine), and
    SIGINT -> exit (max < 0.5 s); BENCH_REPEAT tries (default 20).

Run: `.venv/bin/python -m benchmarks nodes` (or this file). This process
starts no ROS node: the graph-side measurements run in the child processes of
benchmarks/nodes_roles.py; (a) needs only numpy and the Image message class.
"""

from __future__ import annotations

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

from benchmarks.results import Result, baseline, repeat_count  # noqa: E402
from catkinpy.ros.nodes.environment import node_environment  # noqa: E402

BENCH_DOMAIN = "101"  # outside the tests' 1..100, below the ephemeral port range
ROLES = str(Path(__file__).resolve().parent / "nodes_roles.py")
CAMERA = REPO / "catkinpy" / "bundled" / "astra_launch" / "nodes" / "camera.py"
RATE = 30.0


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
    from catkinpy.stages import node_template
    from catkinpy.templating import render

    env = node_environment({**os.environ, "ROS_DOMAIN_ID": BENCH_DOMAIN,
                            "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"})
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-nodes-") as tmp:
        node_file = Path(tmp) / "tutorial_pkg_node.py"
        node_file.write_text(
            # The last stage of "Creating nodes": step 9's also needs tutorial_msgs built.
            render(node_template("service_server"), node_name="example_node", package="bench")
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
            [sys.executable, ROLES, "receiver", str(seconds)],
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
    # Periods the camera skipped (it was late): not losses, but fewer frames.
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


def measure_run_to_graph(repeat: int) -> dict[str, list[float]]:
    env = node_environment({**os.environ, "ROS_DOMAIN_ID": BENCH_DOMAIN,
                            "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"})
    from catkinpy.ros.daemon.address import daemon_address
    from catkinpy.ros.daemon.client import stop_daemon

    try:
        out = subprocess.run(
            [sys.executable, ROLES, "run_to_graph", str(repeat)],
            env=env, capture_output=True, text=True, timeout=60 + 30 * repeat, check=True,
        )
    finally:  # `catkinpy run` started the domain's daemon: it would hold the domain
        stop_daemon(daemon_address(env))
    figures: dict[str, list[float]] = json.loads(out.stdout.strip().splitlines()[-1])
    return figures


# --- figures ----------------------------------------------------------------------


def run() -> list[Result]:
    from catkinpy.stages import STAGES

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
        note=f"a count, not ms; the camera skipped {alone['late'] + pipe['late']:.0f}"
        " periods (load)",
    ))
    results.append(Result(
        "camera CPU s per s (30 Hz)", pipe["camera_cpu"], limit=0.10,
        note=f"{pipe['camera_cpu'] * 100:.1f}% of one core, 2 subscribers",
    ))
    results.append(Result(
        "tutorial node CPU s per s", pipe["node_cpu"],
        note=f"{pipe['node_cpu'] * 100:.1f}% of one core ({STAGES[-1]} stage)",
    ))
    run_figures = measure_run_to_graph(repeat_count(20))
    visible, exits = run_figures["visible"], run_figures["exit"]
    results.append(Result(
        "catkinpy run camera -> in graph (median)", statistics.median(visible), limit=0.5,
        note=f"max {max(visible):.2f} s of {len(visible)}; ROS 1: rosrun 0.71 s (after roscore)",
    ))
    results.append(Result(
        "SIGINT -> camera exited (max)", max(exits), limit=0.5,
        note=f"median {statistics.median(exits):.2f} s of {len(exits)}",
    ))
    return results


def main(argv: Sequence[str]) -> int:
    from benchmarks.__main__ import report

    return 0 if report(run(), baseline()) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
