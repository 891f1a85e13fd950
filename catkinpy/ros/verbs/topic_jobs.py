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


def prepare_pub(args: Mapping[str, Any], _output: Output) -> Any:
    """The plan (pub_plan.py), every message built and checked before
    anything joins the graph. A -f file's text comes from the CLI (the
    daemon may not see the file)."""
    from catkinpy.ros.messages.convert import values_from_args, values_from_documents
    from catkinpy.ros.topics.pub_plan import pub_plan

    if args.get("file_text") is not None:
        documents = values_from_documents(str(args["file_text"]), str(args.get("file")))
    else:
        documents = [values_from_args([str(v) for v in args.get("values") or []])]
    rate = args.get("rate")
    return pub_plan(
        str(args["topic"]), str(args["type"]), documents,
        rate=None if rate is None else float(rate), once=bool(args.get("once")),
        substitute=bool(args.get("substitute")), verbose=bool(args.get("verbose")),
        from_file=args.get("file_text") is not None,
    )  # fmt: skip


def run_pub(graph: Graph, plan: Any, output: Output) -> None:
    from catkinpy.ros.topics.pub_plan import run_pub as publish

    publish(graph, plan, lambda line: output.out(line + "\n"))


JOBS = {
    "topic_echo": (_check_filter, run_echo),
    "topic_hz": (_check_filter, run_hz),
    "topic_bw": (_passed, run_bw),
    "topic_pub": (prepare_pub, run_pub),
}
