#!/usr/bin/env python3
"""image_view's `image_saver`, as in ROS 1 (image_pipeline's image_saver.cpp).

Subscribes to `image` (sensor_msgs/Image), a relative name: redirect it with
`image:=/camera/rgb/image_raw` or `<remap from="/image" to="..."/>`.
Parameters (private, as in ROS 1):
  save_all_image    save every frame (true); false: only on ~save calls
  filename_format   'left%04i.%s': %04i (or %04d) is the count of saved
                    images, %s the extension jpg; a relative path is relative
                    to the node's working folder
  encoding          what is written: bgr8/rgb8 colour (bgr8), rgba8/bgra8 with
                    alpha, mono8 grey, mono16 16-bit grey (PNG)
  stamped_filename  put the time in ns in front of the file name (false)
Service `~save` (std_srvs/Empty): save the next frame that arrives; the
reply is sent at once, as ROS 1 does (it sets a flag and returns).

Differences from ROS 1: an existing file is never overwritten (ROS 1
counts from 0 at every start): the count goes on after the highest one
whose file exists, so a second run writes left0005.jpg after left0000.jpg
to left0004.jpg, and says so once; a format without a count warns once that
each save replaces its file. The node is called `image_saver`, not an
anonymous name, so /image_saver/save exists without a launch file; a missing
folder is created; a file is written to a temporary name and renamed, so a
reader never sees half an image; the time stamp goes in front of the file's
name, not in front of its whole path; a file that cannot be written is
reported once and the node keeps running.

With CATKINPY_SAVES_LOG set to a file, each save also appends a line
`FILE SEC NANOSEC` there: the header stamp of the frame saved. catkinpy's
tutorial checks count the camera's frames between two saves by it, exactly,
however late a file appears. With CATKINPY_SAVE_WITH_FRAMES=1 (the checks
set it too) ~save is offered only once frames arrive: the camera may reach a
new image_saver a second or two after the node that asks for saves, and two
saves asked for before the first frame made one file.
"""

from catkinpy.bundled import node_support  # noqa: I001 (first: quiet signals while loading)

import os
import threading
import time
from pathlib import Path
from typing import Any

from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import Image
from std_srvs.srv import Empty

from catkinpy.bundled.image_encodings import TARGET_MODES, ConversionError, RawImage, to_pillow
from catkinpy.bundled.image_files import (
    file_format_of,
    format_filename,
    has_count,
    highest_saved_count,
    unused_count,
    write_image,
    write_problem,
)

SAVES_LOG = os.environ.get("CATKINPY_SAVES_LOG", "")  # see above
SAVE_WITH_FRAMES = os.environ.get("CATKINPY_SAVE_WITH_FRAMES") == "1"  # see above
# ROS 1's defaults; also what a parameter reads as after `catkinpy param delete`.
DEFAULTS: dict[str, Any] = {
    "save_all_image": True,
    "filename_format": "left%04i.%s",
    "encoding": "bgr8",
    "stamped_filename": False,
}


class ImageSaver(Node):
    def __init__(self) -> None:
        super().__init__("image_saver")
        def declare(name: str, description: str) -> Any:
            return node_support.declare(self, name, DEFAULTS[name], description)

        self.save_all_image: bool = declare("save_all_image", "save every frame")
        self.filename_format: str = declare(
            "filename_format", "%04i: count of saved images, %s: jpg"
        )
        self.encoding: str = declare("encoding", "bgr8, rgb8, mono8, mono16, ...")
        self.stamped_filename: bool = declare(
            "stamped_filename", "put the time in ns in front of file names"
        )
        check_settings(self.filename_format, self.encoding)
        self.save_requested = False
        self.problems = node_support.OnceLog(self)
        self.count = 0
        self.continue_after_existing_files()
        # raw: frames arrive as their CDR bytes, made into a message only when
        # one is saved. With save_all_image false (tutorial_2.launch) nearly
        # every frame is dropped, and converting each to Python (two copies of
        # 0.9 MB) took the CPU that the other subscribers need at that moment.
        # Best effort (as ROS 2's image_view subscribes, sensor data QoS): it
        # gets frames from reliable and best-effort cameras alike, and sends
        # the camera no acknowledgements to handle while it delivers a frame.
        # One frame queued, as ROS 1's queue size 1.
        best_effort = ReliabilityPolicy.BEST_EFFORT
        qos = QoSProfile(depth=1, reliability=best_effort)  # type: ignore[no-untyped-call]
        self.subscription = self.create_subscription(
            Image, "image", self.frame_callback, qos, raw=True
        )
        self.save_service: Any = None
        if not SAVE_WITH_FRAMES:
            self.save_service = self.create_service(Empty, "~/save", self.save_callback)
        node_support.on_parameter_change(self, DEFAULTS, self.reconfigure)
        # Pillow and its writers load now, beside the spinning node, not inside
        # the first save (0.1 s of CPU, 0.5 s on a busy machine): a first save
        # that paid for them came that much later than asked, and a tutorial
        # check measuring the frames between two saves saw 83-89 for 100+.
        threading.Thread(target=_load_pillow, name="load-pillow", daemon=True).start()

    def save_callback(self, request: Empty.Request, response: Empty.Response) -> Empty.Response:
        self.save_requested = True
        return response

    def frame_callback(self, frame: bytes) -> None:
        if self.save_service is None:  # SAVE_WITH_FRAMES: the first frame came
            self.save_service = self.create_service(Empty, "~/save", self.save_callback)
        if self.save_all_image or self.save_requested:
            self.image_callback(deserialize_message(frame, Image))

    def image_callback(self, image: Image) -> None:
        if not image.data:
            self.problems.warning("Couldn't save image, no data!")
            return
        # Never overwrite silently: skip files that appeared since the start,
        # and say once that a format without a count replaces its one file.
        self.count = unused_count(self.filename_format, self.count)
        filename = format_filename(self.filename_format, self.count)
        if not has_count(self.filename_format) and Path(filename).exists():
            self.problems.warning(
                f"filename_format {self.filename_format!r} has no count (%04i): each save "
                f"replaces {filename}"
            )
        if self.stamped_filename:
            path = Path(filename)
            filename = str(path.with_name(f"{time.time_ns()}{path.name}"))
        file_format = file_format_of(filename)
        raw = RawImage(image.width, image.height, image.encoding, image.step,
                       bool(image.is_bigendian), image.data)
        try:
            picture = to_pillow(raw, self.encoding, file_format)
            write_image(Path(filename), picture, file_format)
        except ConversionError as error:
            self.problems.error(str(error))
            return
        except OSError as error:
            self.problems.error(f"Couldn't save image {filename}: {write_problem(error)}")
            self.save_requested = False
            return
        node_support.logger(self).info(f"Saved image {filename}")
        self.save_requested = False
        self.count += 1
        if SAVES_LOG:
            with open(SAVES_LOG, "a", encoding="utf-8") as log:
                log.write(f"{Path(filename).name} {image.header.stamp.sec} "
                          f"{image.header.stamp.nanosec}\n")  # fmt: skip

    def reconfigure(self, changes: dict[str, Any]) -> None:
        filename_format = changes.get("filename_format", self.filename_format)
        encoding = changes.get("encoding", self.encoding)
        check_settings(filename_format, encoding)
        changed_format = filename_format != self.filename_format
        self.filename_format = filename_format
        self.encoding = encoding
        if changed_format:
            self.continue_after_existing_files()
        self.save_all_image = changes.get("save_all_image", self.save_all_image)
        self.stamped_filename = changes.get("stamped_filename", self.stamped_filename)

    def continue_after_existing_files(self) -> None:
        """ROS 1's image_saver counts from 0 at every start and overwrites the
        images of an earlier run; this one goes on after the highest count
        whose file exists (left0004.jpg there: the next is left0005.jpg)."""
        highest = highest_saved_count(self.filename_format)
        if highest is None or highest < self.count:
            return
        self.count = highest + 1
        node_support.logger(self).info(
            f"{format_filename(self.filename_format, highest)} exists: saving from "
            f"{format_filename(self.filename_format, self.count)} on, so that no image "
            "is overwritten"
        )


def check_settings(filename_format: str, encoding: str) -> None:
    if encoding not in TARGET_MODES:
        raise node_support.NodeConfigError(
            f"unknown encoding {encoding!r}; use one of: {', '.join(TARGET_MODES)}"
        )
    try:
        file_format_of(format_filename(filename_format, 0))
    except ValueError as error:
        raise node_support.NodeConfigError(str(error)) from None


def _load_pillow() -> None:
    from PIL import Image as PillowImage

    PillowImage.preinit()  # the JPEG and PNG writers among them


def main() -> None:
    node_support.run(ImageSaver, "image_saver")


if __name__ == "__main__":
    main()
