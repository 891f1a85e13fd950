"""The inspection verbs on a system started by `catkinpy launch`: global
parameters on the launch's parameter server, node parameters, the graph,
and `node kill` of one launched node while the others keep running."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]

LAUNCH = """<launch>
  <param name="use_gazebo" value="false"/>
  <group ns="robot"><param name="name" value="rosbot"/></group>
  <include file="$(find astra_launch)/launch/astra.launch">
    <arg name="width" value="64"/>
    <arg name="height" value="48"/>
    <arg name="rate" value="10.0"/>
  </include>
  <node pkg="image_view" type="image_saver" name="image_saver">
    <param name="save_all_image" value="false"/>
    <remap from="/image" to="/camera/rgb/image_raw"/>
  </node>
</launch>
"""


def test_params_graph_and_kill_on_a_launched_system(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    launch_file = tmp_path / "system.launch"
    launch_file.write_text(LAUNCH)
    argv = [sys.executable, "-m", "catkinpy", "launch", str(launch_file)]
    launch = procs.start(argv, cwd=tmp_path)
    for node in ("/camera", "/image_saver", "/catkinpy_param_server"):
        graph.wait_for_node(node, timeout=30)

    assert catkinpy(ros_env, "param", "get", "/use_gazebo").out == "false\n"
    assert catkinpy(ros_env, "param", "get", "/robot/name").out == "rosbot\n"
    assert catkinpy(ros_env, "param", "get", "/camera/width").out == "64\n"
    assert catkinpy(ros_env, "param", "get", "/image_saver/save_all_image").out == "false\n"
    names = catkinpy(ros_env, "param", "list").out.splitlines()
    assert {"/use_gazebo", "/robot/name", "/camera/rate", "/image_saver/save_all_image"} <= set(
        names
    )

    text = catkinpy(ros_env, "graph").out
    assert "/camera --> /camera/rgb/image_raw [sensor_msgs/Image] --> /image_saver\n" in text
    assert "catkinpy_param_server" not in text

    killed = catkinpy(ros_env, "node", "kill", "/image_saver")
    assert (killed.code, killed.out) == (0, "killing /image_saver\nkilled\n"), killed.err
    launch.wait_output(r"\[image_saver-\d+\] process has finished cleanly", timeout=10)
    graph.wait_for_condition(
        lambda: "/image_saver" not in graph.node_names(), timeout=10, what="image_saver to leave"
    )
    assert launch.popen.poll() is None  # the launch and the camera keep running
    assert "/camera" in graph.node_names()
