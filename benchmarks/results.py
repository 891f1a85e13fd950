"""What a benchmark module returns, and the timing helpers they share.

A module `benchmarks/bench_NAME.py` defines `run() -> list[Result]`.
`python -m benchmarks` runs them all (or those named), measures the
baseline (`python -c pass` in this venv) once, and prints each result with
its ratio to the baseline and whether it meets its target.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Result:
    """One measured figure (best wall time in seconds, and CPU time when
    known) and its target, if any: an absolute limit in seconds and/or a
    limit as a multiple of the baseline. Targets are judged on wall time."""

    name: str
    seconds: float
    cpu: float | None = None
    limit: float | None = None
    ratio_limit: float | None = None
    note: str = ""

    def meets(self, baseline: float) -> bool | None:
        """Whether the target is met; None when there is none."""
        checks: list[bool] = []
        if self.limit is not None:
            checks.append(self.seconds <= self.limit)
        if self.ratio_limit is not None:
            checks.append(self.seconds <= self.ratio_limit * baseline)
        return all(checks) if checks else None


@dataclass(frozen=True)
class Timing:
    """Best wall time and best CPU time (user + system of the child
    processes) of repeated runs, in seconds."""

    wall: float
    cpu: float


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def measure(
    action: Callable[[], object],
    repeat: int,
    prepare: Callable[[], object] | None = None,
    warmup: int = 1,
) -> Timing:
    """Time `action` `repeat` times, after `warmup` untimed runs; `prepare`
    runs untimed before each one. The minimum, not the median: on a shared
    machine the other processes only ever add time, so the best run is the
    one closest to the code's own cost. CPU time is kept too: it barely
    moves when the machine is busy, while wall time does."""
    walls: list[float] = []
    cpus: list[float] = []
    for index in range(warmup + repeat):
        if prepare is not None:
            prepare()
        cpu_before = _children_cpu()
        started = time.perf_counter()
        action()
        elapsed = time.perf_counter() - started
        if index >= warmup:
            walls.append(elapsed)
            cpus.append(_children_cpu() - cpu_before)
    return Timing(min(walls), min(cpus))


# Not in a user's shell: the flag the ROS wheels' bootstrapper sets for this
# process (children would skip its re-exec and look ~20 ms faster than they
# are), and a no-bytecode setting (sources recompiled on every start).
_NOT_IN_A_USER_SHELL = ("_ROS_WHEELS_BOOTSTRAP_COMPLETE", "PYTHONDONTWRITEBYTECODE")


def user_environment() -> dict[str, str]:
    """The environment of a user's shell, derived from this process's."""
    return {k: v for k, v in os.environ.items() if k not in _NOT_IN_A_USER_SHELL}


def run_command(
    argv: Sequence[str], cwd: Path | None = None, env: Mapping[str, str] | None = None
) -> Callable[[], None]:
    """An action running `argv` to completion (output discarded), failing
    loudly; in `env`, by default user_environment()."""

    def action() -> None:
        done = subprocess.run(
            list(argv), cwd=cwd, env=dict(env) if env is not None else user_environment(),
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
        )
        if done.returncode != 0:
            raise RuntimeError(f"{argv} failed ({done.returncode}): {done.stderr.decode()}")

    return action


def catkinpy_argv() -> list[str]:
    """How a user starts catkinpy: the venv's console script, if installed."""
    script = Path(sys.executable).parent / "catkinpy"
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script)]
    return [sys.executable, "-m", "catkinpy"]


def repeat_count(default: int) -> int:
    """`BENCH_REPEAT` overrides every module's repeat count (quick runs)."""
    value = os.environ.get("BENCH_REPEAT")
    return int(value) if value else default


@cache
def baseline() -> Timing:
    """`python -c pass` in this venv: the cost of starting any process."""
    return measure(run_command([sys.executable, "-c", "pass"]), repeat_count(15))
