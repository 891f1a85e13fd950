"""Fixtures shared by all tests.

ROS tests get their own ROS_DOMAIN_ID (unique per test and xdist worker),
localhost-only discovery, a private HOME and ROS_HOME, and a ProcessGroup
that ends every process they start.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from pathlib import Path

import pytest

from catkinpy.interfaces.bundled_cache import CACHE_VAR
from catkinpy.resources import fastdds_profile
from catkinpy.ros.daemon.address import NO_DAEMON_VAR
from catkinpy.ros.nodes.environment import PROFILE_VARS, node_environment
from tests.support.daemons import stop_domain_daemons
from tests.support.graph import GraphProbe
from tests.support.procs import ProcessGroup
from tests.support.ros_domain import next_domain_id, release_domain
from tests.support.shm import remove_dead_shm

REPO = Path(__file__).resolve().parent.parent
# Tests without a domain of their own (fake programs under `catkinpy run`, CLI
# errors) must not start graph daemons on the developer's own ROS_DOMAIN_ID;
# `ros_env` turns the daemon back on for the tests that have one.
os.environ[NO_DAEMON_VAR] = "1"


# A suite started as a background job of a shell without job control (`make
# test &` in a script, some CI runners) inherits SIGINT ignored, and so does
# every process it starts: Ctrl-C tests then time out (seen: 9 failures, node
# and CLI processes deaf to SIGINT). Python's own default, as in a terminal.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """Once per run (the xdist controller, or a plain run): remove the shared
    memory of the nodes the tests killed on purpose."""
    if not hasattr(session.config, "workerinput"):
        remove_dead_shm()


@pytest.fixture(scope="session", autouse=True)
def catkinpy_cache(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """One catkinpy cache for the whole run, shared by the xdist workers (the
    tests' fresh HOMEs would each build tf2_msgs again when a simulated
    ROSbot starts; interfaces/bundled_cache.py builds once, under a lock)."""
    base = tmp_path_factory.getbasetemp()
    folder = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "catkinpy-cache"
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv(CACHE_VAR, str(folder))
        yield folder


@pytest.fixture
def home(tmp_path: Path) -> Path:
    """A fresh HOME for the test."""
    path = tmp_path / "home"
    path.mkdir()
    return path


@pytest.fixture
def ros_env(home: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[dict[str, str]]:
    """Environment for processes of one ROS test: own domain, localhost only.
    Also applied to this process, so in-process rclpy joins the same domain.
    The graph daemon a read-only verb started on the domain ends with the test."""
    domain = next_domain_id()
    values = {
        "ROS_DOMAIN_ID": str(domain),
        "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
        "HOME": str(home),
        "ROS_HOME": str(home / ".ros"),
    }
    for key, value in values.items():
        monkeypatch.setenv(key, value)
    # The in-process probe (fixture `graph`) discovers like the CLI and nodes do.
    if not any(os.environ.get(var) for var in PROFILE_VARS):
        monkeypatch.setenv(PROFILE_VARS[0], str(fastdds_profile()))
    for key in ("ROS_PACKAGE_PATH", "CATKINPY_WORKSPACES", NO_DAEMON_VAR):
        monkeypatch.delenv(key, raising=False)
    try:
        yield node_environment(dict(os.environ))
    finally:
        stop_domain_daemons(domain)
        release_domain(domain)


PROCESSES = pytest.StashKey[ProcessGroup]()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Iterator[None]:
    """A failing test's report carries what its processes printed (their
    log files are in a tmp folder that does not outlive later runs)."""
    outcome = yield
    report = outcome.get_result()  # type: ignore[attr-defined]
    group = item.stash.get(PROCESSES, None)
    if report.failed and group is not None:
        for proc in group.procs:
            state = proc.popen.poll()
            title = f"{' '.join(proc.argv)} ({'running' if state is None else f'exit {state}'})"
            report.sections.append((title, proc.output()[-4000:]))


@pytest.fixture
def procs(
    request: pytest.FixtureRequest, tmp_path: Path, ros_env: dict[str, str]
) -> Iterator[ProcessGroup]:
    log_dir = tmp_path / "proc-logs"
    log_dir.mkdir()
    group = ProcessGroup(log_dir, ros_env)
    request.node.stash[PROCESSES] = group
    try:
        yield group
    finally:
        group.stop_all()


@pytest.fixture
def graph(ros_env: dict[str, str]) -> Iterator[GraphProbe]:
    probe = GraphProbe(int(ros_env["ROS_DOMAIN_ID"]))
    try:
        yield probe
    finally:
        probe.close()
