"""`<rosparam command="delete|dump">`, run before the nodes start, as
roslaunch runs them once every parameter is set: `delete` removes a
parameter (or a whole namespace) from what the nodes and the param server
get; `dump` writes the parameters under a namespace to a YAML file
(nested, as `rosparam dump FILE NS` writes it; a relative FILE is taken
from the launch's current folder).

ROS 1's `clear_params` needs nothing here: no parameter outlives a launch.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import yaml

from catkinpy.fsutil import atomic_write
from catkinpy.launch.plan import LaunchPlan, Param


def _under(name: str, namespace: str) -> bool:
    base = namespace.rstrip("/")
    return not base or name == base or name.startswith(base + "/")


def _nested(params: dict[str, Param], namespace: str) -> Any:
    base = namespace.rstrip("/")
    if base in params:
        return params[base].value
    tree: dict[str, Any] = {}
    for name in sorted(params):
        if not _under(name, namespace):
            continue
        parts = name[len(base) :].strip("/").split("/")
        branch = tree
        for part in parts[:-1]:
            child = branch.setdefault(part, {})
            if not isinstance(child, dict):
                break
            branch = child
        else:
            branch[parts[-1]] = params[name].value
    return tree


def apply_rosparam_commands(plan: LaunchPlan, cwd: Path) -> tuple[LaunchPlan, list[str]]:
    """The plan the nodes see after the commands, and lines to report
    (what was written, what could not be done). Writes the dump files."""
    if not plan.rosparam_commands:
        return plan, []
    params = dict(plan.params)
    notes: list[str] = []
    for command in plan.rosparam_commands:
        if command.command == "delete":
            doomed = [name for name in params if _under(name, command.param)]
            if not doomed:
                notes.append(f"{command.origin}: rosparam delete: parameter [{command.param}] "
                             "is not set")  # fmt: skip
            for name in doomed:
                del params[name]
        elif command.command == "dump" and command.file is not None:
            path = Path(command.file)
            path = path if path.is_absolute() else cwd / path
            text = yaml.safe_dump(_nested(params, command.param), default_flow_style=False)
            try:
                atomic_write(path, text)
            except OSError as error:
                notes.append(f"{command.origin}: rosparam dump: cannot write {path}: {error}")
            else:
                notes.append(f"rosparam dump: wrote the parameters of {command.param} to {path}")
    return dataclasses.replace(plan, params=params), notes
