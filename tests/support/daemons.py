"""Ending the graph daemons a test's commands started (by their pids)."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

from catkinpy.ros.daemon.address import (
    NAME_PREFIX,
    address_domain,
    running_addresses,
    runtime_folder,
)
from catkinpy.ros.daemon.client import DAEMON_MODULE, stop_daemon


def domain_daemons(domain: int) -> list[str]:
    """This user's daemon addresses on `domain` (any discovery settings)."""
    return [a for a in running_addresses() if address_domain(a) == str(domain)]


def _daemon_processes(domain: int) -> list[int]:
    """Daemon processes of ours for `domain`, listening yet or not (one that
    `run` started in the background may still be coming up)."""
    mine = f"{runtime_folder()}/{NAME_PREFIX}{domain}-".encode()
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            args = (entry / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if DAEMON_MODULE.encode() in args and any(a.startswith(mine) for a in args):
            found.append(int(entry.name))
    return found


def stop_domain_daemons(domain: int) -> list[int]:
    """Stop every daemon of ours on `domain` (each test has its own); their pids."""
    stopped = [pid for a in domain_daemons(domain) if (pid := stop_daemon(a)) is not None]
    for pid in _daemon_processes(domain):
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                break
            end = time.monotonic() + 3.0
            while os.path.exists(f"/proc/{pid}") and time.monotonic() < end:
                time.sleep(0.01)
        stopped.append(pid)
    return stopped
