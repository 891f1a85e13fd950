"""Two launches of one file (issue 19 item 19): ROS 2 runs two /camera and
two /catkinpy_param_server side by side where roslaunch's master replaced
the older, so the second launch warns before it starts them, `node list`
warns, and `topic info` counts both publishers."""

from __future__ import annotations

import os
import re
import signal
from pathlib import Path

import pytest

from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, catkinpy
from tests.support.procs import ProcessGroup, wait_for

pytestmark = [pytest.mark.ros, pytest.mark.timeout(180)]

LAUNCH = """<launch>
  <param name="/lesson" value="same names"/>
  <node pkg="astra_launch" type="camera" name="camera">
    <param name="width" value="8"/>
    <param name="height" value="8"/>
    <param name="rate" value="5.0"/>
  </node>
</launch>
"""
SHARED = (
    "WARNING: several nodes share a name: /camera (2 nodes); ROS 2 runs them side by side "
    "(ROS 1 would have shut the older down), and a command naming one reaches any of them: "
    "stop the extra ones, or start them under names of their own (__name:=NAME)"
)


@pytest.fixture(autouse=True)
def cli_discovery_profile(monkeypatch: pytest.MonkeyPatch) -> None:
    """The graph probe discovers as the CLI does (catkinpy's Fast DDS profile)."""
    from catkinpy.resources import fastdds_profile

    monkeypatch.setenv("FASTRTPS_DEFAULT_PROFILES_FILE", str(fastdds_profile()))


def _node_count(env: dict[str, str], name: str) -> int:
    listed = catkinpy(env, "node", "list", "--no-daemon")
    return listed.out.splitlines().count(name) if listed.code == 0 else 0


def test_a_second_launch_of_one_file_is_told_and_seen(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    launch = tmp_path / "same.launch"
    launch.write_text(LAUNCH, encoding="utf-8")
    first = procs.start([*CATKINPY, "launch", str(launch)])
    graph.wait_for_node("/camera", timeout=30)
    graph.wait_for_node("/catkinpy_param_server", timeout=30)
    # The first launch started the graph daemon, which sees its nodes.
    wait_for(lambda: "/camera\n" in catkinpy(ros_env, "node", "list").out, 30,
             what="the daemon to list /camera")  # fmt: skip
    assert "already run" not in first.output()

    second = procs.start([*CATKINPY, "launch", str(launch)])
    second.wait_output(r"warning: /camera, /catkinpy_param_server already run", timeout=30)
    assert (
        "catkinpy launch: warning: /camera, /catkinpy_param_server already run (another launch "
        "of this file?): this launch starts its own, and ROS 2 keeps both where roslaunch would "
        "have shut the old ones down; stop the other launch first, or give these nodes other "
        "names\n"
    ) in second.output()
    wait_for(lambda: _node_count(ros_env, "/camera") == 2, 30, what="two /camera")
    # Two nodes of one name are two names: the view is complete, so commands
    # answer at once (counted as one, each waited out its deadline, 4-8 s).
    wait_for(_daemon_view_complete, 10, what="the daemon's view to be complete")

    for no_daemon in ([], ["--no-daemon"]):
        listed = catkinpy(ros_env, "node", "list", *no_daemon)
        assert listed.code == 0, listed
        assert listed.out.splitlines().count("/camera") == 2
        assert listed.err.splitlines() == [
            SHARED.replace(
                "/camera (2 nodes)", "/camera (2 nodes), /catkinpy_param_server (2 nodes)"
            )
        ]
        info = catkinpy(ros_env, "topic", "info", "/camera/rgb/image_raw", *no_daemon)
        assert (info.code, info.err) == (0, ""), info
        assert info.out == (
            "Type: sensor_msgs/Image\n\nPublishers: \n * /camera (2 nodes of this name)\n\n"
            f"Subscribers: None\n\n{SHARED}\n"
        )
        counted = catkinpy(ros_env, "topic", "list", "-v", *no_daemon)
        assert " * /camera/rgb/image_raw [sensor_msgs/Image] 2 publishers\n" in counted.out

    # Killed hard (no goodbye on the wire; the lease is 10 s): the next launch
    # is not told about nodes whose processes are gone, as the graph leaves
    # out local participants of ended processes.
    started = [first.output(), second.output()]
    node_pids = [int(pid) for out in started for pid in re.findall(r"with pid \[(\d+)\]", out)]
    assert len(node_pids) == 4, started
    for pid in [first.pid, second.pid, *node_pids]:
        _kill(pid)
    first.wait(timeout=10)
    second.wait(timeout=10)
    wait_for(lambda: not any(_alive(pid) for pid in node_pids), 30, what="the nodes to end")
    third = procs.start([*CATKINPY, "launch", str(launch)])
    third.wait_output(r"process\[camera-1\]: started with pid", timeout=30)
    assert "already run" not in third.output()


def _daemon_view_complete() -> bool:
    from catkinpy.ros.daemon import client
    from catkinpy.ros.daemon.address import daemon_address
    from catkinpy.ros.graph.dump import GraphDump

    dump = GraphDump.from_json(client.graph_reply(daemon_address(), start=False))
    return dump.complete and dump.snapshot.nodes.count("/camera") == 2


def _kill(pid: int) -> None:
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _alive(pid: int) -> bool:
    """Whether `pid` runs (a zombie, waiting for its parent, does not)."""
    try:
        with open(f"/proc/{pid}/stat", encoding="utf-8") as stat:
            return stat.read().rpartition(") ")[2].split()[0] != "Z"
    except FileNotFoundError:
        return False
