"""ROS 2's rules for graph names, checked before a command joins the graph.

rcl refuses a bad name only once a node makes a publisher or a
subscription of it (`InvalidTopicNameException`, or a ValueError out of
rcl's expand_topic_name), after `topic pub` already said it publishes. The
same rules here, so a name is refused first, with the rule it broke:
rcl's validate_topic_name (characters, the first character of each part,
`~` and `{}` substitutions) and rmw's validate_full_topic_name (absolute,
no `//`, at most RMW_TOPIC_MAX_NAME_LENGTH characters). A command is no
node, so the forms that need one (`~/x`, `{node}`) are refused too.

Pure Python (no rclpy): `catkinpy topic echo '/a b'` fails before
importing it.
"""

from __future__ import annotations

import re
import string

from catkinpy.errors import RosError

# rmw's RMW_TOPIC_MAX_NAME_LENGTH: 255 less the room DDS takes for its prefixes.
MAX_NAME_LENGTH = 255 - 8
_ALLOWED = frozenset(string.ascii_letters + string.digits + "_/")
# rostopic's field selectors after a topic (`/topic/data[0:3]`): not part of the name.
_SELECTOR = re.compile(r"\[[^\[\]]*\]")
SHOWN_LENGTH = 60

LISTINGS = {
    "topic": "catkinpy topic list",
    "service": "catkinpy service list",
    "node": "catkinpy node list",
    "parameter": "catkinpy param list",
}


def shown(name: str) -> str:
    """`name` for a message: a very long one cut, with its length."""
    if len(name) <= SHOWN_LENGTH:
        return name
    return f"{name[:SHOWN_LENGTH]}... ({len(name)} characters)"


def _character(char: str) -> str:
    return "a space" if char == " " else repr(char)


def name_problem(name: str, kind: str = "topic", extra: str = "") -> str | None:
    """What is wrong with graph name `name` (as typed: relative names are
    taken from `/`, a trailing `/` is dropped), or None when ROS 2 accepts
    it. `extra`: characters allowed besides ROS 2's (`.` in parameter names)."""
    text = name.strip()
    if not text:
        return "it is empty"
    if text[0] == "~":
        return (
            "'~' makes a private name, which only a node can resolve (under its own "
            "name); a command is no node"
        )
    absolute = "/" + text.lstrip("/") if not text.startswith("/") else text
    if absolute != "/":
        absolute = absolute.rstrip("/") or "/"
    if absolute == "/":
        return f"'/' is the root namespace, not a {kind}"
    for index, char in enumerate(absolute):
        if char in _ALLOWED or char in extra:
            continue
        where = f"character {index + 1}"
        if char in "{}":
            return (
                f"{_character(char)} ({where}) belongs to a substitution such as {{node}}, "
                "which only a node can resolve"
            )
        return (
            f"{_character(char)} ({where}) is not allowed: ROS names hold only letters, "
            f"digits, '_' and '/'{' and ' + repr(extra) if extra else ''}"
        )
    if "//" in absolute:
        return f"it repeats '/' (character {absolute.index('//') + 2})"
    if kind == "parameter":
        return None  # ROS 2 parameter names may start with a digit, and have no length cap
    for part in absolute.split("/"):
        if part[:1].isdigit():
            return f"its part '{shown(part)}' starts with a digit, which no part of a name may"
    if len(absolute) > MAX_NAME_LENGTH:
        return f"it is {len(absolute)} characters long; ROS 2 allows at most {MAX_NAME_LENGTH}"
    return None


def check_name(name: str, kind: str = "topic", *, fields: bool = False, extra: str = "") -> None:
    """RosError when `name` is no valid name of a `kind` (topic, service,
    node, parameter). `fields`: `name` may go on with rostopic's field
    selectors (`/topic/data[0]`), whose brackets are not part of it."""
    problem = name_problem(_SELECTOR.sub("", name) if fields else name, kind, extra)
    if problem is None:
        return
    example = {
        "topic": "/camera/rgb/image_raw",
        "service": "/image_saver/save",
        "node": "/camera",
        "parameter": "/camera/width",
    }.get(kind, "/camera")
    hint = f"give the full name as `{LISTINGS.get(kind, 'catkinpy node list')}` prints it, e.g. "
    hint += example
    if fields:
        hint += " (a field of its messages follows it: /topic/field, /topic/data[0])"
    raise RosError(f"invalid {kind} name [{shown(name)}]: {problem}", hint=hint)
