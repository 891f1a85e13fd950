"""`message: {name, type, fields, header_of, timeout}`: the node publishes a
message of TYPE (a custom one: tutorial_msgs/msg/Brightness) on NAME whose
FIELDS have the values given (a number, or what the check's camera sends:
camera_brightness, camera_width, camera_height), and with HEADER_OF (the
camera's topic) whose header is that of an image the camera sent. The
node's publishers are looked at first, as for `topic`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.tutorial.check_support import (
    TOPIC_TIMEOUT,
    byte_values,
    failed_or_stopped,
    passed,
    stuck_result,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.kinds.topic import CRASH_LINGER, publisher_problem
from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check

# The values `fields:` may name instead of a number, known only while checking.
CAMERA_VALUES = ("camera_brightness", "camera_width", "camera_height")
# What the image callback copies each of them from (the hint's words).
SOURCES = {
    "camera_brightness": "the average of all bytes of the image",
    "camera_width": "image.width",
    "camera_height": "image.height",
}


def _camera_value(name: str, ctx: RunContext) -> int:
    from catkinpy.tutorial.session import CAMERA_SIZE

    if name == "camera_brightness":
        return ctx.session.brightness
    return int(CAMERA_SIZE[0] if name == "camera_width" else CAMERA_SIZE[1])


def _wanted(check: Check) -> dict[str, Any]:
    fields = check.args.get("fields", {})
    assert isinstance(fields, dict)
    return fields


def _field_text(field: str, value: Any, known: int | None, seen: bool = False) -> str:
    """`value = 123 (the camera's brightness)`; `seen`: as a ✓ says it."""
    if value == "camera_brightness" and known is None:
        return f"{field} = the camera's brightness"
    if value == "camera_brightness":
        return f"{field} = {known}" + (", the camera's brightness" if seen
                                       else " (the camera's brightness)")  # fmt: skip
    if value in CAMERA_VALUES:
        return f"{field} = " + (str(known) if known is not None else f"the image's {field}")
    return f"{field} = {value}"


def _expects(check: Check, node: str, ctx: RunContext | None = None) -> str:
    parts = [
        _field_text(field, value, _camera_value(value, ctx) if ctx and value in CAMERA_VALUES
                    else None)
        for field, value in _wanted(check).items()
    ]  # fmt: skip
    if check.args.get("header_of"):
        parts.append("the image's header")
    label = f"{check.args['name']} should publish {check.args['type']}"
    if not parts:
        return label
    listed = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]
    return f"{label} with {listed}"


def _field_hint(field: str, value: Any, got: Any, ctx: RunContext, received: dict[str, Any]) -> str:
    if value == "camera_brightness" and got in byte_values(ctx):
        return (
            f"{got} is the value of single bytes of the image, not the average of all of "
            f"them: set {field} to the brightness the node computes"
        )
    if value in ("camera_width", "camera_height"):
        other = "camera_height" if value == "camera_width" else "camera_width"
        other_field = "height" if field == "width" else "width"
        if got == _camera_value(other, ctx) and other_field in received:
            return (
                f"{field} and {other_field} swapped? Set {field}={SOURCES[value]}, "
                f"{other_field}={SOURCES[other]}"
            )
    if value in SOURCES:
        return f"set {field} from {SOURCES[value]}, in the image callback"
    return f"set {field} to {value} in the message"


def _header_problem(answer: dict[str, Any]) -> tuple[str, str] | None:
    """(seen, hint) when the message's header is not that of a camera image."""
    if answer.get("image_header"):
        return None
    header = answer.get("message", {}).get("header")
    copy = "copy the image's header into the message: header=image.header"
    if not isinstance(header, dict):
        return "the message has no header", "add `Header header` to the .msg file, then " + copy
    stamp = header.get("stamp") or {}
    frame = header.get("frame_id", "")
    if not stamp.get("sec") and not stamp.get("nanosec") and not frame:
        return "its header is empty (time 0, no frame_id)", copy
    camera_frame = answer.get("camera_frame_id")
    if camera_frame is not None and frame != camera_frame:
        return f"its header's frame_id is {frame!r}, not the image's {camera_frame!r}", copy
    return (
        "its header's stamp is no image's (the time the image was taken)",
        copy + ", not a time of your own (self.get_clock().now())",
    )


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    name, kind = check.args["name"], check.args["type"]
    timeout = float(check.args.get("timeout", TOPIC_TIMEOUT))
    expects = _expects(check, ctx.node_name, ctx)
    problem = publisher_problem(check, ctx, expects)
    if problem is not None:
        return problem
    camera = check.args.get("header_of")
    request: dict[str, Any] = {"name": name, "type": kind, "timeout": timeout}
    if camera:
        request["header_of"] = camera
    answer = ctx.ask("topic", **request)
    if not answer.get("ok"):
        if (stuck := stuck_result(check, ctx, expects)) is not None:
            return stuck
        seen = f"no message arrived on it within {timeout:.0f} s"
        hint = "publish one for every image, in the image callback"
        return failed_or_stopped(check, ctx, seen, hint, expects=expects)
    received = answer.get("message", {})
    shown: list[str] = []
    for field, value in _wanted(check).items():
        want = _camera_value(value, ctx) if value in CAMERA_VALUES else value
        got = received.get(field)
        if field not in received:
            package, _, short = str(kind).partition("/msg/")
            hint = f"add {field} to {package}/msg/{short}.msg, then catkinpy make"
            return failed_or_stopped(check, ctx, f"{kind} has no field {field}", hint,
                                     expects=expects)  # fmt: skip
        if got != want:
            seen = f"{field} was {got}"
            hint = _field_hint(field, value, got, ctx, received)
            return failed_or_stopped(check, ctx, seen, hint, linger=CRASH_LINGER,
                                     expects=expects)  # fmt: skip
        shown.append(_field_text(field, value, want, seen=True))
    if camera:
        header = _header_problem(answer)
        if header is not None:
            return failed_or_stopped(check, ctx, header[0], header[1], expects=expects)
        shown.append("the image's header")
    listed = ", ".join(shown[:-1]) + " and " + shown[-1] if len(shown) > 1 else "".join(shown)
    return passed(f"{name} publishes {kind}" + (f" with {listed}" if listed else ""))


def validate(args: Mapping[str, Any], where: str) -> None:
    fields = args.get("fields", {})
    if not isinstance(fields, dict) or not all(isinstance(f, str) for f in fields):
        raise ValueError(f"{where}: fields must be a mapping of field names to values")
    for field, value in fields.items():
        if value not in CAMERA_VALUES and (not isinstance(value, int) or isinstance(value, bool)):
            raise ValueError(
                f"{where}: fields: {field} must be an integer or one of {CAMERA_VALUES}"
            )
    if "header_of" in args and not isinstance(args["header_of"], str):
        raise ValueError(f"{where}: header_of must be a topic name")


def _reads(check: Check) -> tuple[str, ...]:
    # The message's own package (its .msg files) is judged too.
    interface_package = str(check.args["type"]).split("/", 1)[0]
    return (*package_files(check.run[0]), f"{interface_package}/**")


KIND = RuntimeKind(
    name="message",
    doc="`message: {name, type, fields, header_of, timeout}`: the node publishes TYPE (a "
    "message of its own) on NAME, a message arrives within TIMEOUT s (5) and its FIELDS have "
    "those values (a number, camera_brightness, camera_width or camera_height); with "
    "HEADER_OF (a camera topic) its header is that of an image the camera sent",
    required=("name", "type"),
    optional=("fields", "header_of", "timeout"),
    validate=validate,
    expects=lambda check, node: _expects(check, node),
    reads=_reads,
    evaluate=evaluate,
    probe_ops=("node_endpoints", "topic"),
)
