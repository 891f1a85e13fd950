"""The supervisor's state and its basic moves, shared by the loop
(supervised.py) and the stop sequence (stopping.py): the processes and
their groups, the console lines, seeing a process end and reaping it."""

from __future__ import annotations

import subprocess
from collections.abc import Callable
from dataclasses import dataclass

from catkinpy.launch.console import Console
from catkinpy.launch.log_files import RunFiles
from catkinpy.launch.output_pipes import OutputPumps
from catkinpy.launch.spawn import ProcessSpec
from catkinpy.launch.tree_guard import TreeGuard
from catkinpy.process_groups import poll_group, signal_group

PERIOD = 0.05  # seconds between checks of the processes (roslaunch: 0.1)


@dataclass
class SupervisedProcess:
    spec: ProcessSpec
    popen: subprocess.Popen[bytes] | None = None
    pipe: int | None = None
    restart_at: float | None = None
    ended: bool = False  # for good: no restart coming
    runs: int = 0
    started_at: float = 0.0  # time.monotonic() of the current run's start
    quick_deaths: int = 0  # in a row (respawn.py)


class SupervisorBase:
    def __init__(
        self,
        sigint_timeout: float,
        sigterm_timeout: float,
        console: Console,
        files: RunFiles | None,
    ) -> None:
        self.sigint_timeout = sigint_timeout
        self.sigterm_timeout = sigterm_timeout
        self.console = console
        self.files = files
        self.bold = False  # roslaunch's bold and red lines (a terminal)
        # Polled while supervising: True stops the launch (for callers
        # running it without signals, e.g. from another thread; then the
        # processes start without the kernel's death signal, which is only
        # safe to set from a single-threaded process: process_groups.py).
        self.should_stop: Callable[[], bool] | None = None
        # Polled while supervising: lines to print on stderr (warnings found
        # by a look-out thread, printed from the loop's own thread).
        self.notices: Callable[[], list[str]] | None = None
        # Called once every node is started: work that would compete with
        # their start-up for the cores waits for it (the graph daemon's start).
        self.after_start: Callable[[], None] | None = None
        self.failed = False  # the exit status is 1
        self.errors: list[str] = []  # "Shutdown errors:" lines
        self.stop_requests = 0
        self.procs: list[SupervisedProcess] = []
        # Groups of processes not reaped yet: only those may be signalled.
        self.groups: set[int] = set()
        self.pumps = OutputPumps()
        # The nodes' whole trees, the watchdog, dead processes' shared memory.
        self.guard = TreeGuard(files.supervisor_log if files else None, self._log_only)

    # -- console ---------------------------------------------------------
    def out(self, text: str, bold: bool = False) -> None:
        line = text + "\n"
        shown = f"\033[1m{text}\033[0m\n" if bold and self.bold else line
        self.console.out(shown)
        for log in self.console.log:
            log(line)

    def err(self, text: str) -> None:
        line = text + "\n"
        self.console.err(f"\033[31m{text}\033[0m\n" if self.bold else line)  # roslaunch's red
        for log in self.console.log:
            log(line)

    def _exit_code(self, proc: SupervisedProcess) -> int | None:
        """`proc`'s exit status once it has ended, None while it runs (or
        never ran). The end is seen before the reap, its group SIGKILLed
        then (process_groups.poll_group), and the group is no longer ours;
        what left the group dies too (tree_guard.py)."""
        if proc.popen is None:
            return None
        code = poll_group(proc.popen)
        if code is not None and proc.popen.pid in self.groups:
            self.groups.discard(proc.popen.pid)
            self.guard.leader_died(proc.popen.pid)
        return code

    def _alive(self, proc: SupervisedProcess) -> bool:
        return proc.popen is not None and self._exit_code(proc) is None

    def start_failed(self, name: str, message: str, hint: str | None = None) -> None:
        self.failed = True
        self.err(f"ERROR: {message}")
        if hint:
            self.err(f"hint: {hint}")

    def request_stop(self) -> None:
        self.stop_requests += 1

    def _log_only(self, text: str) -> None:
        for log in self.console.log:
            log(text + "\n")

    def _flush_console(self) -> None:
        if self.console.flush is not None:
            self.console.flush()

    def _signal(self, proc: SupervisedProcess, sig: int) -> None:
        if proc.popen is not None:
            signal_group(proc.popen, sig)  # not once reaped: the pid may be reused

    def _reap(self, proc: SupervisedProcess) -> int:
        assert proc.popen is not None
        if proc.pipe is not None:
            self.pumps.drain(proc.pipe)
            proc.pipe = None
        code = proc.popen.wait()
        self.groups.discard(proc.popen.pid)
        proc.popen = None
        return code
