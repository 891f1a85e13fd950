"""`rostopic echo -p`: messages as CSV rows, rostopic's plot format.

As ROS 1's `_str_plot_fields` / `_str_plot`: a header line
`%time,field.a,field.b.c` from the first message, then one row a message,
`TIME,a,b.c` with TIME in nanoseconds (the message's header stamp when it
has a header, else now). Arrays give one column an item, the index right
after the name (`field.data0,field.data1`), an empty array none; bools are
1/0; strings as they are. Times and durations (builtin_interfaces) are one
column in nanoseconds, as genpy's Time and Duration. With --offset every
time is printed relative to now; --nostr and --noarr leave out string and
array fields.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from catkinpy.ros.messages.convert import (
    fields_of,
    is_array_slot,
    namespaced_name,
    slot_kind,
    to_value,
)
from catkinpy.ros.messages.text import TIME_TYPE, TextStyle

_TIME_VALUES = {TIME_TYPE, "builtin_interfaces/Duration"}


def _time_ns(value: Any) -> int:
    return int(value.sec) * 1_000_000_000 + int(value.nanosec)


def _is_time_value(slot: Any) -> bool:
    return slot_kind(slot) == "NamespacedType" and namespaced_name(slot) in _TIME_VALUES


def _leaf(value: Any, slot: Any, style: TextStyle) -> str:
    if _is_time_value(slot):
        shift = style.offset_ns if namespaced_name(slot) == TIME_TYPE else None
        return str(_time_ns(value) - (shift or 0))
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, bytes):
        return str(value[0] if value else 0)
    if isinstance(value, str):
        return value
    plain = to_value(value, slot)
    return str(float(plain)) if isinstance(plain, float) else str(plain)


def _kept(slot: Any, style: TextStyle) -> bool:
    """rostopic's field filter for -p: --noarr drops arrays, --nostr strings
    (and arrays of them)."""
    if style.noarr and is_array_slot(slot):
        return False
    inner = slot.value_type if is_array_slot(slot) else slot
    return not (style.nostr and "String" in slot_kind(inner))


def columns(value: Any, slot: Any, label: str, style: TextStyle) -> Iterator[tuple[str, str]]:
    """(column name, text) pairs of `value`, a field of type `slot` (None:
    a whole message)."""
    if slot is not None and is_array_slot(slot):
        for index, item in enumerate(value):
            yield from columns(item, slot.value_type, f"{label}{index}", style)
        return
    is_message = slot is None or slot_kind(slot) == "NamespacedType"
    if is_message and not (slot is not None and _is_time_value(slot)):
        for name, field_slot in fields_of(type(value)):
            if _kept(field_slot, style):
                yield from columns(getattr(value, name), field_slot, f"{label}.{name}", style)
        return
    yield label, _leaf(value, slot, style)


def selection_columns(
    value: Any, slot: Any, depth: int, style: TextStyle
) -> list[tuple[str, str]]:
    """The columns of a selected field (`echo -p /topic/field`); a list that
    slices made (`depth` levels) is one more array level."""
    if depth == 0:
        return list(columns(value, slot, "field", style))
    pairs: list[tuple[str, str]] = []
    for index, item in enumerate(value):
        for label, text in selection_columns(item, slot, depth - 1, style):
            pairs.append((label.replace("field", f"field{index}", 1), text))
    return pairs


def row_time(value: Any, now_ns: int, style: TextStyle) -> int:
    """The row's time: the header stamp of a message that has one, else now;
    relative to `offset_ns` with --offset."""
    header = getattr(value, "header", None)
    names = dict(fields_of(type(value))) if hasattr(type(value), "SLOT_TYPES") else {}
    slot = names.get("header")
    stamped = slot is not None and namespaced_name(slot) == "std_msgs/Header"
    stamp = _time_ns(header.stamp) if stamped and header is not None else now_ns
    return stamp - (style.offset_ns or 0)


def header_line(pairs: list[tuple[str, str]]) -> str:
    return "%time," + ",".join(label for label, _ in pairs)


def row_line(time_ns: int, pairs: list[tuple[str, str]]) -> str:
    return f"{time_ns}," + ",".join(text for _, text in pairs)
