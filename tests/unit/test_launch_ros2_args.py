"""A plan's node as ROS 2 arguments: name, namespace, remaps, private
parameters (typed as ROS 2 can hold them) and its own ROS 1 `args`."""

from __future__ import annotations

from pathlib import Path

import yaml

from catkinpy.launch.loader import load_launch
from catkinpy.launch.plan import LaunchPlan
from catkinpy.launch.ros2_args import params_file_text, ros2_arguments, ros2_parameters


def plan_of(tmp_path: Path, xml: str) -> LaunchPlan:
    path = tmp_path / "t.launch"
    path.write_text(xml)
    return load_launch(path, [], lambda p: tmp_path, environ={})


def test_name_namespace_remaps_params_then_own_args(tmp_path: Path) -> None:
    plan = plan_of(tmp_path, """<launch><group ns="robot">
      <remap from="~in" to="/image"/>
      <node pkg="p" type="t" name="n" args="--fast _rate:=5 a:=b">
        <param name="s" value="1.0" type="str"/><param name="f" value="2"/>
      </node></group></launch>""")
    assert ros2_arguments(plan, plan.nodes[0]) == [
        "--ros-args", "-r", "__node:=n", "-r", "__ns:=/robot", "-r", "~/in:=/image",
        "-p", "f:=2", "-p", "s:='1.0'",
        "--", "--fast", "--ros-args", "-p", "rate:=5", "-r", "a:=b",
    ]  # fmt: skip


def test_parameters_as_ros2_holds_them(tmp_path: Path) -> None:
    plan = plan_of(tmp_path, """<launch><node pkg="p" type="t" name="n"><rosparam>
      nested: {gain: 0.5}
      ints: [1, 2]
      mixed: [1, a]
      empty: []
      none: null
      huge: 99999999999999999999
      flag: true
    </rosparam></node></launch>""")
    params = ros2_parameters(plan, plan.nodes[0])
    assert params == {
        "empty": "[]", "flag": True, "huge": "99999999999999999999", "ints": [1, 2],
        "mixed": "[1, a]", "nested.gain": 0.5, "none": "",
    }  # fmt: skip
    text = params_file_text(plan, plan.nodes[0])
    assert yaml.safe_load(text) == {"/n": {"ros__parameters": params}}
    args = ros2_arguments(plan, plan.nodes[0], params_file=tmp_path / "n.yaml")
    assert args == ["--ros-args", "-r", "__node:=n", "--params-file", str(tmp_path / "n.yaml")]
