"""sensor_msgs/Image data → a Pillow image ready to be written, for
image_view's image_saver (what cv_bridge::toCvShare + cv::imwrite do in ROS 1).

ROS 1's `encoding` parameter (default bgr8) is the OpenCV layout the image is
converted to before cv::imwrite. Image files have one channel order of their
own, so here it only chooses what is written: colour (rgb8/bgr8), colour
with alpha (rgba8/bgra8), grey (mono8) or 16-bit grey (mono16). The colours
in the file are always the ones the camera sent.

No rclpy here: callers pass the message fields.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy

if TYPE_CHECKING:
    from PIL import Image

# Source encoding → (channels, bytes per channel, channel order as Pillow mode)
SOURCE_ENCODINGS: dict[str, tuple[int, int, str]] = {
    "rgb8": (3, 1, "RGB"),
    "bgr8": (3, 1, "BGR"),
    "rgba8": (4, 1, "RGBA"),
    "bgra8": (4, 1, "BGRA"),
    "mono8": (1, 1, "L"),
    "8UC1": (1, 1, "L"),
    "8UC3": (3, 1, "BGR"),
    "8UC4": (4, 1, "BGRA"),
    "mono16": (1, 2, "I;16"),
    "16UC1": (1, 2, "I;16"),
}
# Target encoding (the `encoding` parameter) → Pillow mode written.
TARGET_MODES: dict[str, str] = {
    "bgr8": "RGB",
    "rgb8": "RGB",
    "bgra8": "RGBA",
    "rgba8": "RGBA",
    "mono8": "L",
    "mono16": "I;16",
}
# What each file format can hold, for targets it cannot (JPEG has no alpha
# and no 16-bit grey).
_FORMAT_FALLBACK: dict[tuple[str, str], str] = {
    ("JPEG", "RGBA"): "RGB",
    ("JPEG", "I;16"): "L",
    ("BMP", "RGBA"): "RGB",
    ("BMP", "I;16"): "L",
}


class ConversionError(ValueError):
    """An image that cannot be converted (unknown encoding, wrong size)."""


@dataclass(frozen=True)
class RawImage:
    """The fields of sensor_msgs/Image that describe its pixels."""

    width: int
    height: int
    encoding: str
    step: int
    is_bigendian: bool
    data: bytes | bytearray | memoryview


def to_pillow(raw: RawImage, target: str, file_format: str) -> Image.Image:
    """`raw` converted for writing with Pillow as `file_format` (e.g. JPEG)."""
    layout = SOURCE_ENCODINGS.get(raw.encoding)
    if layout is None:
        raise ConversionError(
            f"Unable to convert {raw.encoding} image to {target}: supported encodings are "
            + ", ".join(SOURCE_ENCODINGS)
        )
    mode = TARGET_MODES.get(target)
    if mode is None:
        raise ConversionError(f"Unable to convert {raw.encoding} image to {target}")
    pixels = _pixel_array(raw, *layout)
    image = _as_image(pixels, layout[2])
    mode = _FORMAT_FALLBACK.get((file_format, mode), mode)
    return _convert(image, mode)


def _pixel_array(raw: RawImage, channels: int, depth: int, order: str) -> numpy.ndarray:
    row_bytes = raw.width * channels * depth
    if raw.width <= 0 or raw.height <= 0:
        raise ConversionError("image has no pixels")
    step = raw.step or row_bytes
    if step < row_bytes or len(raw.data) < step * (raw.height - 1) + row_bytes:
        raise ConversionError(
            f"{raw.encoding} image of {raw.width}x{raw.height} (step {raw.step}) "
            f"needs more than the {len(raw.data)} bytes it has"
        )
    buffer = numpy.frombuffer(raw.data, dtype=numpy.uint8)
    if buffer.size < step * raw.height:  # the last row may come without its padding
        padding = numpy.zeros(step * raw.height - buffer.size, numpy.uint8)
        buffer = numpy.concatenate([buffer, padding])
    rows = buffer[: step * raw.height].reshape(raw.height, step)[:, :row_bytes]
    if depth == 2:
        dtype = numpy.dtype(">u2" if raw.is_bigendian else "<u2")
        return numpy.ascontiguousarray(rows).view(dtype).reshape(raw.height, raw.width)
    return rows.reshape(raw.height, raw.width, channels) if channels > 1 else rows


def _as_image(pixels: numpy.ndarray, order: str) -> Image.Image:
    from PIL import Image  # at the first save, not in the node's start-up

    # Pillow picks the mode from the array: 2-D uint8 → L, uint16 → I;16,
    # 3 channels → RGB, 4 → RGBA.
    if order == "I;16":
        pixels = pixels.astype(numpy.uint16)
    elif order == "BGR":
        pixels = pixels[:, :, ::-1]
    elif order == "BGRA":
        pixels = pixels[:, :, [2, 1, 0, 3]]
    return Image.fromarray(numpy.ascontiguousarray(pixels))


def _convert(image: Image.Image, mode: str) -> Image.Image:
    from PIL import Image

    if image.mode == mode:
        return image
    if image.mode == "I;16":
        # 16-bit grey to 8 bits: keep the high byte, as a right shift by 8.
        high = (numpy.asarray(image, dtype=numpy.uint16) >> 8).astype(numpy.uint8)
        image = Image.fromarray(high)
        return image if mode == "L" else image.convert(mode)
    if mode == "I;16":
        grey = numpy.asarray(image.convert("L"), dtype=numpy.uint16) * 257
        return Image.fromarray(grey)
    return image.convert(mode)
