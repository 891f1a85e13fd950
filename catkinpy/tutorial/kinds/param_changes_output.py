"""`param_changes_output: {name, value, pattern}`: setting the parameter
while the node runs makes it print a line matching PATTERN.

The C++ tutorial reads print_brightness once at start, so a node that does
the same is right (its Task 3 runs the node twice, true and false; the
`prints` and `silent_by_default` checks judge that): then this passes
with a tip, and fails only when the parameter cannot be set."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from catkinpy.tutorial.check_support import (
    failed_or_stopped,
    node_stopped,
    passed,
    readable,
    stuck_result,
    wait_until,
    yaml_text,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check

DEFAULT_PATTERN = r"Brightness: (\d+)"
# Long enough for a node that reads the parameter on every frame.
LIVE_CHANGE_WAIT = 2.0


def _command(check: Check, node: str) -> str:
    value = yaml_text(check.args.get("value", True))
    return f"catkinpy param set {node}/{check.args['name']} {value}"


def _label(check: Check, node: str) -> str:
    pattern = check.args.get("pattern", DEFAULT_PATTERN)
    return f'after {_command(check, node)} the node prints "{readable(pattern)}"'


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    name = check.args["name"]
    value = check.args.get("value", True)
    pattern = check.args.get("pattern", DEFAULT_PATTERN)
    before = len(ctx.node.output())
    answer = ctx.ask("set_param", node=ctx.node_name, name=name, value=value)
    if not answer.get("ok"):
        if (stuck := stuck_result(check, ctx)) is not None:
            return stuck  # not "declare the parameter first"
        seen = f"setting it failed: {answer.get('error')}"
        hint = f'declare the parameter first: self.declare_parameter("{name}", False)'
        return failed_or_stopped(check, ctx, seen, hint)
    regex = re.compile(pattern, re.MULTILINE)
    if wait_until(lambda: regex.search(ctx.node.output()[before:]), LIVE_CHANGE_WAIT):
        return passed(_label(check, ctx.node_name))
    if node_stopped(ctx) is not None:
        return failed_or_stopped(check, ctx, "", None)
    label = (
        f"{_command(check, ctx.node_name)} while the node runs changes nothing: it reads "
        f"{name} once at start, as the C++ tutorial does (fine for Task 3)"
    )
    tip = (
        f'read it in the image callback, self.get_parameter("{name}").value, and a change '
        "takes effect while the node runs (catkinpy param set, rosparam set)"
    )
    return passed(label, tip)


KIND = RuntimeKind(
    name="param_changes_output",
    doc="`param_changes_output: NAME` or `{name, value, pattern}`: setting the parameter "
    "to VALUE (true) while the node runs makes it print a line matching PATTERN; a node "
    "that reads it once at start passes with a tip",
    required=("name",),
    optional=("value", "pattern"),
    shorthand="name",
    expects=lambda check, node: _label(check, node).replace(
        " the node prints ", " the node should print ", 1
    ),
    reads=lambda check: package_files(check.run[0]),
    evaluate=evaluate,
    probe_ops=("set_param",),
)
