"""Where the start-up of `catkinpy launch tutorial_pkg tutorial_2.launch`
goes, phase by phase, until another process (a probe already in the graph)
sees the three nodes, their topics and the saved_images service.

(a) the CLI alone: `catkinpy launch --nodes` (interpreter, CLI, parsing of
    the four launch files; nothing started);
(b) in the real launch: command -> each node's "started with pid" line
    (CLI, parse, log folder, watchdog, spawn);
(c) one bare rclpy node alone, from its own clock: interpreter start,
    `import rclpy`, `rclpy.init`, node (participant) creation, and until the
    probe sees it (discovery); then three of them at once (2 cores shared);
(d) each of the launch's nodes alone (its command line from `launch --args`)
    exec -> visible;
(e) the whole launch: command -> the three nodes visible, and -> the topics
    and the service visible; with the graph daemon already running (the
    learner's usual case) and with none (the first launch of a session,
    which starts one in the background).

Medians and max over BENCH_REPEAT tries (default 10). No targets here: the
target is bench_waits' row; this module says where the time goes.
Run: `.venv/bin/python -m benchmarks launch_phases`.
"""

from __future__ import annotations

import os
import re
import shlex
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.bench_launch import BENCH_DOMAIN, NODES, _Probe, tutorial_workspace  # noqa: E402
from benchmarks.results import catkinpy_argv, repeat_count, user_environment  # noqa: E402

_BARE_NODE = (
    "import time; t0 = time.time()\n"
    "import rclpy; t1 = time.time()\n"
    "rclpy.init(); t2 = time.time()\n"
    "import sys; node = rclpy.create_node(sys.argv[1]); t3 = time.time()\n"
    "print(t0, t1, t2, t3, flush=True); sys.stdin.read()\n"
)


def _until(condition: Callable[[], bool], timeout: float = 30.0) -> float:
    """time.time() when `condition()` first holds (RuntimeError after `timeout`)."""
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise RuntimeError("bench_launch_phases: timed out")
    return time.time()


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _gone(probe: _Probe, names: Sequence[str]) -> None:
    try:
        _until(lambda: not (set(names) & probe.names()), 10)
    except RuntimeError:
        pass  # a node that left without saying so stays until its lease ends


def _visible(probe: _Probe, name: str) -> float:
    return _until(lambda: name in probe.names())


def bare_nodes(probe: _Probe, env: dict[str, str], count: int) -> list[dict[str, float]]:
    """Phases of `count` bare rclpy nodes started at once (seconds)."""
    names = [f"bench_phase_{i}" for i in range(count)]
    started, procs = [], []
    for name in names:
        started.append(time.time())
        procs.append(subprocess.Popen([sys.executable, "-c", _BARE_NODE, name], env=env,
                                      stdin=subprocess.PIPE, stdout=subprocess.PIPE))  # fmt: skip
    try:
        seen = [_visible(probe, "/" + name) for name in names]
        phases = []
        for proc, begun, visible in zip(procs, started, seen, strict=True):
            assert proc.stdout is not None
            t0, t1, t2, t3 = (float(v) for v in proc.stdout.readline().split())
            phases.append({"interpreter": t0 - begun, "import rclpy": t1 - t0,
                           "rclpy.init": t2 - t1, "create node": t3 - t2,
                           "discovered": max(0.0, visible - t3)})  # fmt: skip
        return phases
    finally:
        for proc in procs:
            proc.kill()
            proc.wait()
        _gone(probe, ["/" + n for n in names])


def node_alone(probe: _Probe, argv: list[str], name: str, env: dict[str, str]) -> float:
    begun = time.time()
    proc = subprocess.Popen(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        return _until(lambda: name in probe.names()) - begun
    finally:
        _stop(proc)
        _gone(probe, [name])


def whole_launch(probe: _Probe, ws: Path, env: dict[str, str]) -> dict[str, float]:
    _gone(probe, NODES)
    lines: list[tuple[float, str]] = []
    begun = time.time()
    proc = subprocess.Popen([*catkinpy_argv(), "launch", "tutorial_pkg", "tutorial_2.launch"],
                            cwd=ws, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL)  # fmt: skip

    def read() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append((time.time(), line.decode(errors="replace")))

    threading.Thread(target=read, daemon=True).start()
    try:
        nodes = _until(lambda: set(NODES) <= probe.names())

        everything = _until(probe.endpoints)
    finally:
        _stop(proc)
    spawned = [t for t, line in lines if re.search(r"started with pid \[\d+\]", line)]
    return {"first node spawned": spawned[0] - begun, "last node spawned": spawned[-1] - begun,
            "3 nodes visible": nodes - begun, "topics + service visible": everything - begun}


def _row(name: str, values: Sequence[float]) -> None:
    print(f"  {name:44} median {statistics.median(values) * 1000:7.1f} ms"
          f"  max {max(values) * 1000:7.1f} ms  ({len(values)} tries)", flush=True)


def _table(title: str, runs: Sequence[dict[str, float]]) -> None:
    print(f" {title}", flush=True)
    for key in runs[0]:
        _row(key, [run[key] for run in runs])


def run() -> None:
    from catkinpy.ros.daemon.address import daemon_address
    from catkinpy.ros.daemon.client import stop_daemon
    from catkinpy.ros.nodes.environment import node_environment, prepare_cli_environment

    repeat = repeat_count(10)
    with tempfile.TemporaryDirectory(prefix="bench_phases_") as tmp:
        home = Path(tmp)
        env = user_environment()
        env.update({"HOME": str(home), "ROS_HOME": str(home / ".ros"),
                    "ROS_DOMAIN_ID": str(BENCH_DOMAIN),
                    "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"})  # fmt: skip
        env.pop("ROS_PACKAGE_PATH", None)
        ws = tutorial_workspace(home, env)
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        prepare_cli_environment()
        probe = _Probe()
        address = daemon_address(env)
        try:
            cli = []
            for _ in range(repeat):
                begun = time.time()
                subprocess.run([*catkinpy_argv(), "launch", "--nodes", "tutorial_pkg",
                                "tutorial_2.launch"], cwd=ws, env=env, check=True,
                               stdout=subprocess.DEVNULL)  # fmt: skip
                cli.append(time.time() - begun)
            _row("(a) launch --nodes: CLI + parse only", cli)
            node_env = node_environment(env)
            _table("(c) one bare rclpy node", [bare_nodes(probe, node_env, 1)[0]
                                                for _ in range(repeat)])  # fmt: skip
            _table("(c) three bare rclpy nodes at once (each)",
                   [p for _ in range(repeat) for p in bare_nodes(probe, node_env, 3)])
            print(" (d) each node of the launch alone: exec -> visible", flush=True)
            for name in NODES:
                line = subprocess.run([*catkinpy_argv(), "launch", "--args", name, "tutorial_pkg",
                                       "tutorial_2.launch"], cwd=ws, env=env, check=True,
                                      capture_output=True, text=True).stdout  # fmt: skip
                words = shlex.split(line)  # its params file is written by the launch only
                argv = [a for a in words if a != "--params-file" and "<run_id>" not in a]
                _row(name, [node_alone(probe, argv, name, node_env) for _ in range(repeat)])
            subprocess.run([*catkinpy_argv(), "node", "list"], env=env, check=True,
                           stdout=subprocess.DEVNULL)  # the daemon up and settled
            _table("(e) the launch, daemon running", [whole_launch(probe, ws, env)
                                                       for _ in range(repeat)])  # fmt: skip
            cold = []
            for _ in range(repeat):
                stop_daemon(address)
                cold.append(whole_launch(probe, ws, env))
            _table("(e) the launch, no daemon yet (it starts in the background)", cold)
        finally:
            stop_daemon(address)
            probe.close()


if __name__ == "__main__":
    run()
