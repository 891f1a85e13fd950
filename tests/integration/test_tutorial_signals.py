"""`tutorial check` and `tutorial watch` killed by SIGTERM or SIGHUP (the
terminal closed) in the middle of a check: no process of the check stays
behind (camera, image saver, the learner's node, the graph probe) and the
check's temporary folder is removed. Killed with SIGKILL, its processes
still end (the parent-death signal); only the folder stays."""

from __future__ import annotations

import os
import signal
import sys
from pathlib import Path

import pytest

from catkinpy.tutorial.steps import find_step
from tests.integration.test_tutorial_steps import STEPS, check_env, workspace_at
from tests.support.procs import ProcessGroup, wait_for


def cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def running(pid: int) -> bool:
    """Alive and not a zombie (an orphan waiting for init to reap it)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False


def descendants(pid: int) -> set[int]:
    found: set[int] = set()
    todo = [pid]
    while todo:
        for children in Path(f"/proc/{todo.pop()}/task").glob("*/children"):
            try:
                pids = [int(child) for child in children.read_text().split()]
            except OSError:
                continue
            todo += [child for child in pids if child not in found]
            found.update(pids)
    return found


def left_behind(recorded: set[int], marker: str) -> dict[int, str]:
    """Recorded processes still running, and any process naming `marker`."""
    named = {int(p.name) for p in Path("/proc").iterdir() if p.name.isdigit()}
    named = {pid for pid in named if marker in cmdline(pid) and pid != os.getpid()}
    return {pid: cmdline(pid) for pid in recorded | named if running(pid)}


@pytest.mark.ros
@pytest.mark.timeout(120)
@pytest.mark.parametrize(
    ("command", "step_id", "sig"),
    [
        ("check", "04_subscribe", signal.SIGTERM),
        ("watch", "07_service_client", signal.SIGHUP),
        ("check", "04_subscribe", signal.SIGKILL),
    ],
)
def test_a_signalled_check_leaves_no_process_and_no_folder(
    command: str,
    step_id: str,
    sig: signal.Signals,
    home: Path,
    tmp_path: Path,
    ros_env: dict[str, str],
    procs: ProcessGroup,
) -> None:
    step = find_step(step_id, STEPS)
    workspace = workspace_at(step, home)
    tmp = tmp_path / "tmp"  # where the check's temporary folder goes
    tmp.mkdir()
    env = {**check_env(ros_env), "TMPDIR": str(tmp)}
    run = procs.start(
        [sys.executable, "-m", "catkinpy", "tutorial", command, str(step.number)],
        cwd=workspace, env=env,
    )  # fmt: skip
    wanted = ["astra_launch/nodes/camera.py", str(workspace)]
    if step.number >= 7:
        wanted.append("image_view/nodes/image_saver.py")

    def all_started() -> set[int] | None:
        children = descendants(run.pid)
        lines = [cmdline(child) for child in children]
        return children if all(any(w in line for line in lines) for w in wanted) else None

    # The set seen at the moment all were up (the check restarts the learner's
    # node between its checks, so asking again could miss one).
    found = wait_for(
        lambda: all_started() or run.popen.poll() is not None, 90, what="the check's nodes"
    )
    assert run.popen.poll() is None, run.output()
    assert isinstance(found, set) and found, run.output()
    recorded: set[int] = found
    assert list(tmp.glob("catkinpy-tutorial-*")), "the check's folder is not where expected"

    try:
        os.kill(run.pid, sig)
        run.wait(timeout=20)  # SIGINT, SIGTERM then SIGKILL each node: a few seconds at most
        try:
            wait_for(lambda: not left_behind(recorded, str(tmp_path)), 5)
        except AssertionError:
            pass
        assert left_behind(recorded, str(tmp_path)) == {}
        if sig != signal.SIGKILL:
            assert list(tmp.glob("catkinpy-tutorial-*")) == []
            assert "Traceback" not in run.output()
    finally:  # not even a failing run may leave them to the next tests
        for pid in left_behind(recorded, str(tmp_path)):
            os.kill(pid, signal.SIGKILL)
