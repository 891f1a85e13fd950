"""A stop signal that lands after rclpy.init but before the node exists:
rclpy's handler has shut ROS down, so creating the node raises
NotInitializedException (not an RCLError). The bundled nodes and the
tutorial's stage nodes end quietly then, status 0, as on any other stop.
Found once in a full run: the camera's traceback after a SIGINT 0.15 s into
its start. Here the signal is sent at that very moment, every time."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.resources import bundled_dir
from catkinpy.stages import STAGES
from tests.support.bundled import render_stage

# Signal this process and wait until rclpy's handler has shut ROS down.
STOP_NOW = """
import os, signal, time
import rclpy

def stop_now():
    os.kill(os.getpid(), signal.SIGINT)
    deadline = time.monotonic() + 10.0
    while rclpy.ok() and time.monotonic() < deadline:
        time.sleep(0.005)
    assert not rclpy.ok(), "rclpy did not shut down on SIGINT"
"""

BUNDLED = STOP_NOW + """
import sys
sys.path.insert(0, {bundled!r})
from rclpy.node import Node
import node_support

def make_node():
    stop_now()
    return Node("stopped_early")

node_support.run(make_node, "stopped_early")
"""

STAGE = STOP_NOW + """
import sys
sys.path.insert(0, {folder!r})
import {module} as stage

class StoppedEarly(stage.ExampleNode):
    def __init__(self, *args, **kwargs):
        stop_now()
        super().__init__(*args, **kwargs)

stage.ExampleNode = StoppedEarly
stage.main()
"""


def _run(script: Path, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, str(script)], env=env, capture_output=True, text=True, timeout=60
    )


@pytest.mark.timeout(120)
def test_a_bundled_node_stopped_before_its_node_exists_ends_quietly(
    tmp_path: Path, ros_env: dict[str, str]
) -> None:
    script = tmp_path / "stopped.py"
    script.write_text(BUNDLED.format(bundled=str(bundled_dir())), encoding="utf-8")
    done = _run(script, ros_env)
    assert (done.returncode, done.stderr) == (0, "")


# custom_message and drive_to_light import a message package of the learner's
# own (tutorial_msgs, built by `catkinpy make`); their main() is the others'.
NEEDS_TUTORIAL_MSGS = {"custom_message", "drive_to_light"}
@pytest.mark.timeout(120)
@pytest.mark.parametrize("stage", [s for s in STAGES if s not in NEEDS_TUTORIAL_MSGS])
def test_a_stage_node_stopped_before_its_node_exists_ends_quietly(
    stage: str, tmp_path: Path, ros_env: dict[str, str]
) -> None:
    render_stage(stage, tmp_path)
    script = tmp_path / "stopped.py"
    script.write_text(STAGE.format(folder=str(tmp_path), module=stage), encoding="utf-8")
    done = _run(script, ros_env)
    assert (done.returncode, "Traceback" in done.stderr) == (0, False), done.stderr
