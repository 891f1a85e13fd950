"""Processes started by tests: each in its own session, output captured to a
file, waited on with deadlines, and always ended by pid at teardown."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path


def wait_for(
    condition: Callable[[], object], timeout: float, interval: float = 0.05, what: str = ""
) -> object:
    """Poll `condition` until it returns a truthy value or `timeout` passes."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() >= deadline:
            raise AssertionError(f"timed out after {timeout:.1f} s waiting for {what or condition}")
        time.sleep(interval)


@dataclass
class Proc:
    popen: subprocess.Popen[bytes]
    log: Path
    argv: Sequence[str]

    @property
    def pid(self) -> int:
        return self.popen.pid

    def output(self) -> str:
        return self.log.read_text(encoding="utf-8", errors="replace")

    def wait_output(self, pattern: str, timeout: float = 10.0) -> re.Match[str]:
        regex = re.compile(pattern, re.MULTILINE)

        def found() -> re.Match[str] | None:
            match = regex.search(self.output())
            if match is None and self.popen.poll() is not None:
                match = regex.search(self.output())
                if match is None:
                    raise AssertionError(
                        f"{self.argv} exited ({self.popen.returncode}) before printing "
                        f"{pattern!r}; output:\n{self.output()}"
                    )
            return match

        result = wait_for(found, timeout, what=f"{pattern!r} in output of {self.argv}")
        assert isinstance(result, re.Match)
        return result

    def signal(self, sig: int = signal.SIGINT) -> None:
        if self.popen.poll() is None:
            os.kill(self.popen.pid, sig)

    def wait(self, timeout: float = 5.0) -> int:
        return self.popen.wait(timeout=timeout)

    def stop(self, timeout: float = 3.0) -> int | None:
        """SIGINT the whole session, then SIGKILL it; returns the exit code."""
        if self.popen.poll() is None:
            try:
                os.killpg(self.popen.pid, signal.SIGINT)
            except ProcessLookupError:
                pass
            try:
                self.popen.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(self.popen.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        try:
            return self.popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None


@dataclass
class ProcessGroup:
    """Starts processes for one test and ends all of them at teardown."""

    log_dir: Path
    env: dict[str, str]
    procs: list[Proc] = field(default_factory=list)

    def start(
        self,
        argv: Sequence[str],
        *,
        cwd: Path | None = None,
        env: Mapping[str, str] | None = None,
        stdin: int | None = subprocess.DEVNULL,
    ) -> Proc:
        index = len(self.procs)
        log = self.log_dir / f"proc{index}.log"
        handle = log.open("wb")
        try:
            popen = subprocess.Popen(
                list(argv),
                cwd=cwd,
                env=dict(env if env is not None else self.env),
                stdout=handle,
                stderr=subprocess.STDOUT,
                stdin=stdin,
                start_new_session=True,
            )
        finally:
            handle.close()
        proc = Proc(popen, log, list(argv))
        self.procs.append(proc)
        return proc

    def stop_all(self) -> None:
        for proc in reversed(self.procs):
            proc.stop()
