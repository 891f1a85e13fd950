"""Issue 14's rostopic/rosparam options served by the graph daemon and run
in the command's own process (--no-daemon): the same stdout, stderr and
exit status, each daemon run checked to have been the daemon's. Files
(-f, -b) are read by the CLI, so a daemon that cannot see them still gets
their contents."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

from catkinpy.ros.daemon.address import daemon_address
from catkinpy.ros.daemon.client import daemon_status
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, Result, catkinpy, start_talker, wait_in_graph
from tests.support.procs import ProcessGroup, wait_for

pytestmark = [pytest.mark.ros, pytest.mark.timeout(300)]

_NUMBER = re.compile(r"\d+(\.\d+)?")


def _served(env: dict[str, str]) -> int:
    status = daemon_status(daemon_address(env))
    assert status is not None and status["answering"], "the daemon is not running"
    return int(status["jobs_served"])


def both_ways(env: dict[str, str], *args: str, numbers: bool = True) -> Result:
    """`catkinpy ARGS` by the daemon (it served one more job), then with
    --no-daemon: the same output (`numbers` False: figures may differ)."""
    before = _served(env)
    served = catkinpy(env, *args)
    assert _served(env) == before + 1, f"{args}: not served by the daemon: {served}"
    direct = catkinpy(env, *args, "--no-daemon")

    def shown(result: Result) -> tuple[int, str, str]:
        if numbers:
            return result.code, result.out, result.err
        return result.code, _NUMBER.sub("N", result.out), _NUMBER.sub("N", result.err)

    assert shown(served) == shown(direct), f"{args}: daemon {served} != direct {direct}"
    return served


def test_echo_pub_and_param_options_answer_alike(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    talker = start_talker(procs, "rate:=20.0", "image:=true", "width:=2", "height:=1")
    procs.start([sys.executable, "-m", "catkinpy.ros.params.server"])
    wait_in_graph(graph, "/talker", "/catkinpy_param_server")
    assert catkinpy(ros_env, "daemon", "start").code == 0

    plot = both_ways(ros_env, "topic", "echo", "-p", "-n", "2", "/image_raw", numbers=False)
    assert plot.code == 0 and plot.out.startswith("%time,field.header.stamp,"), plot.err
    kept = both_ways(ros_env, "topic", "echo", "-n", "2", "--filter", "m.data % 2 == 0",
                     "/counter", numbers=False)  # fmt: skip
    values = [int(v) for v in re.findall(r"data: (\d+)", kept.out)]
    assert len(values) == 2 and all(v % 2 == 0 for v in values), kept.out
    styled = both_ways(ros_env, "topic", "echo", "-n", "1", "--nostr", "-w", "4", "--offset",
                       "-c", "/image_raw", numbers=False)  # fmt: skip
    assert styled.out.startswith("\033[2J\033[;Hheader: ") and "<string length: 6>" in styled.out
    # A bad expression is refused by the CLI itself, before any job.
    bad = [catkinpy(ros_env, "topic", "echo", "--filter", "m.data >", "/counter", *extra)
           for extra in ([], ["--no-daemon"])]  # fmt: skip
    assert bad[0] == bad[1] and bad[0].code == 2 and "invalid --filter" in bad[0].err

    messages = tmp_path / "two.yaml"
    messages.write_text("data: 41\n---\ndata: 42\n")
    sent = both_ways(ros_env, "topic", "pub", "-f", str(messages), "/listen", "std_msgs/UInt8")
    assert sent.out == "publishing and latching message for 3.0 seconds\n" * 2, sent.err
    wait_for(lambda: talker.output().count("heard 42") >= 2, 10, what="both runs' messages")
    malformed = tmp_path / "bad.yaml"
    malformed.write_text("data: [\n")
    refused = both_ways(ros_env, "topic", "pub", "-f", str(malformed), "/listen",
                        "std_msgs/UInt8")  # fmt: skip
    assert refused.code == 1 and "malformed YAML in " in refused.err

    blob = tmp_path / "blob.bin"
    blob.write_bytes(bytes([0, 7, 255]))
    assert both_ways(ros_env, "param", "set", "-b", str(blob), "/robot/blob").code == 0
    got = both_ways(ros_env, "param", "get", "/robot/blob")
    assert got.out == "- 0\n- 7\n- 255\n", got.err


def test_hz_filter_answers_alike(procs: ProcessGroup, graph: GraphProbe,
                                 ros_env: dict[str, str]) -> None:
    import signal
    import subprocess

    start_talker(procs, "rate:=20.0")
    wait_in_graph(graph, "/talker")
    assert catkinpy(ros_env, "daemon", "start").code == 0
    outputs = []
    for extra in ([], ["--no-daemon"]):
        before = _served(ros_env)
        hz = subprocess.Popen(
            [*CATKINPY, "topic", "hz", "--filter", "m.data > 255", "--wall-time", "/counter",
             *extra],
            env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )  # fmt: skip
        assert hz.stdout is not None
        try:
            lines = [hz.stdout.readline() for _ in range(3)]
        finally:
            hz.send_signal(signal.SIGINT)
            _, err = hz.communicate(timeout=15)
        assert "Traceback" not in err
        assert (_served(ros_env) == before + 1) == (not extra)
        outputs.append(lines)
    assert outputs[0] == outputs[1] == [
        "subscribed to [/counter]\n", "no new messages\n", "no new messages\n",
    ]  # fmt: skip
