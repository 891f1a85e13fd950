"""Parameter values typed the ROS 1 way, for nodes and launch.

ROS 1 types `_rate:=30` by YAML rules (int 30) and rospy hands the node
whatever type came in; ROS 2 checks a parameter's type against its default.
catkinpy passes values through unchanged (see nodes/ros1_args.py), so nodes declare
their parameters with `dynamic_typing=True` and convert where they read
them. These helpers do both for bundled nodes; node templates inline the
same two steps so that learner code stays plain rclpy.

No rclpy import at module level: launch and the CLI use `ros1_value`.
"""

from __future__ import annotations

from typing import Any

import yaml

from catkinpy.yaml_bounds import YamlRefused, load_yaml

ParamValue = bool | int | float | str | list[Any]

_TRUE = {"true", "yes", "on", "1"}
_FALSE = {"false", "no", "off", "0"}


def ros1_value(text: str) -> ParamValue:
    """`text` typed as rospy types `_x:=text` (YAML): `true` → True, `30` → 30,
    `1.5` → 1.5, `[1, 2]` → [1, 2]; anything else (or anything YAML reads as
    a mapping, a date or null) stays the string itself."""
    if text == "":
        return ""
    try:
        value = load_yaml(text)
    except (yaml.YAMLError, YamlRefused):
        return text
    if isinstance(value, bool | int | float | str):
        return value
    if isinstance(value, list) and all(isinstance(v, bool | int | float | str) for v in value):
        return value
    return text


def as_float(value: object, name: str) -> float:
    if isinstance(value, bool):
        raise ValueError(f"parameter {name!r} must be a number, got {value!r}")
    if isinstance(value, int | float):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            pass
    raise ValueError(f"parameter {name!r} must be a number, got {value!r}")


def as_int(value: object, name: str) -> int:
    if isinstance(value, int) and not isinstance(value, bool):
        return value
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, str):
        try:
            return int(value)
        except ValueError:
            pass
    raise ValueError(f"parameter {name!r} must be an integer, got {value!r}")


def as_bool(value: object, name: str) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, int) and value in (0, 1):
        return bool(value)
    if isinstance(value, str):
        word = value.strip().lower()
        if word in _TRUE:
            return True
        if word in _FALSE:
            return False
    raise ValueError(f"parameter {name!r} must be true or false, got {value!r}")


def as_str(value: object, name: str) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float | str):
        return str(value)
    raise ValueError(f"parameter {name!r} must be a string, got {value!r}")


def declare_dynamic(node: Any, name: str, default: ParamValue, description: str = "") -> Any:
    """Declare `name` on `node` accepting any type (ROS 1 behaviour) and
    return its value: the override from the command line or launch, else
    `default`. Convert the result with as_float/as_int/as_bool/as_str."""
    from rcl_interfaces.msg import ParameterDescriptor

    descriptor = ParameterDescriptor(dynamic_typing=True, description=description)
    return node.declare_parameter(name, default, descriptor).value
