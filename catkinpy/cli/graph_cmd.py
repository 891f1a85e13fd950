"""`graph` (rqt_graph): the live node/topic graph as text or a picture."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from catkinpy.cli.inspect_cmds import NO_DAEMON_HELP
from catkinpy.cli.web_cmds import NO_BROWSER_HELP, PORT_HELP

FORMATS = (".dot", ".gv", ".svg", ".png", ".html", ".htm")


def graph_command(
    output: Annotated[
        Path | None,
        typer.Option(
            "-o", "--output", metavar="FILE", help="Write FILE.svg, .png, .dot or .html."
        ),
    ] = None,
    services: bool = typer.Option(False, "--services", help="Also show services."),
    topics_only: bool = typer.Option(
        False, "--topics-only", help="Only nodes and topics (no services, even with --services)."
    ),
    show_all: bool = typer.Option(
        False, "--all", help="Also show /rosout, /parameter_events, parameter services."
    ),
    nodes_only: bool = typer.Option(
        False, "--nodes-only", help="Node -> node edges labelled with topics (rqt: Nodes only)."
    ),
    active: bool = typer.Option(
        False, "--active", help="Only topics with a publisher and a subscriber."
    ),
    builtin: bool = typer.Option(
        False, "--builtin", help="Lay out with catkinpy even if Graphviz `dot` is installed."
    ),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
    serve: bool = typer.Option(
        False, "--serve", help="Show the graph live in the browser (what rqt_graph runs)."
    ),
    port: int = typer.Option(0, "--port", help=PORT_HELP),
    no_browser: bool = typer.Option(False, "--no-browser", help=NO_BROWSER_HELP),
) -> None:
    """Show the running nodes and the topics between them, like rqt_graph.

    Without -o prints one line per topic: publishers --> topic --> subscribers.
    With --serve, a live page (rqt_graph's window) until Ctrl-C.

    Example: catkinpy graph -o graph.svg
    """
    from catkinpy.errors import UsageError

    if serve:
        if output is not None:
            raise UsageError("--serve shows the graph live; -o writes a file",
                             hint="give one of them")
        from catkinpy.cli.web_cmds import serve_view

        options = {"services": services and not topics_only, "nodes_only": nodes_only,
                   "active": active, "all": show_all}
        serve_view("graph", "graph", {k: 1 for k, v in options.items() if v}, port, no_browser)
        return
    if output is not None and output.suffix.lower() not in FORMATS:
        raise UsageError(
            f"cannot tell the format of {output}",
            hint="name the file .svg, .png, .dot or .html",
        )
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.cli.output_files import check_output_path, write_output

    if output is not None:
        check_output_path(output)
    from catkinpy.graphview.model import build_model
    from catkinpy.ros.graph.query import query_endpoints
    from catkinpy.ros.graph.view import open_view

    with open_view("graph", no_daemon, squat_notice("graph")) as graph:
        found = query_endpoints(graph)
    model = build_model(
        found,
        services=services and not topics_only,
        show_all=show_all,
        nodes_only=nodes_only,
        active_only=active,
    )
    if output is None:
        import sys

        from catkinpy.graphview.text import render_text

        text = render_text(model)
        print(text or "no nodes are running", end="" if text else "\n")
        if text and sys.stdout.isatty():
            hint = "hint: for a picture: catkinpy graph -o graph.svg (or .png, .html)"
            print(hint, file=sys.stderr)
        return
    from catkinpy.graphview.render import render_file

    data, how = render_file(model, output.suffix.lower(), use_dot=not builtin)
    write_output(output, data)
    nodes = len(model.of_kind("node"))
    topics = len(model.of_kind("topic"))
    print(f"Wrote {output} ({_count(nodes, 'node')}, {_count(topics, 'topic')}; {how})")


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}{'' if number == 1 else 's'}"


def register(root: typer.Typer) -> None:
    root.command("graph")(graph_command)
