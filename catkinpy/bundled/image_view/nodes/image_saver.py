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

Differences from ROS 1: the node is called `image_saver`, not an anonymous
name, so /image_saver/save exists without a launch file; a missing folder is
created; a file is written to a temporary name and renamed, so a reader
never sees half an image; the time stamp goes in front of the file's name,
not in front of its whole path; a file that cannot be written is reported
once and the node keeps running.
"""

from catkinpy.bundled import node_support  # noqa: I001 (first: quiet signals while loading)

import time
from pathlib import Path
from typing import Any

from rclpy.node import Node
from sensor_msgs.msg import Image
from std_srvs.srv import Empty

from catkinpy.bundled.image_encodings import TARGET_MODES, ConversionError, RawImage, to_pillow
from catkinpy.bundled.image_files import file_format_of, format_filename, write_image, write_problem

class ImageSaver(Node):
    def __init__(self) -> None:
        super().__init__("image_saver")
        declare = node_support.declare
        self.save_all_image: bool = declare(self, "save_all_image", True, "save every frame")
        self.filename_format: str = declare(
            self, "filename_format", "left%04i.%s", "%04i: count of saved images, %s: jpg"
        )
        self.encoding: str = declare(self, "encoding", "bgr8", "bgr8, rgb8, mono8, mono16, ...")
        self.stamped_filename: bool = declare(
            self, "stamped_filename", False, "put the time in ns in front of file names"
        )
        check_settings(self.filename_format, self.encoding)
        self.count = 0
        self.save_requested = False
        self.problems = node_support.OnceLog(self)
        self.subscription = self.create_subscription(Image, "image", self.image_callback, 1)
        self.save_service = self.create_service(Empty, "~/save", self.save_callback)
        node_support.on_parameter_change(
            self,
            {"save_all_image": bool, "filename_format": str, "encoding": str,
             "stamped_filename": bool},
            self.reconfigure,
        )

    def save_callback(self, request: Empty.Request, response: Empty.Response) -> Empty.Response:
        self.save_requested = True
        return response

    def image_callback(self, image: Image) -> None:
        if not (self.save_all_image or self.save_requested):
            return
        if not image.data:
            self.problems.warning("Couldn't save image, no data!")
            return
        filename = format_filename(self.filename_format, self.count)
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

    def reconfigure(self, changes: dict[str, Any]) -> None:
        filename_format = changes.get("filename_format", self.filename_format)
        encoding = changes.get("encoding", self.encoding)
        check_settings(filename_format, encoding)
        self.filename_format = filename_format
        self.encoding = encoding
        self.save_all_image = changes.get("save_all_image", self.save_all_image)
        self.stamped_filename = changes.get("stamped_filename", self.stamped_filename)


def check_settings(filename_format: str, encoding: str) -> None:
    if encoding not in TARGET_MODES:
        raise node_support.NodeConfigError(
            f"unknown encoding {encoding!r}; use one of: {', '.join(TARGET_MODES)}"
        )
    try:
        file_format_of(format_filename(filename_format, 0))
    except ValueError as error:
        raise node_support.NodeConfigError(str(error)) from None


def main() -> None:
    node_support.run(ImageSaver, "image_saver")


if __name__ == "__main__":
    main()
