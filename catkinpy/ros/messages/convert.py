"""ROS 2 messages <-> plain Python values (YAML-able), for any installed type.

Works from what every generated message class carries:
`get_fields_and_field_types()` (names, in order) and `SLOT_TYPES`
(rosidl_parser definition objects). rosidl_runtime_py is not on PyPI, so
this is our own. Slot types are told apart by class name so that nothing
here imports rosidl_parser (or rclpy) at module import.

`format_message` prints like ROS 1's genpy `strify_message` (in
text.py).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

from catkinpy.errors import RosError
from catkinpy.suggest import suggestion

_BASIC_NAMES = {"boolean": "bool", "octet": "byte", "double": "float64", "float": "float32"}
_INT_RANGES = {
    "int8": (-(2**7), 2**7 - 1),
    "uint8": (0, 2**8 - 1),
    "char": (0, 2**8 - 1),
    "int16": (-(2**15), 2**15 - 1),
    "uint16": (0, 2**16 - 1),
    "int32": (-(2**31), 2**31 - 1),
    "uint32": (0, 2**32 - 1),
    "int64": (-(2**63), 2**63 - 1),
    "uint64": (0, 2**64 - 1),
}
_FLOATS = {"float", "double", "long double", "float32", "float64"}
_TIME_TYPES = {"builtin_interfaces/Time"}


def slot_kind(slot: Any) -> str:
    return type(slot).__name__


def is_message_class(obj: Any) -> bool:
    return isinstance(obj, type) and hasattr(obj, "get_fields_and_field_types")


def fields_of(msg_class: Any) -> list[tuple[str, Any]]:
    """(field name, slot type) pairs of a message class, in definition order."""
    names = list(msg_class.get_fields_and_field_types())
    return list(zip(names, msg_class.SLOT_TYPES, strict=True))


def namespaced_name(slot: Any) -> str:
    """`std_msgs/Header` for a NamespacedType (the ROS 1 spelling)."""
    return f"{slot.namespaces[0]}/{slot.name}"


def type_text(slot: Any) -> str:
    """A slot type in ROS 1 `.msg` spelling: `uint8[]`, `float64[9]`,
    `string<=10`, `std_msgs/Header`, `bool`."""
    kind = slot_kind(slot)
    if kind == "BasicType":
        name: str = slot.typename
        return _BASIC_NAMES.get(name, name)
    if kind == "NamespacedType":
        return namespaced_name(slot)
    if kind in ("UnboundedString", "UnboundedWString"):
        return "string" if kind == "UnboundedString" else "wstring"
    if kind in ("BoundedString", "BoundedWString"):
        base = "string" if kind == "BoundedString" else "wstring"
        return f"{base}<={slot.maximum_size}"
    if kind == "UnboundedSequence":
        return f"{type_text(slot.value_type)}[]"
    if kind == "BoundedSequence":
        return f"{type_text(slot.value_type)}[<={slot.maximum_size}]"
    if kind == "Array":
        return f"{type_text(slot.value_type)}[{slot.size}]"
    return str(kind)


def is_array_slot(slot: Any) -> bool:
    return slot_kind(slot) in ("UnboundedSequence", "BoundedSequence", "Array")


def nested_class(slot: Any) -> Any:
    """The Python class of a NamespacedType slot (`std_msgs.msg.Header`)."""
    import importlib

    module = importlib.import_module(".".join(slot.namespaces))
    return getattr(module, slot.name)


# ---------------------------------------------------------------- msg -> values


def to_value(value: Any, slot: Any | None = None) -> Any:
    """A message (or field value) as plain Python: dicts, lists, ints, floats,
    bools, strings. Byte arrays become lists of ints, as genpy shows them."""
    if hasattr(type(value), "get_fields_and_field_types"):
        return {name: to_value(getattr(value, name), s) for name, s in fields_of(type(value))}
    if isinstance(value, bytes):
        if slot is not None and slot_kind(slot) == "BasicType":
            return value[0] if value else 0
        return list(value)
    if isinstance(value, str | bool) or value is None:
        return value
    if isinstance(value, int):  # numpy's integer scalars are not ints, its float64 is a float
        return int(value)
    if isinstance(value, float):
        return float(value)
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return value.tolist()
    inner = slot.value_type if slot is not None and is_array_slot(slot) else None
    return [to_value(v, inner) for v in value]


# ---------------------------------------------------------------- values -> msg


def _fail(path: str, wanted: str, got: Any) -> RosError:
    return RosError(
        f"field '{path}' wants {wanted}, got {got!r}",
        hint="fix that field's value in the YAML",
    )


def _basic(value: Any, typename: str, path: str) -> Any:
    if typename == "boolean":
        if isinstance(value, bool):
            return value
        if isinstance(value, int) and value in (0, 1):
            return bool(value)
        raise _fail(path, "bool (true/false)", value)
    if typename in _FLOATS:
        if isinstance(value, str) and value.strip().lower().lstrip("+-.") in ("inf", "nan"):
            return float(value.strip().replace(".", ""))  # `inf`, `-inf`, `nan` as echo shows them
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise _fail(path, _BASIC_NAMES.get(typename, typename), value)
        return float(value)
    if typename == "octet":
        if isinstance(value, bytes) and len(value) == 1:
            return value
        if isinstance(value, int) and not isinstance(value, bool) and 0 <= value <= 255:
            return bytes([value])
        raise _fail(path, "byte (0..255)", value)
    if typename in _INT_RANGES:
        low, high = _INT_RANGES[typename]
        if typename == "char" and isinstance(value, str) and len(value) == 1:
            value = ord(value)
        if isinstance(value, bool) or not isinstance(value, int):
            raise _fail(path, f"{typename} (an integer)", value)
        if not low <= value <= high:
            raise _fail(path, f"{typename} ({low}..{high})", value)
        return value
    raise _fail(path, typename, value)


def _string(value: Any, slot: Any, path: str) -> str:
    if not isinstance(value, str):
        if isinstance(value, bool | int | float):
            value = str(value)  # YAML reads `data: 5` as an int; a string field takes it
        else:
            raise _fail(path, type_text(slot), value)
    limit = getattr(slot, "maximum_size", None)
    if limit is not None and len(value) > limit:
        raise _fail(path, f"{type_text(slot)} (at most {limit} characters)", value)
    return str(value)


def _time_now(msg_class: Any) -> Any:
    stamp = time.time_ns()
    return msg_class(sec=stamp // 1_000_000_000, nanosec=stamp % 1_000_000_000)


def field_value(value: Any, slot: Any, path: str) -> Any:
    kind = slot_kind(slot)
    if kind == "BasicType":
        return _basic(value, slot.typename, path)
    if kind in ("UnboundedString", "BoundedString", "UnboundedWString", "BoundedWString"):
        return _string(value, slot, path)
    if kind == "NamespacedType":
        cls = nested_class(slot)
        # rostopic pub's keywords: `now` for a time, `auto` for a header (stamped now).
        if value == "now" and namespaced_name(slot) in _TIME_TYPES:
            return _time_now(cls)
        if value == "auto" and namespaced_name(slot) == "std_msgs/Header":
            return cls(stamp=_time_now(nested_class(cls.SLOT_TYPES[0])))
        return fill_message(cls, value, path)
    if is_array_slot(slot):
        if isinstance(value, bytes | bytearray):
            value = list(value)
        if not isinstance(value, list | tuple):
            raise _fail(path, f"{type_text(slot)} (a list)", value)
        size = getattr(slot, "size", None)
        if size is not None and len(value) != size:
            raise _fail(path, f"{type_text(slot)} (exactly {size} items)", value)
        limit = getattr(slot, "maximum_size", None)
        if limit is not None and len(value) > limit:
            raise _fail(path, f"{type_text(slot)} (at most {limit} items)", value)
        items = [field_value(v, slot.value_type, f"{path}[{i}]") for i, v in enumerate(value)]
        inner = slot.value_type
        if slot_kind(inner) == "BasicType" and inner.typename == "octet":
            return items  # rclpy wants a list of 1-byte bytes
        return items
    raise _fail(path, type_text(slot), value)


def fill_message(msg_class: Any, values: Any, path: str = "") -> Any:
    """A new `msg_class` instance with fields from `values`: a mapping of
    field names (missing ones keep their defaults), a list (fields in
    order, like rostopic's positional arguments), a scalar for a message
    with one field, or None for all defaults."""
    msg = msg_class()
    fields = fields_of(msg_class)
    type_name = message_type_name(msg_class)
    if values is None:
        return msg
    if isinstance(values, list | tuple) and not (len(fields) == 1 and is_array_slot(fields[0][1])):
        if len(values) > len(fields):
            raise RosError(
                f"too many values for {type_name}{_at(path)}: {len(values)} given, "
                f"{len(fields)} fields ({', '.join(n for n, _ in fields)})",
                hint="give one value per field, or a mapping like '{field: value}'",
            )
        values = dict(zip((n for n, _ in fields), values, strict=False))
    elif not isinstance(values, Mapping):
        if len(fields) != 1:
            raise RosError(
                f"{type_name}{_at(path)} wants a mapping of its fields, got {values!r}",
                hint=f"fields: {', '.join(f'{n} ({type_text(s)})' for n, s in fields)}",
            )
        values = {fields[0][0]: values}
    known = dict(fields)
    for key, value in values.items():
        slot = known.get(str(key))
        field_path = f"{path}.{key}" if path else str(key)
        if slot is None:
            hint = suggestion(str(key), known)
            raise RosError(
                f"{type_name} has no field '{field_path}' "
                f"(fields: {', '.join(known) or 'none'})",
                hint=hint or "check the field names with `catkinpy msg show " + type_name + "`",
            )
        setattr(msg, str(key), field_value(value, slot, field_path))
    return msg


def _at(path: str) -> str:
    return f" (field '{path}')" if path else ""


def message_type_name(msg_class: Any) -> str:
    """`std_msgs/UInt8` for the class std_msgs.msg.UInt8 (services' request
    and response classes give `std_srvs/Trigger_Request`)."""
    package = msg_class.__module__.split(".")[0]
    name: str = msg_class.__name__
    for part in ("Request", "Response"):
        if name.endswith("_" + part):
            return f"{package}/{name[: -len(part) - 1]} {part.lower()}"
    return f"{package}/{name}"


# ---------------------------------------------------------------- text output


def format_message(msg: Any, *, noarr: bool = False) -> str:
    """The message as `rostopic echo` prints it (without the `---` line); see
    catkinpy.ros.messages.text."""
    from catkinpy.ros.messages.text import message_text

    return message_text(msg, noarr=noarr)


def parse_yaml(text: str, what: str = "YAML") -> Any:
    """Parse a YAML argument, with a RosError naming the problem."""
    import yaml

    from catkinpy.yaml_bounds import YamlRefused, load_yaml

    try:
        return load_yaml(text) if text.strip() else None
    except YamlRefused as refused:
        shown = text if len(text) <= 60 else f"{text[:60]}... ({len(text)} characters)"
        raise RosError(f"cannot use {what} {shown!r}: {refused}",
                       hint="give plain values, e.g. 'data: 5' or '{a: 1, b: [1, 2]}'") from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(error, "problem", None) or str(error)
        raise RosError(
            f"malformed {what}{where}: {problem}: {text!r}",
            hint="quote the whole YAML in single quotes, e.g. 'data: 5' or '{a: 1, b: [1, 2]}'",
        ) from None


def values_from_documents(text: str, what: str) -> list[Any]:
    """The messages' values of a YAML file of `---`-separated documents
    (rostopic pub -f), empty documents left out."""
    import yaml

    from catkinpy.yaml_bounds import YamlRefused, load_yaml_documents

    try:
        documents = load_yaml_documents(text)
    except YamlRefused as refused:
        raise RosError(f"cannot use {what}: {refused}",
                       hint="give one message a YAML document, documents separated by ---",
                       ) from None  # fmt: skip
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(error, "problem", None) or str(error)
        raise RosError(f"malformed YAML in {what}{where}: {problem}",
                       hint="one message a YAML document, documents separated by ---",
                       ) from None  # fmt: skip
    return [d for d in documents if d is not None]


def values_from_args(args: Sequence[str], what: str = "YAML") -> Any:
    """The message values given as command-line arguments: one YAML document,
    or several (one per field, positional like rostopic)."""
    if not args:
        return None
    if len(args) == 1:
        return parse_yaml(args[0], what)
    return [parse_yaml(a, what) for a in args]
