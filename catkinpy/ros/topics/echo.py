"""`topic echo`: messages of a topic as rostopic prints them (YAML documents
each followed by a `---` line), or one field of them (`/topic/field`, see
messages/fields.py); with -p as CSV rows (messages/plot.py), --filter
(message_filter.py), -c, --offset, --nostr, -w as rostopic's echo."""

from __future__ import annotations

import collections
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.graph.dump import GraphDump
from catkinpy.ros.graph.live import Graph, resolve_name
from catkinpy.ros.messages.catalog import message_class, ros1_type_name
from catkinpy.ros.messages.fields import (
    longest_topic_prefix,
    resolve_field_path,
    select,
    selection_text,
    topic_prefixes,
)
from catkinpy.ros.messages.text import TextStyle, message_text
from catkinpy.ros.topics.message_filter import MessageFilter
from catkinpy.ros.topics.subscribe import (
    nothing_published,
    published_in,
    subscription_qos,
    wait_for_publisher,
    wait_or_warn,
)

CLEAR_SCREEN = "\033[2J\033[;H"  # rostopic's -c prefix


@dataclass(frozen=True)
class EchoOptions:
    """rostopic echo's options that change what is printed."""

    noarr: bool = False
    nostr: bool = False
    plot: bool = False  # -p
    clear: bool = False  # -c
    offset: bool = False  # --offset
    width: int | None = None  # -w
    filter_expr: str | None = None  # --filter


def echo(
    graph: Graph,
    name: str,
    *,
    count: int | None = None,
    timeout: float | None = 10.0,
    noarr: bool = False,
    options: EchoOptions | None = None,
    on_waiting: Callable[[str], None] = lambda text: None,
) -> Iterator[str]:
    """Yield each message of topic `name` as text, at most `count` of them:
    a YAML document and its `---` line, or with -p a CSV row (the first one
    after the header line), without the last newline. Waits up to `timeout`
    seconds for a publisher and for the first message (None: forever);
    RosError when nothing came. When `name` is no topic but names a field
    below one (`/camera/rgb/image_raw/height`), yields that field of each
    message; a field the type lacks is a RosError before subscribing. As in
    rostopic, --filter sees the whole message (`m`), and messages it drops
    do not count for -n."""
    options = options or EchoOptions(noarr=noarr)
    keep = MessageFilter(options.filter_expr, resolve_name(name)) if options.filter_expr else None
    topic, field_path = split_topic(graph, name, timeout, on_waiting)
    topic, ros2_type = wait_for_publisher(graph, topic, timeout, on_waiting)
    msg_class = message_class(ros2_type)
    selection = resolve_field_path(msg_class, field_path) if field_path else None
    received: collections.deque[Any] = collections.deque()
    graph.node.create_subscription(
        msg_class, topic, lambda msg: received.append(msg), subscription_qos(graph, topic)
    )
    first_deadline = None if timeout is None else time.monotonic() + timeout
    shown = 0
    while count is None or shown < count:
        if not received:
            if shown == 0 and first_deadline is not None and time.monotonic() > first_deadline:
                raise RosError(
                    f"no messages received on [{topic}] ({ros1_type_name(ros2_type)}) "
                    f"within {timeout:.1f} s",
                    hint="check that its publisher is running: catkinpy topic info " + topic,
                )
            graph.spin(0.02)
            continue
        msg = received.popleft()
        if keep is not None and not keep.passes(msg):
            continue
        yield _shown(msg, selection, options, first=shown == 0)
        shown += 1


def _shown(msg: Any, selection: Any, options: EchoOptions, *, first: bool) -> str:
    # rostopic takes its --offset "now" as it prints each message.
    now_ns = time.time_ns()
    style = TextStyle(noarr=options.noarr, nostr=options.nostr, width=options.width,
                      offset_ns=now_ns if options.offset else None)  # fmt: skip
    value = msg if selection is None else select(msg, selection)
    if options.plot:
        from catkinpy.ros.messages import plot

        if selection is None:
            pairs = list(plot.columns(msg, None, "field", style))
        else:
            pairs = plot.selection_columns(value, selection.slot, selection.depth, style)
        row = plot.row_line(plot.row_time(value, now_ns, style), pairs)
        return plot.header_line(pairs) + "\n" + row if first else row
    text = message_text(msg, style=style) if selection is None else selection_text(
        value, selection, style=style)
    return (CLEAR_SCREEN if options.clear else "") + text + "\n---"


def split_topic(
    graph: Graph, name: str, timeout: float | None, on_waiting: Callable[[str], None]
) -> tuple[str, str]:
    """(topic, field path) of what `topic echo` was given: the name itself
    with no field path when it is a topic, else (as rostopic) the longest
    prefix that is a topic and the rest. A name that is neither gets the
    plain topic's waiting and errors (the same texts as wait_for_publisher:
    its own first wait would come on top of ours and delay the warning)."""
    full = resolve_name(name)
    if not topic_prefixes(full):
        return full, ""

    def published() -> bool:
        try:
            return bool(graph.node.get_publishers_info_by_topic(full))
        except ValueError:  # `data[0]` is no valid topic name: it can only be a field path
            return False

    def seen() -> bool:
        return published() or longest_topic_prefix(full, graph.snapshot().topics) is not None

    def shown(dump: GraphDump) -> bool:
        published = published_in(full)(dump)
        return published or longest_topic_prefix(full, dump.snapshot.topics) is not None

    if not wait_or_warn(graph, full, seen, timeout, on_waiting, shown):
        raise nothing_published(graph, full, timeout)
    if published():
        return full, ""
    # A prefix showed up first; a longer one (or the name itself) may come
    # with the rest of discovery, so decide on the settled graph.
    topics = graph.settle().topics
    prefix = longest_topic_prefix(full, topics) if full not in topics else None
    if prefix is None:
        if full in topics:
            return full, ""
        prefix = longest_topic_prefix(full, graph.snapshot().topics) or full
    return prefix, full[len(prefix) :]


