"""The bundled packages are real catkin packages: found by discovery with the
executables `catkinpy run` needs, valid for `make`, and their launch files
load (roslaunch semantics) into the nodes and parameters the tutorial needs."""

from __future__ import annotations

from pathlib import Path

import pytest

from catkinpy.launch.loader import load_launch
from catkinpy.launch.plan import LaunchPlan
from catkinpy.resources import bundled_dir
from catkinpy.workspace.discovery import discover_packages
from catkinpy.workspace.model import Package
from catkinpy.workspace.validate import validate_packages


def bundled() -> dict[str, Package]:
    return {p.name: p for p in discover_packages(bundled_dir(), bundled=True)}


def find(name: str) -> Path:
    return bundled()[name].path


def load(package: str, file: str, *args: str) -> LaunchPlan:
    return load_launch(find(package) / "launch" / file, list(args), find,
                       environ={"HOME": "/home/learner"})


def test_the_bundled_packages_and_their_executables() -> None:
    packages = bundled()
    assert sorted(packages) == [
        "astra_launch", "image_view", "rosbot_description", "teleop_twist_keyboard", "tf2_msgs"
    ]
    executables = {
        name: {(e.name, e.source.relative_to(p.path).as_posix()) for e in p.executables}
        for name, p in packages.items()
    }
    assert executables == {
        "astra_launch": {("camera", "nodes/camera.py")},
        "image_view": {("image_saver", "nodes/image_saver.py")},
        "rosbot_description": {
            ("rosbot_sim", "nodes/rosbot_sim.py"), ("picture", "nodes/picture.py")
        },
        # Installed as the original is (catkin_install_python), by its file name.
        "teleop_twist_keyboard": {("teleop_twist_keyboard.py", "teleop_twist_keyboard.py")},
        "tf2_msgs": set(),  # a message definition, built into catkinpy's cache on first need
    }
    for package in packages.values():
        assert package.manifest.format == 2
        assert package.project == package.name
        for executable in package.executables:
            assert executable.source.is_file()
            assert executable.source.read_text(encoding="utf-8").startswith(
                "#!/usr/bin/env python3\n"
            )
    depends = set(packages["rosbot_description"].manifest.depend_names())
    assert {"geometry_msgs", "nav_msgs", "sensor_msgs", "std_srvs"} <= depends
    assert "geometry_msgs" in packages["teleop_twist_keyboard"].manifest.depend_names()


def test_they_pass_make_validation() -> None:
    validate_packages(list(bundled().values()), known=set())


def test_astra_launch_starts_the_camera_node() -> None:
    plan = load("astra_launch", "astra.launch")
    assert [(n.package, n.executable, n.full_name) for n in plan.nodes] == [
        ("astra_launch", "camera", "/camera")
    ]
    assert plan.nodes[0].output == "screen"
    params = plan.node_params(plan.nodes[0])
    assert params["pattern"] == "moving"
    assert params["rate"] == 30.0
    assert (params["width"], params["height"]) == (640, 480)


def test_astra_launch_args_reach_the_camera() -> None:
    plan = load("astra_launch", "astra.launch", "pattern:=constant", "brightness:=77",
                "camera:=front_camera")
    assert plan.nodes[0].full_name == "/front_camera"
    params = plan.node_params(plan.nodes[0])
    assert (params["pattern"], params["brightness"]) == ("constant", 77)


def test_rosbot_launch_starts_the_simulation_with_its_arguments() -> None:
    plan = load("rosbot_description", "rosbot.launch")
    assert [(n.package, n.executable, n.full_name) for n in plan.nodes] == [
        ("rosbot_description", "rosbot_sim", "/rosbot_sim")
    ]
    plan = load("rosbot_description", "rosbot.launch", "world:=/w.yaml", "x:=1.0", "yaw:=1.57")
    params = plan.node_params(plan.nodes[0])
    assert (params["world"], params["x"], params["yaw"], params["camera_rate"]) == (
        "/w.yaml", 1.0, 1.57, 30.0
    )


def test_image_saver_launch_is_the_tutorials() -> None:
    plan = load("image_view", "image_saver.launch")
    (node,) = plan.nodes
    assert (node.package, node.executable, node.full_name) == (
        "image_view", "image_saver", "/image_saver"
    )
    assert node.remaps == (("/image", "/camera/rgb/image_raw"),)
    assert plan.node_params(node) == {
        "save_all_image": False,
        "filename_format": "/home/learner/ros_workspace/image%04d.%s",
    }


@pytest.mark.parametrize("name", ["astra_launch", "image_view", "rosbot_description"])
def test_each_package_documents_an_example(name: str) -> None:
    for launch_file in (find(name) / "launch").glob("*.launch"):
        assert "Example" in launch_file.read_text(encoding="utf-8"), launch_file
