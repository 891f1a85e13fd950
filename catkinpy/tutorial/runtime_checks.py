"""The checks that need the learner's node running (schema.py: runtime
kinds), each turning what the probe saw into a label and, on failure, a hint
that says what to change in the node."""

from __future__ import annotations

import difflib
import re
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.schema import Check
from catkinpy.tutorial.session import Session, Started

NODE_TIMEOUT = 12.0
TOPIC_TIMEOUT = 5.0
PRINT_TIMEOUT = 8.0
SILENT_SECONDS = 3.0
IMAGES_TIMEOUT = 15.0


# Every node has these; they are never the name a learner meant to type.
STANDARD_SUFFIXES = (
    "/describe_parameters", "/get_parameter_types", "/get_parameters", "/list_parameters",
    "/set_parameters", "/set_parameters_atomically", "/get_type_description",
)  # fmt: skip
STANDARD_TOPICS = ("/rosout", "/parameter_events")


def close_name(name: str, candidates: list[str]) -> str | None:
    """A name among `candidates` that looks like a typo of `name`."""
    own = [
        c for c in candidates
        if c != name and c not in STANDARD_TOPICS and not c.endswith(STANDARD_SUFFIXES)
    ]  # fmt: skip
    close = difflib.get_close_matches(name, own, n=1, cutoff=0.8)
    return close[0] if close else None


@dataclass
class RunContext:
    session: Session
    node: Started
    node_name: str  # the graph name, e.g. /example_node
    in_graph: bool
    nodes_seen: list[str]


def readable(pattern: str) -> str:
    """A check's regular expression as a learner reads it: `Brightness: N`."""
    text = re.sub(r"\((?:\\d|\[[^\]]*\])[^)]*\)|\[1-9\]\\d\*|\\d\+", "N", pattern)
    return text.replace("\\", "")


def expected_value(check: Check, ctx: RunContext) -> int | None:
    equals = check.args.get("equals")
    if equals == "camera_brightness":
        return ctx.session.brightness
    return equals if isinstance(equals, int) else None


def node_trouble(ctx: RunContext) -> str | None:
    """Why the node is not there, when it exited (its last output lines)."""
    status = ctx.node.exited()
    if status is None:
        return None
    tail = ctx.node.last_lines()
    return f"your node stopped (exit status {status})" + (f": {tail}" if tail else "")


def check_node_in_graph(check: Check, ctx: RunContext) -> CheckResult:
    label = f"catkinpy run {' '.join(check.run)} shows {ctx.node_name} in the graph"
    if ctx.in_graph:
        return CheckResult(True, label)
    others = [n for n in ctx.nodes_seen if not n.startswith("/camera") and n != "/image_saver"]
    trouble = node_trouble(ctx)
    if trouble:
        hint = f"{trouble}; fix that, then check again"
    elif others:
        hint = (
            f"a node named {', '.join(others)} appeared instead: name it in the constructor, "
            f'super().__init__("{ctx.node_name.lstrip("/")}")'
        )
    else:
        hint = (
            f"no node {ctx.node_name} within {NODE_TIMEOUT:.0f} s: does your file create the "
            "node and call rclpy.spin(node) in main()?"
        )
    return CheckResult(False, label, check.hint or hint)


def _wait(condition: Callable[[], Any], timeout: float) -> Any:
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(0.2)


def check_subscribes(check: Check, ctx: RunContext) -> CheckResult:
    topic, kind = check.args["name"], check.args["type"]
    label = f"{ctx.node_name} subscribes to {topic} ({kind})"

    def subscriptions() -> dict[str, list[str]]:
        answer = ctx.session.ask("node_endpoints", name=ctx.node_name)
        subs = answer.get("subscriptions", {}) if answer.get("ok") else {}
        return subs if kind in subs.get(topic, []) else {}

    if _wait(subscriptions, 3.0):
        return CheckResult(True, label)
    answer = ctx.session.ask("node_endpoints", name=ctx.node_name)
    subs: dict[str, list[str]] = answer.get("subscriptions", {})
    if topic in subs:
        hint = (
            f"{topic} is subscribed as {', '.join(subs[topic])}: use the message type "
            f"{kind.replace('/msg/', '/')} (from {kind.split('/')[0]}.msg import ...)"
        )
    else:
        close = close_name(topic, list(subs))
        found = f" (it subscribes to {close}: a typo?)" if close else ""
        hint = (
            f"your node has no subscription to {topic}{found}: create it with "
            f'self.create_subscription(Image, "{topic}", self.image_callback, 10)'
        )
    return CheckResult(False, label, check.hint or hint)


def check_prints(check: Check, ctx: RunContext) -> CheckResult:
    pattern = check.args["pattern"]
    expected = expected_value(check, ctx)
    args = " ".join(check.node_args)
    run = f" (run with {args})" if args else ""
    label = f'the node prints "{readable(pattern)}"{run}'
    match = ctx.session.wait_output(ctx.node, pattern, PRINT_TIMEOUT)
    if match is None:
        trouble = node_trouble(ctx)
        hint = trouble or (
            f"no line matching {pattern!r} within {PRINT_TIMEOUT:.0f} s while the camera "
            "published: print it in the image callback, "
            'print(f"Brightness: {brightness}", flush=True)'
        )
        return CheckResult(False, label, check.hint or hint)
    if expected is not None and match.groups() and match.group(1) != str(expected):
        hint = (
            f"printed {match.group(0)!r}, but every byte of the camera's images is {expected}: "
            "compute the mean of all bytes of image.data"
        )
        return CheckResult(False, label, hint)
    return CheckResult(True, label + (f" = {expected}" if expected is not None else ""))


def check_silent(check: Check, ctx: RunContext) -> CheckResult:
    pattern = check.args["pattern"]
    seconds = float(check.args.get("seconds", SILENT_SECONDS))
    label = f'without parameters the node prints no "{readable(pattern)}" lines'
    time.sleep(seconds)  # silence can only be observed over a while
    match = re.search(pattern, ctx.node.output(), re.MULTILINE)
    if match is None:
        trouble = node_trouble(ctx)
        if trouble:
            return CheckResult(False, label, trouble)
        return CheckResult(True, label)
    hint = (
        f"it printed {match.group(0)!r} although print_brightness was not set: print only "
        'when self.get_parameter("print_brightness").value is true (default False)'
    )
    return CheckResult(False, label, check.hint or hint)


def check_parameter(check: Check, ctx: RunContext) -> CheckResult:
    name = check.args["name"]
    label = f"{ctx.node_name} declares the parameter {name}"
    answer = ctx.session.ask("param", node=ctx.node_name, name=name, timeout=TOPIC_TIMEOUT)
    if not answer.get("ok"):
        default = check.args.get("default", False)
        hint = (
            f'declare it in the constructor: self.declare_parameter("{name}", {default!r}); '
            f"the node has {', '.join(answer.get('names', [])) or 'no parameters'}"
        )
        return CheckResult(False, label, check.hint or hint)
    if "default" in check.args and answer.get("value") != check.args["default"]:
        hint = f"its default is {answer.get('value')!r}; use {check.args['default']!r}"
        return CheckResult(False, label, check.hint or hint)
    return CheckResult(True, label)


def check_param_changes_output(check: Check, ctx: RunContext) -> CheckResult:
    name = check.args["name"]
    value = check.args.get("value", True)
    pattern = check.args.get("pattern", r"Brightness: (\d+)")
    shown = str(value).lower() if isinstance(value, bool) else str(value)
    command = f"catkinpy param set {ctx.node_name}/{name} {shown}"
    label = f'after {command} the node prints "{readable(pattern)}"'
    before = len(ctx.node.output())
    answer = ctx.session.ask("set_param", node=ctx.node_name, name=name, value=value)
    if not answer.get("ok"):
        hint = f"setting it failed ({answer.get('error')}): declare {name} as in the step's text"
        return CheckResult(False, label, check.hint or trouble_first(ctx, hint))
    regex = re.compile(pattern, re.MULTILINE)
    if _wait(lambda: regex.search(ctx.node.output()[before:]), PRINT_TIMEOUT):
        return CheckResult(True, label)
    hint = (
        f"nothing printed within {PRINT_TIMEOUT:.0f} s: read the parameter in the image "
        f'callback (self.get_parameter("{name}").value), not once in the constructor, so '
        "a change while the node runs takes effect"
    )
    return CheckResult(False, label, check.hint or trouble_first(ctx, hint))


def check_topic(check: Check, ctx: RunContext) -> CheckResult:
    name, kind = check.args["name"], check.args["type"]
    timeout = float(check.args.get("timeout", TOPIC_TIMEOUT))
    expected = expected_value(check, ctx)
    label = f"{name} publishes {kind}"
    if expected is not None:
        label += f" with data = {expected}"
    answer = ctx.session.ask("topic", name=name, type=kind, timeout=timeout)
    if answer.get("ok"):
        value = answer.get("message", {}).get("data")
        if expected is not None and value != expected:
            hint = (
                f"data was {value}, but every byte of the camera's images is {expected}: "
                "publish the brightness computed in the image callback"
            )
            return CheckResult(False, label, check.hint or hint)
        return CheckResult(True, label)
    topics: dict[str, list[str]] = answer.get("topics", {})
    short = kind.replace("/msg/", "/")
    if name in topics and kind not in topics[name]:
        hint = (
            f"{name} carries {', '.join(topics[name])}, not {kind}: create the publisher "
            f"with {short.split('/')[-1]} (from {kind.split('/')[0]}.msg import "
            f"{short.split('/')[-1]})"
        )
    else:
        close = close_name(name, list(topics))
        private = "~/" + name.rsplit("/", 1)[-1]
        create = f'create_publisher({short.split("/")[-1]}, "{private}", 1)'
        if close:
            hint = (
                f"no message on {name} within {timeout:.0f} s, but there is {close}: "
                f"a typo in the topic name? The publisher should be {create}"
            )
        else:
            hint = (
                f"no message on {name} within {timeout:.0f} s: did you create the publisher "
                f"with {create} and call publish() in the image callback?"
            )
    return CheckResult(False, label, check.hint or trouble_first(ctx, hint))


def trouble_first(ctx: RunContext, hint: str) -> str:
    return node_trouble(ctx) or hint


def check_images_saved(check: Check, ctx: RunContext) -> CheckResult:
    minimum = int(check.args["min"])
    timeout = float(check.args.get("timeout", IMAGES_TIMEOUT))
    label = f"image_saver saved at least {minimum} image(s) at the node's request"
    if _wait(lambda: len(ctx.session.image_files()) >= minimum, timeout):
        return CheckResult(True, label)
    answer = ctx.session.ask("node_endpoints", name=ctx.node_name)
    clients: dict[str, list[str]] = answer.get("clients", {})
    if "/image_saver/save" not in clients:
        hint = (
            "your node has no client of /image_saver/save: create it with "
            'self.create_client(Empty, "/image_saver/save") (from std_srvs.srv import Empty)'
        )
    else:
        hint = (
            f"no image saved within {timeout:.0f} s: count the frames in the image callback and "
            "call self.save_client.call_async(Empty.Request()) once more than 100 have passed"
        )
    return CheckResult(False, label, check.hint or trouble_first(ctx, hint))


def check_service(check: Check, ctx: RunContext) -> CheckResult:
    name, kind = check.args["name"], check.args["type"]
    message = check.args.get("message")
    label = f"{name} ({kind}) answers" + (f' "{readable(message)}"' if message else "")
    answer = ctx.session.ask("call", name=name, type=kind, timeout=TOPIC_TIMEOUT)
    if not answer.get("ok"):
        services: dict[str, list[str]] = answer.get("services", {})
        short = kind.replace("/srv/", "/").split("/")[-1]
        private = "~/" + name.rsplit("/", 1)[-1]
        if name in services:
            hint = (
                f"{name} is a {', '.join(services[name])}, not {kind}: create it with "
                f"{short} (from {kind.split('/')[0]}.srv import {short})"
            )
        else:
            close = close_name(name, list(services))
            found = f" (there is {close}: a typo?)" if close else ""
            hint = (
                f"no service {name}{found}: create it in the constructor with "
                f'self.create_service({short}, "{private}", self.saved_images_callback)'
            )
        return CheckResult(False, label, check.hint or trouble_first(ctx, hint))
    response = answer.get("response", {})
    if "success" in check.args and response.get("success") != check.args["success"]:
        return CheckResult(False, label, f"success was {response.get('success')}")
    text = str(response.get("message", ""))
    if message and not re.fullmatch(message, text):
        hint = (
            f"the answer's message was {text!r}: set response.message = "
            'f"Saved images: {self.saved_images}" and count every save request'
        )
        return CheckResult(False, label, check.hint or hint)
    return CheckResult(True, f"{label}: {text!r}" if text else label)


RUNTIME_CHECKS: dict[str, Callable[[Check, RunContext], CheckResult]] = {
    "node_in_graph": check_node_in_graph,
    "subscribes": check_subscribes,
    "prints": check_prints,
    "silent_by_default": check_silent,
    "parameter": check_parameter,
    "param_changes_output": check_param_changes_output,
    "topic": check_topic,
    "images_saved": check_images_saved,
    "service": check_service,
}
