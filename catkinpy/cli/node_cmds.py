"""`node list / info / ping / kill / cleanup` (rosnode)."""

from __future__ import annotations

import typer

from catkinpy.cli.inspect_cmds import NO_DAEMON_HELP, group, talk, warn
from catkinpy.cli.node_kill_cmd import node_kill
from catkinpy.ros.graph.info_text import node_report

app = group("node", "Inspect running nodes, like rosnode.\n\nExample: catkinpy node list")


@app.command("list")
def node_list(
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
    uris: bool = typer.Option(False, "-u", help="rosnode's XML-RPC URIs: ROS 2 has none."),
    everything: bool = typer.Option(False, "-a", "--all", help="rosnode's URI and name: "
                                    "ROS 2 has no URI."),  # fmt: skip
) -> None:
    """List the running nodes.

    Example: catkinpy node list
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.same_names import shared, shared_warning
    from catkinpy.ros.graph.view import open_view

    if uris or everything:
        from catkinpy.errors import UsageError

        raise UsageError(
            f"{'-u' if uris else '-a'}: ROS 2 nodes have no URI: they find each other through "
            "DDS discovery, not at an http:// address",
            hint="`catkinpy node list` names them; `catkinpy node info NODE` shows its process",
        )

    with open_view("node_list", no_daemon, squat_notice("node list")) as graph:
        nodes = graph.settle().nodes
    for name in nodes:
        print(name)
    repeated = shared(nodes)
    if repeated:
        warn(shared_warning(repeated))


@app.command("info")
def node_info(
    node: str = typer.Argument(..., metavar="NODE", help="Node name."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print a node's publications, subscriptions, services, pid and connections.

    Example: catkinpy node info /astra_camera
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.graph.view import open_view

    check_name(node, "node")
    with open_view("node_info", no_daemon, squat_notice("node info")) as graph:
        fqn = graph.find_node(node)
        report = node_report(graph, fqn)
    print("-" * 80)
    print(report, end="")


@app.command("ping")
def node_ping(
    node: str = typer.Argument(..., metavar="NODE", help="Node name."),
    count: int = typer.Option(0, "-c", "--count", help="Pings to send (default: until Ctrl-C)."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Test that a node answers: round trips of its get_parameters service.

    Example: catkinpy node ping -c 3 /astra_camera
    """
    from catkinpy.ros.graph.name_rules import check_name

    check_name(node, "node")
    talk("node_ping", {"node": node, "count": count}, no_daemon)


app.command("kill")(node_kill)


@app.command("cleanup")
def node_cleanup(
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Make the graph forget nodes whose process has ended (asks first, as rosnode).

    Example: catkinpy node cleanup
    """
    import sys

    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.nodes.cleanup import ended_nodes, prompt_text, purge, removed_text

    with open_view("node_cleanup", no_daemon) as graph:
        dump = graph.refresh()
    gone = ended_nodes(dump.prefixes, dump.host)
    if not gone:
        return
    print(prompt_text(gone), end="", flush=True)
    answer = ""
    while answer not in ("y", "n"):  # as rosnode: ask until y or n (end of input: n)
        line = sys.stdin.readline()
        answer = line.strip() if line else "n"
    if answer == "n":
        print("aborting")
        return
    print(removed_text(purge()), end="")
    print("done")


def register(root: typer.Typer) -> None:
    root.add_typer(app, name="node")
