"""`catkinpy launch` under faults, on real processes (issue 19, items 1, 2,
3, 16):

- shared memory stays bounded while rclpy nodes crash-loop (os._exit,
  os.abort): no segment of a run is left 2 s after its death, none at all
  once the launch ends, and the restarts back off (0.5, 1, 2, 4 s...);
- a launch whose stdout is a stalled pipe or terminal stops on SIGINT and
  SIGTERM within its timeouts and says in its log what it dropped;
- a launch killed with SIGKILL, or stopped, leaves no process of its tree
  (a node's forked child and its setsid() child included) and no segment.
"""

from __future__ import annotations

import fcntl
import os
import re
import signal
import subprocess
import sys
import termios
import time
from collections import Counter
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import pytest

from catkinpy.ros.daemon.address import NO_DAEMON_VAR
from tests.support.cli import CATKINPY
from tests.support.procs import ProcessGroup, wait_for
from tests.support.shm import SHM, present
from tests.support.trees import make_tree, package_xml

REPO = Path(__file__).resolve().parents[2]
HOLDER = REPO / "tests" / "support" / "nodes" / "shm_holder.py"
CHATTER = '#!/bin/sh\nwhile :; do echo "chatter: a line to fill the reader\'s buffer"; done\n'


def fault_package(tmp_path: Path, env: dict[str, str]) -> dict[str, str]:
    """A package `fault_pkg` (shm_holder, chatter) and the launch environment
    that finds it (no graph daemon: nothing but the launch's own processes)."""
    pkgs = tmp_path / "pkgs"
    make_tree(pkgs / "fault_pkg", {
        "package.xml": package_xml("fault_pkg"),
        "CMakeLists.txt": "cmake_minimum_required(VERSION 3.0.2)\nproject(fault_pkg)\n",
        "scripts/shm_holder": HOLDER.read_text(),
        "scripts/chatter": CHATTER,
    })  # fmt: skip
    (pkgs / "fault_pkg" / "scripts" / "chatter").chmod(0o755)
    return {**env, "ROS_PACKAGE_PATH": str(pkgs), NO_DAEMON_VAR: "1"}


def launch_file(tmp_path: Path, nodes: str) -> Path:
    path = tmp_path / "faults.launch"
    path.write_text(f"<launch>\n{nodes}</launch>\n")
    return path


def run_log(env: dict[str, str]) -> str:
    logs = list((Path(env["ROS_HOME"]) / "log" / "latest").glob("roslaunch-*.log"))
    return logs[0].read_text(errors="replace") if logs else ""


def gone(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].split()[0]
    except (FileNotFoundError, IndexError):
        return True
    return state in ("Z", "X")


def segments(names: list[str]) -> list[str]:
    return [n for n in names if "_port" not in n]


def domain_ports(domain: int) -> list[str]:
    """This domain's Fast DDS port files (7400 + 250 d ... + 249)."""
    base = 7400 + 250 * domain
    return [f"fastrtps_port{port}" for port in range(base, base + 250)]


# -- 1 and 16: crash loops ----------------------------------------------------


@dataclass
class Runs:
    """What the launch's output says about each run of a node."""

    holds: dict[int, list[str]] = field(default_factory=dict)  # pid -> its files
    died_seen: dict[int, float] = field(default_factory=dict)  # pid -> when we saw it
    started_seen: dict[int, float] = field(default_factory=dict)
    pids: dict[str, list[int]] = field(default_factory=dict)  # process name -> its runs

    def read(self, output: str, now: float) -> None:
        for pid, names in re.findall(r"^holds (\d+) (.*)$", output, re.MULTILINE):
            self.holds.setdefault(int(pid), names.split())
        for pid in re.findall(r"process has died \[pid (\d+),", output):
            self.died_seen.setdefault(int(pid), now)
        for name, pid in re.findall(r"process\[(\S+)\]: started with pid \[(\d+)\]", output):
            if int(pid) not in self.started_seen:
                self.started_seen[int(pid)] = now
                self.pids.setdefault(name, []).append(int(pid))


@pytest.mark.timeout(180)
def test_crash_loops_leave_no_segment_and_back_off(
    tmp_path: Path, procs: ProcessGroup
) -> None:
    env = fault_package(tmp_path, procs.env)
    path = launch_file(tmp_path, (
        '<node pkg="fault_pkg" type="shm_holder" name="exits" args="--exit" respawn="true" '
        'output="screen"/>\n'
        '<node pkg="fault_pkg" type="shm_holder" name="aborts" args="--abort" respawn="true" '
        'output="screen"/>\n'
    ))  # fmt: skip
    launch = procs.start([*CATKINPY, "launch", str(path)], env=env, cwd=REPO)
    runs = Runs()

    def fifth_deaths() -> bool:
        now = time.monotonic()
        output = launch.output()
        runs.read(output, now)
        # /dev/shm stays bounded while it loops: of each node's dead runs, at
        # most the last two still have files (removed after each death, and
        # those too young to judge a second later; a leak would keep all five).
        lingering = Counter(
            name for name, pids in runs.pids.items() for pid in pids
            if pid in runs.died_seen and present(segments(runs.holds.get(pid, [])))
        )  # fmt: skip
        assert all(count <= 2 for count in lingering.values()), (lingering, output)
        return all(f"[{name}-{n}] respawning in 4 s" in output
                   for n, name in ((1, "exits"), (2, "aborts")))  # fmt: skip

    wait_for(fifth_deaths, 150.0, interval=0.1, what="5 quick deaths of each node")
    launch.signal(signal.SIGINT)
    assert launch.wait(timeout=15.0) == 0, launch.output()
    output = launch.output()
    runs.read(output, time.monotonic())
    for name in ("exits-1", "aborts-2"):
        waits = re.findall(rf"^\[{name}\] respawning in (\S+) s: died (\d) times", output,
                           re.MULTILINE)  # fmt: skip
        assert waits[:4] == [("0.5", "2"), ("1", "3"), ("2", "4"), ("4", "5")], output
        # Five deaths, at most one more start after the 4 s wait.
        pids = runs.pids[name]
        assert 5 <= len(pids) <= 6, output
        # Each restart came no sooner than its wait (seen by polling: 0.25 s slack).
        for pid, after, wait in zip(pids, pids[1:], (0.0, 0.5, 1.0, 2.0, 4.0), strict=False):
            assert runs.started_seen[after] - runs.died_seen[pid] > wait - 0.25, (pid, wait)
    # Nothing of any run is left: segments, and this domain's ports.
    leftovers = [n for pid in runs.holds for n in present(segments(runs.holds[pid]))]
    assert leftovers == []
    assert present(domain_ports(int(env["ROS_DOMAIN_ID"]))) == []


# -- 2: a stalled console -----------------------------------------------------


def pending_bytes(fd: int) -> int:
    buffer = bytearray(4)
    fcntl.ioctl(fd, termios.FIONREAD, buffer)
    return int.from_bytes(buffer, sys.byteorder)


@pytest.mark.timeout(90)
@pytest.mark.parametrize(("reader", "sig"), [
    ("pipe", signal.SIGINT), ("pipe", signal.SIGTERM), ("terminal", signal.SIGINT),
])  # fmt: skip
def test_a_stalled_console_does_not_stop_the_stop(
    tmp_path: Path, procs: ProcessGroup, reader: str, sig: int
) -> None:
    env = fault_package(tmp_path, procs.env)
    path = launch_file(tmp_path, '<node pkg="fault_pkg" type="chatter" name="chatter" '
                                 'output="screen"/>\n')  # fmt: skip
    if reader == "pipe":
        read_end, write_end = os.pipe()
    else:
        read_end, write_end = os.openpty()  # a terminal nobody reads: Ctrl-S
    argv = [*CATKINPY, "launch", str(path), "--sigint-timeout", "2", "--sigterm-timeout", "1"]
    launch = subprocess.Popen(argv, stdout=write_end, stderr=write_end, stdin=subprocess.DEVNULL,
                              env=env, cwd=REPO, start_new_session=True)  # fmt: skip
    os.close(write_end)
    try:
        wait_for(lambda: "started with pid" in run_log(env), 30.0, what="the chatter to start")
        sizes: list[int] = []

        def full() -> bool:  # the reader's buffer no longer grows
            sizes.append(pending_bytes(read_end))
            return len(sizes) >= 4 and sizes[-1] > 0 and len(set(sizes[-4:])) == 1

        wait_for(full, 30.0, interval=0.1, what="the console's buffer to fill")
        os.kill(launch.pid, sig)
        code = launch.wait(timeout=20.0)
        assert code == 0
        assert re.search(r"^\[launch\] output stalled: \d+ lines dropped \(the reader never "
                         r"caught up\)$", run_log(env), re.MULTILINE), run_log(env)  # fmt: skip
    finally:
        if launch.poll() is None:
            os.killpg(launch.pid, signal.SIGKILL)
            launch.wait()
        os.close(read_end)


# -- 3: no orphans --------------------------------------------------------------


def watchdog_of(launch_pid: int) -> int | None:
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            words = (entry / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"catkinpy.launch.watchdog" in words and str(launch_pid).encode() in words:
            return int(entry.name)
    return None


@pytest.mark.timeout(90)
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_no_process_of_the_tree_and_no_segment_outlive_the_launch(
    tmp_path: Path, procs: ProcessGroup, sig: int
) -> None:
    env = fault_package(tmp_path, procs.env)
    path = launch_file(tmp_path, '<node pkg="fault_pkg" type="shm_holder" name="holder" '
                                 'args="--stay --children" output="screen"/>\n')  # fmt: skip
    launch = procs.start([*CATKINPY, "launch", str(path)], env=env, cwd=REPO)
    node = int(launch.wait_output(r"process\[holder-1\]: started with pid \[(\d+)\]", 30.0)[1])
    forked, escaped = map(int, launch.wait_output(r"^children (\d+) (\d+)$", 30.0).groups())
    held = segments(launch.wait_output(r"^holds \d+ (.*)$", 30.0)[1].split())
    assert held and all(not gone(pid) for pid in (node, forked, escaped))
    watchdog = watchdog_of(launch.pid)
    assert watchdog is not None
    if sig == signal.SIGKILL:  # the watchdog must know the setsid() child first
        wait_for(lambda: f"process {escaped} left the node's group" in run_log(env), 10.0,
                 what="the supervisor to see the setsid() child")  # fmt: skip
    os.kill(launch.pid, sig)
    launch.wait(timeout=15.0)
    for pid, what in ((node, "node"), (forked, "forked child"), (escaped, "setsid() child"),
                      (watchdog, "watchdog")):  # fmt: skip
        wait_for(partial(gone, pid), 10.0, what=f"the {what} (pid {pid}) to end")
    wait_for(lambda: not present(held), 5.0, what=f"the node's segments {held} to go")
    assert not any(SHM.joinpath(name).exists() for name in held)
    if sig == signal.SIGKILL:
        note = (rf"^\[watchdog\] the launch \(pid {launch.pid}\) ended without stopping its "
                r"processes: killed [1-9]")  # fmt: skip
        assert re.search(note, run_log(env), re.MULTILINE), run_log(env)
