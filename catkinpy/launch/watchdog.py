"""The launch's watchdog: a small process that outlives the supervisor and,
when the supervisor ends without saying it is done (`kill -9`, a crash),
kills what the launch left running and removes its shared memory.

    python -m catkinpy.launch.watchdog --parent PID [--log FILE]

Why a watchdog. The kernel's death signal (PR_SET_PDEATHSIG, set on every
node: process_groups.py) reaches the supervisor's direct children only; a
node's own forked children are reparented to init and run on. A subreaper
(PR_SET_CHILD_SUBREAPER) dies with the supervisor, so it cannot help when
the supervisor is the one killed, and a cgroup needs delegation an ordinary
user often does not have (no systemd user session in a container or over
ssh). A watchdog needs neither root nor systemd: it reads the supervisor's
messages on a pipe, and end of file without "done" means the supervisor
died. It runs in a session of its own, so the terminal's Ctrl-C and hang-up
do not reach it.

What it knows, from the supervisor: every session it started (each node is
the leader of one: process_groups.start_in_session; given with the leader's
start time), sessions that ended, and the processes a node's tree moved out
of its session (setsid(), a daemonizing child: tree_guard.py reports those
it has seen, by pid and start time). On the supervisor's death it SIGKILLs
the members of those sessions and those processes, and anything below them,
again until none is left (a process forking while killed), then removes the
Fast DDS files they owned (catkinpy/ros/dds/shm.py) and notes it in the
launch's log.

Limits, said here once: a session id is a pid; once every member of a
session has ended that pid may be handed out again, and a process that made
itself a session leader with it within the moment between the supervisor's
death and the sweep would be taken for the launch's. A process that left
its session less than a second before the supervisor's death (between two
looks of tree_guard) is not known, and escapes.
"""

from __future__ import annotations

import argparse
import os
import select
import signal
import subprocess
import sys
import time
from collections.abc import Iterable
from contextlib import suppress
from pathlib import Path

from catkinpy.process_tree import ProcessInfo, all_processes, process_info, signal_exact

MODULE = "catkinpy.launch.watchdog"
SWEEP_TIME = 3.0  # at most this long killing and waiting for the killed to end
SWEEP_PERIOD = 0.02
DONE_WAIT = 2.0  # for the watchdog to take the last line, then to exit


class Watchdog:
    """The supervisor's side: starts the watchdog, tells it what to guard.
    Writing never blocks (a watchdog that stopped reading is ignored)."""

    def __init__(self, log: Path | None) -> None:
        argv = [sys.executable, "-m", MODULE, "--parent", str(os.getpid())]
        if log is not None:
            argv += ["--log", str(log)]
        self.popen: subprocess.Popen[bytes] | None = subprocess.Popen(
            argv, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True, close_fds=True,
        )  # fmt: skip
        assert self.popen.stdin is not None
        self._fd: int | None = self.popen.stdin.fileno()
        os.set_blocking(self._fd, False)  # our own pipe: no one else shares the flag

    def _say(self, line: str) -> None:
        if self._fd is None:
            return
        try:
            os.write(self._fd, (line + "\n").encode())
        except OSError:  # gone, or not reading: the guard is best effort
            pass

    def session(self, leader: ProcessInfo) -> None:
        self._say(f"session {leader.sid} {leader.starttime}")

    def ended(self, sid: int) -> None:
        self._say(f"ended {sid}")

    def process(self, info: ProcessInfo) -> None:
        self._say(f"process {info.pid} {info.starttime}")

    def done(self) -> None:
        """Everything is stopped: the watchdog exits without acting."""
        if self.popen is None:
            return
        assert self.popen.stdin is not None
        if self._fd is not None:
            # Unlike the other lines this one must arrive (else the watchdog
            # sweeps for nothing): wait, bounded, for room in the pipe.
            with suppress(OSError, ValueError):
                select.select([], [self._fd], [], DONE_WAIT)
        self._say("done")
        self._fd = None
        self.popen.stdin.close()
        try:
            self.popen.wait(timeout=DONE_WAIT)
        except subprocess.TimeoutExpired:
            self.popen.kill()
            self.popen.wait()
        self.popen = None


# -- the watchdog process -----------------------------------------------------


def _targets(sessions: dict[int, int], processes: dict[int, int]) -> list[ProcessInfo]:
    everyone = [p for p in all_processes() if p.running and p.pid != os.getpid()]
    chosen = {
        p.pid: p
        for p in everyone
        if (p.sid in sessions and p.starttime >= sessions[p.sid])
        or processes.get(p.pid) == p.starttime
    }
    # And whatever those started (setsid() children of a chosen process).
    grown = True
    while grown:
        grown = False
        for p in everyone:
            if p.pid not in chosen and p.ppid in chosen:
                chosen[p.pid] = p
                grown = True
    return list(chosen.values())


def sweep(sessions: dict[int, int], processes: dict[int, int]) -> int:
    """SIGKILL the guarded processes until none runs (or SWEEP_TIME passes);
    how many were killed."""
    killed: set[tuple[int, int]] = set()
    deadline = time.monotonic() + SWEEP_TIME
    while time.monotonic() < deadline:
        targets = _targets(sessions, processes)
        if not targets:
            break
        for target in targets:
            if signal_exact(target.pid, target.starttime, signal.SIGKILL):
                killed.add((target.pid, target.starttime))
        time.sleep(SWEEP_PERIOD)
    _wait_ended(killed, deadline)
    return len(killed)


def _wait_ended(killed: Iterable[tuple[int, int]], deadline: float) -> None:
    """Until the killed have released their files (a zombie has)."""
    left = set(killed)
    while left and time.monotonic() < deadline:
        left = {
            (pid, start)
            for pid, start in left
            if (info := process_info(pid)) is not None and info.starttime == start and info.running
        }
        if left:
            time.sleep(SWEEP_PERIOD)


def _log(path: str | None, text: str) -> None:
    if not path:
        return
    try:
        with open(path, "a", encoding="utf-8") as log:
            log.write(text + "\n")
    except OSError:
        pass


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="catkinpy-launch-watchdog")
    parser.add_argument("--parent", type=int, required=True)
    parser.add_argument("--log", default=None)
    args = parser.parse_args(argv)
    for signum in (signal.SIGINT, signal.SIGHUP, signal.SIGPIPE):
        signal.signal(signum, signal.SIG_IGN)
    sessions: dict[int, int] = {}
    processes: dict[int, int] = {}
    done = False
    for raw in sys.stdin.buffer:
        words = raw.decode(errors="replace").split()
        try:
            if words[:1] == ["session"]:
                sessions[int(words[1])] = int(words[2])
            elif words[:1] == ["ended"]:
                sessions.pop(int(words[1]), None)
            elif words[:1] == ["process"]:
                processes[int(words[1])] = int(words[2])
            elif words == ["done"]:
                done = True
        except (IndexError, ValueError):
            continue
    if done:
        return 0
    killed = sweep(sessions, processes)
    from catkinpy.ros.dds.shm import remove_ownerless_at_last

    # The launch may have been killed just after a node started: its files
    # can be too young to judge at the first look.
    removed = remove_ownerless_at_last()
    _log(args.log, f"[watchdog] the launch (pid {args.parent}) ended without stopping its "
                   f"processes: killed {killed}, removed {removed.segments} shared-memory "
                   f"segments and {removed.ports} ports ({removed.bytes} bytes)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
