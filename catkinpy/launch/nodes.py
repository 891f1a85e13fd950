"""The `<node>` tag: attributes, children (remap, param, rosparam, env) and
the node-name rules, for the loader."""

from __future__ import annotations

from typing import TYPE_CHECKING

from catkinpy.launch.elements import Element, check_attributes, line_of
from catkinpy.launch.graph_names import is_legal_base_name
from catkinpy.launch.params import parse_float_attribute
from catkinpy.launch.plan import Node, Origin, Param
from catkinpy.launch.scope import Scope

if TYPE_CHECKING:
    from catkinpy.launch.loader import _Loader

NODE_ATTRS = (
    "pkg", "type", "machine", "name", "args", "output", "respawn", "respawn_delay", "cwd",
    "ns", "clear_params", "launch-prefix", "required",
)  # fmt: skip


class NodeLoader:
    def __init__(self, loader: _Loader) -> None:
        self.loader = loader
        self.origins: dict[str, Origin] = {}

    def load(self, element: Element, scope: Scope) -> None:
        ld = self.loader
        check_attributes(element, NODE_ATTRS, ld.warner(scope))
        name = ld.required(element, "name", scope)
        if not name:
            raise ld.error(scope, element, "<node> name must not be empty")
        if "/" in name:
            raise ld.error(scope, element, f"node name '{name}' cannot contain a namespace",
                           "put the namespace in the ns attribute or a <group ns=...>")
        if not is_legal_base_name(name):
            ld.warn(scope, element, f"illegal <node> name '{name}'; this will likely cause "
                                    "problems with other ROS tools")
        child = ld.namespaced_scope(element, scope)
        param_ns = child.ns + name + "/"
        if ld.bool_attr(element, "clear_params", scope, False):
            ld.plan.clear_params.append(param_ns)
        pkg, exe = ld.required(element, "pkg", scope), ld.required(element, "type", scope)
        for label, value in (("pkg", pkg), ("type", exe)):
            if not value.strip():
                raise ld.error(scope, element, f"'{label}' must not be empty")
        output = ld.attr(element, "output", scope)
        if output not in (None, "log", "screen"):
            raise ld.error(scope, element, f"output must be 'log' or 'screen', not '{output}'")
        cwd = ld.attr(element, "cwd", scope)
        cwd = "ROS_HOME" if cwd == "ros_home" else cwd
        if cwd not in (None, "ROS_HOME", "node"):
            raise ld.error(scope, element, f"cwd must be 'ROS_HOME' or 'node', not '{cwd}'")
        respawn = ld.bool_attr(element, "respawn", scope, False)
        required = ld.bool_attr(element, "required", scope, False)
        try:
            delay = parse_float_attribute(
                ld.attr(element, "respawn_delay", scope), 0.0, "respawn_delay"
            )
        except ValueError as error:
            raise ld.error(scope, element, str(error)) from None
        if respawn and required:
            raise ld.error(scope, element, "respawn and required cannot both be set to true",
                           "a required node ends the launch when it dies; choose one")
        machine = ld.attr(element, "machine", scope)
        if machine is not None and machine not in ld.machines:
            raise ld.error(scope, element, f"unknown machine [{machine}]",
                           "declare it first with <machine name=... address=\"localhost\"/>")
        node_scope = child.child(None)
        own_params: dict[str, Param] = {}
        for sub in element:
            if not isinstance(sub.tag, str) or not ld.applies(sub, node_scope):
                continue
            if sub.tag == "remap":
                ld.remap_tag(sub, node_scope)
            elif sub.tag == "param":
                ld.param_tag(sub, node_scope, node_params=own_params)
            elif sub.tag == "rosparam":
                ld.rosparam_tag(sub, node_scope, private_to=param_ns)
            elif sub.tag == "env":
                ld.env_tag(sub, node_scope)
            else:
                ld.warn(node_scope, sub, f"unrecognized <{sub.tag}> tag in <node>, ignored")
        # roslaunch order: the scope's ~params, then the node's own <param>s.
        for key, param in [*scope.private_params.items(), *own_params.items()]:
            ld.add_param(param_ns + key, param.value, param.origin)
        origin = scope.origin(line_of(element))
        node = Node(
            package=pkg, executable=exe, name=name, namespace=child.ns, origin=origin,
            args=ld.attr(element, "args", scope) or "",
            remaps=tuple(node_scope.remaps), env=tuple(node_scope.env),
            output=output or "log", respawn=respawn, respawn_delay=delay, required=required,
            launch_prefix=ld.attr(element, "launch-prefix", scope), cwd=cwd,
            clear_params=param_ns in ld.plan.clear_params, machine=machine,
        )  # fmt: skip
        previous = self.origins.get(node.full_name)
        if previous is not None:
            raise ld.error(scope, element,
                           f"there is already a node named [{node.full_name}] at {previous}",
                           "give every <node> a unique name (and $(anon id) different ids)")
        self.origins[node.full_name] = origin
        ld.plan.nodes.append(node)
