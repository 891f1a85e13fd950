"""The `<include>` tag: args passed in (and checked for use), namespace,
env, and the included file loaded in a scope of its own."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from catkinpy.launch.elements import Element, check_attributes, line_of, parse_file
from catkinpy.launch.plan import Origin
from catkinpy.launch.scope import Scope, ScopeError

if TYPE_CHECKING:
    from catkinpy.launch.loader import _Loader


def elements(parent: Element) -> Iterator[Element]:
    for child in parent:
        if isinstance(child.tag, str):
            yield child


def absolute(path: Path) -> Path:
    return Path(os.path.abspath(path))

MAX_INCLUDE_DEPTH = 32


def include_tag(ld: _Loader, element: Element, scope: Scope) -> None:
    check_attributes(element, ("file", "ns", "clear_params", "pass_all_args"), ld.warner(scope))
    file_text = ld.required(element, "file", scope)
    pass_all = ld.bool_attr(element, "pass_all_args", scope, False)
    child = ld.namespaced_scope(element, scope)
    if ld.bool_attr(element, "clear_params", scope, False):
        if element.get("ns") is None:
            raise ld.error(scope, element, "'ns' attribute must be set to use 'clear_params'")
        ld.plan.clear_params.append(child.ns)
    # Args passed in: resolved in the including file, declared anew.
    child.args = dict(scope.args) if pass_all else {}
    child.declared = []
    child.pass_all_args = pass_all
    parent_view = scope.child(None)
    for sub in elements(element):
        if not ld.applies(sub, scope):
            continue
        if sub.tag == "env":
            ld.env_tag(sub, child)
        elif sub.tag == "arg":
            ld.include_arg(sub, parent_view, child)
        else:
            ld.warn(scope, sub, f"unrecognized <{sub.tag}> tag in <include>, ignored")
    passed = list(child.args)
    origin = scope.origin(line_of(element))
    path = Path(file_text)
    cycle = _include_cycle(origin, absolute(path))
    if cycle:
        raise ld.error(scope, element, cycle, "a launch file cannot include itself, "
                       "directly or through other files: remove one of those <include>s")
    depth = _depth(origin)
    if depth > MAX_INCLUDE_DEPTH:
        raise ld.error(scope, element, f"includes nested more than {MAX_INCLUDE_DEPTH} deep",
                         "an included file probably includes itself")
    file_scope = Scope(ns=child.ns, file=absolute(path), included_from=origin, args=child.args,
                       remaps=child.remaps, env=child.env,
                       private_params=child.private_params, pass_all_args=pass_all)
    root = parse_file(path, origin)
    ld.plan.files.append(absolute(path))
    ld.launch_tag(root, file_scope)
    ld.load_children(root, file_scope)
    unused = [] if pass_all else [n for n in passed if n not in file_scope.declared]
    if unused:
        raise ld.error(
            scope, element, f"unused args [{', '.join(unused)}] for include of [{path}]",
            "remove those <arg> tags from the <include>, or declare them in the included file",
        )

def include_arg(ld: _Loader, element: Element, parent_view: Scope, child: Scope) -> None:
    """An `<arg>` inside `<include>`: resolved where the include is, its
    value given to the included file."""
    check_attributes(element, ("name", "value", "default", "doc"), ld.warner(parent_view))
    name = ld.required(element, "name", parent_view)
    value = ld.attr(element, "value", parent_view)
    default = ld.attr(element, "default", parent_view)
    if value is not None and default is not None:
        raise ld.error(parent_view, element, "<arg> must have only one of value and default")
    if value is None and default is None:
        raise ld.error(parent_view, element, f"arg '{name}' passed to an include needs a value")
    try:
        child.declare_arg(name, value, default)
    except ScopeError as error:
        raise ld.error(parent_view, element, str(error)) from None


def _include_cycle(origin: Origin, target: Path) -> str | None:
    """`a.launch includes b.launch which includes a.launch` when `target` is
    already being read (`origin`: the <include> tag's place), else None.
    Found before the file is read again, not when the nesting gets too deep."""
    chain: list[Path] = []  # the files being read, innermost first
    current: Origin | None = origin
    while current is not None:
        chain.append(current.file)
        current = current.included_from
    if target not in chain:
        return None
    if chain[0] == target:
        return f"{target.name} includes itself"
    files = [p.name for p in reversed(chain[: chain.index(target) + 1])]
    return " which includes ".join([f"{files[0]} includes {files[1]}", *files[2:], target.name])


def _depth(origin: Origin) -> int:
    depth, current = 0, origin.included_from
    while current is not None:
        depth, current = depth + 1, current.included_from
    return depth
