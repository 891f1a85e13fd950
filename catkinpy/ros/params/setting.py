"""`param set` / `param load` writes: all or nothing per node.

ROS 2's `set_parameters` service sets a request's parameters one at a time,
each through the node's callbacks on its own: loading `{width: 100000,
height: 100000}` into the camera set the width (100000 x 480 fits its cap)
and refused the height. `set_parameters_atomically` hands the node's
callbacks the whole set, so the camera judges the size it would get and the
node takes all of it or none. Across nodes there is no such service: every
value is checked against its node's declared types first, then nodes are
set one after the other, and a refusal says which nodes were set already
and which were not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from catkinpy.errors import RosError
from catkinpy.ros.params.names import ParamTarget, ros1_param_name
from catkinpy.ros.params.values import fit_to_declared

if TYPE_CHECKING:
    from catkinpy.ros.params.client import ParamClient


@dataclass(frozen=True)
class NodeChange:
    """The parameters to set on one node (dotted name -> value, as given),
    the names it declares and the typed messages to send."""

    node: str
    params: dict[str, Any]
    declared: list[str]
    messages: list[Any]


def _shown(client: ParamClient, node: str, params: list[str]) -> str:
    base = "/" if node == client.server else node
    return ", ".join(ros1_param_name(base, p) for p in params)


def prepare(client: ParamClient, node: str, params: dict[str, Any]) -> NodeChange:
    """Every value of `params` fitted to `node`'s declared types (RosError
    for one that does not fit); nothing is set."""
    from rclpy.parameter import Parameter

    declared = client.names_of([node]).get(node, [])
    known = [p for p in params if p in declared]
    descriptors = client._descriptors(node, known) if known else {}
    messages = []
    for param, raw in params.items():
        value, code = fit_to_declared(ros1_param_name(node, param), raw, descriptors.get(param))
        typed = Parameter(param, Parameter.Type(code), value)  # type: ignore[no-untyped-call]
        messages.append(typed.to_parameter_msg())  # type: ignore[no-untyped-call]
    return NodeChange(node, dict(params), declared, messages)


def _undeclared_error(client: ParamClient, change: NodeChange, param: str) -> RosError:
    hint = client._unknown(ParamTarget(change.node, param), change.declared).hint
    return RosError(
        f"node [{change.node}] has no parameter [{param}] (it accepts only the ones it declares)",
        hint=hint,
    )


def send(client: ParamClient, change: NodeChange) -> None:
    """Set `change` on its node, atomically where the node serves
    set_parameters_atomically (every rclpy and rclcpp node does); RosError
    with the node's reason when it refuses (then nothing of it changed)."""
    from rcl_interfaces.srv import SetParameters, SetParametersAtomically

    node, names = change.node, list(change.params)
    if f"{node.rstrip('/')}/set_parameters_atomically" not in client.services:
        (reply,) = client._calls(
            [(node, "set_parameters", SetParameters.Request(parameters=change.messages))]
        )
        refused = [(p, r.reason) for p, r in zip(names, reply.results, strict=True)
                   if not r.successful]  # fmt: skip
    else:
        request = SetParametersAtomically.Request(parameters=change.messages)
        (reply,) = client._calls([(node, "set_parameters_atomically", request)])
        refused = [] if reply.result.successful else [(names[0], reply.result.reason)]
    if not refused:
        return
    param, reason = refused[0]
    undeclared = [p for p in names if p not in change.declared]
    if undeclared and ("not declared" in reason or "undeclared" in reason):
        raise _undeclared_error(client, change, undeclared[0])
    if len(names) == 1:
        raise RosError(f"cannot set [{_shown(client, node, [param])}]: {reason}")
    raise RosError(
        f"node [{node}] refused [{_shown(client, node, names)}] together: {reason}",
        hint="none of them was set (a node takes a load all or nothing); change the values "
        "so that they fit together",
    )


def set_by_node(client: ParamClient, by_node: dict[str, dict[str, Any]]) -> None:
    """Set each node's parameters: all values checked first, then each node
    all or nothing; a refusal lists what was set and what was not."""
    changes = [prepare(client, node, params) for node, params in by_node.items()]
    for index, change in enumerate(changes):
        try:
            send(client, change)
        except RosError as error:
            if len(changes) > 1:
                error.details += [
                    f"set: [{_shown(client, done.node, list(done.params))}]"
                    for done in changes[:index]
                ] + [
                    f"not set: [{_shown(client, left.node, list(left.params))}]"
                    for left in changes[index:]
                ]
                if index:
                    error.hint = (error.hint + "; " if error.hint else "") + (
                        "the nodes listed as set keep their new values"
                    )
            raise
