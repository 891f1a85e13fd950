"""`topic echo / hz / bw / pub` as jobs (see jobs.py)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.ros.verbs.output import Output

if TYPE_CHECKING:
    from catkinpy.ros.graph.live import Graph


def _passed(args: Mapping[str, Any], _output: Output) -> Mapping[str, Any]:
    return args


def _check_filter(args: Mapping[str, Any], _output: Output) -> Mapping[str, Any]:
    """A bad --filter expression is refused before anything joins the graph."""
    from catkinpy.ros.topics.message_filter import MessageFilter

    if args.get("filter") is not None:
        MessageFilter(str(args["filter"]), str(args["topic"]))
    return args


def run_echo(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    from catkinpy.ros.topics.echo import EchoOptions, echo

    width = args.get("width")
    options = EchoOptions(
        noarr=bool(args.get("noarr")), nostr=bool(args.get("nostr")),
        plot=bool(args.get("plot")), clear=bool(args.get("clear")),
        offset=bool(args.get("offset")), width=None if width is None else int(width),
        filter_expr=None if args.get("filter") is None else str(args["filter"]),
    )  # fmt: skip
    messages = echo(
        graph, str(args["topic"]), count=int(args.get("count") or 0) or None,
        timeout=args.get("timeout"), options=options,
        on_waiting=lambda text: output.err(text + "\n"),
    )  # fmt: skip
    for text in messages:
        output.out(text + "\n")


def _rates(graph: Graph, args: Mapping[str, Any], output: Output, kind: str) -> None:
    from catkinpy.ros.topics import hz

    extra: dict[str, Any] = {}
    if kind == "hz":  # --filter and --wall-time are hz's only, as in rostopic
        extra = {"filter_expr": args.get("filter"), "wall_time": bool(args.get("wall_time"))}
    report = hz.hz if kind == "hz" else hz.bw
    for text in report(
        graph, str(args["topic"]), window=int(args["window"]), timeout=args.get("timeout"),
        on_waiting=lambda text: output.err(text + "\n"),
        on_subscribed=lambda text: output.out(text + "\n"), **extra,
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
    "topic_echo": (_check_filter, run_echo),
    "topic_hz": (_check_filter, run_hz),
    "topic_bw": (_passed, run_bw),
    "topic_pub": (prepare_pub, run_pub),
}
