"""`<param>` and `<rosparam>`: global parameters, `~name` parameters
given to every later node of the scope, and (inside `<node>`, which calls
these with where its own parameters go) the node's private ones."""

from __future__ import annotations

from catkinpy.launch.context import LoaderContext, TagRegistry
from catkinpy.launch.elements import Element, element_text, line_of
from catkinpy.launch.graph_names import canonicalize_name
from catkinpy.launch.limits import LIMIT_HINT
from catkinpy.launch.param_values import param_value, read_text, rosparam_values
from catkinpy.launch.plan import Param, RosparamCommand
from catkinpy.launch.scope import Scope
from catkinpy.value_weight import LimitError

PARAM_SOURCES = ("value", "textfile", "binfile", "command")
ROSPARAM_ATTRS = ("command", "ns", "file", "param", "subst_value")


def param_tag(
    ctx: LoaderContext, element: Element, scope: Scope, node_params: dict[str, Param] | None = None
) -> None:
    """`node_params`: where a <param> inside a <node> goes (node-relative)."""
    ctx.check_attributes(element, ("name", "type", *PARAM_SOURCES), scope)
    name = ctx.required(element, "name", scope).strip()
    if not name:
        raise ctx.error(scope, element, "<param> name must not be empty")
    type_ = ctx.attr(element, "type", scope) or "auto"
    sources = {source: ctx.attr(element, source, scope) for source in PARAM_SOURCES}
    try:
        value = param_value(name, type_, sources, ctx.environ, ctx.budget, ctx.run_commands)
    except LimitError as error:
        raise ctx.error(scope, element, f"parameter [{name}]: {error}", LIMIT_HINT) from None
    except ValueError as error:
        raise ctx.error(scope, element, f"parameter [{name}]: {error}") from None
    origin = scope.origin(line_of(element))
    if sources["command"] is not None and not ctx.run_commands:
        ctx.warn(scope, element, f"parameter [{name}]: command [{sources['command']}] not run "
                                 "(inspection starts nothing); it runs when the launch starts")
    if node_params is not None:
        key = name[1:] if name.startswith("~") else name
        node_params.pop(key, None)
        node_params[key] = Param(key, value, origin)
    elif name.startswith("~"):
        key = name[1:]
        scope.private_params.pop(key, None)
        scope.private_params[key] = Param(key, value, origin)
    else:
        ctx.add_param(name if name.startswith("/") else scope.ns + name, value, origin)


def rosparam_tag(
    ctx: LoaderContext, element: Element, scope: Scope, private_to: str | None = None
) -> None:
    """`private_to`: the node's parameter namespace, inside a <node>."""
    ctx.check_attributes(element, ROSPARAM_ATTRS, scope)
    command, ns, file, param = (ctx.attr(element, a, scope) for a in ROSPARAM_ATTRS[:4])
    subst = ctx.bool_attr(element, "subst_value", scope, False)
    param = _join_rosparam_name(ns or "", param or "")
    ns_here = private_to if private_to is not None else scope.ns
    if param.startswith("~"):
        if private_to is None:
            raise ctx.error(
                scope, element, f"private name '{param}' outside a <node>",
                "put the <rosparam> inside the <node>, or use a relative name",
            )  # fmt: skip
        param = param[1:]
    command = command or "load"
    origin = scope.origin(line_of(element))
    try:
        if command in ("dump", "delete"):
            if command == "delete" and file is not None:
                raise ValueError("'file' attribute is invalid with the 'delete' command")
            full = canonicalize_name(ns_here + param) if param else ns_here
            ctx.plan.rosparam_commands.append(RosparamCommand(command, full, file, origin))
            return
        if command != "load":
            raise ValueError(f"command must be 'load', 'dump' or 'delete', not '{command}'")
        text = read_text(file, ctx.budget) if file is not None else element_text(element)
        if subst:
            text = ctx.resolve(text, scope, element)
        values = rosparam_values(ns_here, param, text, file, ctx.budget)
    except LimitError as error:
        raise ctx.error(scope, element, str(error), LIMIT_HINT) from None
    except ValueError as error:
        raise ctx.error(scope, element, str(error)) from None
    for key, value in values.items():
        ctx.add_param(key, value, origin)


def _join_rosparam_name(ns: str, param: str) -> str:
    if not ns:
        return param
    if not param:
        return ns if ns.endswith("/") else ns + "/"
    if param.startswith(("/", "~")):
        return param
    return ns + param if ns.endswith("/") else f"{ns}/{param}"


def register(registry: TagRegistry) -> None:
    registry.register("param", param_tag)
    registry.register("rosparam", rosparam_tag)
