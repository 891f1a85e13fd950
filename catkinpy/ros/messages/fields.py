"""rostopic's field selection for `topic echo`: `/camera/rgb/image_raw/height`
is the topic `/camera/rgb/image_raw` and the field path `height`.

A field path is fields separated by `/` (`header/stamp`), each optionally
indexed like a Python sequence: `data[0]`, `data[-1]`, `data[0:3]`,
`poses[::2]`. As in rostopic, the fields after a slice apply to every item
it selects (`poses[0:2]/pose` is a list of poses).

Pure: works on message classes and messages only (no graph, no rclpy), so a
wrong path is refused before anything subscribes.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from catkinpy.errors import RosError
from catkinpy.ros.messages.convert import (
    fields_of,
    is_array_slot,
    message_type_name,
    nested_class,
    slot_kind,
    type_text,
)
from catkinpy.suggest import close_matches, did_you_mean

if TYPE_CHECKING:
    from catkinpy.ros.messages.text import TextStyle

# One selector: a field name with an optional [index] or [start:stop:step].
_SELECTOR = re.compile(r"([A-Za-z_]\w*)(?:\[([^\[\]]*)\])?")
_FORMS = "write fields like header/stamp, data[0] or data[0:3]"


@dataclass(frozen=True)
class Step:
    """One field of a path, with its index or slice (None: the whole field)."""

    name: str
    index: int | slice | None = None


@dataclass(frozen=True)
class Selection:
    """A field path checked against a message class.

    `slot` is the type of what is printed per selected value (an item's type
    after an index, the array's own after a slice at the end); `depth` is how
    many list levels the slices before the end add around it."""

    path: str
    steps: tuple[Step, ...]
    slots: tuple[Any, ...]
    slot: Any
    depth: int


def topic_prefixes(name: str) -> list[str]:
    """The names a field path can follow, longest first:
    `/a/b/c` -> [`/a/b`, `/a`]."""
    parts = [p for p in name.split("/") if p]
    return ["/" + "/".join(parts[:n]) for n in range(len(parts) - 1, 0, -1)]


def longest_topic_prefix(name: str, topics: Iterable[str]) -> str | None:
    """The longest proper prefix of `name` (whole name parts) that is one of
    `topics`, as rostopic picks the topic of `rostopic echo /topic/field`."""
    known = set(topics)
    return next((p for p in topic_prefixes(name) if p in known), None)


def _index(text: str, selector: str) -> int | slice:
    def number(part: str) -> int | None:
        part = part.strip()
        if not part:
            return None
        if not re.fullmatch(r"[+-]?\d+", part):
            raise RosError(f"malformed index in field selector '{selector}'", hint=_FORMS)
        return int(part)

    parts = text.split(":")
    if len(parts) == 1:
        value = number(parts[0])
        if value is None:
            raise RosError(f"empty index in field selector '{selector}'", hint=_FORMS)
        return value
    if len(parts) > 3:
        raise RosError(f"malformed slice in field selector '{selector}'", hint=_FORMS)
    start, stop, step = (number(p) for p in [*parts, ""][:3])
    if step == 0:
        raise RosError(f"slice step cannot be zero in field selector '{selector}'", hint=_FORMS)
    return slice(start, stop, step)


def parse_field_path(text: str) -> tuple[Step, ...]:
    """The steps of `header/stamp`, `data[0]`, `ranges[0:3]` (leading and
    doubled slashes ignored); RosError naming a malformed selector."""
    selectors = [s for s in text.split("/") if s]
    if not selectors:
        raise RosError("empty field path", hint=_FORMS)
    steps = []
    for selector in selectors:
        match = _SELECTOR.fullmatch(selector)
        if match is None:
            raise RosError(f"malformed field selector '{selector}'", hint=_FORMS)
        name, index = match.group(1), match.group(2)
        steps.append(Step(name, None if index is None else _index(index, selector)))
    return tuple(steps)


def _step_text(step: Step) -> str:
    if step.index is None:
        return step.name
    if isinstance(step.index, int):
        return f"{step.name}[{step.index}]"
    parts = ["" if v is None else str(v) for v in (step.index.start, step.index.stop)]
    if step.index.step is not None:
        parts.append(str(step.index.step))
    return f"{step.name}[{':'.join(parts)}]"


def _unknown_field(msg_class: Any, name: str, path: str, root: Any) -> RosError:
    names = [n for n, _ in fields_of(msg_class)]
    close = close_matches(name, names)
    ordered = close + [n for n in names if n not in close]
    where = message_type_name(msg_class)
    if msg_class is not root:
        where += f" (field '{path}' of {message_type_name(root)})"
    hint = did_you_mean(close) or (
        f"check the field names with `catkinpy msg show {message_type_name(root)}`"
    )
    return RosError(
        f"{where} has no field '{name}' (fields: {', '.join(ordered) or 'none'})", hint=hint
    )


def resolve_field_path(msg_class: Any, text: str) -> Selection:
    """`text` checked against `msg_class`: every field exists, only arrays
    are indexed, an index fits a fixed-size array; RosError otherwise."""
    steps = parse_field_path(text)
    current: Any = msg_class
    done: list[str] = []
    slots: list[Any] = []
    depth = 0
    slot: Any = None
    for position, step in enumerate(steps):
        if current is None:
            raise RosError(
                f"field '{'/'.join(done)}' of {message_type_name(msg_class)} has type "
                f"{type_text(slot)}, so it has no field '{step.name}'",
                hint=f"echo '{'/'.join(done)}' itself",
            )
        slot = dict(fields_of(current)).get(step.name)
        if slot is None:
            raise _unknown_field(current, step.name, "/".join(done), msg_class)
        done.append(_step_text(step))
        slots.append(slot)
        last = position == len(steps) - 1
        if step.index is not None:
            if not is_array_slot(slot):
                raise RosError(
                    f"field '{'/'.join(done)}' of {message_type_name(msg_class)}: "
                    f"'{step.name}' is a {type_text(slot)}, not an array, so it takes no index",
                    hint=f"echo '{'/'.join([*done[:-1], step.name])}' without the index",
                )
            size = getattr(slot, "size", None) if slot_kind(slot) == "Array" else None
            if isinstance(step.index, int) and size is not None and not -size <= step.index < size:
                raise RosError(
                    f"index {step.index} is out of range for field '{'/'.join(done)}' "
                    f"({type_text(slot)}) of {message_type_name(msg_class)}",
                    hint=f"use an index from 0 to {size - 1}",
                )
            if isinstance(step.index, slice) and not last:
                depth += 1
            if isinstance(step.index, int) or not last:
                slot = slot.value_type
        elif is_array_slot(slot) and not last:
            raise RosError(
                f"field '{'/'.join(done)}' of {message_type_name(msg_class)} is an array "
                f"({type_text(slot)}): pick items before naming their fields",
                hint=f"e.g. {step.name}[0]/{steps[position + 1].name} or "
                f"{step.name}[:]/{steps[position + 1].name}",
            )
        current = nested_class(slot) if slot_kind(slot) == "NamespacedType" else None
    return Selection("/".join(done), steps, tuple(slots), slot, depth)


def select(msg: Any, selection: Selection) -> Any:
    """The selected value of one received message; RosError when an index
    does not fit this message's array."""
    return _select(msg, selection, 0)


def _select(value: Any, selection: Selection, start: int) -> Any:
    for position in range(start, len(selection.steps)):
        step = selection.steps[position]
        value = getattr(value, step.name)
        if isinstance(step.index, slice):
            items = value[step.index]
            if position == len(selection.steps) - 1:
                return items
            return [_select(item, selection, position + 1) for item in items]
        if step.index is not None:
            try:
                value = value[step.index]
            except IndexError:
                path = "/".join(_step_text(s) for s in selection.steps[: position + 1])
                raise RosError(
                    f"index {step.index} is out of range for field '{path}' "
                    f"({type_text(selection.slots[position])}): this message has "
                    f"{len(value)} item{'' if len(value) == 1 else 's'} there",
                    hint="pick an index the messages have, or a slice such as "
                    f"{step.name}[0:3] (it takes what there is)",
                ) from None
    return value


def selection_text(
    value: Any, selection: Selection, *, noarr: bool = False, style: TextStyle | None = None
) -> str:
    """A selected value as `rostopic echo /topic/field` prints it: a scalar
    alone (`480`), a sub-message as its YAML block, an array as today's YAML
    list (or its type and length with `noarr`)."""
    return _text(value, selection.slot, selection.depth, style or TextStyle(noarr=noarr))


def _text(value: Any, slot: Any, depth: int, style: TextStyle) -> str:
    # message_text's field printer, at the top level (no indent): the same
    # quoting and layout as a whole message's fields.
    from catkinpy.ros.messages.text import field_text

    if depth == 0:
        return field_text(value, slot, "", style).removeprefix("\n")
    if not value:
        return "[]"
    lines: list[str] = []
    for item in value:
        first, *rest = _text(item, slot, depth - 1, style).split("\n")
        lines.append(f"- {first}")
        lines.extend(f"  {line}" for line in rest)
    return "\n".join(lines)
