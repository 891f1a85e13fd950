"""What `topic pub` does with its options, as rostopic pub decides it:
values from the command line or from a YAML file (-f: one message a
document, `---` between them, 10 Hz unless -r or -1 says otherwise),
latched, once (-1) or at a rate (-r), `now`/`auto` stamps made anew for
each message (-s), each message printed (-v). The lines printed are
rostopic's."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from catkinpy.ros.graph.live import Graph
from catkinpy.ros.topics.publish import (
    ONCE_DELAY,
    build_message,
    check_topic_type,
    publish_at_rate,
    publish_once,
    publish_sequence,
)

FILE_RATE = 10.0  # rostopic pub's rate for -f (and stdin) when none is given


@dataclass(frozen=True)
class PubPlan:
    topic: str
    type_name: str
    values: list[Any]  # each message's values (one unless -f gave several)
    rate: float | None
    once: bool
    substitute: bool  # -s
    verbose: bool  # -v
    from_file: bool  # -f


def pub_plan(topic: str, type_name: str, values: list[Any], *, rate: float | None, once: bool,
             substitute: bool, verbose: bool, from_file: bool) -> PubPlan:  # fmt: skip
    """The plan, every message built once so that a bad field is said
    before anything joins the graph."""
    from catkinpy.errors import RosError

    if from_file and not values:
        raise RosError("the file holds no message",
                       hint="write one message a YAML document, e.g. 'data: 5'")  # fmt: skip
    for value in values:
        build_message(type_name, value)
    if from_file and rate is None and not once:
        rate = FILE_RATE
    return PubPlan(topic, type_name, values, rate, once, substitute, verbose, from_file)


def _latched_line(msg: Any, plan: PubPlan, once: bool) -> str:
    from catkinpy.ros.messages.convert import format_message

    line = f"publishing and latching [{format_message(msg)}]" if plan.verbose else (
        "publishing and latching message")
    return line + (f" for {ONCE_DELAY} seconds" if once else ". Press ctrl-C to terminate")


def run_pub(graph: Graph, plan: PubPlan, say: Callable[[str], None]) -> None:
    """Publish as `plan` says, telling `say` rostopic's lines."""
    from catkinpy.ros.messages.convert import format_message

    def make(values: Any) -> Callable[[], Any]:
        return lambda: build_message(plan.type_name, values)

    first = build_message(plan.type_name, plan.values[0])
    check_topic_type(graph, plan.topic, first)
    if plan.rate is not None and len(plan.values) > 1 and not plan.once:
        # rostopic publishes each message of the file once, at the rate,
        # with its latched line for each.
        publish_sequence(graph, plan.topic, [make(v) for v in plan.values], plan.rate,
                         on_publish=lambda msg: say(_latched_line(msg, plan, True)))  # fmt: skip
    elif plan.rate is not None and not plan.once:
        if plan.from_file:
            say("Got one message and a rate, publishing repeatedly")
        verbose = (lambda msg: say("publishing " + format_message(msg))) if plan.verbose else None
        rebuild = make(plan.values[0]) if plan.substitute else None
        for _ in publish_at_rate(graph, plan.topic, first, plan.rate, rebuild=rebuild,
                                 on_publish=verbose):  # fmt: skip
            pass
    elif plan.once:
        say(_latched_line(first, plan, True))
        publish_once(graph, plan.topic, first)
    else:
        say(_latched_line(first, plan, False))
        publish_once(graph, plan.topic, first)
        graph.wait_until(lambda: False, None)
