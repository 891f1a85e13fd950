"""`service call` and `node ping` as jobs (see jobs.py)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.ros.verbs.output import Output

if TYPE_CHECKING:
    from catkinpy.ros.graph.live import Graph

PING_TIMEOUT = 3.0
PING_PERIOD = 1.0


def prepare_call(args: Mapping[str, Any], _output: Output) -> tuple[Mapping[str, Any], Any]:
    """The request's field values, parsed before anything joins the graph."""
    from catkinpy.ros.messages.convert import values_from_args

    return args, values_from_args([str(v) for v in args.get("values") or []])


def run_call(graph: Graph, plan: tuple[Mapping[str, Any], Any], output: Output) -> None:
    from catkinpy.ros.messages.convert import format_message
    from catkinpy.ros.services.call import call_service

    args, values = plan
    _, request, response = call_service(
        graph, str(args["service"]), values, timeout=float(args["timeout"])
    )
    if args.get("verbose"):
        output.out(format_message(request) + "\n---\n")
    output.out(format_message(response) + "\n")


def prepare_ping(args: Mapping[str, Any], output: Output) -> Mapping[str, Any]:
    from catkinpy.ros.graph.live import resolve_name

    output.out(f"rosnode: node is [{resolve_name(str(args['node']))}]\n")
    return args


def run_ping(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    """rosnode ping: round trips until `count` (0: until Ctrl-C), then the average."""
    from catkinpy.ros.graph.view import view_of
    from catkinpy.ros.services.call import ping

    count = int(args.get("count") or 0)
    fqn = view_of(graph).find_node(str(args["node"]))
    output.out(f"pinging {fqn} with a timeout of {PING_TIMEOUT}s\n")
    times: list[float] = []
    try:
        while True:
            times.append(ping(graph, fqn, PING_TIMEOUT))
            output.out(f"reply from {fqn}\ttime={times[-1]:f}ms\n")
            if count and len(times) >= count:
                break
            graph.spin(PING_PERIOD)
    except KeyboardInterrupt:
        pass
    if len(times) > 1:
        output.out(f"ping average: {sum(times) / len(times):f}ms\n")


JOBS = {
    "service_call": (prepare_call, run_call),
    "node_ping": (prepare_ping, run_ping),
}
