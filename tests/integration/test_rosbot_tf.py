"""The simulated ROSbot's /tf and /tf_static, with tf2_msgs built from the
definition catkinpy ships, by the simulation, on first need (at most one
build a run, into the session's shared cache: conftest's catkinpy_cache):
odom -> base_link as /odom says,
the sensors' mounts to a late transient-local subscriber, and
`catkinpy topic echo` printing /tf_static from another process."""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Iterator
from typing import Any

import pytest

from catkinpy.bundled.rosbot import robot as rosbot
from catkinpy.interfaces.bundled_cache import built_devel
from catkinpy.interfaces.layout import DevelLayout, preload_typesupports
from catkinpy.ros.nodes.environment import node_environment
from tests.support.cli import catkinpy
from tests.support.procs import Proc
from tests.support.rosbot import QUIET, SMALL_CAMERA, Robot, place, running_sim, yaw_of

pytestmark = [pytest.mark.ros, pytest.mark.timeout(300)]

SENSOR_FRAMES = {"laser", "camera_rgb_optical_frame", "range_fl", "range_fr", "range_rl",
                 "range_rr"}  # fmt: skip


@pytest.fixture(scope="module")
def sim(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Robot, Proc]]:
    """A simulation whose tf2_msgs comes from the session's cache; the first
    simulation of the run that finds it empty builds it (this one, or
    another module's that started earlier: they share it, under a lock)."""
    folder = tmp_path_factory.mktemp("rosbot_tf")
    with running_sim(folder, **QUIET, **SMALL_CAMERA) as running:
        robot, proc = running
        robot.graph.wait_for_condition(
            lambda: "/tf_static" in robot.graph.topics(), 240,
            "/tf_static (after tf2_msgs is built, if it was not)",
        )  # fmt: skip
        yield running


@pytest.fixture(scope="module")
def tf_message(sim: tuple[Robot, Proc]) -> Any:
    """TFMessage, importable in this process from the cache the sim used."""
    devel = built_devel()
    assert devel is not None
    sys.path.insert(0, str(DevelLayout(devel).python))
    preload_typesupports([devel])
    from tf2_msgs.msg import TFMessage  # type: ignore[import-not-found]

    return TFMessage


def test_tf_carries_odom_to_base_link_as_odom_says(
    sim: tuple[Robot, Proc], tf_message: Any
) -> None:
    robot, _ = sim
    robot.fresh("/tf", kind=tf_message)  # the subscription is made, the stream flows
    place(robot, 0.7, -0.4, 0.6)
    odom = robot.fresh("/odom")
    message = robot.fresh("/tf")
    assert len(message.transforms) == 1
    transform = message.transforms[0]
    assert (transform.header.frame_id, transform.child_frame_id) == ("odom", "base_link")
    moved = transform.transform
    pose = odom.pose.pose
    assert (moved.translation.x, moved.translation.y, moved.translation.z) == pytest.approx(
        (pose.position.x, pose.position.y, 0.0), abs=1e-9
    )
    assert yaw_of(moved.rotation) == pytest.approx(0.6, abs=1e-6)
    assert yaw_of(moved.rotation) == pytest.approx(yaw_of(pose.orientation), abs=1e-9)


def test_a_late_subscriber_gets_the_static_transforms(
    sim: tuple[Robot, Proc], tf_message: Any
) -> None:
    from rclpy.qos import DurabilityPolicy, QoSProfile

    robot, _ = sim
    robot.fresh("/odom")  # the simulation has been publishing for a while
    received: list[Any] = []
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)  # type: ignore[no-untyped-call]
    subscription = robot.graph.node.create_subscription(
        tf_message, "/tf_static", received.append, latched
    )
    try:
        robot.graph.wait_for_condition(lambda: bool(received), 30, "a /tf_static message")
    finally:
        robot.graph.node.destroy_subscription(subscription)
    by_child = {t.child_frame_id: t for t in received[0].transforms}
    assert set(by_child) == SENSOR_FRAMES
    assert {t.header.frame_id for t in by_child.values()} == {"base_link"}
    laser = by_child["laser"].transform
    assert (laser.translation.x, laser.translation.y, laser.translation.z) == pytest.approx(
        (rosbot.LASER_X, 0.0, rosbot.LASER_HEIGHT - rosbot.WHEEL_AXLE_HEIGHT)
    )
    assert abs(yaw_of(laser.rotation)) == pytest.approx(math.pi)  # mounted turned round
    camera = by_child["camera_rgb_optical_frame"].transform
    assert camera.translation.x == pytest.approx(rosbot.CAMERA_X)
    assert camera.translation.z == pytest.approx(rosbot.CAMERA_HEIGHT - rosbot.WHEEL_AXLE_HEIGHT)
    rotation = camera.rotation
    assert (rotation.x, rotation.y, rotation.z, rotation.w) == pytest.approx((-0.5, 0.5, -0.5, 0.5))


def test_topic_echo_prints_tf_static(sim: tuple[Robot, Proc]) -> None:
    # The CLI finds tf2_msgs in the cache from any folder: no workspace here.
    env = node_environment(dict(os.environ))
    echo = catkinpy(env, "topic", "echo", "-n", "1", "/tf_static", "--timeout", "30",
                    timeout=90)  # fmt: skip
    assert echo.code == 0, echo.err
    assert 'child_frame_id: "laser"' in echo.out, echo.out
    assert 'frame_id: "base_link"' in echo.out
    info = catkinpy(env, "topic", "info", "/tf", timeout=90)
    assert info.code == 0, info.err
    assert "tf2_msgs/TFMessage" in info.out, info.out
