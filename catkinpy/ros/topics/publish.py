"""`topic pub`: publish a message given as YAML, once or at a rate."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from catkinpy.ros.graph.live import Graph, resolve_name
from catkinpy.ros.messages.catalog import message_class
from catkinpy.ros.messages.convert import fill_message

ONCE_DELAY = 3.0


def build_message(type_name: str, values: Any) -> Any:
    """The message to publish: a RosError names a bad type or field before
    anything joins the graph."""
    return fill_message(message_class(type_name), values)


def check_topic_type(graph: Graph, topic: str, msg: Any) -> None:
    """RosError when the graph carries `topic` with other types only: DDS
    matches endpoints of one type, so the message would reach no subscriber,
    and nothing would say so (in ROS 1 the subscribers drop the connection,
    with an error in their own logs only)."""
    from catkinpy.errors import RosError
    from catkinpy.ros.messages.catalog import ros1_type_name
    from catkinpy.ros.messages.convert import message_type_name

    name = resolve_name(topic)
    carried = {ros1_type_name(t) for t in graph.settle().topics.get(name, [])}
    mine = message_type_name(type(msg))
    if not carried or mine in carried:
        return
    pubs, subs = graph.topic_endpoints(name)
    users = [f"published by {', '.join(pubs)}"] if pubs else []
    users += [f"subscribed by {', '.join(subs)}"] if subs else []
    listed = ", ".join(sorted(carried))
    raise RosError(
        f"topic [{name}] carries {listed}, not {mine} ({'; '.join(users) or 'in the graph'}): "
        "its subscribers would never get the message",
        hint=f"publish {'a ' + min(carried) if len(carried) == 1 else 'its type'} "
        f"(catkinpy msg show {min(carried)}), or another topic",
    )


def _publisher(graph: Graph, topic: str, msg: Any, latched: bool) -> Any:
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    make: Any = QoSProfile
    qos = make(
        depth=10,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )
    return graph.node.create_publisher(type(msg), resolve_name(topic), qos)


def publish_once(graph: Graph, topic: str, msg: Any, *, linger: float = ONCE_DELAY) -> int:
    """Publish `msg` once, like `rostopic pub -1`: wait (up to `linger`
    seconds) for the subscribers the graph knows about to match, publish,
    and wait for them to acknowledge it. Returns how many subscribers matched."""
    from rclpy.duration import Duration

    graph.settle()
    publisher = _publisher(graph, topic, msg, latched=True)
    _wait_for_subscribers(graph, publisher, topic, linger / 3)
    publisher.publish(msg)
    publisher.wait_for_all_acked(Duration(seconds=linger / 3))
    # Latched (transient local): a subscriber that matches in the meantime still gets it.
    graph.spin(0.05)
    return int(publisher.get_subscription_count())


def publish_at_rate(
    graph: Graph, topic: str, msg: Any, rate: float, *,
    rebuild: Callable[[], Any] | None = None, on_publish: Callable[[Any], None] | None = None,
) -> Iterator[int]:
    """Publish `msg` at `rate` Hz until Ctrl-C, yielding the count after each
    message. Deadlines advance by the period (not sleep-after-publish), so
    the rate does not drift with the time publishing takes. `rebuild`
    (rostopic pub -s) makes each message anew, its `now`/`auto` stamps the
    time it is sent; `on_publish` (-v) is told each message first."""
    publisher = _publisher(graph, topic, msg, latched=False)
    yield from _paced(graph, publisher, lambda _sent: rebuild() if rebuild else msg, rate,
                      on_publish=on_publish)  # fmt: skip


def publish_sequence(
    graph: Graph, topic: str, build: Sequence[Callable[[], Any]], rate: float, *,
    on_publish: Callable[[Any], None] | None = None,
) -> None:
    """rostopic pub -f with several messages: publish each in turn at `rate`
    Hz, once, each built as it is sent (its `now` the time it goes), after
    waiting (up to ONCE_DELAY / 3) for the subscribers the graph knows to
    match; then wait for them to acknowledge the last one."""
    from rclpy.duration import Duration

    graph.settle()
    publisher = _publisher(graph, topic, build[0](), latched=False)
    _wait_for_subscribers(graph, publisher, topic, ONCE_DELAY / 3)
    for sent in _paced(graph, publisher, lambda n: build[n](), rate, on_publish=on_publish):
        if sent == len(build):
            break
    publisher.wait_for_all_acked(Duration(seconds=ONCE_DELAY / 3))


def _wait_for_subscribers(graph: Graph, publisher: Any, topic: str, wait: float) -> None:
    name = resolve_name(topic)

    def expected() -> int:
        return sum(1 for i in graph.node.get_subscriptions_info_by_topic(name)
                   if i.node_name != graph.node.get_name())

    # A command that has just joined may not know every subscriber yet: it
    # waits for one at least. The daemon's complete graph knows them all;
    # with none there, waiting would only delay `pub -1` by `wait`.
    known = graph.in_daemon and graph.names_complete()
    graph.wait_until(
        lambda: publisher.get_subscription_count() >= (expected() if known else max(1, expected())),
        wait,
    )


def _paced(
    graph: Graph, publisher: Any, message: Callable[[int], Any], rate: float, *,
    on_publish: Callable[[Any], None] | None,
) -> Iterator[int]:
    period = 1.0 / rate
    next_time = time.monotonic()
    sent = 0
    while True:
        graph.checkpoint()
        msg = message(sent)
        if on_publish is not None:
            on_publish(msg)
        publisher.publish(msg)
        sent += 1
        yield sent
        next_time += period
        now = time.monotonic()
        if next_time < now - period:  # fell far behind (suspended): do not burst
            next_time = now
        while True:
            left = next_time - time.monotonic()
            if left <= 0:
                break
            if left > 0.003:
                graph.checkpoint()  # a slow rate still notices Ctrl-C and a client gone
                graph.executor.spin_once(timeout_sec=min(left - 0.002, 0.1))
            else:
                time.sleep(left)
