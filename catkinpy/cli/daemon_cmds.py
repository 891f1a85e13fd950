"""`daemon start / stop / status` (ros2 daemon): the graph daemon the
read-only verbs ask (node list, topic list, ...; see ros/daemon/client.py)."""

from __future__ import annotations

import os

import typer

from catkinpy.cli.inspect_cmds import SQUAT_HINT, group

app = group(
    "daemon",
    "The graph daemon, like `ros2 daemon`: it stays in the graph so `node list`, `topic list`"
    " and friends answer at once. The first of them (and run, launch) starts it; it ends after"
    " an hour without a question, or a minute after the last node left.\n\n"
    "Example: catkinpy daemon status",
)


def _address() -> str:
    """This graph's daemon address, once its folder is known to be ours
    (RosError naming the squatter otherwise)."""
    from pathlib import Path

    from catkinpy.errors import RosError
    from catkinpy.ros.daemon.address import DaemonSquatted, check_folder, daemon_address

    address = daemon_address()
    try:
        check_folder(Path(address).parent)
    except DaemonSquatted as squat:
        raise RosError(str(squat), hint=SQUAT_HINT) from None
    return address


@app.command("start")
def daemon_start() -> None:
    """Start the graph daemon for this ROS_DOMAIN_ID (if none runs).

    Example: catkinpy daemon start
    """
    from catkinpy.errors import RosError
    from catkinpy.ros.daemon import client as daemon_client
    from catkinpy.ros.daemon.address import log_path

    address = _address()
    status = daemon_client.daemon_status(address)
    if status is not None and not status["answering"]:
        # Not started, and the one there is of no use: a failure, not a success.
        raise RosError(
            f"did not start the graph daemon: one already runs (pid {status['pid']}) but does "
            "not answer",
            hint="stop it with: catkinpy daemon stop, then start it again",
        )
    if status is not None:
        print("The daemon is already running")
        return
    try:
        daemon_client.start_daemon(address)
    except daemon_client.DaemonGone as error:
        raise RosError(str(error), hint="the log may say why: "
                       f"{log_path(os.environ)}") from error
    if daemon_client.daemon_status(address) is None:
        raise RosError("the graph daemon did not stay up",
                       hint=f"the log may say why: {log_path(os.environ)}")
    print("The daemon has been started")


@app.command("stop")
def daemon_stop(
    all_domains: bool = typer.Option(False, "--all", help="Stop your daemons of every domain."),
) -> None:
    """Stop the graph daemon of this ROS_DOMAIN_ID.

    Example: catkinpy daemon stop
    """
    from catkinpy.ros.daemon import client as daemon_client
    from catkinpy.ros.daemon.address import running_addresses

    addresses = running_addresses() if all_domains else [_address()]
    stopped = [a for a in addresses if daemon_client.stop_daemon(a) is not None]
    stuck = [a for a in stopped if daemon_client.daemon_pid(a) is not None]
    if stuck:
        from catkinpy.errors import RosError

        pid = daemon_client.daemon_pid(stuck[0])
        raise RosError(f"could not stop the graph daemon (pid {pid})",
                       hint="it does not look like a catkinpy daemon: end it yourself")
    if all_domains:
        print(f"Stopped {len(stopped)} daemon{'s' if len(stopped) != 1 else ''}")
    else:
        print("The daemon has been stopped" if stopped else "The daemon is not running")


@app.command("status")
def daemon_status() -> None:
    """Say whether the graph daemon of this ROS_DOMAIN_ID runs (pid, since, requests).

    Example: catkinpy daemon status
    """
    import time

    from catkinpy.ros.daemon import client as daemon_client

    status = daemon_client.daemon_status(_address())
    if status is None:
        print("The daemon is not running")
        return
    if not status["answering"]:
        print(f"The daemon is running but not answering (pid {status['pid']})")
        print("  stop it with: catkinpy daemon stop")
        return
    since = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(float(status.get("since", 0))))
    print("The daemon is running")
    print(f"  pid: {status.get('pid')}\n  domain: {status.get('domain')}\n  since: {since}")
    print(f"  graph requests answered: {status.get('requests')}")
    if "jobs" in status:
        print(f"  commands run for clients: {status.get('jobs_served')}"
              f" ({status.get('jobs')} running)")


def register(root: typer.Typer) -> None:
    root.add_typer(app, name="daemon")
