"""The images of the simulated camera (astra_launch's `camera` node), as
rgb8 `bytes` ready to assign to `sensor_msgs/Image.data`.

Assigning `bytes` to a message costs ~0.1 ms a frame where a numpy array
costs ~55 ms, so every source hands out bytes, built once where possible.

Patterns (parameter `pattern`):
- `constant`: every byte is `brightness` (0-255), so the tutorial's average
  is exactly `brightness`.
- `moving`: grey vertical stripes, 32 px wide, that scroll right 4 px a
  frame over a level that rises and falls. Frame k (counted from 0) has the
  level L = 255 * min(k % 120, 120 - k % 120) // 60, stripes alternating
  L + A and L - A with A = min(L, 255 - L, 64). When the width is a multiple
  of 64 the average of frame k is exactly L: 0, 4, 8, ... 255 at k = 60,
  ... 4, then 0 again at k = 120 (a 4 s cycle at 30 Hz).
- `noise`: every byte is brightness - A or brightness + A, with
  A = min(brightness, 255 - brightness, 64), half of each in a fixed
  shuffled order (an odd count gets one byte of brightness itself). The
  average is exactly `brightness`, yet (unless A is 0) no single byte is,
  and no row or column reliably: what the tutorial's checks use to tell the
  average of all bytes from one byte or a part of the image.
- a `folder` of .png/.jpg/.jpeg files: played in name order, looping, each
  resized to width x height.

No rclpy here: the camera node asks a FrameSource for frame k. numpy (and
Pillow, for a folder) is imported where frames are made, not with this
module: the camera creates its node first, so its DDS discovery runs while
numpy loads (~50 ms), not after (camera.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

PATTERNS = ("constant", "moving", "noise")
NOISE_SEED = 20180611  # fixed: the same frame every time, for a given size
MOVING_CYCLE = 120  # frames
STRIPE_WIDTH = 32  # px; a light and a dark stripe make one 64 px period
STRIPE_STEP = 4  # px a frame
MAX_CONTRAST = 64
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
# Decoded folder frames are kept while they fit in this many bytes; beyond
# that each frame is decoded again when it is due.
CACHE_BUDGET = 512 * 1024 * 1024
# The largest image: 4K UHD, the biggest mode of common cameras (the Astra's
# is 1280x1024). A frame is then 24.9 MB; measured peak RSS 227 MB for the
# camera and 252 MB for one subscriber. 8192x8192 frames (201 MB) took the
# camera past 1 GB, and a subscriber twice that.
MAX_PIXELS = 3840 * 2160


class FrameError(ValueError):
    """A configuration no frame can be made from (message says which)."""


@dataclass(frozen=True)
class CameraConfig:
    width: int = 640
    height: int = 480
    pattern: str = "moving"
    brightness: int = 128
    folder: str = ""

    def check(self) -> None:
        if self.width <= 0 or self.height <= 0:
            raise FrameError(
                f"image size must be positive, got width={self.width} height={self.height}"
            )
        if self.width * self.height > MAX_PIXELS:
            raise FrameError(
                f"image size {self.width}x{self.height} is too large: width x height must be "
                f"at most {MAX_PIXELS} pixels (3840x2160)"
            )
        if not self.folder and self.pattern not in PATTERNS:
            raise FrameError(
                f"unknown pattern {self.pattern!r}; use one of: {', '.join(PATTERNS)}"
                " (or set parameter folder)"
            )
        if not 0 <= self.brightness <= 255:
            raise FrameError(f"brightness must be 0-255, got {self.brightness}")


def moving_level(k: int) -> int:
    """The average brightness of frame k of the `moving` pattern."""
    phase = k % MOVING_CYCLE
    half = MOVING_CYCLE // 2
    return 255 * min(phase, MOVING_CYCLE - phase) // half


class FrameSource:
    """Frame k of the configured pattern or folder, as rgb8 bytes."""

    def __init__(self, config: CameraConfig) -> None:
        config.check()
        self.config = config
        self.size = config.width * config.height * 3
        # The one frame of the patterns that do not move (none for the others).
        self._constant = b""
        if not config.folder and config.pattern == "constant":
            self._constant = bytes([config.brightness]) * self.size
        elif not config.folder and config.pattern == "noise":
            self._constant = noise_frame(self.size, config.brightness)
        self._rows: dict[int, bytes] = {}
        self._files: list[Path] = []
        self._decoded: dict[int, bytes] = {}
        if config.folder:
            self._files = folder_images(Path(config.folder))
            # Decode the first image now so that a bad folder fails at start.
            self._decoded[0] = decode_image(self._files[0], config.width, config.height)

    @property
    def description(self) -> str:
        if self.config.folder:
            return f"{len(self._files)} images from {self.config.folder}"
        if self.config.pattern in ("constant", "noise"):
            return f"pattern {self.config.pattern}, brightness {self.config.brightness}"
        return "pattern moving"

    def frame(self, k: int) -> bytes:
        if self.config.folder:
            return self._folder_frame(k % len(self._files))
        if self.config.pattern in ("constant", "noise"):
            return self._constant
        return self._moving_row(k % MOVING_CYCLE) * self.config.height

    def _moving_row(self, k: int) -> bytes:
        row = self._rows.get(k)
        if row is None:
            import numpy

            level = moving_level(k)
            contrast = min(level, 255 - level, MAX_CONTRAST)
            columns = numpy.arange(self.config.width) - STRIPE_STEP * k
            light = (columns // STRIPE_WIDTH) % 2 == 0
            values = numpy.where(light, level + contrast, level - contrast).astype(numpy.uint8)
            row = numpy.repeat(values, 3).tobytes()
            self._rows[k] = row
        return row

    def _folder_frame(self, index: int) -> bytes:
        frame = self._decoded.get(index)
        if frame is None:
            frame = decode_image(self._files[index], self.config.width, self.config.height)
            if (len(self._decoded) + 1) * self.size <= CACHE_BUDGET:
                self._decoded[index] = frame
        return frame


def noise_contrast(brightness: int) -> int:
    """A of the `noise` pattern: how far its bytes are from `brightness`."""
    return min(brightness, 255 - brightness, MAX_CONTRAST)


def noise_frame(size: int, brightness: int) -> bytes:
    """`size` bytes averaging exactly `brightness`, none of them equal to it
    (but one when `size` is odd), in a fixed shuffled order."""
    import numpy

    contrast = noise_contrast(brightness)
    half = size // 2
    values = numpy.full(size, brightness, dtype=numpy.uint8)
    values[:half] = brightness - contrast
    values[half : 2 * half] = brightness + contrast
    numpy.random.default_rng(NOISE_SEED).shuffle(values)
    return values.tobytes()


def folder_images(folder: Path) -> list[Path]:
    """The image files of `folder`, in name order (FrameError if none)."""
    if not folder.is_dir():
        raise FrameError(f"folder {folder} does not exist or is not a folder")
    files = sorted(
        p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES
    )
    if not files:
        raise FrameError(f"folder {folder} holds no .png or .jpg images")
    return files


def decode_image(path: Path, width: int, height: int) -> bytes:
    """The image at `path` as rgb8 bytes of width x height."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            rgb = image.convert("RGB")
            if rgb.size != (width, height):
                rgb = rgb.resize((width, height), Image.Resampling.BILINEAR)
            return rgb.tobytes()
    except (OSError, UnidentifiedImageError, ValueError) as error:
        raise FrameError(f"cannot read image {path}: {error}") from None
