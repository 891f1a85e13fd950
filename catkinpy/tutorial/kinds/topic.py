"""`topic: {name, type, equals, timeout}`: a message of that type arrives on
the topic (its data equal to EQUALS when given). The node's own publishers
are looked at first: a topic it does not publish fails at once, saying
what it publishes instead."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.tutorial.check_support import (
    TOPIC_TIMEOUT,
    byte_values,
    endpoints,
    expected_value,
    explain_name,
    failed_or_stopped,
    import_line,
    own_names,
    passed,
    short_type,
    stuck_result,
    validate_equals,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check

# A node that crashes on its first publish (a float in an integer field)
# may still get one garbled message out: this long to see it end.
CRASH_LINGER = 1.0


def _expects(check: Check, node: str, expected: int | str | None = None) -> str:
    label = f"{check.args['name']} should publish {check.args['type']}"
    equals = check.args.get("equals")
    if expected is None and equals == "camera_brightness":
        return label + " with data = the camera's brightness"
    if expected is None:
        expected = equals
    if expected is not None:
        label += f" with data = {expected}"
        if equals == "camera_brightness":
            label += " (the camera's brightness)"
    return label


def publisher_problem(check: Check, ctx: RunContext, expects: str) -> CheckResult | None:
    """The ✗ when the node has no publisher of TYPE on NAME (saying what it
    publishes instead), None when it has one. The message kind shares it."""
    name, kind = check.args["name"], check.args["type"]
    create = f'self.create_publisher({short_type(kind)}, "~/{name.rsplit("/", 1)[-1]}", 1)'
    pubs = endpoints(ctx, "publishers", lambda found: name in found)
    if name not in pubs:
        named = explain_name(name, list(pubs), ctx.node_name, "publishes")
        if named is not None:
            seen, why = named
            return failed_or_stopped(check, ctx, seen, f"{why}: {create}", expects=expects)
        seen = "your node publishes " + (", ".join(own_names(list(pubs))) or "no topic")
        hint = f"create the publisher, {create}, and publish in the image callback"
        return failed_or_stopped(check, ctx, seen, hint, expects=expects)
    if kind not in pubs[name]:
        seen = f"it carries {', '.join(pubs[name])}"
        hint = f"create the publisher with {short_type(kind)} ({import_line(kind)})"
        return failed_or_stopped(check, ctx, seen, hint, expects=expects)
    return None


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    name, kind = check.args["name"], check.args["type"]
    timeout = float(check.args.get("timeout", TOPIC_TIMEOUT))
    expected = expected_value(check, ctx)
    expects = _expects(check, ctx.node_name, expected)
    problem = publisher_problem(check, ctx, expects)
    if problem is not None:
        return problem
    answer = ctx.ask("topic", name=name, type=kind, timeout=timeout)
    if not answer.get("ok"):
        if (stuck := stuck_result(check, ctx, expects)) is not None:
            return stuck
        seen = f"no message arrived on it within {timeout:.0f} s"
        hint = "publish on every image: self.brightness_pub.publish(msg) in the image callback"
        return failed_or_stopped(check, ctx, seen, hint, expects=expects)
    value = answer.get("message", {}).get("data")
    if expected is not None and value != expected:
        seen = f"data was {value}"
        if value in byte_values(ctx):
            hint = (
                f"{value} is the value of single bytes of the image, not the average of all "
                "of them: sum(image.data) // len(image.data)"
            )
        else:
            hint = "publish the average of all bytes of the image received, in the image callback"
        return failed_or_stopped(check, ctx, seen, hint, linger=CRASH_LINGER, expects=expects)
    about = ", the camera's brightness" if check.args.get("equals") == "camera_brightness" else ""
    data = f" with data = {value}" if expected is not None else ""
    return passed(f"{name} publishes {kind}{data}{about}")


def validate(args: Mapping[str, Any], where: str) -> None:
    validate_equals(args, where)


KIND = RuntimeKind(
    name="topic",
    doc="`topic: {name, type, equals, timeout}`: the node publishes TYPE on topic NAME and "
    "a message arrives within TIMEOUT s (5); with EQUALS its data is that number",
    required=("name", "type"),
    optional=("equals", "timeout"),
    validate=validate,
    expects=_expects,
    reads=lambda check: package_files(check.run[0]),
    evaluate=evaluate,
    probe_ops=("node_endpoints", "topic"),
)
