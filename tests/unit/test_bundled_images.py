"""The pure parts of the bundled nodes: the camera's frames (their documented
brightness) and image_saver's conversion of Image data for Pillow, plus its
ROS 1 file names."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from catkinpy.bundled.camera_frames import (
    MAX_PIXELS,
    MOVING_CYCLE,
    CameraConfig,
    FrameError,
    FrameSource,
    moving_level,
)
from catkinpy.bundled.image_encodings import ConversionError, RawImage, to_pillow
from catkinpy.bundled.image_files import (
    format_filename,
    highest_saved_count,
    unused_count,
)


def mean(frame: bytes) -> int:
    data = numpy.frombuffer(frame, numpy.uint8)
    return int(data.mean())


def test_constant_frame_is_every_byte_the_brightness() -> None:
    source = FrameSource(CameraConfig(pattern="constant", brightness=77))
    frame = source.frame(0)
    assert isinstance(frame, bytes)
    assert len(frame) == 640 * 480 * 3
    assert set(frame) == {77}
    assert source.frame(5) is frame  # built once


@pytest.mark.parametrize("brightness", [0, 1, 40, 128, 210, 255])
def test_noise_frame_averages_the_brightness_that_no_byte_has(brightness: int) -> None:
    source = FrameSource(CameraConfig(width=128, height=96, pattern="noise", brightness=brightness))
    frame = source.frame(0)
    data = numpy.frombuffer(frame, numpy.uint8)
    assert data.sum() == brightness * data.size  # exactly: the tutorial's integer average
    contrast = min(brightness, 255 - brightness, 64)
    assert set(frame) == ({brightness - contrast, brightness + contrast})
    assert source.frame(7) is frame
    if contrast:
        rows = data.reshape(96, 128 * 3).mean(axis=1)
        assert (rows != brightness).any()  # not even a row is the average, most of the time
        assert data[0] != brightness and data[: 3].mean() != brightness


def test_moving_levels_rise_and_fall_over_the_cycle() -> None:
    levels = [moving_level(k) for k in range(MOVING_CYCLE + 1)]
    assert levels[0] == 0
    assert levels[MOVING_CYCLE // 2] == 255
    assert levels[MOVING_CYCLE] == 0
    assert levels[1:4] == [4, 8, 12]
    half = MOVING_CYCLE // 2
    assert all(a < b for a, b in zip(levels[:half], levels[1 : half + 1], strict=True))


@pytest.mark.parametrize("k", [0, 1, 17, 59, 60, 61, 119, 120, 433])
def test_moving_frame_average_is_its_level(k: int) -> None:
    source = FrameSource(CameraConfig(width=640, height=4))
    assert mean(source.frame(k)) == moving_level(k)


def stripe_edges(frame: bytes, width: int) -> list[int]:
    row = numpy.frombuffer(frame, numpy.uint8)[: width * 3 : 3]
    return [x for x in range(1, width) if row[x] != row[x - 1]]


def test_moving_stripes_scroll_right_4_px_a_frame() -> None:
    source = FrameSource(CameraConfig(width=128, height=2))
    edges = stripe_edges(source.frame(30), 128)
    assert len(edges) == 4  # 32 px stripes, light and dark
    assert stripe_edges(source.frame(31), 128) == [x + 4 for x in edges]


@pytest.mark.parametrize(
    ("config", "message"),
    [
        (CameraConfig(width=0), "image size must be positive"),
        (CameraConfig(height=-1), "image size must be positive"),
        (CameraConfig(pattern="plaid"), "unknown pattern 'plaid'"),
        (CameraConfig(brightness=-1), "brightness must be 0-255"),
        (CameraConfig(folder="/nonexistent"), "does not exist"),
        (CameraConfig(width=100000), r"100000x480 is too large: .* at most 8294400 pixels"),
        (CameraConfig(width=3840, height=2161), "3840x2161 is too large"),
    ],
)
def test_bad_configurations_are_refused(config: CameraConfig, message: str) -> None:
    with pytest.raises(FrameError, match=message):
        FrameSource(config)


def test_the_largest_image_is_4k_uhd() -> None:
    CameraConfig(width=3840, height=2160).check()
    CameraConfig(width=2160, height=3840).check()  # portrait: the product counts
    assert MAX_PIXELS == 3840 * 2160


def test_folder_frames_loop_in_name_order_resized(tmp_path: Path) -> None:
    Image.new("RGB", (8, 8), (1, 2, 3)).save(tmp_path / "b.png")
    Image.new("L", (3, 5), 200).save(tmp_path / "a.jpg")
    (tmp_path / "c.txt").write_text("skip me", encoding="utf-8")
    source = FrameSource(CameraConfig(width=4, height=2, folder=str(tmp_path)))
    first, second, third = (source.frame(k) for k in range(3))
    assert len(first) == 4 * 2 * 3
    assert abs(mean(first) - 200) <= 2  # a.jpg (grey, lossy)
    assert set(second) == {1, 2, 3}  # b.png
    assert third == first


def test_unreadable_first_image_is_refused(tmp_path: Path) -> None:
    (tmp_path / "broken.png").write_bytes(b"not a png")
    with pytest.raises(FrameError, match="cannot read image .*broken.png"):
        FrameSource(CameraConfig(folder=str(tmp_path)))


RGB = numpy.arange(2 * 3 * 3, dtype=numpy.uint8).reshape(2, 3, 3) * 10


def raw(encoding: str, pixels: numpy.ndarray, *, bigendian: bool = False, pad: int = 0) -> RawImage:
    """`pixels` as the fields of an Image message, rows padded by `pad` bytes."""
    if pixels.dtype == numpy.uint16:
        pixels = pixels.astype(">u2" if bigendian else "<u2")
    rows = numpy.ascontiguousarray(pixels).view(numpy.uint8).reshape(pixels.shape[0], -1)
    padded = numpy.zeros((rows.shape[0], rows.shape[1] + pad), numpy.uint8)
    padded[:, : rows.shape[1]] = rows
    height, width = pixels.shape[:2]
    return RawImage(width, height, encoding, padded.shape[1], bigendian, padded.tobytes())


@pytest.mark.parametrize("target", ["bgr8", "rgb8"])
@pytest.mark.parametrize("encoding", ["rgb8", "bgr8"])
def test_colour_is_written_as_the_camera_sent_it(encoding: str, target: str) -> None:
    pixels = RGB if encoding == "rgb8" else RGB[:, :, ::-1]
    image = to_pillow(raw(encoding, numpy.ascontiguousarray(pixels)), target, "PNG")
    assert image.mode == "RGB"
    assert numpy.array_equal(numpy.asarray(image), RGB)


def test_row_padding_is_skipped() -> None:
    image = to_pillow(raw("rgb8", RGB, pad=7), "bgr8", "PNG")
    assert numpy.array_equal(numpy.asarray(image), RGB)


@pytest.mark.parametrize("bigendian", [False, True])
def test_mono16_keeps_16_bits_in_png_and_its_high_byte_in_jpeg(bigendian: bool) -> None:
    values = numpy.array([[0, 256, 65535], [4660, 512, 1]], numpy.uint16)
    png = to_pillow(raw("mono16", values, bigendian=bigendian), "mono16", "PNG")
    assert numpy.array_equal(numpy.asarray(png), values)
    jpeg = to_pillow(raw("mono16", values, bigendian=bigendian), "bgr8", "JPEG")
    assert jpeg.mode == "RGB"
    assert numpy.asarray(jpeg)[:, :, 0].tolist() == [[0, 1, 255], [18, 2, 0]]


def test_alpha_is_dropped_for_jpeg_and_kept_for_png() -> None:
    rgba = numpy.dstack([RGB, numpy.full((2, 3), 99, numpy.uint8)])
    assert to_pillow(raw("rgba8", rgba), "rgba8", "JPEG").mode == "RGB"
    png = to_pillow(raw("bgra8", numpy.ascontiguousarray(rgba[:, :, [2, 1, 0, 3]])), "rgba8",
                    "PNG")
    assert numpy.array_equal(numpy.asarray(png), rgba)


def test_mono8_target_is_grey() -> None:
    assert to_pillow(raw("rgb8", RGB), "mono8", "JPEG").mode == "L"


@pytest.mark.parametrize(
    ("image", "message"),
    [
        (RawImage(2, 2, "yuv422", 4, False, bytes(8)), "Unable to convert yuv422 image"),
        (RawImage(2, 2, "rgb8", 6, False, bytes(7)), "needs more than the 7 bytes"),
        (RawImage(0, 0, "rgb8", 0, False, b""), "no pixels"),
    ],
)
def test_unconvertible_images(image: RawImage, message: str) -> None:
    with pytest.raises(ConversionError, match=message):
        to_pillow(image, "bgr8", "JPEG")


@pytest.mark.parametrize(
    ("fmt", "count", "expected"),
    [
        ("left%04i.%s", 0, "left0000.jpg"),
        ("/home/u/ros_workspace/image%04d.%s", 12, "/home/u/ros_workspace/image0012.jpg"),
        ("frame%d.png", 3, "frame3.png"),
        ("always.jpg", 7, "always.jpg"),
        ("100%%_%03i.%s", 5, "100%_005.jpg"),
    ],
)
def test_filename_format_as_ros1(fmt: str, count: int, expected: str) -> None:
    assert format_filename(fmt, count) == expected


@pytest.mark.parametrize("fmt", ["a%d%d%d.%s", "a%s%04d.png", "x%q.jpg"])
def test_unusable_filename_formats(fmt: str) -> None:
    with pytest.raises(ValueError, match="filename_format"):
        format_filename(fmt, 0)


def touch(folder: Path, *names: str) -> None:
    for name in names:
        (folder / name).write_bytes(b"")


@pytest.mark.parametrize(
    ("fmt", "expected"),
    [
        ("image%04d.%s", 12),  # image12.jpg is not %04d's; image0012.jpg is
        ("image%04i.png", 3),
        ("image%d.%s", 12),  # %d writes image7.jpg and image12.jpg, never image0012.jpg
        ("other%04d.%s", None),
        ("image.jpg", None),  # no count: nothing to go on from
        ("sub%02d/image.jpg", None),  # a count in the folder's name is not searched for
    ],
)
def test_the_highest_count_among_existing_files(
    fmt: str, expected: int | None, tmp_path: Path
) -> None:
    touch(tmp_path, "image0000.jpg", "image0012.jpg", "image7.jpg", "image12.jpg",
          "image0003.png", "imageXY.jpg", "image0005.jpg.tmp", "image.jpg")  # fmt: skip
    assert highest_saved_count(str(tmp_path / fmt)) == expected


def test_relative_formats_look_in_the_working_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    touch(tmp_path, "left0000.jpg", "left0001.jpg", "100%left0009.jpg")
    assert highest_saved_count("left%04i.%s") == 1
    assert highest_saved_count("100%%left%04i.%s") == 9
    assert highest_saved_count(str(tmp_path / "missing" / "left%04i.%s")) is None


def test_a_file_that_appeared_is_skipped(tmp_path: Path) -> None:
    touch(tmp_path, "shot0005.jpg", "shot0006.jpg")
    fmt = str(tmp_path / "shot%04d.%s")
    assert unused_count(fmt, 3) == 3
    assert unused_count(fmt, 5) == 7
    assert unused_count(str(tmp_path / "shot0005.jpg"), 5) == 5  # no count: nothing to skip to


@settings(max_examples=60, deadline=None)
@given(
    width=st.integers(1, 9),
    height=st.integers(1, 7),
    pad=st.integers(0, 5),
    encoding=st.sampled_from(["rgb8", "bgr8", "rgba8", "bgra8", "mono8", "mono16"]),
    bigendian=st.booleans(),
    seed=st.integers(0, 2**16),
)
def test_any_layout_round_trips_through_png(
    width: int, height: int, pad: int, encoding: str, bigendian: bool, seed: int
) -> None:
    channels = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "mono16": 1}[encoding]
    rng = numpy.random.default_rng(seed)
    if encoding == "mono16":
        pixels = rng.integers(0, 65536, (height, width), dtype=numpy.uint16)
    else:
        shape = (height, width, channels) if channels > 1 else (height, width)
        pixels = rng.integers(0, 256, shape, dtype=numpy.uint8)
    image = to_pillow(raw(encoding, pixels, bigendian=bigendian, pad=pad), encoding, "PNG")
    # What the camera meant, in the file's own channel order (RGB/RGBA).
    expected = {"bgr8": lambda p: p[:, :, ::-1], "bgra8": lambda p: p[:, :, [2, 1, 0, 3]]}.get(
        encoding, lambda p: p
    )(pixels)
    assert image.size == (width, height)
    assert numpy.array_equal(numpy.asarray(image), expected)


def test_importing_the_pure_helpers_leaves_signals_alone() -> None:
    """Only node scripts import node_support (which takes SIGINT/SIGTERM over)."""
    import signal

    import catkinpy.bundled.camera_frames
    import catkinpy.bundled.image_encodings
    import catkinpy.bundled.image_files  # noqa: F401

    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_the_common_formats_are_pillows_own_and_need_no_plugin_loaded() -> None:
    """image_saver checks its filename_format at start without loading
    Pillow's plugins (0.1-0.35 s); what it answers is what Pillow says."""
    code = (
        "import sys\n"
        "from catkinpy.bundled.image_files import COMMON_FORMATS, file_format_of\n"
        "answers = [file_format_of('a' + suffix) for suffix in COMMON_FORMATS]\n"
        "print('PIL' in sys.modules)\n"
        "from PIL import Image\n"
        "print(answers == [Image.registered_extensions()[s] for s in COMMON_FORMATS])\n"
        "print(all(Image.SAVE.get(f) for f in answers))\n"
    )
    ran = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert ran.stdout.split() == ["False", "True", "True"], ran.stderr
