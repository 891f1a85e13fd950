#!/usr/bin/env python3
"""rosbot_description's `rosbot_sim`: a simulated ROSbot 2.0 in a 2D world of
coloured walls (catkinpy/bundled/rosbot/ holds the simulation itself).

Subscribes /cmd_vel (geometry_msgs/Twist: linear.x, angular.z); the robot
stops when no command came for cmd_vel_timeout (0.5 s) and at walls.
Publishes /odom, /pose, /joint_states, /battery, /range/{fl,fr,rl,rr},
/scan, /map (transient local), /path (transient local: where it drove),
/camera/rgb/image_raw (the world seen from the robot's camera), /tf
(odom -> base_link) and /tf_static (transient local: the sensors' mounts;
tf2_msgs is built on first need, see catkinpy/bundled/rosbot/transforms.py).
Serves /reset (std_srvs/Empty): back to the start pose. Setting x, y or yaw
while it runs teleports the robot. See catkinpy/bundled/rosbot/config.py
for every parameter.

Three threads: the executor (commands, services, parameters), the
simulation (100 steps a second, the sensors at their rates) and the camera
(renders and publishes at camera_rate).
"""

from catkinpy.bundled import node_support  # noqa: I001 (first: quiet signals while loading)

import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry, Path as PathMessage
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import BatteryState, Image, JointState, LaserScan, Range
from std_srvs.srv import Empty

from catkinpy.bundled.rosbot import config, messages, robot, transforms
from catkinpy.bundled.rosbot.drive import Drive, Limits
from catkinpy.bundled.rosbot.render import CameraModel, Renderer
from catkinpy.bundled.rosbot.sensors import ScanConfig, occupancy_grid, ranges, scan
from catkinpy.bundled.rosbot.world import Pose, World, WorldError, default_world_path, load_world

PHYSICS_RATE = 100.0  # Hz
BATTERY_RATE = 2.5  # Hz, as the firmware
PATH_RATE = 2.0  # Hz, when the path grew
LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)  # type: ignore[no-untyped-call]


class Every:
    """Due at a rate on the simulation clock, without drift."""

    def __init__(self, rate: float) -> None:
        self.period, self.due = 1.0 / rate, 0.0

    def __call__(self, now: float) -> bool:
        if now < self.due:
            return False
        self.due = max(self.due + self.period, now)
        return True


class RosbotSim(Node):
    def __init__(self) -> None:
        super().__init__("rosbot_sim")
        self.values: dict[str, Any] = {}
        for param in config.PARAMS:
            self.values[param.name] = self._declare(param)
        self.world = _load(self.values["world"])
        self.start = self._start_pose(self.world.start)
        self.lock = threading.Lock()
        self.drive = Drive(self.world, self.start, self._limits(),
                           odom_noise=self.values["odom_noise"], seed=self.values["seed"] or None)
        problem = self.drive.teleport(self.start)
        if problem is not None:
            raise node_support.NodeConfigError(f"cannot start: {problem}")
        self.told: set[str] = set()
        self.stopping = threading.Event()
        self._make_interfaces()
        self.add_on_set_parameters_callback(self._parameters_changed)
        self.threads = [
            threading.Thread(target=self._loop, args=(self._simulate,), name="sim", daemon=True),
            threading.Thread(target=self._loop, args=(self._camera,), name="camera", daemon=True),
        ]
        for thread in self.threads:
            thread.start()
        start = self.start
        node_support.logger(self).info(
            f"ROSbot 2.0 in {self.world.path.name} at x {start.x:g}, y {start.y:g}, yaw "
            f"{start.yaw:g}: drive it on /cmd_vel; /odom, /scan, /camera/rgb/image_raw ..."
        )

    # -- parameters ---------------------------------------------------------
    def _declare(self, param: config.Param) -> Any:
        if param.name in config.POSE or param.name == "world":
            from catkinpy.ros.params.ros1_types import declare_dynamic

            value = declare_dynamic(self, param.name, param.default, param.description)
            if param.name == "world":
                return str(value)
            return _checked(lambda: config.optional_number(value, param.name))
        value = node_support.declare(self, param.name, param.default, param.description)
        why = param.check(value) if param.check is not None else None
        if why is not None:
            raise node_support.NodeConfigError(f"parameter {param.name!r} {why}")
        return value

    def _start_pose(self, world_start: Pose) -> Pose:
        x, y, yaw = (self.values[name] for name in config.POSE)
        return Pose(world_start.x if x is None else x, world_start.y if y is None else y,
                    world_start.yaw if yaw is None else yaw)  # fmt: skip

    def _limits(self) -> Limits:
        values = self.values
        return Limits(
            max_linear=values["linear.x.max_velocity"],
            max_angular=values["angular.z.max_velocity"],
            linear_accel=values["linear.x.max_acceleration"],
            angular_accel=values["angular.z.max_acceleration"],
            cmd_vel_timeout=values["cmd_vel_timeout"],
            wheel_separation=values["wheel_separation"],
            wheel_radius=values["wheel_radius"],
        )

    def _parameters_changed(self, parameters: list[Any]) -> SetParametersResult:
        changes: dict[str, Any] = {}
        for parameter in parameters:
            param = config.BY_NAME.get(parameter.name)
            if param is None:
                continue  # use_sim_time and the like
            if not param.runtime:
                why = f"{param.name} is read at start only: restart the simulation to change it"
                return SetParametersResult(successful=False, reason=why)
            try:
                if param.name in config.POSE:
                    changes[param.name] = config.optional_number(parameter.value, param.name)
                    continue
                value = node_support.convert(param.name, parameter.value, type(param.default))
            except (ValueError, node_support.NodeConfigError) as error:
                return SetParametersResult(successful=False, reason=str(error))
            refused = param.check(value) if param.check is not None else None
            if refused is not None:
                return SetParametersResult(successful=False, reason=f"{param.name} {refused}")
            changes[param.name] = value
        problem = self._apply(changes)
        return SetParametersResult(successful=problem is None, reason=problem or "")

    def _apply(self, changes: dict[str, Any]) -> str | None:
        with self.lock:
            if any(name in changes for name in config.POSE):
                current = self.drive.pose
                pose = Pose(*(
                    getattr(current, name) if changes.get(name, getattr(current, name)) is None
                    else changes.get(name, getattr(current, name))
                    for name in config.POSE
                ))  # fmt: skip
                why = self.drive.teleport(pose)
                if why is not None:
                    return f"cannot teleport: {why}"
                self.start = pose  # /reset comes back here
                self.drive.start = pose
                self.path.clear()
            self.values.update(changes)
            self.drive.limits = self._limits()
            self.drive.odom_noise = self.values["odom_noise"]
        return None

    # -- interfaces ---------------------------------------------------------
    def _make_interfaces(self) -> None:
        values = self.values
        odom_frame, base_frame = values["odom_frame_id"], values["base_frame_id"]
        covariance = (values["covariance_x"], values["covariance_y"], values["covariance_yaw"])
        self.odom_message = messages.odometry(odom_frame, base_frame, covariance)
        self.pose_message = PoseStamped()
        self.joints_message = messages.joint_states(base_frame)
        self.scan_config = ScanConfig(values["scan_samples"], values["range_min"],
                                      values["range_max"], values["scan_noise"])  # fmt: skip
        self.scan_message = messages.laser_scan(self.scan_config, values["scan_rate"])
        self.range_messages = {s.name: messages.range_message(s.name) for s in robot.RANGE_SENSORS}
        self.battery_message = messages.battery_state()
        model = CameraModel(values["camera_width"], values["camera_height"], values["camera_fov"])
        self.renderer = Renderer(self.world, model)
        self.image_message = messages.image(values["camera_frame_id"], model.width, model.height)
        self.path = messages.PathBuilder("map")
        self.odom_pub = self.create_publisher(Odometry, "/odom", 10)
        self.pose_pub = self.create_publisher(PoseStamped, "/pose", 10)
        self.joints_pub = self.create_publisher(JointState, "/joint_states", 10)
        self.scan_pub = self.create_publisher(LaserScan, "/scan", 10)
        self.range_pubs = {name: self.create_publisher(Range, f"/range/{name}", 10)
                           for name in self.range_messages}  # fmt: skip
        self.battery_pub = self.create_publisher(BatteryState, "/battery", 10)
        self.image_pub = self.create_publisher(Image, "/camera/rgb/image_raw", 10)
        self.map_pub = self.create_publisher(OccupancyGrid, "/map", LATCHED)
        self.path_pub = self.create_publisher(PathMessage, "/path", LATCHED)
        grid = occupancy_grid(self.world)
        self.map_pub.publish(messages.occupancy_grid(grid, "map", self.get_clock().now().to_msg()))
        self.create_subscription(Twist, "/cmd_vel", self._command, 10)
        self.create_service(Empty, "/reset", self._reset)
        self.tf_message: Any = None  # set once tf2_msgs imports
        self.odom_transform = transforms.odom_transform(odom_frame, base_frame)
        log = node_support.logger(self)
        transforms.when_available(self._start_tf, log.info, log.warning)

    def _start_tf(self, message_class: Any) -> None:
        """With TFMessage, now or from the thread that built tf2_msgs."""
        values = self.values
        try:  # As tf2's broadcasters: /tf depth 100, /tf_static depth 1 transient local.
            tf_pub = self.create_publisher(message_class, "/tf", 100)
            static_pub = self.create_publisher(message_class, "/tf_static", LATCHED)
            stamp = self.get_clock().now().to_msg()
            static_pub.publish(message_class(transforms=transforms.static_transforms(
                values["base_frame_id"], values["camera_frame_id"], stamp)))  # fmt: skip
        except Exception:
            if self.stopping.is_set() or not self.context.ok():
                return  # ended while tf2_msgs was being built
            raise
        self.static_pub = static_pub  # kept: it serves late subscribers
        with self.lock:
            self.tf_pub, self.tf_message = tf_pub, message_class(transforms=[self.odom_transform])

    def _command(self, twist: Twist) -> None:
        ignored = [f"{name} {value:g}" for name, value in (
            ("linear.y", twist.linear.y), ("linear.z", twist.linear.z),
            ("angular.x", twist.angular.x), ("angular.y", twist.angular.y),
        ) if value]  # fmt: skip
        notes = [("ignored", f"/cmd_vel {', '.join(ignored)} ignored: a differential drive "
                  "follows only linear.x and angular.z")] if ignored else []  # fmt: skip
        with self.lock:
            notes += self.drive.command(twist.linear.x, twist.angular.z, time.monotonic())
        for kind, sentence in notes:  # each kind once: a stream of them would flood the log
            if kind not in self.told:
                self.told.add(kind)
                node_support.logger(self).warning(f"{sentence} (said once)")

    def _reset(self, request: Empty.Request, response: Empty.Response) -> Empty.Response:
        with self.lock:
            self.drive.reset()
            self.path.clear()
        node_support.logger(self).info("reset: back at the start pose")
        return response

    # -- threads ------------------------------------------------------------
    def _loop(self, body: Callable[[], float]) -> None:
        """Run `body` until the node stops; it returns how long to sleep."""
        while not self.stopping.is_set():
            try:
                pause = body()
            except RuntimeError:
                if self.context.ok():
                    raise
                return  # shut down by a signal, before destroy_node stopped us
            if pause > 0:
                self.stopping.wait(pause)

    def _setup_timers(self) -> None:
        values = self.values
        self.due_odom = Every(values["publish_rate"])
        self.due_scan = Every(values["scan_rate"])
        self.due_range = Every(values["range_rate"])
        self.due_battery = Every(BATTERY_RATE)
        self.due_path = Every(PATH_RATE)
        self.next_step = time.monotonic()

    def _simulate(self) -> float:
        if not hasattr(self, "next_step"):
            self._setup_timers()
        now = time.monotonic()
        dt = 1.0 / PHYSICS_RATE
        if now - self.next_step > 0.5:  # stalled (a stopped process): do not catch up
            self.next_step = now
        while self.next_step <= now:
            with self.lock:
                self.drive.step(dt, self.next_step)
            self.next_step += dt
        stamp = self.get_clock().now().to_msg()
        with self.lock:
            pose = self.drive.pose
            self.path.add(pose, stamp)
            if self.due_odom(now):
                messages.fill_odometry(self.odom_message, self.drive, stamp)
                messages.pose_stamped(self.values["odom_frame_id"], self.drive.odom, stamp,
                                      self.pose_message)  # fmt: skip
                messages.fill_joint_states(self.joints_message, self.drive, stamp)
                self.odom_pub.publish(self.odom_message)
                self.pose_pub.publish(self.pose_message)
                self.joints_pub.publish(self.joints_message)
                if self.tf_message is not None:
                    transforms.fill_odom_transform(self.odom_transform, self.drive.odom, stamp)
                    self.tf_message.transforms = [self.odom_transform]
                    self.tf_pub.publish(self.tf_message)
            if self.due_battery(now):
                messages.fill_battery(self.battery_message, self.drive, stamp)
                self.battery_pub.publish(self.battery_message)
            if self.due_path(now) and self.path.changed:
                self.path.message.header.stamp = stamp
                self.path_pub.publish(self.path.message)
                self.path.changed = False
        if self.due_scan(now):
            self.scan_config = ScanConfig(self.scan_config.samples, self.scan_config.range_min,
                                          self.scan_config.range_max, self.values["scan_noise"])
            messages.fill_scan(self.scan_message,
                               scan(self.world, pose, self.scan_config, self.drive.rng), stamp)
            self.scan_pub.publish(self.scan_message)
        if self.due_range(now):
            for name, value in ranges(self.world, pose, self.values["range_noise"],
                                      self.drive.rng).items():  # fmt: skip
                message = self.range_messages[name]
                message.header.stamp = stamp
                message.range = value
                self.range_pubs[name].publish(message)
        return self.next_step - time.monotonic()

    def _camera(self) -> float:
        if not hasattr(self, "next_frame"):
            self.next_frame = time.monotonic()
        with self.lock:
            pose = self.drive.pose
        message = self.image_message
        message.data = self.renderer.frame(pose)
        message.header.stamp = self.get_clock().now().to_msg()
        self.image_pub.publish(message)
        period = 1.0 / self.values["camera_rate"]
        self.next_frame += period
        now = time.monotonic()
        if self.next_frame < now - period:  # late by more than a frame: skip those
            self.next_frame = now
        return self.next_frame - now

    def destroy_node(self) -> None:
        self.stopping.set()
        for thread in self.threads:
            if thread.is_alive() and thread is not threading.current_thread():
                thread.join(timeout=1.0)
        super().destroy_node()  # type: ignore[no-untyped-call]


def _checked(read: Callable[[], Any]) -> Any:
    try:
        return read()
    except ValueError as error:
        raise node_support.NodeConfigError(str(error)) from None


def _load(world: str) -> World:
    path = Path(world).expanduser() if world else default_world_path()
    try:
        return load_world(path)
    except WorldError as error:
        raise node_support.NodeConfigError("\n".join(error.problems)) from None


def main() -> None:
    node_support.run(RosbotSim, "rosbot_sim")


if __name__ == "__main__":
    main()
