"""`catkinpy node list / info / ping` against real node processes."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.support.graph import GraphProbe
from tests.support.inspect_graph import (
    catkinpy,
    start_node,
    start_server,
    start_talker,
    wait_in_graph,
)
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]


@pytest.fixture
def two_nodes(procs: ProcessGroup, graph: GraphProbe) -> None:
    start_talker(procs)
    start_server(procs)
    wait_in_graph(graph, "/talker", "/server")


def test_node_list_names_every_running_node(
    two_nodes: None, ros_env: dict[str, str], graph: GraphProbe
) -> None:
    probe = graph.node_names()  # the test's own probe node is part of the graph too
    for _ in range(5):  # every try must be complete: no retry to hide a partial answer
        result = catkinpy(ros_env, "node", "list")
        assert result.code == 0, result.err
        assert result.out.splitlines() == sorted(probe)
        assert result.err == ""


def test_node_info_prints_rosnode_sections(two_nodes: None, ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "node", "info", "talker")
    assert result.code == 0, result.err
    assert result.out.startswith("-" * 80 + "\nNode [/talker]\nPublications: \n")
    assert " * /counter [std_msgs/UInt8]\n" in result.out
    assert " * /rosout [rcl_interfaces/Log]\n" in result.out
    assert "\nSubscriptions: \n * /listen [std_msgs/UInt8]\n" in result.out
    assert "\nServices: \n" in result.out
    assert " * /talker/get_parameters\n" in result.out

    server = catkinpy(ros_env, "node", "info", "/server")
    assert "\nSubscriptions: None\n" in server.out
    assert " * /server/saved_images\n" in server.out


def test_node_info_unknown_node_lists_close_matches(
    two_nodes: None, ros_env: dict[str, str]
) -> None:
    result = catkinpy(ros_env, "node", "info", "/talkr")
    assert result.code == 1
    assert result.out == ""
    assert result.err.splitlines() == [
        "catkinpy node info: error: unknown node [/talkr]",
        "hint: did you mean /talker?",
    ]


def test_node_ping_reports_round_trips(two_nodes: None, ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "node", "ping", "-c", "2", "server")
    assert result.code == 0, result.err
    lines = result.out.splitlines()
    assert lines[:2] == ["rosnode: node is [/server]", "pinging /server with a timeout of 3.0s"]
    assert len(lines) == 5
    for line in lines[2:4]:
        match = re.fullmatch(r"reply from /server\ttime=(\d+\.\d{6})ms", line)
        assert match and 0 < float(match.group(1)) < 1000
    assert re.fullmatch(r"ping average: \d+\.\d{6}ms", lines[4])


def test_node_ping_unknown_node(ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "node", "ping", "-c", "1", "/nobody")
    assert result.code == 1
    assert "catkinpy node ping: error: unknown node [/nobody]" in result.err
    assert "Traceback" not in result.err


def test_local_participants_counts_live_processes(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    """The settle-wait's completeness signal: RTPS ports bound per participant."""
    from catkinpy.ros.dds.participants import local_participants

    domain = int(ros_env["ROS_DOMAIN_ID"])
    assert local_participants(domain) == 1  # the test's own probe
    talker = start_talker(procs)
    assert local_participants(domain) == 2
    talker.stop()
    assert local_participants(domain) == 1


def test_graph_is_complete_only_with_every_participants_node_names(
    graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    """A participant of two nodes (the graph daemon's while it runs a job:
    its node and the job's) must not make up for another whose node names
    are still on the way: counting names, a graph just joined was complete
    without the probe's node 7 times in 8 (and `param list` through a
    just-started daemon left the probe out)."""
    import rclpy

    from catkinpy.ros.graph.live import Graph

    probe = f"/test_probe_{ros_env['ROS_DOMAIN_ID']}"
    for _join in range(3):  # each join is a fresh race
        with Graph("daemon") as joined:
            job_node = rclpy.create_node(
                "_catkinpy_daemon_job", context=joined.context,
                start_parameter_services=False, enable_rosout=False,
            )  # fmt: skip
            try:
                assert joined.wait_until(joined.names_complete, 10)
                assert probe in joined.snapshot().nodes
            finally:
                job_node.destroy_node()  # type: ignore[no-untyped-call]


def test_in_process_run_returns_instead_of_exiting(
    two_nodes: None, capsys: pytest.CaptureFixture[str]
) -> None:
    """The quick exit after a graph command is only for the catkinpy process
    itself: a program calling run() (this test) gets its return value."""
    from catkinpy.cli.app import run

    assert run(["node", "list"]) == 0
    out, err = capsys.readouterr()
    assert {"/server", "/talker"} <= set(out.splitlines())
    assert err == ""
    assert run(["topic", "echo", "-n", "1", "/counter"]) == 0
    assert capsys.readouterr().out.startswith("data: ")


def test_node_info_prints_pid_and_connections(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    talker = start_talker(procs)
    # A second talker named /listener that hears the first one's /counter.
    start_node(procs, "publisher.py", "-r", "__node:=listener", "-r", "listen:=/counter",
               "-r", "counter:=/other")
    wait_in_graph(graph, "/talker", "/listener")
    graph.wait_for_condition(
        lambda: graph.node.get_subscriptions_info_by_topic("/counter"), 10, "/listener on /counter"
    )
    result = catkinpy(ros_env, "node", "info", "/talker")
    assert result.code == 0, result.err
    _, _, process = result.out.partition("\nPid: ")
    assert process.startswith(f"{talker.pid}\nConnections:\n")
    assert (" * topic: /counter\n    * to: /listener\n    * direction: outbound\n"
            "    * transport: DDS\n") in process

    listener = catkinpy(ros_env, "node", "info", "/listener", "--no-daemon")
    assert listener.code == 0, listener.err
    assert " * topic: /counter\n    * to: /talker\n    * direction: inbound\n" in listener.out
    assert "\nPid: " in listener.out


def test_fast_dds_messages_go_to_stderr(ros_env: dict[str, str], tmp_path: Path) -> None:
    """The shipped profile sends Fast DDS's own errors to stderr: stdout stays
    what the command prints (here an error is provoked with a transport that
    may use no interface)."""
    from catkinpy.resources import fastdds_profile

    text = fastdds_profile().read_text(encoding="utf-8").replace(
        "<type>UDPv4</type>",
        "<type>UDPv4</type><interfaceWhiteList><address>10.99.99.99</address>"
        "</interfaceWhiteList>",
    )
    profile = tmp_path / "profile.xml"
    profile.write_text(text, encoding="utf-8")
    env = dict(ros_env, FASTRTPS_DEFAULT_PROFILES_FILE=str(profile))
    result = catkinpy(env, "node", "list", "--no-daemon")
    assert result.code == 0, result.err
    assert result.out == ""
    assert "TRANSPORT_UDPV4" in result.err
