"""What a launch file asks for, as plain values: the nodes to start, the
parameters to set, and where each came from. Loading builds a LaunchPlan;
inspection prints it and the supervisor runs it."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from catkinpy.errors import LaunchError
from catkinpy.launch.params import ParamValue

MAX_SHOWN_HOPS = 4  # `included from` places an Origin prints in full


@dataclass(frozen=True)
class Origin:
    """A place in a launch file, with the chain of includes that led there."""

    file: Path
    line: int
    included_from: Origin | None = None

    def __str__(self) -> str:
        hops = []
        parent = self.included_from
        while parent is not None:
            hops.append(f" included from {parent.file}:{parent.line}")
            parent = parent.included_from
        if len(hops) > MAX_SHOWN_HOPS:  # the nearest includes and the root file tell where
            kept = MAX_SHOWN_HOPS // 2
            hidden = len(hops) - 2 * kept
            hops[kept:-kept] = [f" ... ({hidden} more includes)"]
        return f"{self.file}:{self.line}" + "".join(hops)


@dataclass(frozen=True)
class Param:
    name: str  # full name, e.g. /image_saver/save_all_image
    value: ParamValue
    origin: Origin


@dataclass(frozen=True)
class Node:
    """One `<node>`: what to start and how, with names fully resolved."""

    package: str
    executable: str  # roslaunch's `type`
    name: str
    namespace: str  # roslaunch's form: "/" or "/grp/"
    origin: Origin
    args: str = ""
    remaps: tuple[tuple[str, str], ...] = ()
    env: tuple[tuple[str, str], ...] = ()
    output: str = "log"
    respawn: bool = False
    respawn_delay: float = 0.0
    required: bool = False
    launch_prefix: str | None = None
    cwd: str | None = None
    clear_params: bool = False
    machine: str | None = None

    @property
    def full_name(self) -> str:
        return self.namespace + self.name if self.namespace.endswith("/") else (
            f"{self.namespace}/{self.name}"
        )


@dataclass(frozen=True)
class RosparamCommand:
    """`<rosparam command="dump|delete">`: run before the nodes start."""

    command: str
    param: str
    file: str | None
    origin: Origin


@dataclass(frozen=True)
class ArgDeclaration:
    """An `<arg>` of the root file (what `name:=value` can set)."""

    name: str
    default: str | None
    value: str | None
    doc: str | None


@dataclass
class LaunchPlan:
    root: Path
    nodes: list[Node] = field(default_factory=list)
    params: dict[str, Param] = field(default_factory=dict)
    clear_params: list[str] = field(default_factory=list)
    rosparam_commands: list[RosparamCommand] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)
    args: list[ArgDeclaration] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def param_values(self) -> dict[str, ParamValue]:
        return {name: param.value for name, param in self.params.items()}

    def node_params(self, node: Node) -> dict[str, ParamValue]:
        """The parameters under the node's name, keyed relative to it
        (`/ns/node/a/b` → `a/b`): its private parameters."""
        prefix = node.full_name + "/"
        return {
            name[len(prefix) :]: param.value
            for name, param in self.params.items()
            if name.startswith(prefix)
        }

    def global_params(self) -> dict[str, ParamValue]:
        """Parameters outside every node's private namespace."""
        prefixes = tuple(node.full_name + "/" for node in self.nodes)
        return {
            name: param.value
            for name, param in self.params.items()
            if not name.startswith(prefixes)
        }

    def node_names(self) -> list[str]:
        return [node.full_name for node in self.nodes]

    def find_node(self, name: str) -> Node:
        """The node called `name` (`/ns/n`; a relative name is taken from `/`)."""
        wanted = name if name.startswith("/") else "/" + name
        for node in self.nodes:
            if node.full_name == wanted:
                return node
        listed = [f"* {n}" for n in self.node_names()] or ["(the launch file has no nodes)"]
        raise LaunchError(
            f"cannot find node named [{wanted}] in {self.root}",
            hint="use one of the node names listed (see `catkinpy launch --nodes FILE`)",
            details=["node names are:", *listed],
        )
