"""roslaunch XML → LaunchPlan, in one pass in document order.

The semantics are roslaunch's (ros_comm xmlloader.py/loader.py), the code is
catkinpy's: `if`/`unless` first on every tag, args scoped per file and per
group, ~params/remaps/env flowing to later nodes of the same scope, params
typed as roslaunch types them. Every error names `file:line` (with the chain
of includes) and says what to do. Nothing is started.
"""

from __future__ import annotations

import os
import socket
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

from catkinpy.errors import LaunchError
from catkinpy.launch import includes, value_tags
from catkinpy.launch.elements import (
    Element,
    Warn,
    check_attributes,
    line_of,
    parse_file,
    required_attribute,
)
from catkinpy.launch.graph_names import canonicalize_name, is_legal_name
from catkinpy.launch.includes import absolute, elements
from catkinpy.launch.nodes import NodeLoader
from catkinpy.launch.params import ParamValue, parse_bool_attribute, parse_condition
from catkinpy.launch.plan import ArgDeclaration, LaunchPlan, Origin, Param
from catkinpy.launch.scope import Scope, ScopeError
from catkinpy.launch.substitutions import (
    ArgMissing,
    PackageFinder,
    SubstitutionContext,
    SubstitutionError,
    resolve,
    substitution_hint,
)

ARG_HINT = (
    "declare each <arg> once per file or group; an arg set from outside needs default=, "
    "not value="
)
LOCAL_ADDRESSES = ("localhost", "127.0.0.1", "::1")


def parse_cli_args(argv_args: Sequence[str]) -> dict[str, str]:
    """`name:=value` words of the command line → the root file's arg values."""
    values: dict[str, str] = {}
    for word in argv_args:
        name, sep, value = word.partition(":=")
        if not sep or not name:
            raise LaunchError(
                f"argument '{word}' is not of the form name:=value",
                hint="pass launch args as name:=value, e.g. use_gazebo:=true",
            )
        values[name] = value
    return values


def load_launch(
    path: Path,
    argv_args: Sequence[str] | Mapping[str, str],
    find: PackageFinder,
    *,
    environ: Mapping[str, str] | None = None,
) -> LaunchPlan:
    """Read launch file `path` with command-line args (`name:=value` words or
    a mapping) into a LaunchPlan; `find(pkg)` gives a package's folder for
    `$(find pkg)`. Raises LaunchError; starts no process."""
    args = dict(argv_args) if isinstance(argv_args, Mapping) else parse_cli_args(argv_args)
    loader = _Loader(find, os.environ if environ is None else environ, path)
    return loader.load_root(path, args)


class _Loader:
    def __init__(self, find: PackageFinder, environ: Mapping[str, str], root: Path) -> None:
        self.find = find
        self.environ = environ
        self.plan = LaunchPlan(root=absolute(root))
        self.anons: dict[str, str] = {}
        self.nodes = NodeLoader(self)
        self.machines: set[str] = set()
        self.root_scope: Scope | None = None

    # -- helpers shared with NodeLoader ------------------------------------

    def resolve(self, text: str, scope: Scope, element: Element) -> str:
        ctx = SubstitutionContext(scope.args, scope.file, self.find, self.environ, self.anons)
        try:
            return resolve(text, ctx)
        except ArgMissing as missing:
            raise self.missing_arg(missing.name, scope, element) from None
        except SubstitutionError as error:
            raise self.error(scope, element, str(error), substitution_hint(str(error))) from None

    def attr(self, element: Element, name: str, scope: Scope) -> str | None:
        raw = element.get(name)
        return None if raw is None else self.resolve(raw, scope, element)

    def required(self, element: Element, name: str, scope: Scope) -> str:
        raw = required_attribute(element, name, self.error_factory(scope, element))
        return self.resolve(raw, scope, element)

    def error(
        self, scope: Scope, element: Element, message: str, hint: str | None = None
    ) -> LaunchError:
        origin = scope.origin(line_of(element))
        return LaunchError(
            f"{origin}: <{element.tag}>: {message}",
            hint=hint or "fix the launch file at that line",
        )

    def error_factory(self, scope: Scope, element: Element) -> Callable[[str], LaunchError]:
        return lambda message: self.error(scope, element, message)

    def missing_arg(self, name: str, scope: Scope, element: Element) -> LaunchError:
        if name not in scope.declared:
            hint = f'declare it first with <arg name="{name}" default="..."/>'
        elif scope.included_from is None:
            hint = f"pass it on the command line as {name}:=VALUE, or give the <arg> a default"
        else:
            hint = f"pass it from the <include> with <arg name=\"{name}\" value=\"...\"/>"
        declared = "declared without a value" if name in scope.declared else "not declared"
        return self.error(scope, element, f"arg '{name}' is required but {declared}", hint)

    def warn(self, scope: Scope, element: Element, message: str) -> None:
        self.plan.warnings.append(f"{scope.origin(line_of(element))}: {message}")

    def applies(self, element: Element, scope: Scope) -> bool:
        """roslaunch's if/unless test, done before anything else of a tag."""
        if_text, unless_text = element.get("if"), element.get("unless")
        if if_text is not None and unless_text is not None:
            raise self.error(scope, element, "cannot set both 'if' and 'unless' on the same tag",
                             "keep one of them; unless=\"X\" is if=\"not X\"")
        for label, raw, wanted in (("if", if_text, True), ("unless", unless_text, False)):
            if raw is not None:
                value = self.resolve(raw, scope, element)
                try:
                    return parse_condition(value) == wanted
                except ValueError as error:
                    raise self.error(
                        scope, element, f"{label}=\"{raw}\": {error}",
                        f"write {label}=\"true\" or {label}=\"false\" (or an $(arg) holding one)",
                    ) from None
        return True

    def bool_attr(self, element: Element, name: str, scope: Scope, default: bool) -> bool:
        try:
            return parse_bool_attribute(self.attr(element, name, scope), default, name)
        except ValueError as error:
            raise self.error(scope, element, str(error)) from None

    def add_param(self, name: str, value: ParamValue, origin: Origin) -> None:
        key = canonicalize_name(name)
        parents = [key[:i] for i in range(1, len(key)) if key[i] == "/"]
        for parent in parents:
            if parent in self.plan.params:
                self.plan.warnings.append(
                    f"{origin}: parameter [{key}] conflicts with parent parameter [{parent}]"
                )
        self.plan.params[key] = Param(key, value, origin)

    # -- files ----------------------------------------------------------------

    def load_root(self, path: Path, args: dict[str, str]) -> LaunchPlan:
        root = parse_file(path, None)
        scope = Scope(ns="/", file=absolute(path), included_from=None, args=dict(args))
        self.root_scope = scope
        self.plan.files.append(absolute(path))
        self.launch_tag(root, scope)
        self.load_children(root, scope)
        for name in args:
            if name not in scope.declared:
                self.plan.warnings.append(
                    f"{path}: arg '{name}' given on the command line is not declared by the file"
                )
        return self.plan

    def launch_tag(self, root: Element, scope: Scope) -> None:
        if self.applies(root, scope):
            deprecated = root.get("deprecated")
            if deprecated:
                self.plan.warnings.append(f"{scope.file}: DEPRECATED: {deprecated}")

    def load_children(self, parent: Element, scope: Scope) -> None:
        for element in elements(parent):
            handler = self.TAGS.get(element.tag)
            if handler is None:
                if self.applies(element, scope):
                    self.warn(scope, element, f"unrecognized tag <{element.tag}>, ignored")
                continue
            if self.applies(element, scope):
                handler(self, element, scope)

    # -- tags -------------------------------------------------------------

    def arg_tag(self, element: Element, scope: Scope) -> None:
        check_attributes(element, ("name", "value", "default", "doc"), self.warner(scope))
        name = self.required(element, "name", scope)
        value, default = self.attr(element, "value", scope), self.attr(element, "default", scope)
        doc = self.attr(element, "doc", scope)
        if value is not None and default is not None:
            raise self.error(scope, element, "<arg> must have only one of value and default")
        try:
            scope.declare_arg(name, value, default)
        except ScopeError as error:
            raise self.error(scope, element, str(error), ARG_HINT) from None
        if scope is self.root_scope:
            self.plan.args.append(ArgDeclaration(name, default, value, doc))

    def param_tag(
        self, element: Element, scope: Scope, node_params: dict[str, Param] | None = None
    ) -> None:
        value_tags.param_tag(self, element, scope, node_params)

    def rosparam_tag(self, element: Element, scope: Scope, private_to: str | None = None) -> None:
        value_tags.rosparam_tag(self, element, scope, private_to)

    def remap_tag(self, element: Element, scope: Scope) -> None:
        check_attributes(element, ("from", "to"), self.warner(scope))
        source, target = self.required(element, "from", scope), self.required(element, "to", scope)
        try:
            scope.add_remap(source, target)
        except ScopeError as error:
            raise self.error(scope, element, str(error)) from None

    def env_tag(self, element: Element, scope: Scope) -> None:
        check_attributes(element, ("name", "value"), self.warner(scope))
        name, value = self.required(element, "name", scope), self.required(element, "value", scope)
        if not name:
            raise self.error(scope, element, "<env> name must not be empty")
        scope.env.append((name, value))

    def group_tag(self, element: Element, scope: Scope) -> None:
        check_attributes(element, ("ns", "clear_params"), self.warner(scope))
        child = self.namespaced_scope(element, scope)
        if self.bool_attr(element, "clear_params", scope, False):
            if element.get("ns") is None:
                raise self.error(scope, element, "'ns' attribute must be set to use 'clear_params'")
            self.plan.clear_params.append(child.ns)
        self.load_children(element, child)

    def namespaced_scope(self, element: Element, scope: Scope) -> Scope:
        ns = self.attr(element, "ns", scope)
        if ns is not None and not ns:
            raise self.error(scope, element, f"<{element.tag}> has an empty 'ns' attribute")
        if ns is not None and not is_legal_name(canonicalize_name(ns)):
            raise self.error(scope, element, f"ns '{ns}' is not a valid ROS namespace")
        return scope.child(ns)

    def include_tag(self, element: Element, scope: Scope) -> None:
        includes.include_tag(self, element, scope)

    def include_arg(self, element: Element, parent_view: Scope, child: Scope) -> None:
        includes.include_arg(self, element, parent_view, child)

    def machine_tag(self, element: Element, scope: Scope) -> None:
        attrs = ("name", "address", "env-loader", "ssh-port", "user", "password", "default",
                 "timeout")
        check_attributes(element, attrs, self.warner(scope))
        name = self.required(element, "name", scope)
        address = self.required(element, "address", scope)
        local = (*LOCAL_ADDRESSES, socket.gethostname())
        if address not in local:
            raise self.error(
                scope, element, f"machine '{name}' at '{address}' is not this computer",
                "catkinpy runs every node locally; remove the <machine> tag or use "
                'address="localhost"',
            )
        self.machines.add(name)

    def test_tag(self, element: Element, scope: Scope) -> None:
        raise self.error(scope, element, "<test> (rostest) is not supported by catkinpy launch",
                         "remove the <test> tag, or start that program as a <node>")

    def master_tag(self, element: Element, scope: Scope) -> None:
        self.warn(scope, element, "ignoring defunct <master /> tag")

    def node_tag(self, element: Element, scope: Scope) -> None:
        self.nodes.load(element, scope)

    def warner(self, scope: Scope) -> Warn:
        return lambda element, message: self.warn(scope, element, message)

    TAGS = {
        "arg": arg_tag,
        "param": param_tag,
        "rosparam": rosparam_tag,
        "remap": remap_tag,
        "env": env_tag,
        "group": group_tag,
        "include": include_tag,
        "machine": machine_tag,
        "test": test_tag,
        "master": master_tag,
        "node": node_tag,
    }





