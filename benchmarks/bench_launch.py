"""`catkinpy launch tutorial_pkg tutorial_2.launch`: time from the command
until a process already in the graph sees the three nodes (/camera,
/tutorial_pkg_node, /image_saver), their topics and the saved_images service
(target: median < 1.5 s; roslaunch took 3.5 s with roscore on this machine),
and from SIGINT to every process of the launch gone (target: max < 0.5 s).

The workspace is the tutorial's (init_workspace, create_pkg --stage
service_server, the step 7 launch files, make) in a temporary HOME. The
graph is watched by an rclpy node in this process, started (and warmed up)
before the launches. Median and max of BENCH_REPEAT runs (default 20).

Run: `.venv/bin/python -m benchmarks launch`.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.results import Result, catkinpy_argv, repeat_count, user_environment  # noqa: E402

# Benchmarks run one after another, so they can share a domain.
BENCH_DOMAIN = 101  # as bench_inspect: below the ephemeral port range
NODES = ("/camera", "/tutorial_pkg_node", "/image_saver")
TOPICS = {"/camera/rgb/image_raw", "/tutorial_pkg_node/brightness"}
SERVICE = "/tutorial_pkg_node/saved_images"
ROS1_LAUNCH = "roslaunch 3.5 s (with roscore)"
STEPS = REPO / "tutorial_steps"
TIMEOUT = 30.0


def tutorial_workspace(home: Path, env: dict[str, str]) -> Path:
    """The tutorial's workspace at step 7, made in `home`."""
    ws = home / "ros_workspace"
    src = ws / "src"
    src.mkdir(parents=True)

    def catkinpy(cwd: Path, *args: str) -> None:
        subprocess.run([*catkinpy_argv(), *args], cwd=cwd, env=env, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip

    catkinpy(src, "init_workspace")
    catkinpy(src, "create_pkg", "tutorial_pkg", "roscpp", "--node", "tutorial_pkg_node",
             "--stage", "service_server")  # fmt: skip
    for relative in ("07_service_client/files/launch/tutorial_2.launch",
                     "07_service_client/files/launch/image_saver.launch",
                     "05_param/files/launch/tutorial_pkg_node.launch"):  # fmt: skip
        shutil.copy(STEPS / relative, src / "tutorial_pkg" / "launch")
    catkinpy(ws, "make")
    return ws


class _Probe:
    def __init__(self) -> None:
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.utilities import try_shutdown

        self.try_shutdown = try_shutdown
        self.context = Context()
        rclpy.init(context=self.context, domain_id=BENCH_DOMAIN)
        self.node = rclpy.create_node("bench_launch_probe", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def names(self) -> set[str]:
        self.executor.spin_once(timeout_sec=0.01)
        return {ns.rstrip("/") + "/" + n for n, ns in self.node.get_node_names_and_namespaces()}

    def endpoints(self) -> bool:
        """The launch's topics and its service are in the graph."""
        topics = {t for t, _ in self.node.get_topic_names_and_types()}
        services = {s for s, _ in self.node.get_service_names_and_types()}
        return TOPICS <= topics and SERVICE in services

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()  # type: ignore[no-untyped-call]
        self.try_shutdown(context=self.context)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    stat = Path(f"/proc/{pid}/stat").read_text()
    return stat.rsplit(") ", 1)[-1].split()[0] != "Z"


def _until(condition: Any, what: str, timeout: float = TIMEOUT) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise RuntimeError(f"bench_launch: timed out waiting for {what}")
        time.sleep(0.005)


def _one_run(
    ws: Path, env: dict[str, str], probe: _Probe, log: Path
) -> tuple[float, float, str | None]:
    """(up, down, what went wrong): a launch that did not end cleanly (a node
    needing SIGKILL) is a slow stop in the row, its log's last lines printed."""
    try:  # a node that left without saying so stays in the graph until its lease ends
        _until(lambda: not (set(NODES) & probe.names()), "the last run's nodes to leave", 10)
    except RuntimeError:
        pass
    with log.open("wb") as out:
        started = time.monotonic()
        launch = subprocess.Popen(
            [*catkinpy_argv(), "launch", "tutorial_pkg", "tutorial_2.launch"], cwd=ws, env=env,
            stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
        )  # fmt: skip
        try:
            _until(lambda: set(NODES) <= probe.names() and probe.endpoints(),
                   "the three nodes, their topics and the service in the graph")
            up = time.monotonic() - started
            pids = [int(p) for p in re.findall(rb"started with pid \[(\d+)\]", log.read_bytes())]
            stop = time.monotonic()
            launch.send_signal(signal.SIGINT)
            launch.wait(timeout=TIMEOUT)
            _until(lambda: not any(_alive(p) for p in pids), "every node process to end")
            down = time.monotonic() - stop
        finally:
            if launch.poll() is None:
                launch.kill()
                launch.wait()
    if launch.returncode != 0:
        tail = "\n".join(log.read_text(errors="replace").splitlines()[-8:])
        print(f"bench_launch: launch exited {launch.returncode} after Ctrl-C:\n{tail}",
              file=sys.stderr)  # fmt: skip
        return up, down, f"exit {launch.returncode}"
    return up, down, None


def run() -> list[Result]:
    from catkinpy.ros.daemon.address import daemon_address
    from catkinpy.ros.daemon.client import stop_daemon

    repeat = repeat_count(20)
    with tempfile.TemporaryDirectory(prefix="bench_launch_") as tmp:
        home = Path(tmp)
        env = user_environment()
        env.update({
            "HOME": str(home), "ROS_HOME": str(home / ".ros"),
            "ROS_DOMAIN_ID": str(BENCH_DOMAIN), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
        })  # fmt: skip
        env.pop("ROS_PACKAGE_PATH", None)
        ws = tutorial_workspace(home, env)
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        # The probe discovers as `catkinpy node list` does (catkinpy's profile).
        from catkinpy.ros.nodes.environment import prepare_cli_environment

        prepare_cli_environment()
        probe = _Probe()
        try:
            runs = [_one_run(ws, env, probe, home / f"launch{i}.log") for i in range(repeat)]
        finally:
            probe.close()
            # The daemon the launches started would hold the domain for the next module.
            stop_daemon(daemon_address(env))
    ups, downs = [u for u, _, _ in runs], [d for _, d, _ in runs]
    unclean = [why for _, _, why in runs if why is not None]
    stops = f"; {len(unclean)} of {repeat} not clean ({', '.join(unclean)})" if unclean else ""
    return [
        Result("launch tutorial_2: nodes, topics, service seen (median)",
               statistics.median(ups), limit=1.5,
               note=f"max {max(ups):.2f} s of {repeat}; ROS 1: {ROS1_LAUNCH}"),
        Result("launch tutorial_2: SIGINT to all gone (max)", max(downs), limit=0.5,
               note=f"median {statistics.median(downs):.2f} s of {repeat}{stops}"),
    ]  # fmt: skip
