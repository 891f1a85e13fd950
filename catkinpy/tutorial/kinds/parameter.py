"""`parameter: NAME` or `{name, default}`: the node declares the parameter
(with that default)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from catkinpy.ros.params.names import RCLPY_OWN
from catkinpy.tutorial.check_support import (
    TOPIC_TIMEOUT,
    failed_or_stopped,
    passed,
    stuck_result,
    yaml_text,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check


def _label(check: Check, node: str) -> str:
    return f"{node} declares the parameter {check.args['name']}"


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    name = check.args["name"]
    answer = ctx.ask("param", node=ctx.node_name, name=name, timeout=TOPIC_TIMEOUT)
    default = check.args.get("default", False)
    if not answer.get("ok"):
        # A node stuck in a callback lists no parameter either: "declares none"
        # would send the learner the wrong way.
        if (stuck := stuck_result(check, ctx)) is not None:
            return stuck
        others = [n for n in answer.get("names", []) if n not in RCLPY_OWN]
        seen = "it declares " + (f"only {', '.join(others)}" if others else "none of its own")
        hint = (
            f'declare it once, where the node starts: self.declare_parameter("{name}", '
            f"{default!r}) (or node.declare_parameter(...) on the node you created)"
        )
        return failed_or_stopped(check, ctx, seen, hint)
    value = answer.get("value")
    if "default" in check.args and value != default:
        seen = f"its default is {yaml_text(value)}"
        hint = f'use {default!r} as the default: declare_parameter("{name}", {default!r})'
        return failed_or_stopped(check, ctx, seen, hint)
    return passed(f"{_label(check, ctx.node_name)} (default {yaml_text(value)})")


KIND = RuntimeKind(
    name="parameter",
    doc="`parameter: NAME` or `{name, default}`: the node declares the parameter NAME "
    "(with that default value)",
    required=("name",),
    optional=("default",),
    shorthand="name",
    expects=lambda check, node: _label(check, node).replace(" declares ", " should declare ", 1),
    reads=lambda check: package_files(check.run[0]),
    evaluate=evaluate,
    probe_ops=("param",),
)
