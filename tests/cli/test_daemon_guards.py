"""What a daemon that acts for its clients must guard against: a client
killed mid-stream (no subscription left behind, the others still served),
many clients at once, a daemon that runs no jobs (an older catkinpy's), and
a daemon that floods or trickles its replies (issue 19 item 18)."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from catkinpy.ros.daemon.address import check_folder, daemon_address
from catkinpy.ros.daemon.client import daemon_status
from catkinpy.ros.daemon.job_client import INTERRUPT_GRACE
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, catkinpy, start_server, start_talker
from tests.support.procs import ProcessGroup, wait_for

pytestmark = [pytest.mark.ros, pytest.mark.timeout(300)]


def _status(env: dict[str, str]) -> dict[str, object]:
    status = daemon_status(daemon_address(env))
    assert status is not None and status["answering"]
    return status


def _daemon_subscriptions(graph: GraphProbe, topic: str) -> list[str]:
    """The daemon's nodes subscribed to `topic` (hidden nodes included)."""
    graph.spin_for(0.05)
    infos = graph.node.get_subscriptions_info_by_topic(topic)
    return [i.node_name for i in infos if i.node_name.startswith("_catkinpy_daemon_")]


def test_a_client_killed_mid_echo_leaves_nothing_behind(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    assert catkinpy(ros_env, "daemon", "start").code == 0
    echo = procs.start([*CATKINPY, "topic", "echo", "/counter"])
    other = procs.start([*CATKINPY, "topic", "echo", "/counter"])
    for proc in (echo, other):
        proc.wait_output(r"^data: \d+\n---$", timeout=30)
    assert _status(ros_env)["jobs"] == 2
    wait_for(lambda: len(_daemon_subscriptions(graph, "/counter")) == 2, 10,
             what="the daemon's two subscriptions")  # fmt: skip
    os.kill(echo.pid, signal.SIGKILL)
    wait_for(lambda: _status(ros_env)["jobs"] == 1, 5, what="the killed client's job to end")
    graph.wait_for_condition(lambda: len(_daemon_subscriptions(graph, "/counter")) == 1, 10,
                             "the killed client's subscription to go")  # fmt: skip
    # The other client is still served, and a new one too.
    seen = other.output().count("---")
    wait_for(lambda: other.output().count("---") >= seen + 3, 10, what="the other echo going on")
    again = catkinpy(ros_env, "topic", "echo", "-n", "1", "/counter")
    assert again.code == 0 and again.out.startswith("data: ")
    other.signal(signal.SIGINT)
    assert other.wait(10) == 130
    wait_for(lambda: _status(ros_env)["jobs"] == 0, 5, what="no job left")
    graph.wait_for_condition(lambda: not _daemon_subscriptions(graph, "/counter"), 10,
                             "no daemon subscription left")  # fmt: skip
    # The daemon's log tells the lost client from a bug, and why the daemon ended.
    assert catkinpy(ros_env, "daemon", "stop").code == 0
    domain = ros_env["ROS_DOMAIN_ID"]
    log = Path(ros_env["ROS_HOME"]) / "log" / f"catkinpy_graph_daemon-{domain}.log"
    lines = log.read_text().splitlines()
    assert [line for line in lines if "job topic_echo: its client left" in line], lines
    assert re.search(r"\] ends: asked to stop \(by process \d+\)$", lines[-1]), lines
    assert "Traceback" not in log.read_text()


def test_a_daemon_stopped_mid_echo_tells_its_client_why(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    """`daemon stop` (or `node cleanup`) while a served echo streams: the
    echo ends with what happened, not an internal error of a destroyed node."""
    start_talker(procs)
    assert catkinpy(ros_env, "daemon", "start").code == 0
    echo = procs.start([*CATKINPY, "topic", "echo", "/counter"])
    echo.wait_output(r"^data: \d+\n---$", timeout=30)
    assert catkinpy(ros_env, "daemon", "stop").code == 0
    assert echo.wait(10) == 1
    assert "the graph daemon was stopped while this command ran" in echo.output(), echo.output()
    assert "internal error" not in echo.output()


def test_many_clients_at_once(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    start_server(procs)
    assert catkinpy(ros_env, "daemon", "start").code == 0
    before = int(_status(ros_env)["jobs_served"])  # type: ignore[call-overload]
    commands = [
        ["topic", "echo", "-n", "1", "/counter"],
        ["service", "call", "/server/set_flag", "data: true"],
        ["param", "get", "/talker/rate"],
        ["node", "ping", "-c", "1", "/server"],
    ] * 3
    with ThreadPoolExecutor(len(commands)) as pool:
        results = list(pool.map(lambda args: catkinpy(ros_env, *args, timeout=60), commands))
    for args, result in zip(commands, results, strict=True):
        assert result.code == 0, (args, result.err)
    assert [r.out.split("\n")[0][:6] for r in results[:4]] == [
        "data: ", "succes", "10.0", "rosnod"]
    assert int(_status(ros_env)["jobs_served"]) == before + len(commands)  # type: ignore[call-overload]


# A daemon of the protocol before jobs: it answers every request with one line.
NO_JOBS_DAEMON = """
import json, os, socket, sys
path = sys.argv[1]
if os.path.exists(path):
    os.unlink(path)
sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
sock.bind(path)
sock.listen(8)
print("listening", flush=True)
while True:
    conn = sock.accept()[0]
    conn.recv(65536)
    reply = {"ok": False, "error": "unknown request 'run'"}
    if MODE == "flood":
        try:
            while True:
                conn.sendall(b"x" * 65536)
        except OSError:
            pass
    elif MODE == "deaf":  # takes the job, streams on, never hears an interrupt
        try:
            conn.sendall(json.dumps({"accepted": True}).encode() + b"\\n")
            while True:
                conn.sendall(json.dumps({"out": "data: 1\\n---\\n"}).encode() + b"\\n")
                __import__("time").sleep(0.2)
        except OSError:
            pass
    elif MODE == "trickle":
        try:
            for byte in json.dumps(reply).encode():
                conn.sendall(bytes([byte]))
                __import__("time").sleep(0.5)
        except OSError:
            pass
    else:
        conn.sendall(json.dumps(reply).encode() + b"\\n")
    conn.close()
"""


def _fake_daemon(procs: ProcessGroup, env: dict[str, str], mode: str) -> None:
    address = daemon_address(env)
    check_folder(Path(address).parent, create=True)
    script = f"MODE = {mode!r}\n" + NO_JOBS_DAEMON
    fake = procs.start([sys.executable, "-c", script, address])
    fake.wait_output("^listening$")


def _timed(env: dict[str, str], *args: str) -> tuple[float, int, str]:
    """(seconds, exit status, stdout) of `catkinpy ARGS`."""
    started = time.monotonic()
    result = catkinpy(env, *args, timeout=60)
    return time.monotonic() - started, result.code, result.out


@pytest.mark.parametrize("mode", ["no_jobs", "flood", "trickle"])
def test_a_daemon_that_does_not_answer_properly_is_left(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], mode: str
) -> None:
    start_talker(procs)
    graph.wait_for_node("/talker")
    _fake_daemon(procs, ros_env, mode)
    # A trickled reply takes ~25 s to come: each command is bound by its whole
    # reply's deadline (4 s), then joins the graph itself.
    took, code, out = _timed(ros_env, "topic", "echo", "-n", "1", "/counter")
    assert code == 0 and out.startswith("data: "), out
    assert took < 20.0
    took, code, out = _timed(ros_env, "node", "list")
    assert code == 0 and "/talker" in out.split()
    assert took < 20.0


def test_ctrl_c_ends_the_client_even_if_the_daemon_streams_on(
    procs: ProcessGroup, ros_env: dict[str, str]
) -> None:
    """The interrupt's grace counts from the Ctrl-C: each frame of a daemon
    that keeps streaming used to start it again, and the client never ended."""
    _fake_daemon(procs, ros_env, "deaf")
    echo = procs.start([*CATKINPY, "topic", "echo", "/counter"])
    echo.wait_output(r"^data: 1\n---$", timeout=30)
    interrupted = time.monotonic()
    echo.signal(signal.SIGINT)
    assert echo.wait(10) == 130
    assert time.monotonic() - interrupted < INTERRUPT_GRACE + 1.5


def test_a_flooding_daemon_costs_bounded_memory(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    graph.wait_for_node("/talker")
    _fake_daemon(procs, ros_env, "flood")
    # Measured in a child of a child: RUSAGE_CHILDREN of this process holds every test's.
    probe = (
        "import resource, subprocess, sys\n"
        f"subprocess.run({[*CATKINPY, 'node', 'list']!r}, stdout=subprocess.DEVNULL)\n"
        "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], env=ros_env, capture_output=True,
                          text=True, timeout=120)  # fmt: skip
    max_rss_kb = int(done.stdout.strip())
    # The direct path's own (rclpy, a participant) is ~100 MB; the reply is cut at 8 MiB.
    assert max_rss_kb < 200_000, done.stderr
