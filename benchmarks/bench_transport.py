"""Discovery time and image latency across processes, with and without
catkinpy's Fast DDS profile (catkinpy/ros/dds/fastdds_profile.xml).

(a) discovery: a publisher process runs; a fresh process (what a node or
    `catkinpy node list` is) starts, and we time from its node's creation
    until it sees the publisher's node, and until its first message arrives.
    Repeated N times; median, p90, max and the count of slow (> 1 s) tries.
(b) images: camera -> node latency as in tutorial_2.launch (the bundled
    camera, image_saver and the tutorial's node), p50, p99 and frames lost
    next to the target and rospy's figures, with the budget of one frame
    (benchmarks/image_pipeline.py; docs/notes/image-latency.md).

Run: `.venv/bin/python benchmarks/bench_transport.py [--tries N]`
(or through `python -m benchmarks`, which calls `run()`);
`--images-only [--against main]` measures only (b), alternating with the
bundled nodes and profile of git ref main. The child processes are
benchmarks/transport_roles.py and benchmarks/image_roles.py.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks import image_pipeline  # noqa: E402
from benchmarks.results import (  # noqa: E402
    Result,
    baseline,
    catkinpy_argv,
    repeat_count,
    user_environment,
)
from catkinpy.ros.nodes.environment import PROFILE_VARS, node_environment  # noqa: E402

# Outside the tests' domains (1..100), still clear of ephemeral ports.
BENCH_DOMAIN = "101"
SLOW_S = 1.0
RANGES = ("LOCALHOST", "SUBNET")
ROLES = str(Path(__file__).resolve().parent / "transport_roles.py")
IMAGE_WINDOWS = 4  # alternating windows, each a fresh camera, image_saver and node
IMAGE_WINDOW_S = 10.0
# `--profile PATH`: measure another profile than the shipped one (tuning).
_profile_override: list[str] = []


# --- the parent: orchestration and figures -----------------------------------


def _env(with_profile: bool, discovery_range: str) -> dict[str, str]:
    base = {k: v for k, v in os.environ.items() if k not in PROFILE_VARS}
    base["ROS_DOMAIN_ID"] = BENCH_DOMAIN
    base["ROS_AUTOMATIC_DISCOVERY_RANGE"] = discovery_range
    env = node_environment(base)
    if with_profile and _profile_override:
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = _profile_override[0]
    if not with_profile:
        for var in PROFILE_VARS:
            env.pop(var, None)
    return env


def _start(role: Sequence[str], env: dict[str, str]) -> subprocess.Popen[str]:
    proc = subprocess.Popen(
        [sys.executable, ROLES, *role],
        env=env,
        stdout=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if line.strip() != "ready":
        proc.kill()
        raise RuntimeError(f"publisher did not start: {line!r}")
    return proc


def _stop(proc: subprocess.Popen[str]) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=5)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def _percentile(values: Sequence[float], q: float) -> float:
    ordered = sorted(values)
    index = min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))
    return ordered[index]


def _summary(values: Sequence[float]) -> dict[str, float]:
    return {
        "median": statistics.median(values),
        "p90": _percentile(values, 0.9),
        "p99": _percentile(values, 0.99),
        "max": max(values),
    }


def measure_discovery(with_profile: bool, discovery_range: str, tries: int) -> dict[str, Any]:
    env = _env(with_profile, discovery_range)
    pub = _start(["publisher", "small", "50"], env)
    node_times: list[float] = []
    msg_times: list[float] = []
    failures = 0
    try:
        for _ in range(tries):
            out = subprocess.run(
                [sys.executable, ROLES, "discover"],
                env=env, capture_output=True, text=True, timeout=30,
            )
            result = json.loads(out.stdout.strip().splitlines()[-1])
            if result["node"] is None or result["message"] is None:
                failures += 1
                continue
            node_times.append(result["node"])
            msg_times.append(result["message"])
    finally:
        _stop(pub)
    return {
        "node": _summary(node_times) if node_times else {},
        "message": _summary(msg_times) if msg_times else {},
        "slow": sum(1 for t in msg_times if t > SLOW_S),
        "failures": failures,
        "tries": tries,
    }


def _fmt(summary: dict[str, float], unit: float = 1.0, suffix: str = "s") -> str:
    if not summary:
        return "n/a"
    return " ".join(
        f"{key} {summary[key] * unit:.3f}{suffix}" for key in ("median", "p90", "p99", "max")
    )


def measure_all(tries: int) -> dict[str, Any]:
    """Both cases with and without the profile; prints a table of figures."""
    figures: dict[str, Any] = {}
    for discovery_range in RANGES:
        for with_profile in (False, True):
            label = f"discovery {discovery_range} {'profile' if with_profile else 'default'}"
            result = measure_discovery(with_profile, discovery_range, tries)
            figures[label] = result
            print(
                f"    {label:32} node: {_fmt(result['node'])}\n    {'':32} first msg: "
                f"{_fmt(result['message'])}  slow(>{SLOW_S:.0f}s) {result['slow']}/{tries}"
                f" failed {result['failures']}",
                flush=True,
            )
    return figures


def measure_run_start(repeat: int) -> tuple[float, float]:
    """Median seconds from spawning to a node's first line: `catkinpy run PKG
    EXE`, and `python node.py` for comparison."""
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-run-") as tmp:
        pkg = Path(tmp) / "ws" / "src" / "bench_pkg"
        (pkg / "src").mkdir(parents=True)
        (pkg / "package.xml").write_text(
            '<?xml version="1.0"?>\n<package format="2">\n  <name>bench_pkg</name>\n'
            "  <version>0.0.0</version>\n  <description>bench</description>\n"
            '  <maintainer email="learner@example.com">learner</maintainer>\n'
            "  <license>BSD</license>\n</package>\n"
        )
        (pkg / "CMakeLists.txt").write_text(
            "project(bench_pkg)\nadd_executable(first_line src/first_line.py)\n"
        )
        node = pkg / "src" / "first_line.py"
        node.write_text("import time\nprint(time.time(), flush=True)\n")
        env = node_environment(dict(os.environ))

        def first_line(argv: Sequence[str], run_env: dict[str, str] | None) -> float:
            started = time.time()
            out = subprocess.run(
                list(argv), cwd=pkg, env=run_env, capture_output=True, text=True, check=True
            )
            return float(out.stdout.split()[0]) - started

        # As from a user's shell: catkinpy pays the wheels' re-exec, the node does not.
        user = user_environment()
        runs = [first_line([*catkinpy_argv(), "run", "bench_pkg", "first_line"], user)
                for _ in range(repeat)]
        plain = [first_line([sys.executable, str(node)], env) for _ in range(repeat)]
        return statistics.median(runs), statistics.median(plain)


def run(tries: int | None = None, windows: int = IMAGE_WINDOWS) -> list[Result]:
    """Measure and return the figures with their targets (python -m benchmarks)."""
    tries = tries or repeat_count(20)
    figures = measure_all(tries)
    results: list[Result] = []
    for discovery_range in RANGES:
        default = figures[f"discovery {discovery_range} default"]
        tuned = figures[f"discovery {discovery_range} profile"]
        if not tuned["message"]:
            continue
        results.append(
            Result(
                f"discovery {discovery_range.lower()}, p90",
                tuned["message"]["p90"],
                limit=1.0,
                note=f"median {tuned['message']['median']:.3f} max {tuned['message']['max']:.3f}"
                f" slow {tuned['slow']}/{tries}; without profile: p90 "
                f"{default['message'].get('p90', 0):.3f} max {default['message'].get('max', 0):.3f}"
                f" slow {default['slow']}/{tries}",
            )
        )
    if windows:
        results += image_pipeline.results(windows, IMAGE_WINDOW_S)
    with_catkinpy, plain = measure_run_start(repeat_count(10))
    results.append(
        Result(
            "catkinpy run -> node's first line (median)",
            with_catkinpy,
            ratio_limit=6.0,
            note=f"python node.py: {plain * 1000:.0f} ms",
        )
    )
    return results


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--tries", type=int, default=None)
    parser.add_argument("--windows", type=int, default=IMAGE_WINDOWS,
                        help="image windows of %(default)s s each (0: none)")
    parser.add_argument("--images-only", action="store_true")
    parser.add_argument("--against", help="with --images-only: alternate with this git ref")
    parser.add_argument("--profile", help="a Fast DDS profile to compare instead of catkinpy's")
    parser.add_argument("--discovery-only", action="store_true")
    options = parser.parse_args(argv)
    if options.profile:
        _profile_override.append(str(Path(options.profile).resolve()))
    from benchmarks.__main__ import report

    if options.images_only and options.against:
        image_pipeline.compare(options.against, options.windows, IMAGE_WINDOW_S)
        return 0
    if options.images_only:
        return 0 if report(image_pipeline.results(options.windows, IMAGE_WINDOW_S),
                           baseline()) else 1  # fmt: skip
    results = run(options.tries, 0 if options.discovery_only else options.windows)
    return 0 if report(results, baseline()) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
