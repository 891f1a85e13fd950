"""Parameter values between YAML and rcl_interfaces, with the node's declared types.

ROS 1 (rosparam) typed values by YAML alone; a ROS 2 node may fix a
parameter's type when it declares it. Values are fitted to that type where
nothing is lost, and refused with the type named otherwise.
"""

from __future__ import annotations

from typing import Any

from catkinpy.errors import RosError

# ParameterType numbers -> (what to call the type, an example value).
TYPE_NAMES = {
    1: ("bool", "true"),
    2: ("integer", "30"),
    3: ("double", "1.5"),
    4: ("string", "hello"),
    5: ("byte array", "[1, 2]"),
    6: ("bool array", "[true, false]"),
    7: ("integer array", "[1, 2]"),
    8: ("double array", "[1.0, 2.5]"),
    9: ("string array", "[a, b]"),
}


INT64_RANGE = (-(2**63), 2**63 - 1)


def type_name(code: int) -> str:
    return TYPE_NAMES.get(code, ("unset", ""))[0]


def _a(noun: str) -> str:
    return ("an " if noun[:1] in "aeiou" else "a ") + noun


def to_python(value_msg: Any) -> Any:
    """A ParameterValue as plain YAML-able Python (arrays as lists)."""
    from rclpy.parameter import parameter_value_to_python

    value = parameter_value_to_python(value_msg)
    if isinstance(value, bytes | bytearray):
        return list(value)
    if not isinstance(value, str | bool | int | float) and value is not None:
        # byte arrays come back as a list of one-byte `bytes`
        return [v[0] if isinstance(v, bytes) and len(v) == 1 else v for v in value]
    return value


def value_code(value: Any) -> int:
    """The ParameterType a Python value would be sent as; 0 when none fits."""
    from rclpy.parameter import Parameter

    try:
        return int(Parameter.Type.from_parameter_value(value).value)  # type: ignore[no-untyped-call]
    except TypeError:
        return 0


def _too_big(value: Any) -> int | None:
    """The first integer in `value` (one or a list) that a ROS 2 integer
    parameter (int64) cannot hold."""
    items = value if isinstance(value, list) else [value]
    low, high = INT64_RANGE
    whole = [v for v in items if isinstance(v, int) and not isinstance(v, bool)]
    return next((v for v in whole if not low <= v <= high), None)


def _as_doubles(name: str, value: Any, huge: int, wanted: int) -> Any:
    """`value` (holding `huge`, too big for an integer parameter) as floats
    for a double (array) parameter; RosError for any other."""
    digits = str(huge)
    shown = digits if len(digits) <= 30 else f"{digits[:12]}... ({len(digits)} digits)"
    try:
        doubles = [float(v) for v in value] if isinstance(value, list) else float(value)
        as_double = True
    except OverflowError:  # more than a double's ~1.8e308
        doubles, as_double = None, False
    if wanted not in (3, 8) or not as_double:
        low, high = INT64_RANGE
        hint = "give a smaller number"
        if as_double:
            hint += f", or a double: catkinpy param set {name} {float(huge):g}"
        raise RosError(
            f"cannot set [{name}] to {shown}: a ROS 2 integer parameter holds {low} to {high}"
            + ("" if as_double else ", and a double at most about 1.8e308"),
            hint=hint,
        )
    return doubles


def byte_array(data: bytes) -> list[bytes]:
    """rosparam set -b's binary value as ROS 2 holds bytes: a byte array
    parameter (rclpy's list of one-byte `bytes`)."""
    return [data[i : i + 1] for i in range(len(data))]


def _brief(value: Any) -> str:
    """repr(value), cut short for a long list (a file's bytes, `param set -b`)."""
    text = repr(value)
    if len(text) <= 80:
        return text
    count = f" ({len(value)} items)" if isinstance(value, list) else ""
    return text[:60] + "..." + count


def fit_to_declared(name: str, value: Any, descriptor: Any) -> tuple[Any, int]:
    """(value, ParameterType) for setting ROS 1 name `name` to `value`:
    made to fit the declared type where that loses nothing (30 for a double
    is 30.0); RosError naming the wanted type otherwise. `descriptor`: the
    node's ParameterDescriptor (None for a parameter it has not declared)."""
    wanted = 0 if descriptor is None else int(descriptor.type)
    huge = _too_big(value)
    if huge is not None:
        value = _as_doubles(name, value, huge, wanted)
    got = value_code(value)
    if got == 0 and not (isinstance(value, list) and not value):
        raise RosError(
            f"cannot set [{name}] to {_brief(value)}: a parameter holds a bool, integer, "
            "double, string or a list of one of them",
            hint="give a YAML scalar or a list of one type, e.g. [1, 2, 3]",
        )
    if got and (descriptor is None or descriptor.dynamic_typing or wanted in (0, got)):
        return value, got
    if wanted == 3 and got == 2:
        return float(value), wanted
    if wanted == 8 and got == 7:
        return [float(v) for v in value], wanted
    if isinstance(value, list) and not value:
        # An empty list has no element type: take the declared one (strings otherwise).
        return (b"" if wanted == 5 else []), (wanted if wanted in (5, 6, 7, 8, 9) else 9)
    label, example = TYPE_NAMES.get(wanted, ("?", ""))
    got_label = _a(type_name(got)) if got else "an empty list"
    raise RosError(
        f"parameter [{name}] is {_a(label)}; {_brief(value)} is {got_label}",
        hint=f"give {_a(label)}, e.g. catkinpy param set {name} {example}",
    )
