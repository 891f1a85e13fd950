"""`silent_by_default: PATTERN`: run without parameters, the node prints no
line matching PATTERN for a while (counted from when it joined the graph)."""

from __future__ import annotations

import re
import time
from typing import TYPE_CHECKING

from catkinpy.tutorial.check_support import (
    SILENT_SECONDS,
    failed,
    failed_or_stopped,
    node_stopped,
    passed,
    readable,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check


def _label(check: Check) -> str:
    return f'without parameters the node prints no "{readable(check.args["pattern"])}" lines'


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    pattern = check.args["pattern"]
    seconds = float(check.args.get("seconds", SILENT_SECONDS))
    # Silence can only be observed over a while, with frames coming in.
    time.sleep(max(0.0, ctx.appeared + seconds - time.monotonic()))
    output = ctx.node.output()
    match = re.search(pattern, output, re.MULTILINE)
    if match is not None:
        start = output.rfind("\n", 0, match.start()) + 1
        end = output.find("\n", match.end())
        line = output[start : end if end >= 0 else len(output)].strip()
        hint = (
            "print only when the parameter print_brightness is true (its default is false), "
            'e.g. if self.get_parameter("print_brightness").value: print(...)'
        )
        return failed(check, ctx.node_name, f"it printed {line!r}", hint)
    if node_stopped(ctx) is not None:
        return failed_or_stopped(check, ctx, "", None)
    return passed(_label(check))


KIND = RuntimeKind(
    name="silent_by_default",
    doc="`silent_by_default: PATTERN` or `{pattern, seconds}`: run without parameters, "
    f"the node prints no line matching PATTERN for SECONDS ({SILENT_SECONDS:g}: 200 frames of the "
    "check's camera) "
    "after it joined the graph",
    required=("pattern",),
    optional=("seconds",),
    shorthand="pattern",
    expects=lambda check, node: _label(check).replace(" prints no ", " should print no ", 1),
    reads=lambda check: package_files(check.run[0]),
    evaluate=evaluate,
    probe_ops=(),
    output_only=True,
)
