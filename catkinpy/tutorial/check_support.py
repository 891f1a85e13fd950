"""Helpers the check kinds (kinds/) share: the sentences of a result (what
was expected, what was seen), how an error, a pattern or a name reads in a
hint, waiting with a deadline, and why a node stopped."""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.errors import CatkinpyError
from catkinpy.suggest import STRICT_CUTOFF, close_matches
from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.diagnosis import Diagnosis
    from catkinpy.tutorial.kind import RunContext
    from catkinpy.tutorial.schema import Check

NODE_TIMEOUT = 12.0
TOPIC_TIMEOUT = 5.0
PRINT_TIMEOUT = 5.0
# The check's camera: small frames at a high rate, so that what the tutorial
# counts in frames (a save every 100) comes quickly: 200 Hz, step 7's two
# saves a second after the node's start, step 5's silence watched over 200
# frames in one. A check's CPU is that of its processes' start-up: measured
# with `time`, a check of step 7 took 2.0-2.5 s of CPU at 200 Hz and
# 2.3-2.7 s at 100 Hz (docs/notes/tutorial-check-speed.md).
CAMERA_RATE = 200.0
SILENT_SECONDS = 200 / CAMERA_RATE  # of camera frames the node handles: 200 of them
# How far two saves may come short of the node's period, in frames: 0.1 s of
# them (what a save's service call may lag under load).
PERIOD_SLACK = round(0.1 * CAMERA_RATE)
IMAGES_TIMEOUT = 20.0  # a slow node (see images_saved.py) takes 5 s a save under load
DISCOVERY_LAG = 1.0  # s: a node's endpoints may show up this long after the node

# Every node has these; they are never the name a learner meant to type.
STANDARD_SUFFIXES = (
    "/describe_parameters", "/get_parameter_types", "/get_parameters", "/list_parameters",
    "/set_parameters", "/set_parameters_atomically", "/get_type_description",
)  # fmt: skip
STANDARD_TOPICS = ("/rosout", "/parameter_events")


def error_text(error: CatkinpyError) -> str:
    parts = [error.message, *error.details]
    if error.hint:
        parts.append(error.hint)
    return "; ".join(parts)


def close_name(name: str, candidates: list[str]) -> str | None:
    """A name among `candidates` that looks like a typo of `name`."""
    own = [
        c for c in candidates
        if c != name and c not in STANDARD_TOPICS and not c.endswith(STANDARD_SUFFIXES)
    ]  # fmt: skip
    close = close_matches(name, own, n=1, cutoff=STRICT_CUTOFF)
    return close[0] if close else None


def readable(pattern: str) -> str:
    """A check's regular expression as a learner reads it: `Brightness: N`."""
    text = re.sub(r"\((?:\\d|\[[^\]]*\])[^)]*\)|\[1-9\]\\d\*|\\d\+", "N", pattern)
    return text.replace("\\", "")


def byte_values(ctx: RunContext) -> set[int]:
    """The values single bytes of the camera's frames have (pattern noise)."""
    from catkinpy.bundled.camera_frames import noise_contrast

    brightness = ctx.session.brightness
    contrast = noise_contrast(brightness)
    return {brightness - contrast, brightness + contrast} - ({brightness} if contrast else set())


def expected_value(check: Check, ctx: RunContext) -> int | None:
    equals = check.args.get("equals")
    if equals == "camera_brightness":
        return ctx.session.brightness
    return equals if isinstance(equals, int) else None


def passed(label: str, tip: str | None = None) -> CheckResult:
    return CheckResult(True, label, tip=tip)


def failed(
    check: Check, node: str, seen: str, hint: str | None, expects: str | None = None
) -> CheckResult:
    """The ✗ sentence "<what was expected>, but <what was seen>" (the step's
    own hint, when it has one, replaces `hint`). `expects` replaces the
    kind's sentence when the check knows more (the value it expected)."""
    expects = expects or check.spec.expects(check, node)
    return CheckResult(False, f"{expects}, but {seen}", check.hint or hint)


def not_checked(check: Check, node: str, why: str, hint: str | None = None) -> CheckResult:
    return CheckResult(False, f"{check.spec.expects(check, node)}: not checked, {why}", hint)


DYING_WAIT = 3.0  # s: a node that printed a traceback is ending (rclpy shuts down first)


def node_stopped(ctx: RunContext) -> Diagnosis | None:
    """Why the learner's node ended, when it did (or is ending: it printed
    a traceback)."""
    from catkinpy.tutorial.diagnosis import TRACEBACK, stopped

    if ctx.node.exited() is None and TRACEBACK in ctx.node.output():
        wait_until(lambda: ctx.node.exited() is not None, DYING_WAIT)
    status = ctx.node.exited()
    if status is None:
        return None
    return stopped(status, ctx.node.output(), ctx.source)


def failed_or_stopped(
    check: Check,
    ctx: RunContext,
    seen: str,
    hint: str | None,
    linger: float = 0.0,
    expects: str | None = None,
) -> CheckResult:
    """`failed(...)`, unless the node has ended (within `linger` seconds:
    a node that crashes on what it just did takes a moment): then why."""
    if linger:
        wait_until(lambda: ctx.node.exited() is not None, linger)
    stop = node_stopped(ctx)
    if stop is not None:
        return stopped_result(check, ctx, stop, expects)
    return failed(check, ctx.node_name, seen, hint, expects)


def stopped_result(
    check: Check, ctx: RunContext, stop: Diagnosis, expects: str | None = None
) -> CheckResult:
    """The ✗ of a check whose node stopped: why (which matters more than
    the step's own hint), said once even when another run stops the same way."""
    expects = expects or check.spec.expects(check, ctx.node_name)
    if ctx.findings.get("stopped") == stop.seen:
        return CheckResult(False, f"{expects}, but your node stopped again, as above")
    ctx.findings["stopped"] = stop.seen
    return CheckResult(False, f"{expects}, but {stop.seen}", stop.fix)


# A finding (RunContext.findings) whose key is this and a topic: the node
# gets no message from that topic (it subscribes to another one, or type).
NO_MESSAGES_FROM = "no messages from "
PING_TIMEOUT = 1.0  # s: a node's own parameter services answer in ms


def stuck_hint(ctx: RunContext) -> str | None:
    """When the node runs but answers no request, not even its parameter
    services (all served by its one thread): why, naming its blocking
    client.call() lines if it has some. None when it answers (or ended)."""
    from catkinpy.tutorial.diagnosis import blocking_calls

    if "stuck" in ctx.findings:
        return ctx.findings["stuck"]
    if ctx.node.exited() is not None:
        return None
    answer = ctx.ask("ping", node=ctx.graph_name or ctx.node_name, timeout=PING_TIMEOUT)
    if answer.get("ok"):
        return None
    lines = blocking_calls(ctx.source)
    if lines:
        where = ", ".join(f"{ctx.source}:{line}" for line in lines)
        hint = (
            f"{where} calls a client's blocking call(), which waits for the reply on the "
            "thread that should receive it: a deadlock (rclpy's executor runs every callback "
            "on that one thread). Use call_async(request), which returns at once"
        )
    else:
        hint = (
            "something in a callback waits forever (a blocking client.call(), a sleep loop, "
            "spin inside a callback): callbacks must return quickly; use "
            "client.call_async(request) for services"
        )
    ctx.findings["stuck"] = hint
    return hint


def stuck_result(
    check: Check, ctx: RunContext, expects: str | None = None
) -> CheckResult | None:
    """The ✗ of a check that saw nothing from a node that answers no request
    (stuck in a callback: it publishes nothing more either), with why; None
    when the node answers. A node stuck from its first save on may be stuck
    before the brightness check sees a message ("publish one for every
    image" sent the learner the wrong way)."""
    if node_stopped(ctx) is not None:
        return None  # it ended, or is ending (a traceback): failed_or_stopped says why
    stuck = stuck_hint(ctx)
    if stuck is None:
        return None
    expects = expects or check.spec.expects(check, ctx.node_name)
    return CheckResult(False, f"{expects}, but your node answers no request (it is stuck)", stuck)


# The tutorial's node saves every 100 frames (frames_passed > 100): one that
# blocks on its first save prints a line for each of its first 101 frames and
# no more. A node printing for every frame goes past this many lines.
LIVE_LINES = 101 + PERIOD_SLACK
STALL_GAP = 0.5  # s without a new line (100 frames of the check's camera): ask whether it answers


def stopped_printing(
    check: Check, ctx: RunContext, pattern: str, expects: str
) -> CheckResult | None:
    """The ✗ of a node whose lines matching `pattern` stop before LIVE_LINES
    because it is stuck or ended (a node whose wrong part comes with its first
    save, e.g. a blocking call, prints right until then); None when they go
    on, or when it prints less often and answers (PRINT_TIMEOUT at most).
    Nothing to wait for when the run has printed that many already, or when
    the node creates no service client (its saves are what may block)."""
    from catkinpy.tutorial.diagnosis import may_call_services

    if not may_call_services(ctx.source):
        return None
    regex = re.compile(pattern, re.MULTILINE)
    deadline = time.monotonic() + PRINT_TIMEOUT
    lines, since = -1, 0.0
    while (count := len(regex.findall(ctx.node.output()))) < LIVE_LINES:
        now = time.monotonic()
        if count != lines:
            lines, since = count, now
        elif now - since >= STALL_GAP:
            if node_stopped(ctx) is not None:
                return failed_or_stopped(check, ctx, "", None, expects=expects)
            if (stuck := stuck_result(check, ctx, expects)) is not None:
                return stuck
            since = time.monotonic()  # it answers: it prints less often than the camera sends
        if now >= deadline:
            return None
        time.sleep(0.02)
    return None


def own_names(names: list[str]) -> list[str]:
    """`names` without the topics and services every node has."""
    return sorted(
        n for n in names if n not in STANDARD_TOPICS and not n.endswith(STANDARD_SUFFIXES)
    )


def explain_name(
    expected: str, names: list[str], node: str, verb: str
) -> tuple[str, str] | None:
    """When `expected` is not among the node's own `names`: what it has
    instead and why that differs, as (seen, why). Covers the private name
    mistake both ways (`brightness` for `~/brightness`, `~/x` for `/x`) and
    typos; None when nothing looks meant."""
    own = [n for n in own_names(names) if n != expected]
    prefix = node.rstrip("/") + "/"
    if expected.startswith(prefix):
        rest = expected[len(prefix) :]
        for name in own:
            if name == "/" + rest or name.endswith("/" + rest):
                return (
                    f"your node {verb} {name}",
                    f"the private name ~/{rest} makes it {expected} (a name without ~/ is "
                    "not under the node's name)",
                )
    for name in own:
        if name.endswith(expected) and name.startswith(prefix):
            return (
                f"your node {verb} {name}",
                f"a name starting with ~/ is private, under {node}: use the global name "
                f'"{expected}"',
            )
    close = close_name(expected, own)
    if close:
        return f"your node {verb} {close}", f"a typo? The name is {expected}"
    return None


def wait_until(condition: Callable[[], Any], timeout: float, poll: float = 0.1) -> Any:
    """`condition()` once truthy, or its last value after `timeout` seconds."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(poll)


def short_type(ros2_type: str) -> str:
    """`UInt8` for `std_msgs/msg/UInt8`."""
    return ros2_type.rsplit("/", 1)[-1]


def import_line(ros2_type: str) -> str:
    """`from std_msgs.msg import UInt8` for `std_msgs/msg/UInt8`."""
    package, kind, name = (ros2_type.split("/") + ["", ""])[:3]
    if not name:  # a ROS 1 form, package/Name
        kind, name = "msg", kind
    return f"from {package}.{kind} import {name}"


def endpoints(ctx: RunContext, key: str, wanted: Callable[[dict[str, list[str]]], bool]) -> dict[
    str, list[str]
]:
    """The node's `key` endpoints (publishers, subscriptions, services,
    clients: name -> types) once `wanted(...)` holds, or as they are
    DISCOVERY_LAG seconds after the node appeared (counted from then, not
    from this call: a check that comes later need not wait again for
    endpoints that had all that time to show up)."""
    found: dict[str, list[str]] = {}

    def look() -> bool:
        answer = ctx.ask("node_endpoints", name=ctx.node_name)
        found.clear()
        found.update(answer.get(key, {}) if answer.get("ok") else {})
        return wanted(found)

    wait_until(look, ctx.appeared + DISCOVERY_LAG - time.monotonic())  # at least one look
    return found


# The values `equals:` may name instead of a number, known only while checking.
EQUALS_VALUES = ("camera_brightness",)


def validate_equals(args: Mapping[str, Any], where: str) -> None:
    if "equals" in args and args["equals"] not in EQUALS_VALUES and not isinstance(
        args["equals"], int
    ):
        raise ValueError(f"{where}: equals must be an integer or one of {EQUALS_VALUES}")


def yaml_text(value: object) -> str:
    """A parameter value as a learner types it: true, 1.5, hello."""
    if isinstance(value, bool):
        return str(value).lower()
    return str(value)


def plural(count: int, noun: str) -> str:
    return f"{count} {noun}" + ("" if count == 1 else "s")
