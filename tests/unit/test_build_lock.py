"""The make lock: a second holder waits, told once, until the first ends."""

from __future__ import annotations

import subprocess
import sys
import threading
from pathlib import Path

from catkinpy.workspace.build_lock import LOCK_NAME, build_lock
from tests.support.procs import wait_for

_HOLDER = """
import fcntl, os, sys, time
fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT)
fcntl.flock(fd, fcntl.LOCK_EX)
print("locked", flush=True)
sys.stdin.readline()
"""


def test_second_make_waits_for_the_first(tmp_path: Path) -> None:
    build = tmp_path / "build"
    build.mkdir()
    holder = subprocess.Popen(
        [sys.executable, "-c", _HOLDER, str(build / LOCK_NAME)],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
    )
    try:
        assert holder.stdout is not None and holder.stdin is not None
        assert holder.stdout.readline() == "locked\n"
        waits: list[str] = []
        acquired = threading.Event()

        def second() -> None:
            with build_lock(build, on_wait=lambda: waits.append("wait")):
                acquired.set()

        thread = threading.Thread(target=second)
        thread.start()
        wait_for(lambda: waits, 10, what="the second make to report waiting")
        assert not acquired.is_set()
        holder.stdin.write("\n")
        holder.stdin.flush()
        thread.join(10)
        assert acquired.is_set()
        assert waits == ["wait"]
    finally:
        holder.kill()
        holder.wait()


def test_free_lock_does_not_wait(tmp_path: Path) -> None:
    waits: list[str] = []
    with build_lock(tmp_path / "build", on_wait=lambda: waits.append("wait")):
        pass
    with build_lock(tmp_path / "build", on_wait=lambda: waits.append("wait")):
        pass
    assert waits == []
    assert (tmp_path / "build" / LOCK_NAME).is_file()
