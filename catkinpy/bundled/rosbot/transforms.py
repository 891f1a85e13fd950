"""The simulated ROSbot's transforms: /tf (odom -> base_link, as /odom, at
its rate) and /tf_static (base_link -> laser, the camera's frame and the
four range sensors', from robot.py's mounts), as tf2_msgs/TFMessage.

The ROS 2 wheels lack tf2_msgs: catkinpy ships its definition and builds it
into a per-user cache on first need (catkinpy/interfaces/bundled_cache.py).
`when_available` gives the node the TFMessage class at once when it can be
imported, else builds it in a child process watched by a thread (a few
seconds, once per user and venv) and calls back then; without a compiler
the node says once how to get one (make's hint) and runs without /tf.
This module imports the message packages, not rclpy's node API.
"""

from __future__ import annotations

import importlib
import subprocess
import sys
import threading
from collections.abc import Callable
from typing import Any

from geometry_msgs.msg import TransformStamped

from catkinpy.bundled.rosbot import robot
from catkinpy.bundled.rosbot.messages import set_yaw
from catkinpy.bundled.rosbot.world import Pose

# The camera's optical frame looks along z, x to the right, y down (REP 103):
# the URDF's camera_optical_joint, rpy (-pi/2, 0, -pi/2).
OPTICAL = (-0.5, 0.5, -0.5, 0.5)  # x, y, z, w


def _transform(parent: str, child: str, x: float, y: float, z: float) -> TransformStamped:
    transform = TransformStamped()
    transform.header.frame_id = parent
    transform.child_frame_id = child
    transform.transform.translation.x = x
    transform.transform.translation.y = y
    transform.transform.translation.z = z
    transform.transform.rotation.w = 1.0
    return transform


def static_transforms(base_frame: str, camera_frame: str, stamp: Any) -> list[TransformStamped]:
    """base_link -> laser, -> `camera_frame` (the images' frame, optical
    axes), -> range_fl ... range_rr: the frames the sensors' messages name.
    Heights are above base_link, which is on the wheels' axis."""
    axle = robot.WHEEL_AXLE_HEIGHT
    laser = _transform(base_frame, "laser", robot.LASER_X, 0.0, robot.LASER_HEIGHT - axle)
    set_yaw(laser.transform.rotation, robot.LASER_YAW)
    camera = _transform(base_frame, camera_frame, robot.CAMERA_X, 0.0, robot.CAMERA_HEIGHT - axle)
    rotation = camera.transform.rotation
    rotation.x, rotation.y, rotation.z, rotation.w = OPTICAL
    found = [laser, camera]
    for sensor in robot.RANGE_SENSORS:
        mount = _transform(base_frame, f"range_{sensor.name}", sensor.x, sensor.y,
                           robot.RANGE_HEIGHT - axle)  # fmt: skip
        set_yaw(mount.transform.rotation, sensor.yaw)
        found.append(mount)
    for transform in found:
        transform.header.stamp = stamp
    return found


def odom_transform(odom_frame: str, base_frame: str) -> TransformStamped:
    return _transform(odom_frame, base_frame, 0.0, 0.0, 0.0)


def fill_odom_transform(transform: TransformStamped, odom: Pose, stamp: Any) -> None:
    """The pose /odom reports, as odom -> base_link."""
    transform.header.stamp = stamp
    transform.transform.translation.x = odom.x
    transform.transform.translation.y = odom.y
    set_yaw(transform.transform.rotation, odom.yaw)


def _imported() -> Any | None:
    """TFMessage, when this process can import it now: from its environment
    (a workspace's own tf2_msgs, or the cache `run`/`launch` added), or
    from the cache, loaded into this process."""
    found = _import_tf_message()
    if found is not None:
        return found
    from catkinpy.interfaces.bundled_cache import built_devel
    from catkinpy.interfaces.layout import DevelLayout, preload_typesupports

    devel = built_devel()
    if devel is None:
        return None
    sys.path.insert(0, str(DevelLayout(devel).python))
    preload_typesupports([devel])
    sys.modules.pop("tf2_msgs", None)  # a failed import may have left a namespace package
    return _import_tf_message()


def _import_tf_message() -> Any | None:
    try:
        return importlib.import_module("tf2_msgs.msg").TFMessage
    except (ImportError, AttributeError):
        return None


def when_available(
    ready: Callable[[Any], None], info: Callable[[str], None], warn: Callable[[str], None]
) -> threading.Thread | None:
    """Call `ready(TFMessage)` now if it imports; else build tf2_msgs into
    the cache in a daemon thread (returned) and call `ready` from it, or
    `warn` once why /tf is not published."""
    found = _imported()
    if found is not None:
        ready(found)
        return None

    def build() -> None:
        from catkinpy.interfaces.bundled_cache import bundled_devel

        info(f"building tf2_msgs/TFMessage for /tf and /tf_static (once, into {bundled_devel()})")
        # In a child process: parsing and generating would hold this
        # interpreter, and the simulation's clock, for a while.
        done = subprocess.run(
            [sys.executable, "-m", "catkinpy.interfaces.bundled_cache"],
            stdin=subprocess.DEVNULL, capture_output=True, text=True, check=False,
        )  # fmt: skip
        if done.returncode != 0:
            why = done.stderr.strip().splitlines()[-1:] or [f"status {done.returncode}"]
            warn(f"no /tf or /tf_static: {why[0]}; the rest runs as usual")
            return
        message = _imported()
        if message is None:
            warn("no /tf or /tf_static: tf2_msgs was built but does not import")
            return
        info("tf2_msgs built: publishing /tf and /tf_static")
        ready(message)

    thread = threading.Thread(target=build, name="tf2_msgs", daemon=True)
    thread.start()
    return thread
