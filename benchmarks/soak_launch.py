"""A soak of `catkinpy launch tutorial_pkg tutorial_2.launch`: does it stay
flat, and does a Ctrl-C leave nothing behind? (Issue 19's "How it is checked".)

    .venv/bin/python -m benchmarks.soak_launch --minutes 10

Not a `bench_*` module: `make bench` does not run it. The tutorial's
workspace at step 7 is made in a temporary HOME (as benchmarks/bench_launch.py
does), the launch runs in a domain of its own (ROS_AUTOMATIC_DISCOVERY_RANGE
=LOCALHOST), and after a warm-up (the first image saved, then --warmup s)
every --interval s it samples, over every process of the launch's tree, the
summed RSS, open descriptors and threads; the soak's other processes (the
graph daemon the launch starts) apart; and the Fast DDS files of /dev/shm
they map or hold (count, allocated bytes). Images are counted and each is
decoded by Pillow. Then SIGINT to the launch's process group (what Ctrl-C in
a terminal sends), timed until every process of the tree is gone; then
`catkinpy daemon stop`, and a look for any process or /dev/shm file left (a
Fast DDS file is left when it was not there before the launch, is the same
file, inode and all, and no process maps or holds it: a port's name recurs
across domains, so other suites' participants may share one).

Flat, the rule (the measured window cut in quarters by time): the tree's and
the daemon's RSS, last quarter's mean within 10% of the first quarter's;
descriptors within 4 and threads within 2 of it; the tree's processes the
same ones throughout (no restart); no more Fast DDS files at any sample than
at the first, their bytes within 10%; images still saved in the last
quarter, every one decodable. Exit 1 when not flat or anything is left.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.bench_launch import tutorial_workspace  # noqa: E402
from benchmarks.results import catkinpy_argv, user_environment  # noqa: E402
from benchmarks.soak_probe import (  # noqa: E402
    SoakProcess,
    marked_pids,
    saved_images,
    shm_files,
    shm_snapshot,
    shm_still_there,
    soak_processes,
    still_running,
)
from benchmarks.soak_report import Sample, Verdict, judge, print_report  # noqa: E402

STOP_TIMEOUT = 30.0  # beyond the launch's own SIGINT -> SIGTERM -> SIGKILL escalation
START_TIMEOUT = 60.0  # to the first image saved, on a busy machine
# In the environment of every process the soak starts (nodes and daemon inherit it).
MARKER_VAR = "CATKINPY_SOAK_RUN"
DOMAIN_LOCKS = Path(tempfile.gettempdir()) / f"catkinpy-test-domains-{os.getuid()}"


def _claim_domain(wanted: int | None) -> tuple[int, int]:
    """The domain `wanted`, or else one nobody uses here (no participant, no
    test's lock: the lock files of tests/support/ros_domain.py), locked while
    the soak runs, from 100 down. Returns it and its lock's descriptor (-1: none)."""
    import fcntl

    from catkinpy.ros.dds.participants import local_participants

    if wanted is not None:
        return wanted, -1  # the caller's choice (a test holds its lock itself)
    DOMAIN_LOCKS.mkdir(exist_ok=True)
    for domain in range(100, 0, -1):
        fd = os.open(DOMAIN_LOCKS / f"{domain}.lock", os.O_RDWR | os.O_CREAT, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            continue
        if not local_participants(domain):
            return domain, fd
        os.close(fd)
    raise SystemExit("soak_launch: no free ROS domain in 1..100")


Taken = tuple[Sample, list[SoakProcess], list[SoakProcess]]


def _take(launch_pid: int, marker: str, started: float, ws: Path,
          checked: dict[str, bool]) -> Taken:  # fmt: skip
    tree, others = soak_processes(launch_pid, marker)
    names = set().union(*(p.shm_files for p in tree + others))
    size, files = shm_files(names)
    images = saved_images(ws, checked)
    sample = Sample(
        at=time.monotonic() - started,
        tree=frozenset((p.pid, p.starttime) for p in tree),
        rss_kib=sum(p.rss_kib for p in tree), fds=sum(p.fds for p in tree),
        threads=sum(p.threads for p in tree),
        other_rss_kib=sum(p.rss_kib for p in others), others=len(others),
        shm_files=len(files), shm_bytes=size, shm_names=files, images=images.count,
    )  # fmt: skip
    return sample, tree, others


def _wait_gone(processes: Sequence[SoakProcess], timeout: float) -> float | None:
    """Seconds until every one of `processes` ended; None past `timeout`."""
    began = time.monotonic()
    while still_running(processes):
        if time.monotonic() - began > timeout:
            return None
        time.sleep(0.01)
    return time.monotonic() - began


def soak(minutes: float, interval: float, warmup: float, wanted_domain: int | None) -> Verdict:
    domain, lock = _claim_domain(wanted_domain)
    with tempfile.TemporaryDirectory(prefix="soak_launch_") as tmp:
        home = Path(tmp)
        # A caller may choose the tag, to look for the soak's processes itself.
        tag = os.environ.get(MARKER_VAR) or f"{os.getpid()}-{time.time_ns()}"
        marker = f"{MARKER_VAR}={tag}"
        env = user_environment()
        env.update({
            "HOME": str(home), "ROS_HOME": str(home / ".ros"), "ROS_DOMAIN_ID": str(domain),
            "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST", MARKER_VAR: tag,
        })  # fmt: skip
        env.pop("ROS_PACKAGE_PATH", None)
        print(f"soak_launch: {minutes:g} min after warm-up, a sample every {interval:g} s, "
              f"domain {domain}", flush=True)  # fmt: skip
        ws = tutorial_workspace(home, env)
        log = home / "launch.log"
        checked: dict[str, bool] = {}
        samples: list[Sample] = []
        seen: list[SoakProcess] = []
        # Files there before the launch are not its own, though its nodes may use them.
        before = shm_snapshot()
        with log.open("wb") as out:
            started = time.monotonic()
            launch = subprocess.Popen(
                [*catkinpy_argv(), "launch", "tutorial_pkg", "tutorial_2.launch"], cwd=ws,
                env=env, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                start_new_session=True,
            )  # fmt: skip
            try:
                while not saved_images(ws, checked).count:
                    if launch.poll() is not None or time.monotonic() - started > START_TIMEOUT:
                        raise SystemExit(f"soak_launch: no image saved; log:\n{log.read_text()}")
                    time.sleep(0.2)
                first_image = time.monotonic() - started
                time.sleep(warmup)
                window_end = time.monotonic() + minutes * 60
                while True:
                    sample, tree, others = _take(launch.pid, marker, started, ws, checked)
                    samples.append(sample)
                    if len(samples) == 1:
                        print("processes: " + "; ".join(_short(p) for p in tree)
                              + " | outside the tree: " + "; ".join(_short(p) for p in others))
                    if time.monotonic() >= window_end or launch.poll() is not None:
                        break
                    time.sleep(max(0.0, min(interval, window_end - time.monotonic())))
                # Ctrl-C in a terminal: SIGINT to the foreground process group.
                seen = tree + [p for p in others if p.pid not in marked_daemons(others)]
                os.killpg(launch.pid, signal.SIGINT)
                stop_seconds = _wait_gone(tree, STOP_TIMEOUT)
                with contextlib.suppress(subprocess.TimeoutExpired):
                    launch.wait(timeout=STOP_TIMEOUT)  # else killed below, and reported
            finally:
                if launch.poll() is None:
                    os.killpg(launch.pid, signal.SIGKILL)
                    launch.wait()
        left_after_launch = still_running(seen)
        subprocess.run([*catkinpy_argv(), "daemon", "stop"], env=env, cwd=ws, check=False,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
        daemon = [p for p in others if p.pid in marked_daemons(others)]
        daemon_stop = _wait_gone(daemon, 10.0)
        left = sorted(marked_pids(marker))
        for pid in left:  # the soak's own clean-up: nothing of it may outlive it
            os.kill(pid, signal.SIGKILL)
        used = set().union(*(s.shm_names for s in samples))
        shm_left, shm_shared = shm_still_there(used - before)
        images = saved_images(ws, checked, final=True)
        output = log.read_text(errors="replace")
    if lock >= 0:
        os.close(lock)
    verdict = judge(samples, images, stop_seconds, left_after_launch, left, shm_left,
                    daemon_stop, launch.returncode)  # fmt: skip
    shared = (f"; {len(shm_shared)} Fast DDS files it made still used by other processes (a "
              f"port's name recurs across domains): {shm_shared[:6]}") if shm_shared else ""
    print_report(samples, verdict, first_image, _log_notes(output) + shared)
    return verdict


def marked_daemons(others: Sequence[SoakProcess]) -> set[int]:
    """The graph daemon(s) among the soak's processes outside the tree."""
    return {p.pid for p in others if "catkinpy.ros.daemon" in p.command}


def _short(process: SoakProcess) -> str:
    """A process as `pid name`: its program, or the script or module it runs."""
    words = process.command.split()
    run = next((w for w in words[1:] if not w.startswith("-")), words[0] if words else "?")
    return f"{process.pid} {Path(run).name}"


def _log_notes(output: str) -> str:
    tracebacks = output.count("Traceback (most recent call last)")
    died = len(re.findall(r"process has died|died \[", output))
    return f"launch log: {len(output.splitlines())} lines, {tracebacks} tracebacks, {died} deaths"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.soak_launch", description=(
        "Soak `catkinpy launch tutorial_pkg tutorial_2.launch`; exit 1 unless flat and clean."))
    parser.add_argument("--minutes", type=float, default=1.0, help="measured time (default 1)")
    parser.add_argument("--interval", type=float, default=None,
                        help="seconds between samples (default: 5, or a tenth of a short run)")
    parser.add_argument("--warmup", type=float, default=10.0,
                        help="seconds after the first image saved before measuring (default 10)")
    parser.add_argument("--domain", type=int, default=None,
                        help="ROS_DOMAIN_ID (default: a free one)")
    args = parser.parse_args(argv)  # fmt: skip
    interval = args.interval or max(1.0, min(5.0, args.minutes * 60 / 10))
    verdict = soak(args.minutes, interval, args.warmup, args.domain)
    return 0 if verdict.ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
