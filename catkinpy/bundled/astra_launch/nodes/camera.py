#!/usr/bin/env python3
"""astra_launch's `camera`: a simulated Orbbec Astra RGB camera.

Publishes sensor_msgs/Image (rgb8, header stamped, frame_id
camera_rgb_optical_frame) on the private topic `~/rgb/image_raw`. The node
is called `camera`, so the topic is /camera/rgb/image_raw, the topic of the
real Astra driver, both for `catkinpy run astra_launch camera` and for
astra.launch. Renaming the node (`__name:=front_camera`) moves its topic
with it (/front_camera/rgb/image_raw), as a namespace moves the real one.

Parameters (all may be set at start, `_rate:=60`, or at runtime with
`catkinpy param set /camera/brightness 200`; a deleted one reads as its
default, as in ROS 1):
  width, height  image size in pixels (640 x 480), at most 3840 x 2160
                 pixels in all (width x height), checked at start and on
                 every change of either
  rate           frames per second (30.0)
  pattern        `moving` (default), `constant` or `noise`; see camera_frames.py
                 for the brightness of each frame
  brightness     0-255, the value of every byte with pattern `constant`, the
                 average with `noise` (128)
  folder         play the .png/.jpg images of this folder instead, in name
                 order, looping, resized to width x height ('')
  frame_id       header.frame_id (camera_rgb_optical_frame)
A value that cannot work prints one line on stderr and exits with status 1.
"""

from catkinpy.bundled import node_support  # noqa: I001 (first: quiet signals while loading)

import threading
import time
from dataclasses import replace
from typing import Any

from rclpy.node import Node

from catkinpy.bundled.camera_frames import CameraConfig, FrameError, FrameSource

DEFAULT_FRAME_ID = "camera_rgb_optical_frame"
DEFAULT_RATE = 30.0
QUEUE_DEPTH = 10
_FRAME_DEFAULTS = CameraConfig()
# What each parameter is when not given, or after `catkinpy param delete`.
DEFAULTS: dict[str, Any] = {
    "width": _FRAME_DEFAULTS.width,
    "height": _FRAME_DEFAULTS.height,
    "pattern": _FRAME_DEFAULTS.pattern,
    "brightness": _FRAME_DEFAULTS.brightness,
    "folder": _FRAME_DEFAULTS.folder,
    "rate": DEFAULT_RATE,
    "frame_id": DEFAULT_FRAME_ID,
}


class Camera(Node):
    def __init__(self) -> None:
        super().__init__("camera")
        # Imported once the node exists: sensor_msgs loads numpy (~50 ms)
        # while the DDS participant made just now is being discovered
        # (camera_frames defers numpy likewise). Measured with one other
        # participant in the graph: `catkinpy run astra_launch camera`
        # visible in 0.34 s instead of 0.44 s (docs/notes/run-to-graph.md).
        from sensor_msgs.msg import Image

        def declare(name: str, description: str) -> Any:
            return node_support.declare(self, name, DEFAULTS[name], description)

        config = CameraConfig(
            width=declare("width", "image width in pixels (width x height <= 3840x2160)"),
            height=declare("height", "image height in pixels (width x height <= 3840x2160)"),
            pattern=declare("pattern", "moving, constant or noise"),
            brightness=declare(
                "brightness", "0-255: every byte (pattern constant), the average (pattern noise)"
            ),
            folder=declare("folder", "folder of .png/.jpg images to play"),
        )
        self.rate: float = declare("rate", "frames per second")
        self.frame_id: str = declare("frame_id", "header.frame_id")
        check_rate(self.rate)
        self.source = make_source(config)
        self.count = 0
        self.problems = node_support.OnceLog(self)
        self.message: Image = Image()
        self.publisher = self.create_publisher(Image, "~/rgb/image_raw", QUEUE_DEPTH)
        # Frames come from a thread of their own that sleeps between them: the
        # executor waking for a timer costs more (6.5% of a core at 30 Hz
        # against 4%). The executor still serves the parameter services.
        self.wake = threading.Event()  # a new rate, or the end
        self.stopping = False
        self.frames = threading.Thread(target=self.publish_loop, name="frames", daemon=True)
        node_support.on_parameter_change(self, DEFAULTS, self.reconfigure)
        self.frames.start()
        node_support.logger(self).info(
            f"publishing {config.width}x{config.height} rgb8 at {self.rate:g} Hz on "
            f"{self.publisher.topic_name} ({self.source.description})"
        )

    def publish_loop(self) -> None:
        """Publish a frame every 1/rate s, on time: a late frame does not
        delay the next ones, and periods missed altogether are skipped. Each
        frame is put in the message while waiting for its time, so that only
        the stamp and the publish call lie between its stamp and its
        subscribers (0.1 ms less; docs/notes/image-latency.md)."""
        due = time.monotonic()
        prepared = self.prepare_frame()
        while not self.stopping:
            try:
                if prepared:
                    self.publish_prepared()
                self.count += 1
                prepared = self.prepare_frame()
            except RuntimeError:
                if self.context.ok():
                    raise
                return  # shut down by a signal, before destroy_node stopped us
            period = 1.0 / self.rate
            due += period
            delay = due - time.monotonic()
            if delay < -period:
                due = time.monotonic()
            elif delay > 0 and self.wake.wait(delay):
                self.wake.clear()
                due = time.monotonic()

    def destroy_node(self) -> None:
        self.stopping = True
        self.wake.set()
        if self.frames.is_alive() and self.frames is not threading.current_thread():
            self.frames.join(timeout=1.0)
        super().destroy_node()  # type: ignore[no-untyped-call]

    def prepare_frame(self) -> bool:
        """Frame `count` into the message, all but its stamp and frame_id;
        False (and a warning, once) if it cannot be made."""
        source = self.source  # one source per frame, even while it is replaced
        config = source.config
        try:
            data = source.frame(self.count)
        except FrameError as error:
            self.problems.warning(f"{error}; frame skipped")
            return False
        message = self.message
        message.height = config.height
        message.width = config.width
        message.encoding = "rgb8"
        message.is_bigendian = 0
        message.step = config.width * 3
        message.data = data
        return True

    def publish_prepared(self) -> None:
        message = self.message
        message.header.stamp = self.get_clock().now().to_msg()
        message.header.frame_id = self.frame_id
        self.publisher.publish(message)

    def reconfigure(self, changes: dict[str, Any]) -> None:
        """A runtime parameter change: checked in full before anything changes."""
        frame_keys = {"width", "height", "pattern", "brightness", "folder"}
        frame_changes = {key: value for key, value in changes.items() if key in frame_keys}
        source = self.source
        if frame_changes:
            source = make_source(replace(self.source.config, **frame_changes))
        rate = changes.get("rate", self.rate)
        check_rate(rate)
        self.source = source
        self.frame_id = changes.get("frame_id", self.frame_id)
        if rate != self.rate:
            self.rate = rate
            self.wake.set()


def check_rate(rate: float) -> None:
    if not rate > 0 or rate > 1000:
        raise node_support.NodeConfigError(f"rate must be between 0 and 1000 Hz, got {rate:g}")


def make_source(config: CameraConfig) -> FrameSource:
    try:
        return FrameSource(config)
    except FrameError as error:
        raise node_support.NodeConfigError(str(error)) from None


def main() -> None:
    node_support.run(Camera, "camera")


if __name__ == "__main__":
    main()
