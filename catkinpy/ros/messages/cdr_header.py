"""A std_msgs/Header read straight from a serialized message whose first
field it is (Image, CameraInfo, nearly every stamped message), without
deserializing the rest: a 900 KB image costs a few bytes' read instead of
its conversion to Python. CDR: a 4-byte encapsulation header (its second
byte's low bit set for little endian: CDR_LE 0x0001, PL_CDR_LE 0x0003),
then stamp.sec (int32),
stamp.nanosec (uint32), frame_id (uint32 length with its NUL, the bytes)."""

from __future__ import annotations

import struct

STAMP_OFFSET = 4
FRAME_ID_OFFSET = 12


def _order(data: bytes) -> str:
    return "<" if len(data) > 1 and data[1] & 1 else ">"


def header_stamp(data: bytes) -> tuple[int, int]:
    """(sec, nanosec) of the header; struct.error when `data` is too short."""
    sec, nanosec = struct.unpack_from(f"{_order(data)}iI", data, STAMP_OFFSET)
    return int(sec), int(nanosec)


def header_frame_id(data: bytes) -> str:
    """header.frame_id; struct.error or ValueError when `data` is no header."""
    (length,) = struct.unpack_from(f"{_order(data)}I", data, FRAME_ID_OFFSET)
    start = FRAME_ID_OFFSET + 4
    if length == 0 or start + length > len(data):
        raise ValueError("not a serialized std_msgs/Header")
    return data[start : start + length - 1].decode("utf-8", errors="replace")
