"""The verbs that talk to the graph, served by the graph daemon and joined
by the command itself (--no-daemon, CATKINPY_NO_DAEMON=1): the same stdout,
stderr and exit status against one live graph, each daemon run checked to
have been the daemon's."""

from __future__ import annotations

import re
import signal
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

from catkinpy.ros.daemon.address import daemon_address
from catkinpy.ros.daemon.client import daemon_status
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, Result, catkinpy, start_server, start_talker
from tests.support.procs import Proc, ProcessGroup, wait_for

pytestmark = [pytest.mark.ros, pytest.mark.timeout(300)]

# Figures that differ from run to run (round trips, rates, counters).
_NUMBER = re.compile(r"\d+(\.\d+)?")


def _served(env: dict[str, str]) -> int:
    status = daemon_status(daemon_address(env))
    assert status is not None and status["answering"], "the daemon is not running"
    return int(status["jobs_served"])


def _start_daemon(env: dict[str, str]) -> None:
    result = catkinpy(env, "daemon", "start")
    assert result.code == 0, result.err


def both_ways(env: dict[str, str], *args: str, numbers: bool = True) -> Result:
    """Run `catkinpy ARGS` through the daemon (checked: it served one more
    job), then with --no-daemon; assert both gave the same. `numbers`
    False: figures may differ."""
    before = _served(env)
    served = catkinpy(env, *args)
    assert _served(env) == before + 1, f"{args}: not served by the daemon: {served}"
    direct = catkinpy(env, *args, "--no-daemon")
    assert _served(env) == before + 1

    def shown(result: Result) -> tuple[int, str, str]:
        if numbers:
            return result.code, result.out, result.err
        return result.code, _NUMBER.sub("N", result.out), _NUMBER.sub("N", result.err)

    assert shown(served) == shown(direct), f"{args}: daemon {served} != direct {direct}"
    return served


def _latched(procs: ProcessGroup, env: dict[str, str]) -> Proc:
    """/fixed (std_msgs/String 'hello', latched), published by a command of its own."""
    pub = procs.start([*CATKINPY, "topic", "pub", "/fixed", "std_msgs/String", "data: hello",
                       "--no-daemon"], env=env)  # fmt: skip
    pub.wait_output("publishing and latching", timeout=30)
    return pub


def test_topic_verbs_answer_alike(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    talker = start_talker(procs)
    _latched(procs, ros_env)
    graph.wait_for_condition(lambda: "/fixed" in graph.topics(), 20, "/fixed in the graph")
    _start_daemon(ros_env)
    assert both_ways(ros_env, "topic", "echo", "-n", "1", "/fixed").out == 'data: "hello"\n---\n'
    field = both_ways(ros_env, "topic", "echo", "-n", "1", "/fixed/data")
    assert field.code == 0 and field.out.endswith("---\n") and "hello" in field.out
    echoed = both_ways(ros_env, "topic", "echo", "-n", "2", "/counter", numbers=False)
    assert _NUMBER.sub("N", echoed.out) == "data: N\n---\ndata: N\n---\n"
    missing = both_ways(ros_env, "topic", "echo", "/countr", "--timeout", "1")
    assert missing.code == 1 and "WARNING: topic [/countr]" in missing.err
    assert "/counter" in missing.err  # the close match, at once: the daemon knows the graph
    no_field = both_ways(ros_env, "topic", "echo", "/fixed/nope", "--timeout", "2")
    assert no_field.code == 1 and "nope" in no_field.err
    pub = both_ways(ros_env, "topic", "pub", "-1", "/listen", "std_msgs/UInt8", "data: 7")
    assert pub.out == "publishing and latching message for 3.0 seconds\n"
    wait_for(lambda: talker.output().count("heard 7") >= 2, 10, what="both messages heard")
    bad = both_ways(ros_env, "topic", "pub", "-1", "/listen", "std_msgs/UInt8", "data: 300")
    assert bad.code == 1 and "300" in bad.err
    # main's checks hold on both paths: the type the topic carries (in the
    # job, against its graph), the graph name and -r (in the CLI).
    other_type = both_ways(ros_env, "topic", "pub", "-1", "/listen", "std_msgs/String", "data: x")
    assert other_type.code == 1 and "carries std_msgs/UInt8, not std_msgs/String" in other_type.err
    before = _served(ros_env)
    for args in (["topic", "echo", "/no way"], ["topic", "hz", "/a//b"],
                 ["topic", "pub", "-r", "0", "/listen", "std_msgs/UInt8", "data: 1"],
                 ["service", "call", "/x", "--timeout", "0"], ["node", "ping", "/1node"]):
        served, direct = catkinpy(ros_env, *args), catkinpy(ros_env, *args, "--no-daemon")
        assert served.code in (1, 2) and "error:" in served.err, served
        assert (served.code, served.out, served.err) == (direct.code, direct.out, direct.err)
    assert _served(ros_env) == before  # refused before any job was sent


def _streamed(
    env: dict[str, str], args: list[str], until: str, times: int,
    done: Callable[[], bool] | None = None,
) -> tuple[int, str]:
    """A streaming verb's exit status and output until Ctrl-C, sent once
    `until` was printed `times` times (or once `done()`)."""
    import subprocess

    proc = subprocess.Popen([*CATKINPY, *args], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)  # fmt: skip
    assert proc.stdout is not None
    lines: list[str] = []
    try:
        if done is not None:
            wait_for(done, 20, what=f"{args} to have done its part")
        while sum(until in line for line in lines) < times:
            line = proc.stdout.readline()
            if not line:
                break
            lines.append(line)
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=15)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return proc.returncode, "".join(lines)


def test_streaming_verbs_answer_alike_and_stop_on_ctrl_c(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    talker = start_talker(procs)
    _start_daemon(ros_env)
    results = {}
    for way in ([], ["--no-daemon"]):
        before = _served(ros_env)
        hz = _streamed(ros_env, ["topic", "hz", "/counter", *way], "average rate", 2)
        bw = _streamed(ros_env, ["topic", "bw", "/counter", *way], "average:", 2)
        heard = talker.output().count("heard 9")

        def published(heard: int = heard) -> bool:
            return talker.output().count("heard 9") >= heard + 2

        rate = _streamed(ros_env, ["topic", "pub", "-r", "20", "/listen", "std_msgs/UInt8",
                                   "data: 9", *way], "", 0, published)  # fmt: skip
        echo = _streamed(ros_env, ["topic", "echo", "/counter", *way], "---", 3)
        # Served by the daemon (to their end: Ctrl-C) or not at all.
        expected = before + (0 if way else 4)
        wait_for(lambda: _served(ros_env) == expected, 10,  # noqa: B023 - used at once
                 what="the daemon to have served the 4 jobs")  # fmt: skip
        results[bool(way)] = [(code, _NUMBER.sub("N", out)) for code, out in (hz, bw, echo)]
        assert rate[0] == 130
    assert results[False] == results[True]
    hz_code, hz_out = results[False][0]
    assert hz_code == 130 and hz_out.startswith("subscribed to [/counter]\naverage rate: N\n")
    assert results[False][2][1].startswith("data: N\n---\ndata: N\n---\n")
    status = daemon_status(daemon_address(ros_env))
    assert status is not None and status["jobs"] == 0


def test_service_and_node_verbs_answer_alike(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    start_talker(procs)
    start_server(procs)
    _start_daemon(ros_env)
    called = both_ways(ros_env, "service", "call", "/server/set_flag", "data: true")
    assert called.out == 'success: True\nmessage: "flag is True"\n'
    verbose = both_ways(ros_env, "service", "call", "-v", "/server/set_flag", "data: false")
    assert verbose.out.startswith("data: False\n---\n")
    assert both_ways(ros_env, "service", "call", "/server/save").code == 0
    unknown = both_ways(ros_env, "service", "call", "/server/saved_imagez")
    assert unknown.code == 1 and "/server/saved_images" in unknown.err
    wrong = both_ways(ros_env, "service", "call", "/server/set_flag", "nope: 1")
    assert wrong.code == 1 and "nope" in wrong.err
    ping = both_ways(ros_env, "node", "ping", "-c", "2", "/talker", numbers=False)
    assert ping.out.startswith("rosnode: node is [/talker]\npinging /talker with a timeout")
    assert "ping average:" in ping.out
    no_node = both_ways(ros_env, "node", "ping", "-c", "1", "/talkr")
    assert no_node.code == 1 and "/talker" in no_node.err


STUCK_SERVER = """
import time, rclpy
from std_srvs.srv import Trigger
rclpy.init()
node = rclpy.create_node("stuck")
node.create_service(Trigger, "~/hang", lambda req, resp: time.sleep(60) or resp)
print("ready", flush=True)
rclpy.spin(node)
"""


def test_a_stuck_call_times_out_alike(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    stuck = procs.start([sys.executable, "-c", STUCK_SERVER])
    stuck.wait_output("^ready$", timeout=20)
    graph.wait_for_condition(lambda: "/stuck/hang" in graph.services(), 20, "/stuck/hang")
    _start_daemon(ros_env)
    result = both_ways(ros_env, "service", "call", "/stuck/hang", "--timeout", "1.5")
    assert result.code == 1
    assert "no response from [/stuck/hang] within 1.5 s" in result.err


def test_param_verbs_answer_alike(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    start_talker(procs)
    _start_daemon(ros_env)
    listed = both_ways(ros_env, "param", "list")
    assert "/talker/rate" in listed.out.split()
    assert both_ways(ros_env, "param", "list", "/talker").out == listed.out
    assert both_ways(ros_env, "param", "get", "/talker/rate").out == "10.0\n"
    assert both_ways(ros_env, "param", "set", "/talker/rate", "20").out == ""
    assert both_ways(ros_env, "param", "get", "/talker/rate").out == "20.0\n"
    wrong = both_ways(ros_env, "param", "set", "/talker/rate", "fast")
    assert wrong.code == 1 and "double" in wrong.err
    unknown = both_ways(ros_env, "param", "get", "/talker/rat")
    assert unknown.code == 1 and "/talker/rate" in unknown.err
    dumped = both_ways(ros_env, "param", "dump", "/talker")
    assert "rate: 20.0" in dumped.out
    for way in ([], ["--no-daemon"]):
        target = tmp_path / f"dump{len(way)}.yaml"
        result = catkinpy(ros_env, "param", "dump", str(target), "/talker", *way)
        assert result.code == 0 and result.out == "", result.err
        assert target.read_text() == dumped.out
    params = tmp_path / "params.yaml"
    params.write_text("rate: 5.0\nwidth: 320\n")
    assert both_ways(ros_env, "param", "load", str(params), "/talker").code == 0
    assert both_ways(ros_env, "param", "get", "/talker/width").out == "320\n"
    # All or nothing, and the names in the file checked, either way.
    refused = tmp_path / "refused.yaml"
    refused.write_text("extra_ok: 1\nrate: fast\n")
    assert both_ways(ros_env, "param", "load", str(refused), "/talker").code == 1
    assert both_ways(ros_env, "param", "get", "/talker/extra_ok").code == 1
    bad_names = tmp_path / "bad_names.yaml"
    bad_names.write_text("bad-name: 1\n")
    named = both_ways(ros_env, "param", "load", str(bad_names), "/talker")
    assert named.code == 1 and f"{bad_names}:" in named.err and "fix the name" in named.err
    deleted = both_ways(ros_env, "param", "delete", "/talker/rate")
    assert deleted.code == 1 and "rate" in deleted.err
    env = dict(ros_env, CATKINPY_NO_DAEMON="1")
    before = _served(ros_env)
    assert catkinpy(env, "param", "get", "/talker/rate").out == "5.0\n"
    assert _served(ros_env) == before  # the variable keeps the daemon out
