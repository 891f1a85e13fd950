"""The ROS 2 params files a launch run writes: one per node holding private
parameters (`<fqn>: {ros__parameters: ...}`, given with `--params-file`),
and one for the param server holding the global ones.

ROS 2 parameters are flat (`a/b` becomes `a.b`, as roslaunch's dictionaries
are already unrolled to one parameter per leaf) and cannot hold mappings,
mixed or empty lists, null or integers beyond 64 bits: such values are
passed as their YAML text, and each one is named in a warning.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import yaml

from catkinpy.launch.plan import LaunchPlan, Node
from catkinpy.launch.ros2_args import ros2_parameters
from catkinpy.ros.param_server import NODE_FQN, ros2_name

INT64 = 2**63


@dataclass
class ParamsFile:
    """The text of a params file and what it could not represent."""

    text: str
    count: int
    warnings: list[str] = field(default_factory=list)


def representable(value: Any) -> bool:
    """Whether a ROS 2 parameter can hold `value` as it is."""
    if isinstance(value, bool | float | str | bytes):
        return True
    if isinstance(value, int):
        return -INT64 <= value < INT64
    if isinstance(value, list) and value:
        kinds = {type(v) for v in value}
        if not kinds <= {bool, int, float, str}:
            return False
        if any(isinstance(v, int) and not -INT64 <= v < INT64 for v in value):
            return False
        return len(kinds) == 1 or kinds == {int, float}
    return False


def _as_ros2(value: Any) -> Any:
    if isinstance(value, bytes):
        return list(value)
    if representable(value):
        return value
    if value is None:
        return ""
    text = yaml.safe_dump(value, default_flow_style=True, width=2**30)
    return text.removesuffix("\n...\n").rstrip("\n")


def _warning(name: str, value: Any, origin: str) -> str:
    kind = "null" if value is None else type(value).__name__
    return (
        f"{origin}: parameter {name} ({kind} {_short(value)}) cannot be a ROS 2 parameter; "
        "the node gets its YAML text as a string"
    )


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _dump(fqn: str, params: dict[str, Any]) -> str:
    return yaml.safe_dump({fqn: {"ros__parameters": params}}, sort_keys=True)


def node_params_file(plan: LaunchPlan, node: Node) -> ParamsFile | None:
    """The params file of `node`, or None when it has no private parameters."""
    raw = plan.node_params(node)
    if not raw:
        return None
    warnings = []
    prefix = node.full_name + "/"
    for key, value in sorted(raw.items()):
        if not representable(value):
            param = plan.params.get(prefix + key)
            origin = str(param.origin) if param is not None else str(node.origin)
            warnings.append(_warning(prefix + key, value, origin))
    params = ros2_parameters(plan, node)
    return ParamsFile(_dump(node.full_name, params), len(params), warnings)


def global_params_file(plan: LaunchPlan, extra: dict[str, Any] | None = None) -> ParamsFile | None:
    """The param server's params file (global parameters, plus `extra` such
    as /run_id), or None when the plan has no global parameters."""
    values = plan.global_params()
    if not values:
        return None
    warnings = []
    params: dict[str, Any] = {}
    for name, value in sorted({**values, **(extra or {})}.items()):
        if not representable(value):
            param = plan.params.get(name)
            origin = str(param.origin) if param is not None else str(plan.root)
            warnings.append(_warning(name, value, origin))
        params[ros2_name(name)] = _as_ros2(value)
    return ParamsFile(_dump(NODE_FQN, params), len(params), warnings)
