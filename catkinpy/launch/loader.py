"""roslaunch XML → LaunchPlan, in one pass in document order.

The semantics are roslaunch's (ros_comm xmlloader.py/loader.py), the code is
catkinpy's: `if`/`unless` first on every tag, args scoped per file and per
group, ~params/remaps/env flowing to later nodes of the same scope, params
typed as roslaunch types them. Every error names `file:line` (with the chain
of includes) and says what to do. Nothing is started, and with
`run_commands=False` (inspection) nothing is run either.

`Loader` is the loader context (context.py) the tag handlers (tags/) see:
it resolves substitutions, makes errors, walks children and files, and
keeps the load within its budget (limits.py).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, TypeVar

from catkinpy.errors import LaunchError
from catkinpy.launch.context import TagRegistry, skip_tag
from catkinpy.launch.elements import (
    Element,
    Warn,
    absolute_path,
    check_attributes,
    child_elements,
    line_of,
    parse_bytes,
    read_launch_file,
    required_attribute,
)
from catkinpy.launch.graph_names import canonicalize_name
from catkinpy.launch.limits import LIMIT_HINT, LoadBudget
from catkinpy.launch.params import ParamValue, parse_bool_attribute, parse_condition
from catkinpy.launch.plan import LaunchPlan, Origin, Param
from catkinpy.launch.scope import Scope
from catkinpy.launch.substitutions import (
    ArgMissing,
    PackageFinder,
    SubstitutionContext,
    SubstitutionError,
    resolve,
    substitution_hint,
)
from catkinpy.launch.tags import default_registry
from catkinpy.suggest import close_matches
from catkinpy.value_weight import LimitError

State = TypeVar("State")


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
    run_commands: bool = True,
    registry: TagRegistry | None = None,
) -> LaunchPlan:
    """Read launch file `path` with command-line args (`name:=value` words or
    a mapping) into a LaunchPlan; `find(pkg)` gives a package's folder for
    `$(find pkg)`. `run_commands=False`: `<param command=...>` values are
    `<output of: COMMAND>`, not run. Raises LaunchError; starts no process."""
    args = dict(argv_args) if isinstance(argv_args, Mapping) else parse_cli_args(argv_args)
    loader = Loader(
        find, os.environ if environ is None else environ, path,
        run_commands=run_commands, registry=registry or default_registry(),
    )  # fmt: skip
    return loader.load_root(path, args)


class Loader:
    """One load: implements context.LoaderContext."""

    def __init__(
        self,
        find: PackageFinder,
        environ: Mapping[str, str],
        root: Path,
        *,
        run_commands: bool,
        registry: TagRegistry,
    ) -> None:
        self.find = find
        self.environ = environ
        self.plan = LaunchPlan(root=absolute_path(root))
        self.budget = LoadBudget()
        self.run_commands = run_commands
        self.registry = registry
        self.anons: dict[str, str] = {}
        self.root_scope: Scope | None = None
        self._states: dict[type[Any], Any] = {}

    def state(self, kind: type[State]) -> State:
        if kind not in self._states:
            self._states[kind] = kind()
        found: State = self._states[kind]
        return found

    # -- attributes and substitutions -----------------------------------------
    def resolve(self, text: str, scope: Scope, element: Element) -> str:
        ctx = SubstitutionContext(scope.args, scope.file, self.find, self.environ, self.anons)
        try:
            resolved = resolve(text, ctx)
            if resolved is not text:
                self.budget.charge_text(len(resolved))
            return resolved
        except ArgMissing as missing:
            raise self.missing_arg(missing.name, scope, element) from None
        except LimitError as error:
            raise self.error(scope, element, str(error), LIMIT_HINT) from None
        except SubstitutionError as error:
            raise self.error(scope, element, str(error), substitution_hint(str(error))) from None

    def attr(self, element: Element, name: str, scope: Scope) -> str | None:
        raw = element.get(name)
        return None if raw is None else self.resolve(raw, scope, element)

    def required(self, element: Element, name: str, scope: Scope) -> str:
        raw = required_attribute(element, name, lambda message: self.error(scope, element, message))
        return self.resolve(raw, scope, element)

    def bool_attr(self, element: Element, name: str, scope: Scope, default: bool) -> bool:
        try:
            return parse_bool_attribute(self.attr(element, name, scope), default, name)
        except ValueError as error:
            raise self.error(scope, element, str(error)) from None

    def check_attributes(self, element: Element, allowed: Sequence[str], scope: Scope) -> None:
        check_attributes(element, allowed, self.warner(scope))

    # -- errors and warnings ----------------------------------------------------
    def error(
        self, scope: Scope, element: Element, message: str, hint: str | None = None
    ) -> LaunchError:
        origin = scope.origin(line_of(element))
        return LaunchError(
            f"{origin}: <{element.tag}>: {message}",
            hint=hint or "fix the launch file at that line",
        )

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

    def warner(self, scope: Scope) -> Warn:
        return lambda element, message: self.warn(scope, element, message)

    # -- structure --------------------------------------------------------------
    def applies(self, element: Element, scope: Scope) -> bool:
        """roslaunch's if/unless test, done before anything else of a tag
        (and where each tag is counted against the budget)."""
        size = len(scope.args) + len(scope.remaps) + len(scope.env) + len(scope.private_params)
        try:
            self.budget.charge_tag(size)
        except LimitError as error:
            raise self.error(scope, element, str(error), LIMIT_HINT) from None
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

    def load_children(self, parent: Element, scope: Scope) -> None:
        for element in child_elements(parent):
            handler = self.registry.handler(element.tag)
            if handler is skip_tag:
                continue
            if not self.applies(element, scope):
                continue
            if handler is None:
                self.warn(scope, element, f"unrecognized tag <{element.tag}>, ignored")
            else:
                handler(self, element, scope)

    def load_file(self, path: Path, scope: Scope) -> None:
        origin = scope.included_from
        try:
            self.budget.charge_file()
        except LimitError as error:
            raise LaunchError(f"{origin or path}: {error}", hint=LIMIT_HINT) from None
        data = read_launch_file(path, origin)
        try:
            self.budget.charge_read(len(data))
        except LimitError as error:
            raise LaunchError(f"{origin or path}: {error}", hint=LIMIT_HINT) from None
        root = parse_bytes(data, path, origin)
        self.plan.files.append(absolute_path(path))
        if self.applies(root, scope):
            deprecated = root.get("deprecated")
            if deprecated:
                self.plan.warnings.append(f"{scope.file}: DEPRECATED: {deprecated}")
        self.load_children(root, scope)

    def is_root(self, scope: Scope) -> bool:
        return scope is self.root_scope

    def add_param(self, name: str, value: ParamValue, origin: Origin) -> None:
        key = canonicalize_name(name)
        if key not in self.plan.params:
            try:
                self.budget.charge_params(1)
            except LimitError as error:
                raise LaunchError(f"{origin}: {error}", hint=LIMIT_HINT) from None
        parents = [key[:i] for i in range(1, len(key)) if key[i] == "/"]
        for parent in parents:
            if parent in self.plan.params:
                self.plan.warnings.append(
                    f"{origin}: parameter [{key}] conflicts with parent parameter [{parent}]"
                )
        self.plan.params[key] = Param(key, value, origin)

    # -- the root file ------------------------------------------------------------
    def load_root(self, path: Path, args: dict[str, str]) -> LaunchPlan:
        scope = Scope(ns="/", file=absolute_path(path), included_from=None, args=dict(args))
        self.root_scope = scope
        self.load_file(path, scope)
        for name in args:
            if name not in scope.declared:
                close = close_matches(name, sorted(scope.declared), n=1)
                also = f" (did you mean '{close[0]}'?)" if close else ""
                self.plan.warnings.append(
                    f"{path}: arg '{name}' given on the command line is not declared by the "
                    f"file{also}"
                )
        return self.plan
