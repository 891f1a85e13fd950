"""What the supervisor does about its nodes' whole process trees, beyond the
process group each node leads (process_groups.py kills a group when its
leader dies or the launch stops):

- While the supervisor runs, it is a child subreaper (when it owns its
  process: the CLI), so a process orphaned anywhere below it (a node's child
  whose node died, a daemon that double-forked) becomes its child instead of
  init's: it can be signalled without any pid race and is reaped. At the
  end of a launch every such adopted process is SIGKILLed.
- About once a second it looks at each node's descendants; those outside
  the node's group (a child that called setpgid() or setsid()) are
  remembered, by pid and start time, and get the stop signals with their
  node, die with it, and are told to the watchdog.
- The watchdog (watchdog.py) learns every session started and ended, so a
  `kill -9` of the supervisor still ends every node's tree.

A node's child that calls setsid() thus no longer escapes a stop, whether
its node still runs (it is found below it) or died (it was adopted); only
one that leaves less than a second before the supervisor is SIGKILLed
escapes, as said in watchdog.py.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from catkinpy.launch.watchdog import Watchdog
from catkinpy.process_tree import (
    ProcessInfo,
    children,
    descendants,
    process_info,
    reap,
    set_child_subreaper,
    signal_exact,
)

LOOK_PERIOD = 1.0  # seconds between looks at the nodes' trees


@dataclass
class _Leader:
    info: ProcessInfo
    name: str  # the process name (`camera-1`), for the log
    escaped: dict[int, int] = field(default_factory=dict)  # pid -> start time


class TreeGuard:
    def __init__(self, log: Path | None, note: Callable[[str], object] = lambda _: None) -> None:
        # Set before the run: become a subreaper (only for a process the
        # launch owns: the CLI); start a watchdog (against kill -9); remove
        # dead processes' Fast DDS files.
        self.adopt_orphans = False
        self.use_watchdog = False
        self.remove_shm = True
        self.subreaper = False
        self.watchdog: Watchdog | None = None
        self._log = log  # the watchdog notes what it did there
        self._note = note  # a line for the run's log (not the console)
        self.leaders: dict[int, _Leader] = {}
        self._next_look = 0.0
        self._shm_recheck: float | None = None  # when young files of the dead are judged

    def start(self) -> None:
        if self.adopt_orphans:
            self.subreaper = set_child_subreaper(True)
        if self.use_watchdog:
            try:
                self.watchdog = Watchdog(self._log)
            except OSError:
                self.watchdog = None  # the launch runs unguarded against kill -9

    def started(self, popen: subprocess.Popen[bytes], name: str) -> None:
        info = process_info(popen.pid)
        if info is None:
            return
        self.leaders[popen.pid] = _Leader(info, name)
        if self.watchdog is not None:
            self.watchdog.session(info)

    def look(self, now: float) -> None:
        """Every LOOK_PERIOD: record who left each live node's group; reap
        adopted processes that ended."""
        if now < self._next_look:
            return
        self._next_look = now + LOOK_PERIOD
        if self._shm_recheck is not None and now >= self._shm_recheck:
            self.remove_dead_shm()
        for pid, leader in self.leaders.items():
            for info in descendants(pid):
                if info.pgid != pid and info.pid not in leader.escaped:
                    leader.escaped[info.pid] = info.starttime
                    self._note(f"[{leader.name}] process {info.pid} left the node's group "
                               "(setsid or setpgid): it is stopped with the node")  # fmt: skip
                    if self.watchdog is not None:
                        self.watchdog.process(info)
        if self.subreaper:
            reap(self._adopted())

    def _adopted(self) -> list[int]:
        known = set(self.leaders)
        if self.watchdog is not None and self.watchdog.popen is not None:
            known.add(self.watchdog.popen.pid)
        return [pid for pid in children(os.getpid()) if pid not in known]

    def signal_escaped(self, leaders: Iterable[int], sig: int) -> None:
        """`sig` to what left the groups of `leaders` (still running)."""
        for pid in leaders:
            leader = self.leaders.get(pid)
            if leader is not None:
                for escaped, start in leader.escaped.items():
                    signal_exact(escaped, start, sig)

    def leader_died(self, pid: int) -> None:
        """Called once `pid` (a node) has ended: what left its group dies
        with it, as its group does (process_groups.poll_group)."""
        self.signal_escaped([pid], signal.SIGKILL)
        self.leader_reaped(pid)

    def leader_reaped(self, pid: int) -> None:
        leader = self.leaders.pop(pid, None)
        if leader is not None and self.watchdog is not None:
            self.watchdog.ended(leader.info.sid)

    def kill_adopted(self, timeout: float) -> None:
        """SIGKILL every adopted process and reap it (the end of a launch)."""
        if not self.subreaper:
            return
        deadline = time.monotonic() + timeout
        while (adopted := self._adopted()) and time.monotonic() < deadline:
            for pid in adopted:
                info = process_info(pid)
                if info is not None and info.running:
                    signal_exact(pid, info.starttime, signal.SIGKILL)
            reap(adopted)
            time.sleep(0.02)

    def remove_dead_shm(self, final: bool = False) -> None:
        """Remove the Fast DDS files of processes that have ended (the
        launch's or any of this user's), noting it in the run's log. `final`
        (the launch ends: no later look will come): files too young to judge
        are waited for, at most SETTLE seconds, and judged once more."""
        if not self.remove_shm:
            return
        from catkinpy.ros.dds.shm import SETTLE

        self._remove_ownerless()
        if final and self._shm_recheck is not None:
            time.sleep(max(0.0, min(SETTLE, self._shm_recheck - time.monotonic())))
            self._remove_ownerless()

    def _remove_ownerless(self) -> None:
        from catkinpy.ros.dds.shm import SETTLE, remove_ownerless

        removed = remove_ownerless()
        # Files too young to judge (a node that died just after it started):
        # looked at again once they are old enough.
        self._shm_recheck = time.monotonic() + SETTLE if removed.waiting else None
        if removed.bytes or removed.segments or removed.ports:
            self._note(f"[launch] removed the shared memory of ended processes: "
                       f"{removed.segments} segments, {removed.ports} ports "
                       f"({removed.bytes / 1e6:.1f} MB)")  # fmt: skip

    def close(self) -> None:
        if self.subreaper:
            set_child_subreaper(False)
            self.subreaper = False
        if self.watchdog is not None:
            self.watchdog.done()
            self.watchdog = None
