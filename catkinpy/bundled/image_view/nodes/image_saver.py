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

import io
import os
import re
import time
from pathlib import Path
from typing import Any

from PIL import Image as PillowImage
from rclpy.node import Node
from sensor_msgs.msg import Image
from std_srvs.srv import Empty

from catkinpy.bundled.image_encodings import TARGET_MODES, ConversionError, RawImage, to_pillow
from catkinpy.fsutil import atomic_write

_SPEC = re.compile(r"%(%|[-+ #0]*\d*(?:\.\d+)?[a-zA-Z])")
EXTENSION = "jpg"  # what %s becomes, as in ROS 1
JPEG_QUALITY = 95  # OpenCV's default for cv::imwrite


def format_filename(filename_format: str, count: int) -> str:
    """ROS 1's boost::format use: no field, one field (the count), or two
    fields (the count and the extension jpg)."""
    fields = [m.group(1) for m in _SPEC.finditer(filename_format) if m.group(1) != "%"]
    if len(fields) > 2 or any(f[-1] not in "diuxXos" for f in fields):
        raise ValueError(f"filename_format {filename_format!r} must have at most %04i and %s")
    values: tuple[object, ...] = (count, EXTENSION)[: len(fields)]
    try:
        return filename_format % values
    except (TypeError, ValueError):
        raise ValueError(
            f"filename_format {filename_format!r} cannot be filled with the count and "
            f"{EXTENSION!r} (use e.g. left%04i.%s)"
        ) from None


def file_format_of(filename: str) -> str:
    """The Pillow format writing `filename` (from its extension)."""
    suffix = Path(filename).suffix.lower()
    file_format = PillowImage.registered_extensions().get(suffix)
    if file_format is None or file_format not in PillowImage.SAVE:
        raise ValueError(
            f"cannot write {filename!r}: unknown image type {suffix or '(no extension)'}; "
            "use .jpg or .png"
        )
    return file_format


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


def write_problem(error: OSError) -> str:
    """Why a file could not be written, in words (mkdir of a folder whose
    name is taken by a file says only "File exists")."""
    if isinstance(error, FileExistsError | NotADirectoryError) and error.filename:
        return f"{error.filename} is a file, not a folder"
    return error.strerror or str(error)


def _file_mode() -> int:
    """The mode a plain open() would give a new file (0o666 less the umask);
    the temporary file of atomic_write is private (0o600) until renamed."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


FILE_MODE = _file_mode()


def write_image(path: Path, picture: PillowImage.Image, file_format: str) -> None:
    """Encode first, then write through a temporary file and a rename."""
    buffer = io.BytesIO()
    options = {"quality": JPEG_QUALITY} if file_format == "JPEG" else {}
    picture.save(buffer, format=file_format, **options)
    atomic_write(path, buffer.getvalue(), mode=FILE_MODE)


def main() -> None:
    node_support.run(ImageSaver, "image_saver")


if __name__ == "__main__":
    main()
