"""Another local user and the graph daemon (issue 19 item 10): they cannot
connect to it (flood it, read the graph through it), nor put anything in
its folder, and a folder they made first in its place is reported as
theirs. Users created by the test and removed after; root only."""

from __future__ import annotations

import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import time
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from catkinpy.ros.daemon import address as daemon_address_module
from catkinpy.ros.daemon.address import DaemonSquatted, check_folder, daemon_address
from catkinpy.ros.daemon.client import daemon_status
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy, start_talker
from tests.support.procs import ProcessGroup

pytestmark = [
    pytest.mark.ros,
    pytest.mark.timeout(180),
    pytest.mark.skipif(os.geteuid() != 0, reason="creating users needs root"),
]


@pytest.fixture
def other_user() -> Iterator[int]:
    """The uid of a user made for this test (removed afterwards)."""
    name = f"ckpy{uuid.uuid4().hex[:8]}"
    subprocess.run(["useradd", "--no-create-home", "--shell", "/usr/sbin/nologin", name],
                   check=True, capture_output=True)  # fmt: skip
    try:
        yield pwd.getpwnam(name).pw_uid
    finally:
        subprocess.run(["userdel", name], check=False, capture_output=True)


def as_user(uid: int, action: Callable[[], object]) -> str:
    """Run `action` in a child process that became `uid`; what it returned
    or raised, as text (the interpreter is not reachable for that user, so a
    fork of this one, with what it needs loaded)."""
    with tempfile.TemporaryFile("w+") as result:
        pid = os.fork()
        if pid == 0:  # the child: never returns into pytest
            try:
                os.setgroups([])
                os.setgid(uid)
                os.setuid(uid)
                try:
                    text = f"ok {action()!r}"
                except BaseException as error:  # noqa: BLE001 - reported to the parent
                    text = f"{type(error).__name__}: {error}"
                result.write(text)
                result.flush()
            finally:
                os._exit(0)
        os.waitpid(pid, 0)
        result.seek(0)
        return result.read()


def test_another_user_cannot_reach_or_fill_the_daemons_folder(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], other_user: int
) -> None:
    start_talker(procs)
    graph.wait_for_node("/talker")
    assert catkinpy(ros_env, "daemon", "start").code == 0
    address = daemon_address(ros_env)
    folder = Path(address).parent
    assert folder.stat().st_mode & 0o777 == 0o700

    def connect() -> object:
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        sock.connect(address)
        return sock.recv(10)

    assert as_user(other_user, connect).startswith("PermissionError")
    assert as_user(other_user, lambda: os.listdir(folder)).startswith("PermissionError")
    planted = folder / "graph-0-planted.sock"
    assert as_user(other_user, lambda: planted.write_text("x")).startswith("PermissionError")

    def flood() -> object:  # a connect loop, as issue 19 tried
        refused = 0
        end = time.monotonic() + 3.0
        while time.monotonic() < end:
            try:
                connect()
            except PermissionError:
                refused += 1
        return refused

    before = daemon_status(address)
    assert before is not None
    pid = os.fork()
    if pid == 0:
        try:
            as_user(other_user, flood)
        finally:
            os._exit(0)
    try:
        listed = catkinpy(ros_env, "node", "list")
    finally:
        os.waitpid(pid, 0)
    assert listed.code == 0 and "/talker" in listed.out.split()
    after = daemon_status(address)
    # Answered by the daemon (not by joining the graph itself), flood or not.
    assert after is not None and int(after["requests"]) == int(before["requests"]) + 1


def test_a_folder_made_by_another_user_is_reported_as_theirs(
    ros_env: dict[str, str], other_user: int
) -> None:
    # The victim is a user of its own too: root's folder may be in use by other tests.
    victim = other_user
    name = f"ckpy{uuid.uuid4().hex[:8]}"
    subprocess.run(["useradd", "--no-create-home", "--shell", "/usr/sbin/nologin", name],
                   check=True, capture_output=True)  # fmt: skip
    try:
        squatter = pwd.getpwnam(name).pw_uid
        squatted = Path(f"/tmp/catkinpy-{victim}")
        assert not squatted.exists()
        assert as_user(squatter, lambda: squatted.mkdir(mode=0o777)) == "ok None"
        try:
            env = {k: v for k, v in ros_env.items() if k != "XDG_RUNTIME_DIR"}

            def look() -> object:
                folder = daemon_address_module.runtime_folder(env)
                try:
                    check_folder(folder, create=True)
                except DaemonSquatted as squat:
                    return str(squat)
                return "not reported"

            said = as_user(victim, look)
            assert said.startswith("ok ")
            assert f"{squatted} belongs to user {name} (uid {squatter}), not to you" in said
        finally:
            squatted.rmdir()
    finally:
        subprocess.run(["userdel", name], check=False, capture_output=True)


def test_a_squatted_folder_is_reported_by_the_commands(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], other_user: int,
) -> None:
    start_talker(procs)
    graph.wait_for_node("/talker")
    runtime = Path(tempfile.mkdtemp(prefix="ckpy-run-", dir="/tmp"))  # short: a socket path
    try:
        (runtime / "catkinpy").mkdir()
        os.chown(runtime / "catkinpy", other_user, other_user)  # as if made by that user
        env = dict(ros_env, XDG_RUNTIME_DIR=str(runtime))
        status = catkinpy(env, "daemon", "status")
        assert status.code == 1
        assert f"{runtime / 'catkinpy'} belongs to user" in status.err
        assert "hint: that folder is not yours" in status.err
        listed = catkinpy(env, "node", "list")
        assert listed.code == 0 and "/talker" in listed.out.split()
        assert "warning:" in listed.err and "answering without the graph daemon" in listed.err
        echoed = catkinpy(env, "topic", "echo", "-n", "1", "/counter")
        assert echoed.code == 0 and echoed.out.startswith("data: ")
        assert "belongs to user" in echoed.err
    finally:
        shutil.rmtree(runtime)
