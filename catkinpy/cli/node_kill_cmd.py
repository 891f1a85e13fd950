"""`node kill` (rosnode kill), added to the `node` group of node_cmds.py."""

from __future__ import annotations

from typing import Annotated

import typer


def node_kill(
    nodes: Annotated[list[str] | None, typer.Argument(metavar="NODE...", help="Nodes to end.")]
    = None,
    kill_all: bool = typer.Option(False, "-a", "--all", help="End every running node."),
    yes: bool = typer.Option(False, "-y", "--yes", help="Do not ask before -a."),
) -> None:
    """End running nodes (started by catkinpy run or launch): SIGINT, then SIGTERM.

    Example: catkinpy node kill /tutorial_pkg_node
    """
    from catkinpy.cli.inspect_cmds import open_graph, warn
    from catkinpy.errors import RosError, UsageError
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.nodes.kill import NodeKiller

    names = list(nodes or [])
    if not names and not kill_all:
        raise UsageError("name the nodes to kill, or give -a", hint="catkinpy node list")
    for name in names:
        check_name(name, "node")
    with open_graph("node_kill") as graph:
        killer = NodeKiller(graph)
        if kill_all:
            names = list(killer.nodes)
            if not names:
                print("no nodes are running")
                return
            if not yes and not typer.confirm("Are you sure you want to kill all nodes?"):
                return
        # Every name is resolved before anything is signalled: a typo kills nothing.
        # With -a a node whose process cannot be told is left alone (and reported).
        targets = []
        skipped: list[str] = []
        for name in dict.fromkeys(names):
            try:
                targets.append(killer.locate(name))
            except RosError as error:
                if not kill_all:
                    raise
                warn(f"catkinpy node kill: warning: {error.message}; left running")
                skipped.append(name)
        failed = []
        ended: set[int] = set()
        for target in targets:
            if target.pid in ended:  # a sibling of a node already ended
                continue
            ended.add(target.pid)
            print(f"killing {target.node}", flush=True)
            for sibling in target.siblings:
                print(f"  (also ends {sibling}: same process {target.pid})", flush=True)
            if not killer.end(target):
                failed.append(target)
    if failed:
        raise RosError(
            "still running after SIGINT and SIGTERM: "
            + ", ".join(f"{t.node} (pid {t.pid})" for t in failed),
            hint=f"end it by force: kill -9 {' '.join(str(t.pid) for t in failed)}",
        )
    if targets:
        print("killed")
    if skipped:
        raise RosError(
            f"left running: {', '.join(skipped)} (catkinpy cannot tell their processes)",
            hint="stop them where they were started",
        )
