"""ROS 1 parameter names over ROS 2 node parameters (pure Python, no rclpy).

ROS 1 has one parameter tree (`/tutorial_pkg_node/print_brightness`); ROS 2
keeps parameters inside each node, nested with dots (`a.b`). A ROS 1 name is
split at the longest prefix that is a live node's fully qualified name:
`/node/a/b` is node `/node`, parameter `a.b`. A name under no node is a
global parameter, held by the launch's parameter server node as `foo`
(`/foo`) or `foo.bar` (`/foo/bar`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

# Parameters every rclpy (Jazzy) node declares for itself, whatever its code
# does: not the node's own (tutorial checks), and on the launch's parameter
# server not global parameters (listings leave them out).
RCLPY_OWN = frozenset({"use_sim_time", "start_type_description_service"})

# The ROS 2 parameter-file level that holds a node's parameters.
ROS2_PARAMS_KEY = "ros__parameters"


@dataclass(frozen=True)
class ParamTarget:
    """Where a ROS 1 name points: `node` (fully qualified) and the ROS 2
    parameter name or dotted prefix `param` ("" = all of the node's)."""

    node: str
    param: str

    @property
    def ros1_param_name(self) -> str:
        return ros1_param_name(self.node, self.param)


def normalize(name: str) -> str:
    """`x/y` -> `/x/y`, `/x/` -> `/x`, `~` and `//` tidied; `/` stays `/`."""
    parts = [p for p in name.strip().split("/") if p]
    return "/" + "/".join(parts)


def ros1_param_name(node: str, param: str) -> str:
    """The ROS 1 spelling of parameter `param` (dotted) of `node`."""
    base = node.rstrip("/")
    if not param:
        return base or "/"
    return base + "/" + param.replace(".", "/")


def split_name(name: str, nodes: Iterable[str]) -> ParamTarget | None:
    """The node owning `name` (the longest node name that is `name` or a
    prefix of it at a `/`) and the dotted parameter below it; None when no
    node owns it."""
    full = normalize(name)
    best: str | None = None
    for node in nodes:
        if (full == node or full.startswith(node.rstrip("/") + "/")) and (
            best is None or len(node) > len(best)
        ):
            best = node
    if best is None:
        return None
    rest = full[len(best) :].strip("/")
    return ParamTarget(best, rest.replace("/", "."))


def global_param(name: str) -> str:
    """The parameter server's parameter for global `name` (`/foo/bar` -> `foo.bar`)."""
    return normalize(name).strip("/").replace("/", ".")


def nodes_under(name: str, nodes: Iterable[str]) -> list[str]:
    """The nodes inside namespace `name` (`/` holds all of them)."""
    full = normalize(name)
    prefix = full.rstrip("/") + "/"
    return sorted(n for n in nodes if full == "/" or n == full or n.startswith(prefix))


def matches_prefix(param: str, prefix: str) -> bool:
    """Whether dotted `param` is `prefix` or inside it ("" matches all)."""
    return not prefix or param == prefix or param.startswith(prefix + ".")


def nest(flat: Mapping[str, Any], prefix: str = "") -> Any:
    """Dotted names -> a nested dict, relative to `prefix`; the value itself
    when `prefix` names one parameter."""
    if prefix in flat:
        return flat[prefix]
    tree: dict[str, Any] = {}
    for name in sorted(flat):
        if not matches_prefix(name, prefix):
            continue
        rest = name[len(prefix) + 1 :] if prefix else name
        parts = rest.split(".")
        level = tree
        for part in parts[:-1]:
            child = level.setdefault(part, {})
            if not isinstance(child, dict):  # `a` and `a.b` both set: keep both readable
                child = level[part] = {"": child}
            level = child
        level[parts[-1]] = flat[name]
    return tree


def flatten(values: Any, base: str) -> dict[str, Any]:
    """A YAML tree loaded at ROS 1 name `base` -> {full ROS 1 name: leaf value}.
    ROS 2 parameter files' `ros__parameters` level is transparent, so both
    `node: {rate: 5}` and `node: {ros__parameters: {rate: 5}}` work."""
    base = normalize(base)
    if not isinstance(values, dict):
        return {base: values}
    flat: dict[str, Any] = {}
    for key, value in values.items():
        if not isinstance(key, str):
            raise ValueError(f"parameter names must be strings, got {key!r}")
        below = base if key == ROS2_PARAMS_KEY else normalize(base + "/" + key)
        flat.update(flatten(value, below))
    return flat
