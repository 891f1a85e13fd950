"""Issue 13's table: what the learner waits for in Tasks 2-6, each row next
to its target, with the ROS 1 figure (Debian's ROS 1 measured on this
machine when the issue was written) quoted as the comparison.

The tutorial's workspace (as bench_launch builds it) runs
`catkinpy launch tutorial_pkg tutorial_2.launch`; a first `node list` has
started the graph daemon (warm, as after the learner's first command). Each
verb is run as a user runs it (a fresh `catkinpy` process), BENCH_REPEAT
times (default 20): median and max. Then the launch itself (command -> the
three nodes, their topics and saved_images seen by a probe already in the
graph), `catkinpy run astra_launch camera` -> visible, and the camera ->
node image latency as in tutorial_2.launch, with its budget
(benchmarks/image_pipeline.py).

Run: `.venv/bin/python -m benchmarks waits`.
"""

from __future__ import annotations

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

from benchmarks.bench_launch import BENCH_DOMAIN, _Probe, tutorial_workspace  # noqa: E402
from benchmarks.results import Result, catkinpy_argv, repeat_count, user_environment  # noqa: E402

# (row, argv, ROS 1's figure in seconds or None, the ROS 1 command measured)
VERBS: tuple[tuple[str, list[str], float | None, str], ...] = (
    ("topic echo -n 1 brightness", ["topic", "echo", "-n", "1", "/tutorial_pkg_node/brightness"],
     1.03, "rostopic echo -n 1"),
    ("service call saved_images", ["service", "call", "/tutorial_pkg_node/saved_images"],
     0.95, "rosservice call"),
    ("param get", ["param", "get", "/tutorial_pkg_node/print_brightness"], 0.07,
     "rosparam get"),
    ("param set", ["param", "set", "/tutorial_pkg_node/print_brightness", "true"], None, ""),
    ("param list", ["param", "list"], None, ""),
    ("param dump", ["param", "dump"], None, ""),
    ("topic pub -1", ["topic", "pub", "-1", "/bench_waits", "std_msgs/UInt8", "data: 1"], None,
     "rostopic pub -1 lingers 3 s"),
    ("node ping -c 1", ["node", "ping", "-c", "1", "/camera"], None, ""),
)  # fmt: skip
# A name one letter off the node's topic: echo warns with a hint, and waits.
MISSING = "/tutorial_pkg_node/brightnes"


def _timed(argv: Sequence[str], env: dict[str, str], cwd: Path) -> float:
    started = time.perf_counter()
    done = subprocess.run([*catkinpy_argv(), *argv], env=env, cwd=cwd, capture_output=True,
                          text=True, timeout=60)  # fmt: skip
    took = time.perf_counter() - started
    if done.returncode != 0:
        raise RuntimeError(f"catkinpy {' '.join(argv)} failed: {done.stderr}")
    return took


def _hint_delay(env: dict[str, str], cwd: Path) -> float:
    """Seconds from `topic echo MISSING` to its hint line (it keeps waiting)."""
    started = time.perf_counter()
    echo = subprocess.Popen([*catkinpy_argv(), "topic", "echo", MISSING], env=env, cwd=cwd,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)  # fmt: skip
    try:
        assert echo.stderr is not None
        for line in echo.stderr:
            if line.startswith("hint:"):
                took = time.perf_counter() - started
                if echo.poll() is not None:
                    raise RuntimeError("topic echo of a missing topic did not keep waiting")
                return took
        raise RuntimeError("topic echo of a missing topic gave no hint")
    finally:
        os.killpg(echo.pid, signal.SIGINT)
        echo.wait(timeout=20)


def _row(name: str, values: Sequence[float], median_limit: float | None,
         max_limit: float | None, ros1: str,
         ros1_seconds: float | None = None) -> list[Result]:  # fmt: skip
    median, worst = statistics.median(values), max(values)
    versus = f" (catkinpy {median / ros1_seconds:.2f}x)" if ros1_seconds else ""
    note = f"max {worst:.3f} s over {len(values)}; ROS 1: {ros1 or 'not measured'}{versus}"
    rows = [Result(f"{name} (median)", median, limit=median_limit, note=note)]
    if max_limit is not None:
        rows.append(Result(f"{name} (max)", worst, limit=max_limit,
                           note=f"median {median:.3f} s"))  # fmt: skip
    return rows


def _verbs(ws: Path, env: dict[str, str], repeat: int) -> list[Result]:
    launch = subprocess.Popen([*catkinpy_argv(), "launch", "tutorial_pkg", "tutorial_2.launch"],
                              cwd=ws, env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL)  # fmt: skip
    results: list[Result] = []
    try:
        deadline = time.monotonic() + 60
        while True:  # the learner's first command: it also starts the daemon
            listed = subprocess.run([*catkinpy_argv(), "service", "list"], env=env, cwd=ws,
                                    capture_output=True, text=True, timeout=60).stdout  # fmt: skip
            if "/tutorial_pkg_node/saved_images" in listed.split():
                break
            if time.monotonic() > deadline:
                raise RuntimeError("bench_waits: the tutorial's nodes did not come up")
        for name, argv, ros1, ros1_what in VERBS:
            _timed(argv, env, ws)  # untimed: the first call of a verb in the daemon
            times = [_timed(argv, env, ws) for _ in range(repeat)]
            quoted = f"{ros1_what} {ros1:.2f} s" if ros1 is not None else ros1_what
            strict = name.startswith(("topic echo", "service call"))
            results += _row(name, times, 0.3, 0.5 if strict else None, quoted, ros1)
        hints = [_hint_delay(env, ws) for _ in range(repeat)]
        results += _row("echo of a missing topic: hint", hints, 0.3, None,
                        "rostopic warns at once (10 s here before the daemon knew)")
    finally:
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(timeout=30)
        except subprocess.TimeoutExpired:
            launch.kill()
            launch.wait()
    return results


def _launches(ws: Path, env: dict[str, str], repeat: int) -> list[Result]:
    from benchmarks.bench_launch_phases import whole_launch
    from catkinpy.ros.nodes.environment import prepare_cli_environment

    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    prepare_cli_environment()
    probe = _Probe()
    try:
        runs = [whole_launch(probe, ws, env) for _ in range(repeat)]
    finally:
        probe.close()
    return _row("launch tutorial_2 -> seen by another process",
                [r["topics + service visible"] for r in runs], 1.5, None,
                "roslaunch 3.5 s (with roscore); catkinpy was 2.5 s")


def _camera(repeat: int) -> list[Result]:
    from benchmarks import image_pipeline
    from benchmarks.bench_nodes import measure_run_to_graph
    from benchmarks.bench_transport import IMAGE_WINDOW_S, IMAGE_WINDOWS

    visible = measure_run_to_graph(repeat)["visible"]
    results = _row("rosrun astra_launch camera -> visible", visible, 0.5, None,
                   "0.71 s (after roscore)")
    # The image rows: bench_transport's (benchmarks/image_pipeline.py), with its budget.
    results += image_pipeline.results(IMAGE_WINDOWS, IMAGE_WINDOW_S)
    return results


def run() -> list[Result]:
    from catkinpy.ros.daemon.address import daemon_address
    from catkinpy.ros.daemon.client import stop_daemon
    from catkinpy.ros.dds.participants import local_participants

    if local_participants(BENCH_DOMAIN):
        raise RuntimeError(f"ROS domain {BENCH_DOMAIN} is in use on this machine")
    repeat = repeat_count(20)
    with tempfile.TemporaryDirectory(prefix="bench_waits_") as tmp:
        home = Path(tmp)
        env = user_environment()
        env.update({"HOME": str(home), "ROS_HOME": str(home / ".ros"),
                    "ROS_DOMAIN_ID": str(BENCH_DOMAIN),
                    "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"})  # fmt: skip
        env.pop("ROS_PACKAGE_PATH", None)
        ws = tutorial_workspace(home, env)
        try:
            results = _verbs(ws, env, repeat)
            results += _launches(ws, env, repeat)
            results += _camera(repeat)
        finally:
            stop_daemon(daemon_address(env))  # also the one `catkinpy run` started
    return results


if __name__ == "__main__":
    from benchmarks.__main__ import report
    from benchmarks.results import baseline

    sys.exit(0 if report(run(), baseline()) else 1)
