"""The ROS 2 arguments of a launch node work in rclpy as roslaunch's would
in ROS 1: the tutorial's `<remap from="/image" to="/camera/rgb/image_raw"/>`
for image_saver (which subscribes the relative `image` in namespace `/`)
reaches the camera topic, and the node name and parameters apply."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.launch.loader import load_launch
from catkinpy.launch.ros2_args import ros2_arguments

CORPUS = Path(__file__).resolve().parent.parent / "launch_corpus"

PROBE = """
import json, sys
import rclpy
from rclpy.node import Node
from rcl_interfaces.msg import ParameterDescriptor
from std_msgs.msg import String
rclpy.init(args=sys.argv)
node = Node("example_node")
dyn = ParameterDescriptor(dynamic_typing=True)
sub = node.create_subscription(String, "image", lambda m: None, 1)
values = {k: node.declare_parameter(k, None, dyn).value
          for k in ("save_all_image", "filename_format")}
print(json.dumps({"name": node.get_fully_qualified_name(), "topic": sub.topic_name,
                  "params": values}))
node.destroy_node()
rclpy.shutdown()
"""


@pytest.mark.ros
@pytest.mark.timeout(60)
def test_image_saver_arguments_in_rclpy(tmp_path: Path, ros_env: dict[str, str]) -> None:
    path = CORPUS / "pkgs" / "tutorial_pkg" / "launch" / "image_saver.launch"
    plan = load_launch(path, [], lambda p: CORPUS / "pkgs" / p, environ={"HOME": "/h"})
    probe = tmp_path / "probe.py"
    probe.write_text(PROBE)
    argv = [sys.executable, str(probe), *ros2_arguments(plan, plan.nodes[0])]
    done = subprocess.run(argv, env=ros_env, capture_output=True, text=True, timeout=50,
                          check=False)
    assert done.returncode == 0, done.stderr
    seen = json.loads(done.stdout.strip().splitlines()[-1])
    assert seen == {
        "name": "/image_saver",
        "topic": "/camera/rgb/image_raw",
        "params": {"save_all_image": False,
                   "filename_format": "/h/ros_workspace/image%04d.%s"},
    }
