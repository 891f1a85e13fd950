"""Messages as text, the way ROS 1's genpy `strify_message` prints them: what
`rostopic echo` and `rosservice call` show. Strings double-quoted (YAML
escaped), the empty string `''`, bools `True`/`False`, numeric arrays inline
`[1, 2]`, string arrays as YAML block lists, nested messages indented two
spaces under `name: ` (trailing space included, as genpy writes it), and
arrays of messages as `- ` items. The result is YAML that reads back to
`convert.to_value(msg)`.

TextStyle holds rostopic echo's options that change the text: --noarr,
--nostr (a string as `<string length: N>`), -w N (genpy's fixed numeric
width) and --offset (times printed relative to a given now).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from catkinpy.ros.messages.convert import (
    fields_of,
    is_array_slot,
    namespaced_name,
    slot_kind,
    to_value,
    type_text,
)

TIME_TYPE = "builtin_interfaces/Time"


@dataclass(frozen=True)
class TextStyle:
    noarr: bool = False
    nostr: bool = False
    width: int | None = None  # -w: genpy's fixed_numeric_width
    offset_ns: int | None = None  # --offset: the now that times are printed against


def _style(style: TextStyle | bool) -> TextStyle:
    return style if isinstance(style, TextStyle) else TextStyle(noarr=style)


def _quoted(text: str) -> str:
    if not text:
        return "''"
    import yaml

    dumped: str = yaml.dump(text, default_style='"')
    return dumped.rstrip("\n")


def _scalar(value: Any, width: int | None = None) -> str:
    if width is not None and type(value) in (int, float):
        return fixed_width(value, width)
    if isinstance(value, float) and not isinstance(value, bool):
        return _float_text(value)
    return str(value)


def fixed_width(value: int | float, width: int) -> str:
    """genpy's fixed_numeric_width: an int right-aligned in `width`, a float
    with `width` decimals cut to `width` characters (never into its integer
    part)."""
    if isinstance(value, float):
        text = f"%.{width}f" % value
        return text[: max(text.find("."), width)]
    return f"%{width}d" % value


def _time_text(value: Any, indent: str, style: TextStyle) -> str:
    """A builtin_interfaces/Time with --offset or -w: as genpy prints a time,
    relative to `offset_ns` (a negative offset has negative seconds and
    nanoseconds in 0..1e9, genpy's canonical form)."""
    total = value.sec * 1_000_000_000 + value.nanosec
    if style.offset_ns is not None:
        total -= style.offset_ns
    sec, nanosec = divmod(total, 1_000_000_000)
    width = style.width
    shown = [fixed_width(n, width) if width is not None else str(n) for n in (sec, nanosec)]
    return f"\n{indent}sec: {shown[0]}\n{indent}nanosec: {shown[1]}"


def _float_text(value: float) -> str:
    """Python's shortest repr, as genpy prints floats; `inf`/`nan` stay as ROS 1
    shows them (LaserScan ranges), and an exponent gets a `.0` so YAML 1.1
    (PyYAML) reads `1.0e+20` back as a float, not the string `1e+20`."""
    text = repr(float(value))
    if math.isinf(value) or math.isnan(value) or "e" not in text or "." in text:
        return text
    mantissa, exponent = text.split("e")
    return f"{mantissa}.0e{exponent}"


def _array_text(items: list[Any], slot: Any, indent: str, style: TextStyle) -> str:
    if not items:
        return "[]"
    inner = slot.value_type
    if slot_kind(inner) == "NamespacedType":
        child = indent + "  "
        return "\n" + "\n".join(
            f"{indent}- {_message_text(v, child, style)}" for v in items
        )
    if isinstance(items[0], str):
        import yaml

        dumped = str(yaml.dump(items)).rstrip("\n")
        if dumped.startswith("["):
            return dumped
        return "\n" + "\n".join(indent + line for line in dumped.splitlines())
    return "[" + ", ".join(_scalar(v, style.width) for v in to_value(items, slot)) + "]"


def _is_string_slot(slot: Any) -> bool:
    return "String" in slot_kind(slot)


def field_text(value: Any, slot: Any, indent: str, style: TextStyle | bool) -> str:
    style = _style(style)
    kind = slot_kind(slot)
    if is_array_slot(slot):
        if style.noarr or (style.nostr and _is_string_slot(slot.value_type)):
            return _quoted(f"<array type: {type_text(slot.value_type)}, length: {len(value)}>")
        return _array_text(list(value), slot, indent, style)
    if kind == "NamespacedType":
        timed = style.offset_ns is not None or style.width is not None
        if timed and namespaced_name(slot) == TIME_TYPE:
            return _time_text(value, indent, style)
        return _message_text(value, indent, style)
    if isinstance(value, str):
        return _quoted(f"<string length: {len(value)}>" if style.nostr else value)
    if isinstance(value, bytes):
        return _scalar(value[0] if value else 0, style.width)
    return _scalar(value, style.width)


def _message_text(msg: Any, indent: str, style: TextStyle) -> str:
    lines = [
        f"{indent}{name}: {field_text(getattr(msg, name), slot, indent + '  ', style)}"
        for name, slot in fields_of(type(msg))
    ]
    body = "\n".join(lines)
    return "\n" + body if indent else body


def message_text(msg: Any, *, noarr: bool = False, style: TextStyle | None = None) -> str:
    """The message as `rostopic echo` prints it (without the `---` line)."""
    return _message_text(msg, "", style or TextStyle(noarr=noarr))
