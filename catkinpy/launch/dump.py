"""Inspection output in roslaunch's formats: `--nodes`, `--args NODE`,
`--dump-params`, `--files`."""

from __future__ import annotations

import shlex
from collections.abc import Callable, Mapping, Sequence

import yaml

from catkinpy.launch.plan import LaunchPlan, Node

# Gives the program part of a node's command line (interpreter, source...).
ProgramFor = Callable[[Node], Sequence[str]]


def dump_params(plan: LaunchPlan) -> str:
    """`roslaunch --dump-params`: YAML of full names to typed values, sorted,
    followed by an empty line as roslaunch prints it."""
    return yaml.safe_dump(plan.param_values()) + "\n"


def node_list(plan: LaunchPlan) -> str:
    """`roslaunch --nodes`: one full node name a line."""
    return "\n".join(plan.node_names()) + "\n"


def file_list(plan: LaunchPlan) -> str:
    """`roslaunch --files`: every launch file read, absolute, each once."""
    seen: list[str] = []
    for path in plan.files:
        if str(path) not in seen:
            seen.append(str(path))
    return "\n".join(seen) + "\n"


def node_args(
    plan: LaunchPlan, name: str, program_for: ProgramFor, environ: Mapping[str, str]
) -> str:
    """`roslaunch --args NODE`: the environment the node gets beyond the
    current one, then its command line with ROS 1 remaps and `__name:=`."""
    node = plan.find_node(name)
    env: dict[str, str] = {}
    namespace = node.namespace.rstrip("/")
    if namespace:
        env["ROS_NAMESPACE"] = namespace
    for key, value in node.env:
        env[key] = value
    assignments = [f'{k}="{v}"' for k, v in env.items() if environ.get(k) != v]
    prefix = shlex.split(node.launch_prefix) if node.launch_prefix else []
    remaps = [f"{source}:={target}" for source, target in node.remaps]
    words = [
        *assignments,
        *prefix,
        *program_for(node),
        *shlex.split(node.args),
        *remaps,
        f"__name:={node.name}",
    ]
    return " ".join(words) + "\n"
