"""The service clients the graph daemon keeps from one job to the next
(daemon/seats.py): a node restarted under its name answers afresh, and a
client whose server left is dropped, so that no stopped node's service
stays listed because of the daemon and a call of it fails as it did."""

from __future__ import annotations

import signal

import pytest

from tests.cli.test_daemon_verbs import _served, _start_daemon, both_ways
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy, start_server, start_talker
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(300)]


def _daemon_clients(graph: GraphProbe, service: str) -> list[str]:
    """The daemon's nodes holding a client of `service`."""
    graph.spin_for(0.05)
    holders = []
    for name, namespace in graph.node.get_node_names_and_namespaces():
        if not name.startswith("_catkinpy_daemon_"):
            continue
        try:
            clients = graph.node.get_client_names_and_types_by_node(name, namespace)
        except Exception:  # noqa: BLE001 - the node left between listing and asking
            continue
        if any(found == service for found, _types in clients):
            holders.append(name)
    return holders


def _served_get(env: dict[str, str], name: str) -> str:
    before = _served(env)
    result = catkinpy(env, "param", "get", name)
    assert result.code == 0, result.err
    assert _served(env) == before + 1, "not served by the daemon"
    return result.out


@pytest.mark.parametrize("stop", ["interrupt", "kill"])
def test_a_node_restarted_under_its_name_answers_afresh(
    stop: str, procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    talker = start_talker(procs, "rate:=10.0")
    graph.wait_for_node("/talker", timeout=20)
    _start_daemon(ros_env)
    assert _served_get(ros_env, "/talker/rate") == "10.0\n"
    # The probe learns of the daemon's client by discovery, after the call.
    graph.wait_for_condition(lambda: _daemon_clients(graph, "/talker/get_parameters"), 5,
                             "the daemon to keep its client")  # fmt: skip
    if stop == "kill":  # its endpoints stay known until its lease ends
        talker.signal(signal.SIGKILL)
        talker.wait()
    else:
        talker.stop()
    start_talker(procs, "rate:=7.0")
    graph.wait_for_condition(lambda: "/talker/rate" in catkinpy(
        ros_env, "param", "list", "--no-daemon").out.split(), 20, "the new /talker")  # fmt: skip
    assert _served_get(ros_env, "/talker/rate") == "7.0\n"
    assert both_ways(ros_env, "param", "get", "/talker/rate").out == "7.0\n"


def test_a_service_that_went_away_fails_as_before(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    server = start_server(procs)
    graph.wait_for_condition(lambda: "/server/save" in graph.services(), 20, "/server/save")
    _start_daemon(ros_env)
    assert both_ways(ros_env, "service", "call", "/server/save").code == 0
    graph.wait_for_condition(lambda: _daemon_clients(graph, "/server/save"), 5,
                             "the daemon to keep its client")  # fmt: skip
    server.stop()
    # Nothing of the daemon's keeps the service listed, here or in another process.
    graph.wait_for_condition(lambda: not _daemon_clients(graph, "/server/save"), 5,
                             "the daemon to drop its client of /server/save")  # fmt: skip
    graph.wait_for_condition(lambda: "/server/save" not in graph.services(), 10,
                             "/server/save to leave the graph")  # fmt: skip
    assert "/server/save" not in catkinpy(ros_env, "service", "list").out.split()
    gone = both_ways(ros_env, "service", "call", "/server/save")
    assert gone.code == 1 and "/server/save" in gone.err


def test_a_killed_servers_client_is_dropped_before_its_lease_ends(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    server = start_server(procs)
    graph.wait_for_condition(lambda: "/server/save" in graph.services(), 20, "/server/save")
    _start_daemon(ros_env)
    assert both_ways(ros_env, "service", "call", "/server/save").code == 0
    server.signal(signal.SIGKILL)
    server.wait()
    # The lease is 10 s (the profile catkinpy ships); the daemon sees the process gone.
    graph.wait_for_condition(lambda: not _daemon_clients(graph, "/server/save"), 5,
                             "the daemon to drop its client of the killed server")  # fmt: skip
