"""benchmarks/soak_launch.py, for ~20 s: it reports every measure and a
verdict, and the launch it soaked leaves no process and no Fast DDS file."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from benchmarks.soak_probe import marked_pids

REPO = Path(__file__).resolve().parents[2]
MEASURES = (
    "tree RSS (MiB)", "tree open fds", "tree threads", "tree processes", "daemon RSS (MiB)",
    "Fast DDS files in /dev/shm", "their RAM (MiB)", "images saved",
)  # fmt: skip


@pytest.mark.ros
@pytest.mark.timeout(300)
def test_a_short_soak_reports_flat_and_leaves_nothing(ros_env: dict[str, str]) -> None:
    tag = f"test-{os.getpid()}-{ros_env['ROS_DOMAIN_ID']}"
    env = {**ros_env, "CATKINPY_SOAK_RUN": tag}
    done = subprocess.run(
        [sys.executable, "-m", "benchmarks.soak_launch", "--minutes", "0.34", "--warmup", "3",
         "--interval", "2", "--domain", ros_env["ROS_DOMAIN_ID"]],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=240,
    )  # fmt: skip
    report = done.stdout + done.stderr
    for measure in MEASURES:
        assert re.search(rf"^{re.escape(measure)} +[\d.]+ +[\d.]+", report, re.M), report
    images = re.search(r"^images: (\d+) saved, (\d+) decode", report, re.M)
    assert images and int(images[1]) >= 1 and images[1] == images[2], report
    assert re.search(r"^stop: SIGINT to every process of the tree gone in [\d.]+ s$", report, re.M)
    assert "left: nothing (processes, /dev/shm)" in report, report
    assert "verdict: flat" in report and done.returncode == 0, report
    # Looked at here too, not only by the soak: nothing it started still runs.
    assert marked_pids(f"CATKINPY_SOAK_RUN={tag}") == set()
