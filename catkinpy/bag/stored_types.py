"""`rosmsg show -b BAG TYPE`: a type as the bag stored it, not as installed.

An MCAP bag keeps each type's full definition in its schema (the type's
`.msg` text, then each type it uses after a line of `=` and `MSG: name`,
see definitions.py); a ROS 1 bag the same layout in its connection headers.
With -r that text is printed as it is (rosmsg's `_full_text`); without,
its fields as rosmsg show prints them: constants, then `type name` lines,
nested types expanded two spaces deeper from the text's own sections.
"""

from __future__ import annotations

import re
from pathlib import Path

from catkinpy.bag.contents import BagError, open_bag
from catkinpy.bag.definitions import PRIMITIVES

_SECTION = re.compile(r"^={10,}\n", re.MULTILINE)
_CONSTANT = re.compile(r"^(\S+)\s+([A-Za-z][A-Za-z0-9_]*)\s*=\s*(.*)$")
_FIELD = re.compile(r"^(\S+)\s+([A-Za-z][A-Za-z0-9_]*)")
_ROS1_PRIMITIVES = PRIMITIVES | {"time", "duration", "wstring"}
MAX_DEPTH = 50


def short_name(type_name: str) -> str:
    """`sensor_msgs/Image` for `sensor_msgs/msg/Image` or `sensor_msgs/Image`."""
    parts = type_name.split("/")
    return f"{parts[0]}/{parts[-1]}" if len(parts) >= 2 else type_name


def stored_definition(bag_path: Path, type_name: str) -> str | None:
    """The full definition text of `type_name` stored in the bag (None: no
    topic of the bag has that type)."""
    wanted = short_name(type_name)
    bag = open_bag(bag_path)
    try:
        from catkinpy.bag.mcap_reading import McapBag

        if isinstance(bag, McapBag):
            for schema in bag.layout.schemas.values():
                if short_name(schema.name) == wanted:
                    return bytes(schema.data).decode("utf-8", errors="replace")
            return None
        from catkinpy.bag.ros1_bags import Ros1Bag

        if isinstance(bag, Ros1Bag):
            for info in bag.reader.topics.values():
                if short_name(info.msgtype) == wanted and info.msgdef is not None:
                    return str(info.msgdef.data)
        return None
    finally:
        bag.close()


def _sections(text: str) -> tuple[str, dict[str, str]]:
    """(the type's own text, {`pkg/Name`: text} of the types it uses)."""
    own, *rest = _SECTION.split(text)
    used: dict[str, str] = {}
    for part in rest:
        first, _, body = part.partition("\n")
        if first.startswith("MSG: "):
            used[short_name(first[len("MSG: "):].strip())] = body
    return own, used


def _resolved(base: str, package: str, used: dict[str, str]) -> str:
    if "/" in base:
        return short_name(base)
    if base == "Header" and "std_msgs/Header" in used:  # ROS 1's implicit package
        return "std_msgs/Header"
    return f"{package}/{base}"


def _fields(text: str, package: str, used: dict[str, str], indent: str, depth: int) -> list[str]:
    if depth > MAX_DEPTH:
        raise BagError("the bag's type definition nests deeper than 50 levels")
    constants: list[str] = []
    fields: list[str] = []
    for raw_line in text.splitlines():
        line = raw_line.strip()
        if not line or line.startswith("#"):
            continue
        constant = _CONSTANT.match(line)
        if constant and "#" not in constant.group(1):
            type_text, name, value = constant.groups()
            kept = value if type_text == "string" else value.split("#", 1)[0].strip()
            constants.append(f"{indent}{type_text} {name}={kept}")
            continue
        field = _FIELD.match(line.split("#", 1)[0].strip())
        if field is None:
            continue
        type_text, name = field.groups()
        base, bracket, suffix = type_text.partition("[")
        bare = base.split("<=")[0]
        if bare in _ROS1_PRIMITIVES:
            fields.append(f"{indent}{type_text} {name}")
            continue
        full = _resolved(base, package, used)
        fields.append(f"{indent}{full}{bracket}{suffix} {name}")
        if full in used:
            fields += _fields(used[full], full.split("/")[0], used, indent + "  ", depth + 1)
    return constants + fields


def shown_definition(text: str, type_name: str) -> str:
    """The stored definition as `rosmsg show` prints a type's fields."""
    own, used = _sections(text)
    return "\n".join(_fields(own, short_name(type_name).split("/")[0], used, "", 0))
