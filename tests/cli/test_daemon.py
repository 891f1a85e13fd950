"""The graph daemon: started by the first read-only verb, answers the next
ones from its own view of the graph, follows the graph as nodes come and
go, and ends on `daemon stop`, on its idle timeout, or is replaced after
being killed."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from catkinpy.ros.daemon.address import check_folder, daemon_address, running_addresses
from catkinpy.ros.daemon.client import daemon_status
from catkinpy.ros.dds.procfs import alive
from tests.support.daemons import domain_daemons
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy, start_server, start_talker, wait_in_graph
from tests.support.procs import ProcessGroup, wait_for
from tests.support.ros_domain import next_domain_id

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]


def _status_pid(env: dict[str, str]) -> int | None:
    result = catkinpy(env, "daemon", "status")
    assert result.code == 0, result.err
    match = re.search(r"pid: (\d+)", result.out)
    return int(match.group(1)) if match else None


def _start_daemon(env: dict[str, str], *options: str) -> tuple[int, dict[str, object]]:
    """Start a daemon for `env` with `options`; its pid and status."""
    address = daemon_address(env)
    done = subprocess.run(
        [sys.executable, "-m", "catkinpy.ros.daemon.server", "--address", address, *options],
        env=env, timeout=20,
    )
    assert done.returncode == 0
    status = daemon_status(address)
    assert status is not None
    return int(status["pid"]), status


def _requests(env: dict[str, str]) -> int:
    status = daemon_status(daemon_address(env))
    assert status is not None
    return int(status["requests"])


def test_first_list_starts_the_daemon_and_later_ones_ask_it(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    wait_in_graph(graph, "/talker")
    assert catkinpy(ros_env, "daemon", "status").out == "The daemon is not running\n"

    first = catkinpy(ros_env, "node", "list")
    assert first.code == 0, first.err
    assert "/talker" in first.out.split()
    pid = _status_pid(ros_env)
    assert pid is not None and alive(pid)
    # Hidden from listings, like ros2cli's daemon node.
    assert not any("daemon" in line for line in first.out.splitlines())

    before = _requests(ros_env)
    for args in (["node", "list"], ["topic", "list"], ["node", "info", "/talker"]):
        result = catkinpy(ros_env, *args)
        assert result.code == 0, result.err
    assert _requests(ros_env) == before + 3
    assert _status_pid(ros_env) == pid  # still the one daemon

    stopped = catkinpy(ros_env, "daemon", "stop")
    assert stopped.out == "The daemon has been stopped\n"
    wait_for(lambda: not alive(pid), 5, what="the daemon process to end")
    assert catkinpy(ros_env, "daemon", "stop").out == "The daemon is not running\n"


def test_the_daemon_follows_nodes_that_start_and_end(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    talker = start_talker(procs)
    wait_in_graph(graph, "/talker")
    assert catkinpy(ros_env, "node", "list").out.split().count("/talker") == 1

    start_server(procs)
    wait_in_graph(graph, "/server")
    # The daemon was in the graph before /server: its next answer has it, at once.
    listed = catkinpy(ros_env, "node", "list").out.split()
    assert "/server" in listed and "/talker" in listed
    assert "/server/saved_images" in catkinpy(ros_env, "service", "list").out.split()

    talker.stop()
    graph.wait_for_condition(lambda: "/talker" not in graph.node_names(), 15, "/talker to leave")
    listed = catkinpy(ros_env, "node", "list").out.split()
    assert "/talker" not in listed and "/server" in listed


def test_no_daemon_joins_the_graph_itself(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    wait_in_graph(graph, "/talker")
    result = catkinpy(ros_env, "node", "list", "--no-daemon")
    assert result.code == 0, result.err
    assert "/talker" in result.out.split()
    env = dict(ros_env, CATKINPY_NO_DAEMON="1")
    assert "/counter" in catkinpy(env, "topic", "list").out.split()
    assert domain_daemons(int(ros_env["ROS_DOMAIN_ID"])) == []


def test_a_killed_daemon_is_replaced(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    wait_in_graph(graph, "/talker")
    assert catkinpy(ros_env, "daemon", "start").out == "The daemon has been started\n"
    assert catkinpy(ros_env, "daemon", "start").out == "The daemon is already running\n"
    pid = _status_pid(ros_env)
    assert pid is not None
    os.kill(pid, signal.SIGKILL)
    wait_for(lambda: not alive(pid), 5, what="the killed daemon to end")
    # Its socket file stays, stale: the next daemon takes the lock it held and replaces it.
    result = catkinpy(ros_env, "node", "list")
    assert result.code == 0, result.err
    assert "/talker" in result.out.split()
    new_pid = _status_pid(ros_env)
    assert new_pid is not None and new_pid != pid


def test_each_domain_has_its_own_daemon(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    wait_in_graph(graph, "/talker")
    assert "/talker" in catkinpy(ros_env, "node", "list").out.split()
    other = dict(ros_env, ROS_DOMAIN_ID=str(next_domain_id()))
    try:
        result = catkinpy(other, "node", "list")
        assert result.code == 0, result.err
        assert result.out == ""  # nothing runs on the other domain
        assert daemon_address(other) in running_addresses()
        assert daemon_address(ros_env) in running_addresses()
    finally:
        catkinpy(other, "daemon", "stop")
    assert daemon_address(other) not in running_addresses()


def test_two_starts_at_once_leave_one_daemon(ros_env: dict[str, str]) -> None:
    starters = [
        subprocess.Popen([sys.executable, "-m", "catkinpy", "daemon", "start"], env=ros_env,
                         stdout=subprocess.PIPE, text=True)
        for _ in range(3)
    ]
    outputs = [p.communicate(timeout=30)[0] for p in starters]
    assert all(p.returncode == 0 for p in starters)
    assert outputs.count("The daemon has been started\n") >= 1
    assert len(domain_daemons(int(ros_env["ROS_DOMAIN_ID"]))) == 1


def test_the_daemon_ends_after_its_idle_timeout(ros_env: dict[str, str]) -> None:
    address = daemon_address(ros_env)
    started = time.monotonic()
    pid, status = _start_daemon(ros_env, "--idle-timeout", "1.5")
    assert status["idle_timeout"] == 1.5
    wait_for(lambda: not alive(pid), 15, what="the idle daemon to end")
    assert time.monotonic() - started >= 1.5
    assert address not in running_addresses()


def test_the_daemon_ends_once_it_is_alone_in_the_graph(
    procs: ProcessGroup, ros_env: dict[str, str]
) -> None:
    # No in-process probe here: it would keep the daemon company.
    talker = start_talker(procs)
    address = daemon_address(ros_env)
    pid, _ = _start_daemon(ros_env, "--alone-timeout", "1")
    # While the talker runs the daemon stays, well past its alone timeout.
    wait_for(lambda: "/talker" in catkinpy(ros_env, "node", "list").out.split(), 10,
             what="the daemon to see /talker")
    seen = time.monotonic()
    while time.monotonic() - seen < 3.0:
        assert "/talker" in catkinpy(ros_env, "node", "list").out.split()
        assert alive(pid)
    talker.stop()
    wait_for(lambda: not alive(pid), 20, what="the daemon, alone, to end")
    assert address not in running_addresses()


# A daemon that accepts and never answers. Not a stopped real daemon: a
# SIGSTOPped DDS participant keeps its shared-memory port locked and disturbs
# every other participant of the machine. Its argv names the daemon module, as
# a real daemon's does (stop only signals processes that look like one).
HUNG_DAEMON = """
import os, socket, sys, time
sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
if os.path.exists(sys.argv[2]):
    os.unlink(sys.argv[2])
sock.bind(sys.argv[2])
sock.listen(8)
print("listening", flush=True)
held = []
while True:
    held.append(sock.accept()[0])
"""


def test_a_hung_daemon_is_not_waited_for(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    wait_in_graph(graph, "/talker")
    address = daemon_address(ros_env)
    check_folder(Path(address).parent, create=True)
    hung = procs.start([sys.executable, "-c", HUNG_DAEMON, "catkinpy.ros.daemon.server", address])
    hung.wait_output("^listening$")
    started = time.monotonic()
    result = catkinpy(ros_env, "node", "list")
    assert result.code == 0, result.err
    assert "/talker" in result.out.split()  # answered by joining the graph itself
    assert time.monotonic() - started < 10.0
    status = catkinpy(ros_env, "daemon", "status")
    assert status.out.startswith(f"The daemon is running but not answering (pid {hung.pid})")
    # Nothing was started and the daemon there is of no use: a failure (issue 19 item 19).
    start = catkinpy(ros_env, "daemon", "start")
    assert (start.code, start.out) == (1, ""), start
    assert start.err.splitlines() == [
        "catkinpy daemon start: error: did not start the graph daemon: one already runs "
        f"(pid {hung.pid}) but does not answer",
        "hint: stop it with: catkinpy daemon stop, then start it again",
    ]
    stopped = catkinpy(ros_env, "daemon", "stop")
    assert stopped.out == "The daemon has been stopped\n"
    wait_for(lambda: hung.popen.poll() is not None, 10, what="the hung daemon to be ended")


def test_daemons_do_not_keep_each_otheralive(ros_env: dict[str, str]) -> None:
    # Two daemons of one domain (another setting, same graph): nobody else is there.
    other_env = dict(ros_env, RMW_IMPLEMENTATION="rmw_fastrtps_cpp")
    pids = []
    for env in (ros_env, other_env):
        pids.append(_start_daemon(env, "--alone-timeout", "1")[0])
    assert daemon_address(ros_env) != daemon_address(other_env)
    wait_for(lambda: not any(alive(pid) for pid in pids), 20, what="the daemons, alone, to end")


def _start_time(pid: int) -> int:
    """The process's start time in clock ticks since boot (/proc/PID/stat)."""
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].split()[19])


def test_a_launch_starts_the_daemon_once_its_nodes_are_started(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    from tests.support.trees import make_tree, package_xml

    publisher = Path(__file__).resolve().parents[1] / "support" / "nodes" / "publisher.py"
    pkgs = tmp_path / "pkgs"
    make_tree(pkgs / "daemon_pkg", {
        "package.xml": package_xml("daemon_pkg"),
        "CMakeLists.txt": "cmake_minimum_required(VERSION 3.0.2)\nproject(daemon_pkg)\n",
        "scripts/talker": f"#!/bin/sh\nexec {sys.executable} {publisher} \"$@\"\n",
    })  # fmt: skip
    (pkgs / "daemon_pkg" / "scripts" / "talker").chmod(0o755)
    launch = tmp_path / "one.launch"
    launch.write_text('<launch>\n  <node pkg="daemon_pkg" type="talker" name="talker"/>\n'
                      "</launch>\n")  # fmt: skip
    env = {**ros_env, "ROS_PACKAGE_PATH": str(pkgs)}
    run = procs.start([sys.executable, "-m", "catkinpy", "launch", str(launch)], env=env)
    wait_for(lambda: b"started with pid" in run.log.read_bytes(), 60, what="the node's start")
    node_pid = int(re.findall(rb"started with pid \[(\d+)\]", run.log.read_bytes())[0])
    wait_in_graph(graph, "/talker")
    wait_for(lambda: bool(domain_daemons(int(env["ROS_DOMAIN_ID"]))), 30,
             what="the daemon the launch started")  # fmt: skip
    daemon_pid = _status_pid(ros_env)
    assert daemon_pid is not None
    # Its start-up did not compete with the node's: it began after the node.
    assert _start_time(daemon_pid) >= _start_time(node_pid)
    listed = catkinpy(ros_env, "node", "list")
    assert "/talker" in listed.out.split(), listed.err
    assert _status_pid(ros_env) == daemon_pid  # the launch's daemon answered
    run.signal(signal.SIGINT)
    assert run.wait(timeout=20) == 0


def test_a_launch_that_starts_nothing_still_starts_the_daemon(
    ros_env: dict[str, str], tmp_path: Path
) -> None:
    launch = tmp_path / "broken.launch"
    launch.write_text('<launch>\n  <node pkg="no_such_pkg" type="x" name="x"/>\n</launch>\n')
    done = subprocess.run([sys.executable, "-m", "catkinpy", "launch", str(launch)],
                          env=ros_env, capture_output=True, text=True, timeout=60)  # fmt: skip
    assert done.returncode == 1
    assert "no_such_pkg" in done.stderr + done.stdout
    # The starter was held until the nodes were started; none was, and the
    # launch ended: it was released all the same.
    wait_for(lambda: bool(domain_daemons(int(ros_env["ROS_DOMAIN_ID"]))), 30,
             what="the daemon the launch started")  # fmt: skip
