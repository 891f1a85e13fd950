"""The header of a serialized stamped message, read from its bytes as
rclpy's own serialization writes them (catkinpy/ros/messages/cdr_header.py)."""

from __future__ import annotations

import struct

import pytest

from catkinpy.ros.messages.cdr_header import header_frame_id, header_stamp


def _image_bytes(sec: int, nanosec: int, frame_id: str) -> bytes:
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import Image

    image = Image()
    image.header.stamp.sec, image.header.stamp.nanosec = sec, nanosec
    image.header.frame_id = frame_id
    image.width, image.height, image.step, image.encoding = 4, 2, 12, "rgb8"
    image.data = bytes(range(24))
    return bytes(serialize_message(image))


@pytest.mark.parametrize("frame_id", ["camera_rgb_optical_frame", "", "é/x"])
def test_the_stamp_and_frame_id_are_read_as_rclpy_wrote_them(frame_id: str) -> None:
    data = _image_bytes(1_765_000_123, 999_999_999, frame_id)
    assert header_stamp(data) == (1_765_000_123, 999_999_999)
    assert header_frame_id(data) == frame_id


def test_a_negative_second_and_big_endian_bytes() -> None:
    data = b"\x00\x00\x00\x00" + struct.pack(">iI", -5, 7) + struct.pack(">I", 2) + b"a\x00"
    assert header_stamp(data) == (-5, 7)
    assert header_frame_id(data) == "a"


def test_bytes_that_are_no_header_are_refused() -> None:
    with pytest.raises(struct.error):
        header_stamp(b"\x00\x01\x00\x00\x01")
    with pytest.raises(ValueError):
        header_frame_id(b"\x00\x01\x00\x00" + struct.pack("<iII", 1, 2, 500) + b"short")
