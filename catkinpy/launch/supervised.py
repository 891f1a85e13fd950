"""The supervision loop (roslaunch's ProcessMonitor, in one thread): start
processes, pump their output, react to deaths, and stop them all with
SIGINT → SIGTERM → SIGKILL. Works on ProcessSpecs, knows nothing of plans.

Under faults: a node's whole tree is stopped with it, even after a `kill -9`
of the supervisor (tree_guard.py, watchdog.py); the Fast DDS files of ended
processes are removed at the start, after each death and at the end
(catkinpy/ros/dds/shm.py); a node that keeps dying soon after it starts is
restarted less and less often (respawn.py); a stalled console never blocks
the loop (console_streams.py, through Console.flush).
"""

from __future__ import annotations

import os
import subprocess
import time
from collections.abc import Iterable
from typing import IO

from catkinpy.launch.respawn import next_respawn
from catkinpy.launch.spawn import ProcessSpec, start_process
from catkinpy.launch.stop_signals import stop_signals
from catkinpy.launch.stopping import Stopping
from catkinpy.launch.supervisor_state import PERIOD, SupervisedProcess

__all__ = ["Supervisor"]


class Supervisor(Stopping):
    """Runs ProcessSpecs (see SupervisorBase for its settings)."""

    def run(
        self,
        core: ProcessSpec | None,
        nodes: Iterable[ProcessSpec],
        handle_signals: bool = True,
    ) -> int:
        """Start `core` (if any) then `nodes`, supervise until the launch
        ends; returns the exit status."""
        with stop_signals(self.request_stop, handle_signals):
            try:
                self.guard.start()
                self.guard.remove_dead_shm()
                if core is not None:
                    self._launch(SupervisedProcess(core))
                started = 0
                for spec in nodes:
                    if self.stop_requests:
                        break
                    started += self._launch(SupervisedProcess(spec))
                if self.after_start is not None:
                    self.after_start()
                if not self.stop_requests:
                    self._monitor(started, has_core=core is not None)
                self._shutdown()
            finally:
                self._kill_leftovers()
                self.pumps.close_all()
                self.guard.remove_dead_shm(final=True)
                self.guard.close()
                self._flush_console()
        return 1 if self.failed else 0

    def _launch(self, proc: SupervisedProcess) -> int:
        """Start (or restart) `proc`; 1 if it runs."""
        spec = proc.spec
        stdout: int | IO[bytes]
        stderr: int | IO[bytes]
        handles: list[IO[bytes]] = []
        if spec.output == "screen" or self.files is None:
            stdout, stderr = subprocess.PIPE, subprocess.STDOUT
        else:
            mode = "ab" if spec.respawn else "wb"
            handles = [
                open(self.files.stdout_log(spec.name), mode),  # noqa: SIM115
                open(self.files.stderr_log(spec.name), mode),  # noqa: SIM115
            ]
            stdout, stderr = handles
        try:
            proc.popen = start_process(spec, stdout, stderr)
        except OSError as error:
            proc.ended = True
            self.start_failed(
                spec.name, f"cannot launch [{' '.join(spec.argv)}]: {error.strerror or error}",
                "check that the executable exists and is executable (or fix launch-prefix)",
            )  # fmt: skip
            return 0
        finally:
            for handle in handles:
                handle.close()
        if proc not in self.procs:
            self.procs.append(proc)
        proc.runs += 1
        proc.restart_at = None
        proc.started_at = time.monotonic()
        self.groups.add(proc.popen.pid)
        self.guard.started(proc.popen, spec.name)
        if proc.popen.stdout is not None:
            # The pumps read a raw fd of their own; the file object goes.
            proc.pipe = os.dup(proc.popen.stdout.fileno())
            proc.popen.stdout.close()
            proc.popen.stdout = None
            self.pumps.add(proc.pipe, self.console.out)
        self.out(f"process[{spec.name}]: started with pid [{proc.popen.pid}]", bold=True)
        if proc.runs == 1:
            for note in spec.notes:
                self.out(note, bold=True)
            if spec.output != "screen" and self.files is not None and not spec.core:
                self.out(f"[{spec.name}] output in {self.files.log_pattern(spec.name)}")
        return 1

    def _monitor(self, started: int, has_core: bool) -> None:
        if not started:
            if self.failed or not has_core:
                if not self.failed:
                    self.out("No processes to monitor", bold=True)
                return
        while not self.stop_requests:
            self.pumps.wait(PERIOD)
            for notice in self.notices() if self.notices is not None else ():
                self.err(notice)
            self._flush_console()
            if self.should_stop is not None and self.should_stop():
                self.request_stop()
                return
            now = time.monotonic()
            self.guard.look(now)
            for proc in list(self.procs):
                if self._exit_code(proc) is not None:
                    if self._died(proc, now):
                        return
                if proc.restart_at is not None and now >= proc.restart_at:
                    self.out(f"[{proc.spec.name}] restarting process")
                    self._launch(proc)
            nodes = [p for p in self.procs if not p.spec.core]
            if started and all(p.ended for p in nodes):
                self.out("all processes on machine have died, roslaunch will exit")
                return

    def _describe(self, proc: SupervisedProcess, pid: int, code: int) -> str:
        if code != 0:
            command = " ".join(proc.spec.argv)
            text = f"process has died [pid {pid}, exit code {code}, cmd {command}]."
        else:
            text = "process has finished cleanly"
        if proc.spec.output != "screen" and self.files is not None:
            text += f"\nlog file: {self.files.log_pattern(proc.spec.name)}"
        return text

    def _died(self, proc: SupervisedProcess, now: float) -> bool:
        """Report a death; True when it ends the launch (a required node)."""
        assert proc.popen is not None
        pid = proc.popen.pid
        code = self._reap(proc)
        description = self._describe(proc, pid, code)
        if proc.spec.required:
            self.failed = True
            proc.ended = True
            bar = "=" * 80
            self.err(f"{bar}REQUIRED process [{proc.spec.name}] has died!\n{description}\n"
                     f"Initiating shutdown!\n{bar}")  # fmt: skip
            return True
        if code != 0:
            self.err(f"[{proc.spec.name}] {description}")
        else:
            self.out(f"[{proc.spec.name}] {description}", bold=True)
        if proc.spec.output != "screen" and self.files is not None:
            # The node's own explanation of its end is in its log (not on screen).
            from catkinpy.ros.nodes.runtime_hints import logged_hints

            for line in logged_hints(self.files.stderr_log(proc.spec.name)):
                self.err(f"[{proc.spec.name}] {line}")
        self.guard.remove_dead_shm()  # its segments now, not at the end
        if proc.spec.respawn:
            respawn = next_respawn(now - proc.started_at, proc.quick_deaths,
                                   proc.spec.respawn_delay)  # fmt: skip
            proc.quick_deaths = respawn.quick_deaths
            proc.restart_at = time.monotonic() + respawn.delay
            if (message := respawn.message(proc.spec.name, proc.spec.respawn_delay)) is not None:
                self.out(message)
        else:
            proc.ended = True
            if code != 0 and not proc.spec.core:
                self.failed = True
        return False

