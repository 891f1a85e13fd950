"""The `<param>` and `<rosparam>` tags, for the loader."""

from __future__ import annotations

from typing import TYPE_CHECKING

from catkinpy.launch.elements import Element, check_attributes, element_text, line_of
from catkinpy.launch.graph_names import canonicalize_name
from catkinpy.launch.param_tags import param_value, read_rosparam_file, rosparam_values
from catkinpy.launch.plan import Param, RosparamCommand
from catkinpy.launch.scope import Scope

if TYPE_CHECKING:
    from catkinpy.launch.loader import _Loader


def param_tag(
    ld: _Loader, element: Element, scope: Scope, node_params: dict[str, Param] | None = None
) -> None:
    """`node_params`: where a <param> inside a <node> goes (node-relative)."""
    check_attributes(
        element, ("name", "value", "type", "textfile", "binfile", "command"), ld.warner(scope)
    )
    name = ld.required(element, "name", scope).strip()
    if not name:
        raise ld.error(scope, element, "<param> name must not be empty")
    type_ = ld.attr(element, "type", scope) or "auto"
    value_text, textfile, binfile, command = (
        ld.attr(element, a, scope) for a in ("value", "textfile", "binfile", "command")
    )
    try:
        value = param_value(name, type_, value_text, textfile, binfile, command, ld.environ)
    except ValueError as error:
        raise ld.error(scope, element, f"parameter [{name}]: {error}") from None
    origin = scope.origin(line_of(element))
    if node_params is not None:
        key = name[1:] if name.startswith("~") else name
        node_params.pop(key, None)
        node_params[key] = Param(key, value, origin)
    elif name.startswith("~"):
        key = name[1:]
        scope.private_params.pop(key, None)
        scope.private_params[key] = Param(key, value, origin)
    else:
        ld.add_param(name if name.startswith("/") else scope.ns + name, value, origin)


def rosparam_tag(
    ld: _Loader, element: Element, scope: Scope, private_to: str | None = None
) -> None:
    attrs = ("command", "ns", "file", "param", "subst_value")
    check_attributes(element, attrs, ld.warner(scope))
    command, ns, file, param = (ld.attr(element, a, scope) for a in attrs[:4])
    subst = ld.bool_attr(element, "subst_value", scope, False)
    param = _join_rosparam_name(ns or "", param or "")
    ns_here = private_to if private_to is not None else scope.ns
    if param.startswith("~"):
        if private_to is None:
            raise ld.error(
                scope, element, f"private name '{param}' outside a <node>",
                "put the <rosparam> inside the <node>, or use a relative name",
            )
        param = param[1:]
    command = command or "load"
    origin = scope.origin(line_of(element))
    try:
        if command in ("dump", "delete"):
            if command == "delete" and file is not None:
                raise ValueError("'file' attribute is invalid with the 'delete' command")
            full = canonicalize_name(ns_here + param) if param else ns_here
            ld.plan.rosparam_commands.append(RosparamCommand(command, full, file, origin))
            return
        if command != "load":
            raise ValueError(f"command must be 'load', 'dump' or 'delete', not '{command}'")
        text = read_rosparam_file(file) if file is not None else element_text(element)
        if subst:
            text = ld.resolve(text, scope, element)
        values = rosparam_values(ns_here, param, text, file)
    except ValueError as error:
        raise ld.error(scope, element, str(error)) from None
    for key, value in values.items():
        ld.add_param(key, value, origin)


def _join_rosparam_name(ns: str, param: str) -> str:
    if not ns:
        return param
    if not param:
        return ns if ns.endswith("/") else ns + "/"
    if param.startswith(("/", "~")):
        return param
    return ns + param if ns.endswith("/") else f"{ns}/{param}"
