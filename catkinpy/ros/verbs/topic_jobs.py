"""`topic echo / hz / bw / pub` as jobs (see jobs.py)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.ros.verbs.output import Output

if TYPE_CHECKING:
    from catkinpy.ros.graph.live import Graph


def _passed(args: Mapping[str, Any], _output: Output) -> Mapping[str, Any]:
    return args


def run_echo(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    from catkinpy.ros.topics.echo import echo

    messages = echo(
        graph, str(args["topic"]), count=int(args.get("count") or 0) or None,
        timeout=args.get("timeout"), noarr=bool(args.get("noarr")),
        on_waiting=lambda text: output.err(text + "\n"),
    )  # fmt: skip
    for text in messages:
        output.out(text + "\n---\n")


def _rates(graph: Graph, args: Mapping[str, Any], output: Output, kind: str) -> None:
    from catkinpy.ros.topics import hz

    report = hz.hz if kind == "hz" else hz.bw
    for text in report(
        graph, str(args["topic"]), window=int(args["window"]), timeout=args.get("timeout"),
        on_waiting=lambda text: output.err(text + "\n"),
        on_subscribed=lambda text: output.out(text + "\n"),
    ):  # fmt: skip
        output.out(text + "\n")


def run_hz(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    _rates(graph, args, output, "hz")


def run_bw(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    _rates(graph, args, output, "bw")


def prepare_pub(args: Mapping[str, Any], _output: Output) -> tuple[Mapping[str, Any], Any]:
    """The message, built (and checked) before anything joins the graph."""
    from catkinpy.ros.messages.convert import values_from_args
    from catkinpy.ros.topics.publish import build_message

    values = [str(v) for v in args.get("values") or []]
    return args, build_message(str(args["type"]), values_from_args(values))


def run_pub(graph: Graph, plan: tuple[Mapping[str, Any], Any], output: Output) -> None:
    from catkinpy.ros.topics.publish import (
        ONCE_DELAY,
        check_topic_type,
        publish_at_rate,
        publish_once,
    )

    args, msg = plan
    topic, rate = str(args["topic"]), float(args.get("rate") or 0.0)
    check_topic_type(graph, topic, msg)
    if rate > 0:
        for _ in publish_at_rate(graph, topic, msg, rate):
            pass
    elif args.get("once"):
        output.out(f"publishing and latching message for {ONCE_DELAY} seconds\n")
        publish_once(graph, topic, msg)
    else:
        output.out("publishing and latching message. Press ctrl-C to terminate\n")
        publish_once(graph, topic, msg)
        graph.wait_until(lambda: False, None)


JOBS = {
    "topic_echo": (_passed, run_echo),
    "topic_hz": (_passed, run_hz),
    "topic_bw": (_passed, run_bw),
    "topic_pub": (prepare_pub, run_pub),
}
