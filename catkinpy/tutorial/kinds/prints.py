"""`prints: {pattern, equals}`: the node prints a line matching PATTERN, its
first group equal to EQUALS when given. With `equals: camera_brightness`
the camera's frames (pattern noise) average that brightness while no byte
has it, so a node printing one byte, or a constant, is told apart.

A node that creates a service client must also go on printing past its first
save (check_support.stopped_printing): a run whose lines stop there because a
blocking call() holds it fails, whichever step checks it (`tutorial next`
checks a step-8 node at steps 4-6)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.tutorial.check_support import (
    LIVE_LINES,
    NO_MESSAGES_FROM,
    PRINT_TIMEOUT,
    byte_values,
    expected_value,
    failed,
    failed_or_stopped,
    not_checked,
    passed,
    readable,
    stopped_printing,
    validate_equals,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.session import CAMERA_TOPIC

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check


def _subject(check: Check) -> str:
    args = " ".join(check.node_args)
    return f"run with {args}, the node" if args else "the node"


def _expects(check: Check, node: str, expected: int | str | None = None) -> str:
    pattern = readable(check.args["pattern"])
    if expected is not None:
        pattern = pattern.replace("N", str(expected), 1)
    about = " (the camera's brightness)" if check.args.get("equals") == "camera_brightness" else ""
    return f'{_subject(check)} should print "{pattern}"{about}'


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    pattern = check.args["pattern"]
    expected = expected_value(check, ctx)
    expects = _expects(check, ctx.node_name, expected)
    if NO_MESSAGES_FROM + CAMERA_TOPIC in ctx.findings:
        return not_checked(check, ctx.node_name, "your node gets no camera image (see above)")
    match = ctx.session.wait_output(ctx.node, pattern, PRINT_TIMEOUT)
    if match is None:
        seen = f'it printed no "{readable(pattern)}" line within {PRINT_TIMEOUT:.0f} s'
        hint = (
            "print it in the image callback, with flush=True so that it shows at once: "
            'print(f"Brightness: {brightness}", flush=True)'
        )
        return failed_or_stopped(check, ctx, seen, hint, expects=expects)
    if expected is not None and match.groups() and match.group(1) != str(expected):
        seen = f"it printed {match.group(0)!r}"
        if match.group(1) in {str(value) for value in byte_values(ctx)}:
            hint = (
                f"{match.group(1)} is the value of single bytes of the image, not the average "
                "of all of them: add up every byte of image.data and divide by their count, "
                "sum(image.data) // len(image.data)"
            )
        else:
            hint = (
                "compute the average of all bytes of the image you received, "
                "sum(image.data) // len(image.data), in the image callback"
            )
        return failed(check, ctx.node_name, seen, hint, expects)
    if (stopped := stopped_printing(check, ctx, pattern, expects)) is not None:
        return stopped
    about = ", the camera's brightness" if expected is not None else ""
    return passed(f'{_subject(check)} prints "{match.group(0).strip()}"{about}')


def validate(args: Mapping[str, Any], where: str) -> None:
    validate_equals(args, where)


KIND = RuntimeKind(
    name="prints",
    doc="`prints: {pattern, equals}`: the node prints a line matching the regular "
    "expression PATTERN; with EQUALS its first group is that number. A node that creates a "
    f"service client goes on printing past its first save ({LIVE_LINES} lines), or answers "
    "requests while it does not",
    required=("pattern",),
    optional=("equals",),
    validate=validate,
    expects=_expects,
    reads=lambda check: package_files(check.run[0]),
    evaluate=evaluate,
    probe_ops=("ping",),
    output_only=True,
)
