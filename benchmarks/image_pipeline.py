"""Camera -> node image latency as in tutorial_2.launch, with its budget.

The bundled camera (640x480 rgb8, 30 Hz, pattern moving), the bundled
image_saver (save_all_image false, as the launch sets it; it saves one frame
every 100, on the tutorial node's request) and the tutorial's own node
(benchmarks/image_roles.py: the learner's last template, unchanged, its image
callback wrapped to note times) run as separate processes, with catkinpy's
node environment and Fast DDS profile. For each frame:

    header stamp -> Fast DDS source timestamp     publish: the camera's
        rclpy conversion to the C message, CDR serialisation, DataWriter
    source -> reception timestamp                 transfer: shared memory,
        the subscriber's Fast DDS listener thread, reassembly
    reception -> callback entry                   the executor waking up,
        take, conversion to Python
    callback entry -> exit                        the tutorial's callback

latency = callback entry - header stamp. Frames lost are told by the moving
pattern's first row (benchmarks/nodes_roles.py).

Run: `.venv/bin/python benchmarks/bench_transport.py --images-only
[--against main]` (or `python -m benchmarks transport`, which calls results()).

A/B: `trees` are copies of the catkinpy package (camera, image_saver,
node_support, the profile): main's, extracted by `git archive`, against this
checkout's. They are measured alternately in the same run, window after
window, so that the load of a shared machine falls on both.
"""

from __future__ import annotations

import json
import os
import signal
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.results import Result  # noqa: E402

ROLE = str(Path(__file__).resolve().parent / "image_roles.py")
BENCH_DOMAIN = "101"  # as the other benchmarks: below the ephemeral port range
WARMUP_S = 2.0
STAGES = ("publish", "transfer", "wake-up + take", "callback")
# Issue 13's anchor: rospy over TCPROS on this machine, same frames.
ROSPY_P50_MS, ROSPY_P99_MS = 3.0, 7.7
TARGET_P50_MS, TARGET_P99_MS = 3.0, 6.0


@dataclass
class Window:
    """One measuring window's frames: latency and stages, in ms."""

    latency: list[float] = field(default_factory=list)
    stages: dict[str, list[float]] = field(default_factory=lambda: {s: [] for s in STAGES})
    lost: int = 0
    cpu: dict[str, float] = field(default_factory=dict)  # s of CPU per s, by process


def percentile(values: Sequence[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))]


def extract_tree(ref: str, into: Path) -> Path:
    """The catkinpy package at git `ref`, extracted under `into`."""
    archive = subprocess.run(["git", "-C", str(REPO), "archive", "--format=tar", ref, "catkinpy"],
                             capture_output=True, check=True).stdout  # fmt: skip
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(into, filter="data")
    return into


def _environment(tree: Path) -> dict[str, str]:
    from catkinpy.ros.nodes.environment import PROFILE_VARS, node_environment

    base = {k: v for k, v in os.environ.items() if k not in PROFILE_VARS}
    base.update({"ROS_DOMAIN_ID": BENCH_DOMAIN, "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
                 "PYTHONPATH": str(tree)})  # fmt: skip
    env = node_environment(base)
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(tree / "catkinpy/ros/dds/fastdds_profile.xml")
    return env


def _cpu_seconds(pid: int) -> float:
    """utime + stime of `pid` (fields 14 and 15 of /proc/PID/stat)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def measure_window(tree: Path, node_file: Path, seconds: float) -> Window:
    """The three processes of `tree` for WARMUP_S + `seconds`; the frames of
    the last `seconds`."""
    env = _environment(tree)
    bundled = tree / "catkinpy" / "bundled"
    quiet = subprocess.DEVNULL
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-images-") as saves:
        camera = subprocess.Popen([sys.executable, str(bundled / "astra_launch/nodes/camera.py")],
                                  env=env, stdout=quiet, stderr=quiet)  # fmt: skip
        saver = subprocess.Popen(
            [sys.executable, str(bundled / "image_view/nodes/image_saver.py"), "--ros-args",
             "-r", "image:=/camera/rgb/image_raw", "-p", "save_all_image:=false"],
            env=env, cwd=saves, stdout=quiet, stderr=quiet)  # fmt: skip
        try:
            started = time.monotonic(), _cpu_seconds(camera.pid), _cpu_seconds(saver.pid)
            done = subprocess.run([sys.executable, ROLE, str(node_file), str(WARMUP_S),
                                   str(seconds)], env=env, capture_output=True, text=True,
                                  timeout=seconds + 60)  # fmt: skip
            # Over the warm-up too (start-up excluded): the node's whole life.
            elapsed = time.monotonic() - started[0]
            cpu = {"camera": (_cpu_seconds(camera.pid) - started[1]) / elapsed,
                   "image_saver": (_cpu_seconds(saver.pid) - started[2]) / elapsed}  # fmt: skip
        finally:
            _stop(saver)
            _stop(camera)
    if done.returncode != 0 or not done.stdout.strip():
        raise RuntimeError(f"the tutorial node's role failed: {done.stderr[-2000:]}")
    data = json.loads(done.stdout.strip().splitlines()[-1])
    window = Window(lost=int(data["lost"]), cpu=cpu)
    for stamp, source, received, entry, leave in data["frames"]:
        window.latency.append((entry - stamp) / 1e6)
        times = (stamp, source, received, entry, leave)
        for index, stage in enumerate(STAGES):
            window.stages[stage].append((times[index + 1] - times[index]) / 1e6)
    if len(window.latency) < 2:  # fewer than 30 a second is load, and stays in the figures
        raise RuntimeError(f"only {len(window.latency)} frames arrived in {seconds:g} s")
    return window


def _best_ms(action: object, tries: int = 60) -> float:
    assert callable(action)
    times = []
    for _ in range(tries):
        started = time.perf_counter()
        action()
        times.append(time.perf_counter() - started)
    return min(times) * 1000


def in_process_budget() -> dict[str, float]:
    """The CPU parts of one 640x480 rgb8 frame's trip, best of 60 (ms): the
    camera's frame into the message (before its stamp), the publish side's
    conversion to the C message and CDR serialisation (what rclpy's publish
    does before Fast DDS), and the receive side's deserialisation and
    conversion to Python. Run in a process with a node's environment."""
    import numpy
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import Image

    data = numpy.random.default_rng(1).integers(0, 256, 640 * 480 * 3, numpy.uint8).tobytes()
    message = Image(height=480, width=640, encoding="rgb8", step=640 * 3)
    prepare = _best_ms(lambda: setattr(message, "data", data))
    serialise = _best_ms(lambda: serialize_message(message))
    raw = serialize_message(message)
    receive = _best_ms(lambda: deserialize_message(raw, Image))
    return {"frame into message": prepare, "to C + serialise": serialise,
            "deserialise + to Python": receive}  # fmt: skip


def in_process_budget_as_a_node() -> dict[str, float]:
    """in_process_budget() in a process with a node's environment (its
    allocator settings: catkinpy/ros/nodes/environment.py)."""
    from catkinpy.ros.nodes.environment import node_environment

    code = ("import json, sys; sys.path.insert(0, sys.argv[1]); "
            "from benchmarks.image_pipeline import in_process_budget; "
            "print(json.dumps(in_process_budget()))")  # fmt: skip
    done = subprocess.run([sys.executable, "-c", code, str(REPO)], env=node_environment(),
                          capture_output=True, text=True, check=True, timeout=120)  # fmt: skip
    budget: dict[str, float] = json.loads(done.stdout.strip().splitlines()[-1])
    return budget


def node_file(into: Path) -> Path:
    """The tutorial's node, last stage, as `catkinpy create_pkg` writes it."""
    from catkinpy.stages import node_template
    from catkinpy.templating import render

    path = into / "tutorial_pkg_node.py"
    path.write_text(render(node_template("service_server"), node_name="example_node",
                           package="bench"))  # fmt: skip
    return path


def pooled(windows: Sequence[Window]) -> Window:
    total = Window()
    for window in windows:
        total.latency += window.latency
        for stage in STAGES:
            total.stages[stage] += window.stages[stage]
        total.lost += window.lost
    return total


def describe(name: str, windows: Sequence[Window]) -> str:
    """One line: p50/p99/lost pooled, the range of the windows' p50 and p99."""
    total = pooled(windows)
    p50s = [statistics.median(w.latency) for w in windows]
    p99s = [percentile(w.latency, 0.99) for w in windows]
    cpu = " ".join(f"{proc} {statistics.median(w.cpu[proc] for w in windows) * 100:.1f}%"
                   for proc in windows[0].cpu)  # fmt: skip
    return (f"{name:10} p50 {statistics.median(total.latency):.2f} ms "
            f"p99 {percentile(total.latency, 0.99):.2f} ms lost {total.lost} "
            f"({len(total.latency)} frames, {len(windows)} windows: p50 "
            f"{min(p50s):.2f}-{max(p50s):.2f}, p99 {min(p99s):.2f}-{max(p99s):.2f}); "
            f"CPU of a core: {cpu}")  # fmt: skip


def budget_line(windows: Sequence[Window]) -> str:
    total = pooled(windows)
    return ", ".join(f"{stage} {statistics.median(total.stages[stage]):.2f}" for stage in STAGES)


def measure(trees: dict[str, Path], rounds: int, seconds: float) -> dict[str, list[Window]]:
    """`rounds` windows of each tree, alternating; prints each window."""
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-node-") as tmp:
        node = node_file(Path(tmp))
        windows: dict[str, list[Window]] = {name: [] for name in trees}
        for index in range(rounds):
            order = list(trees) if index % 2 == 0 else list(reversed(trees))
            for name in order:
                window = measure_window(trees[name], node, seconds)
                windows[name].append(window)
                print(f"      {describe(name, [window])}", flush=True)
    return windows



def results(rounds: int, seconds: float) -> list[Result]:
    """This checkout's camera -> node latency and its budget, as Results."""
    measured = measure({"checkout": REPO}, rounds, seconds)["checkout"]
    total = pooled(measured)
    cpu = in_process_budget_as_a_node()
    stage = {name: statistics.median(total.stages[name]) / 1000 for name in STAGES}
    p50s = [statistics.median(w.latency) for w in measured]
    p99s = [percentile(w.latency, 0.99) for w in measured]
    spread = (f"{len(total.latency)} frames in {len(measured)} windows of {seconds:g} s, p50 "
              f"{min(p50s):.2f}-{max(p50s):.2f} ms, p99 {min(p99s):.2f}-{max(p99s):.2f} ms")
    return [
        Result("frame budget: into the message", cpu["frame into message"] / 1000,
               note="in-process, before the stamp (not in the latency)"),
        Result("frame budget: publish", stage["publish"],
               note=f"stamp -> Fast DDS source timestamp; in-process to C + serialise "
               f"{cpu['to C + serialise']:.2f} ms"),
        Result("frame budget: transfer", stage["transfer"],
               note="source -> reception timestamp: shared memory, listener thread"),
        Result("frame budget: wake-up + take", stage["wake-up + take"],
               note=f"reception -> callback; in-process deserialise + to Python "
               f"{cpu['deserialise + to Python']:.2f} ms"),
        Result("frame budget: the node's callback", stage["callback"],
               note="the tutorial's own work (after the latency)"),
        Result("camera -> node latency p50", statistics.median(total.latency) / 1000,
               limit=TARGET_P50_MS / 1000, note=f"rospy TCPROS p50 {ROSPY_P50_MS} ms; {spread}"),
        Result("camera -> node latency p99", percentile(total.latency, 0.99) / 1000,
               limit=TARGET_P99_MS / 1000, note=f"rospy TCPROS p99 {ROSPY_P99_MS} ms"),
        Result("camera -> node frames lost (a count)", float(total.lost), limit=0.0,
               note="tutorial node and image_saver subscribed, as tutorial_2.launch"),
        Result("image_saver CPU s per s (not saving)", statistics.median(
            w.cpu["image_saver"] for w in measured),
               note=f"camera {statistics.median(w.cpu['camera'] for w in measured):.3f}"),
    ]  # fmt: skip


def compare(against: str, rounds: int, seconds: float) -> None:
    """This checkout against git `against`, alternately; ratios per round."""
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-tree-") as tmp:
        trees = {against: extract_tree(against, Path(tmp)), "checkout": REPO}
        windows = measure(trees, rounds, seconds)
    for name, measured in windows.items():
        print(f"    {describe(name, measured)}\n    {'':10} budget (p50 of each stage, ms): "
              f"{budget_line(measured)}")  # fmt: skip
    for q, label in ((0.5, "p50"), (0.99, "p99")):
        ratios = [percentile(new.latency, q) / percentile(old.latency, q)
                  for old, new in zip(windows[against], windows["checkout"], strict=True)]
        print(f"    checkout / {against} {label} per round: "
              + " ".join(f"{r:.2f}" for r in ratios)
              + f" (median {statistics.median(ratios):.2f})")
