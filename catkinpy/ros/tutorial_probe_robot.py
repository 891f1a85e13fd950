"""The tutorial probe's look at the simulated ROSbot (tutorial_probe.py's
`robot_settles` request), for the drive-to-light step's check:

    {"op": "robot_settles", "odom": "/odom", "cmd": "/cmd_vel", "quiet": 2, "timeout": 30}

It listens to the robot's /odom and to the motion commands on /cmd_vel
until the robot is at rest and no command that moves it (a Twist with a
non-zero field) came for QUIET seconds, or until the timeout. The answer
says where the robot is and what was commanded while it listened.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from catkinpy.ros.tutorial_probe import Probe

AT_REST = 1e-6  # m/s, rad/s: the simulation reports exactly 0 when it stopped


@dataclass
class Listened:
    started: float
    commands: int = 0
    motions: int = 0
    last_motion: float | None = None
    odom: Any = None
    moved_at: float | None = None  # when /odom last showed the robot moving

    def command(self, message: Any) -> None:
        self.commands += 1
        linear, angular = message.linear, message.angular
        values = (linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
        if any(abs(v) > 0.0 for v in values):
            self.motions += 1
            self.last_motion = time.monotonic()

    def odometry(self, message: Any) -> None:
        self.odom = message
        if self.moving:
            self.moved_at = time.monotonic()

    @property
    def moving(self) -> bool:
        if self.odom is None:
            return False
        twist = self.odom.twist.twist
        return bool(abs(twist.linear.x) > AT_REST or abs(twist.angular.z) > AT_REST)

    def settled(self, quiet: float) -> bool:
        """At rest, with no motion command and no motion for `quiet` seconds."""
        if self.odom is None or self.moving:
            return False
        now = time.monotonic()
        latest = max(self.started, self.last_motion or 0.0, self.moved_at or 0.0)
        return now - latest >= quiet


def robot_settles(probe: Probe, request: dict[str, Any]) -> dict[str, Any]:
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry

    from catkinpy.ros.tutorial_probe import request_ended

    listened = Listened(time.monotonic())
    quiet = float(request.get("quiet", 2.0))
    subscriptions = [
        probe.node.create_subscription(Twist, request.get("cmd", "/cmd_vel"), listened.command, 50),
        probe.node.create_subscription(
            Odometry, request.get("odom", "/odom"), listened.odometry, 50
        ),
    ]
    try:
        settled = probe._wait(lambda: listened.settled(quiet), request)
    finally:
        for subscription in subscriptions:
            probe.node.destroy_subscription(subscription)
    now = time.monotonic()
    answer: dict[str, Any] = {
        "ok": settled,
        "commands": listened.commands,
        "motions": listened.motions,
        "since_motion": None if listened.last_motion is None else now - listened.last_motion,
        "odom": listened.odom is not None,
        "ended": request_ended(request),
    }
    if listened.odom is not None:
        pose = listened.odom.pose.pose
        answer.update(
            x=pose.position.x, y=pose.position.y,
            yaw=2 * math.atan2(pose.orientation.z, pose.orientation.w),
            moving=listened.moving,
        )  # fmt: skip
    return answer
