"""`topic list / info / type / echo / hz / bw / pub` (rostopic)."""

from __future__ import annotations

from pathlib import Path

import typer

from catkinpy.cli.inspect_cmds import NO_DAEMON_HELP, bound, group, positive, talk
from catkinpy.errors import UsageError

app = group("topic", "Inspect and use topics, like rostopic.\n\nExample: catkinpy topic list -v")

TIMEOUT_HELP = "Seconds to wait for a publisher and the first message (0: forever)."


@app.command("list")
def topic_list(
    verbose: bool = typer.Option(False, "-v", "--verbose", help="Types and endpoint counts."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """List the topics of the running nodes.

    Example: catkinpy topic list -v
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.messages.catalog import ros1_type_name

    with open_view("topic_list", no_daemon, squat_notice("topic list")) as graph:
        snapshot = graph.settle()
        endpoints = {t: graph.topic_endpoints(t) for t in snapshot.topics} if verbose else {}
    if not verbose:
        for topic in sorted(snapshot.topics):
            print(topic)
        return

    def lines(index: int, noun: str) -> list[str]:
        out = []
        for topic, types in sorted(snapshot.topics.items()):
            count = len(endpoints[topic][index])
            if count:
                plural = f"{count} {noun}s" if count > 1 else f"1 {noun}"
                out.append(f" * {topic} [{ros1_type_name(types[0])}] {plural}")
        return out

    print("\nPublished topics:")
    print("\n".join(lines(0, "publisher")))
    print("\nSubscribed topics:")
    print("\n".join(lines(1, "subscriber")))
    print("")


@app.command("type")
def topic_type(
    topic: str = typer.Argument(..., metavar="TOPIC"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the message type of a topic.

    Example: catkinpy topic type /camera/rgb/image_raw
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.messages.catalog import ros1_type_name

    check_name(topic, "topic")
    with open_view("topic_type", no_daemon, squat_notice("topic type")) as graph:
        _, ros2_type = graph.find_topic(topic)
    print(ros1_type_name(ros2_type))


@app.command("find")
def topic_find(
    msg_type: str = typer.Argument(..., metavar="TYPE", help="e.g. sensor_msgs/Image"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the topics that carry messages of TYPE.

    Example: catkinpy topic find sensor_msgs/Image
    """
    from catkinpy.ros.messages.catalog import installed_interfaces, ros1_type_name, split_type_name

    package, name = split_type_name(msg_type, "msg")
    wanted = f"{package}/{name}"
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.view import open_view

    with open_view("topic_find", no_daemon, squat_notice("topic find")) as graph:
        topics = graph.settle().topics
    found = sorted(t for t, types in topics.items() if wanted in (ros1_type_name(x) for x in types))
    if not found:
        installed = installed_interfaces()["msg"]
        if wanted not in installed:
            from catkinpy.ros.graph.unknown import not_found

            raise not_found("message type", wanted, installed, "list the types: catkinpy msg list")
    for topic in found:
        print(topic)


@app.command("info")
def topic_info(
    topic: str = typer.Argument(..., metavar="TOPIC"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print a topic's type, publishers and subscribers.

    Example: catkinpy topic info /camera/rgb/image_raw
    """
    from collections import Counter

    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.graph.same_names import shared, shared_warning
    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.messages.catalog import ros1_type_name

    check_name(topic, "topic")
    with open_view("topic_info", no_daemon, squat_notice("topic info")) as graph:
        name, ros2_type = graph.find_topic(topic)
        pubs, subs = graph.topic_endpoints(name)
        mismatches = graph.mismatches(name)
        types = {
            (node, role): table.get(name, [])
            for node in {*pubs, *subs}
            for role, table in (
                ("Publishers", graph.node_interfaces(node).publications),
                ("Subscribers", graph.node_interfaces(node).subscriptions),
            )
        }
    type_name = mismatches[0].expected if mismatches else ros1_type_name(ros2_type)
    text = f"Type: {type_name}\n\n"
    for title, nodes in (("Publishers", pubs), ("Subscribers", subs)):
        if nodes:
            # Each endpoint's own type, when they differ; a name that stands for
            # several nodes, once with their count.
            counts = Counter(nodes)
            lines = [
                f" * {n}"
                + (f" [{', '.join(types.get((n, title), [])) or 'unknown type'}]"
                   if mismatches else "")
                + (f" ({counts[n]} nodes of this name)" if counts[n] > 1 else "")
                for n in sorted(counts)
            ]  # fmt: skip
            text += f"{title}: \n" + "".join(line + "\n" for line in lines) + "\n"
        else:
            text += f"{title}: None\n\n"
    text += "".join(m.warning() + "\n" for m in mismatches)
    repeated = shared(pubs, subs)
    if repeated:
        text += shared_warning(repeated) + "\n"
    print(text, end="")


@app.command("echo")
def topic_echo(
    topic: str = typer.Argument(..., metavar="TOPIC"),
    count: int = typer.Option(0, "-n", help="Print N messages and exit (default: until Ctrl-C)."),
    noarr: bool = typer.Option(False, "--noarr", help="Show arrays as their type and length."),
    nostr: bool = typer.Option(False, "--nostr", help="Show strings as their length."),
    plot: bool = typer.Option(False, "-p", help="CSV rows, rostopic's plot format."),
    width: int | None = typer.Option(
        None, "-w", metavar="NUM_WIDTH", help="Fixed width for numbers.", show_default=False
    ),
    filter_expr: str | None = typer.Option(
        None, "--filter", metavar="EXPR", show_default=False,
        help="Print only the messages m for which EXPR is true (e.g. m.data > 100).",
    ),
    clear: bool = typer.Option(False, "-c", "--clear", help="Clear the screen before each."),
    offset: bool = typer.Option(False, "--offset", help="Times as offsets from now."),
    timeout: float = typer.Option(10.0, "--timeout", help=TIMEOUT_HELP),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the messages of a topic as YAML documents, or one field of them.

    A name below a topic selects a field of its messages, as with rostopic:
    /topic/header/stamp, /topic/data[0], /topic/data[0:3].

    Example: catkinpy topic echo -n 1 /tutorial_pkg_node/brightness

    Example: catkinpy topic echo /camera/rgb/image_raw/height

    Example: catkinpy topic echo -p --filter 'm.data > 100' /tutorial_pkg_node/brightness
    """
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.topics.message_filter import MessageFilter

    check_name(topic, "topic", fields=True)
    if width is not None and width < 2:
        raise UsageError("fixed width for numeric values (-w) must be at least 2",
                         hint="e.g. catkinpy topic echo -w 6 " + topic)  # fmt: skip
    if filter_expr is not None:
        MessageFilter(filter_expr, topic)  # a bad expression is refused before joining
    talk("topic_echo", {"topic": topic, "count": count, "noarr": noarr, "nostr": nostr,
                        "plot": plot, "width": width, "filter": filter_expr, "clear": clear,
                        "offset": offset, "timeout": bound(timeout)}, no_daemon)  # fmt: skip


@app.command("hz")
def topic_hz(
    topic: str = typer.Argument(..., metavar="TOPIC"),
    window: int = typer.Option(-1, "-w", "--window", help="Messages to average over."),
    filter_expr: str | None = typer.Option(
        None, "--filter", metavar="EXPR", show_default=False,
        help="Count only the messages m for which EXPR is true (e.g. m.data > 100).",
    ),
    wall_time: bool = typer.Option(
        False, "--wall-time", help="Time messages by the wall clock as they are handled."
    ),
    timeout: float = typer.Option(10.0, "--timeout", help="Seconds to wait for a publisher."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print a topic's publishing rate every second.

    Messages are timed by when the middleware received them; --wall-time
    (rostopic's, for a simulation whose /clock stands still) times them by
    the wall clock as catkinpy handles them. catkinpy never follows /clock,
    so both are wall-clock rates.

    Example: catkinpy topic hz /camera/rgb/image_raw

    Example: catkinpy topic hz --filter 'm.data % 2 == 0' /counter
    """
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.topics.message_filter import MessageFilter

    check_name(topic, "topic")
    if filter_expr is not None:
        MessageFilter(filter_expr, topic)  # a bad expression is refused before joining
    talk("topic_hz", {"topic": topic, "window": window, "filter": filter_expr,
                      "wall_time": wall_time, "timeout": bound(timeout)}, no_daemon)  # fmt: skip


@app.command("bw")
def topic_bw(
    topic: str = typer.Argument(..., metavar="TOPIC"),
    window: int = typer.Option(100, "-w", "--window", help="Messages to average over."),
    timeout: float = typer.Option(10.0, "--timeout", help="Seconds to wait for a publisher."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the bandwidth a topic uses every second.

    Example: catkinpy topic bw /camera/rgb/image_raw
    """
    from catkinpy.ros.graph.name_rules import check_name

    check_name(topic, "topic")
    talk("topic_bw", {"topic": topic, "window": window, "timeout": bound(timeout)}, no_daemon)


@app.command("pub")
def topic_pub(
    topic: str = typer.Argument(..., metavar="TOPIC"),
    msg_type: str = typer.Argument(..., metavar="TYPE", help="e.g. std_msgs/UInt8"),
    values: list[str] | None = typer.Argument(  # noqa: B008
        None, metavar="YAML...", help="Field values, e.g. 'data: 5'.", show_default=False
    ),
    rate: float | None = typer.Option(None, "-r", "--rate", help="Publish at HZ until Ctrl-C."),
    once: bool = typer.Option(False, "-1", "--once", help="Publish once and exit."),
    file: Path | None = typer.Option(  # noqa: B008
        None, "-f", "--file", metavar="FILE", show_default=False,
        help="Messages from a YAML file, --- between them (10 Hz unless -r or -1).",
    ),
    substitute: bool = typer.Option(
        False, "-s", "--substitute-keywords",
        help="With -r, stamp each message anew: 'now' (a time), 'auto' (a header).",
    ),
    verbose: bool = typer.Option(False, "-v", "--verbose", help="Print each message sent."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Publish a message given as YAML: latched until Ctrl-C, once (-1), or at a rate (-r).

    A time field given as 'now' and a header given as 'auto' are stamped
    with the time the message is made (each message with -s).

    Example: catkinpy topic pub -1 /brightness std_msgs/UInt8 'data: 120'

    Example: catkinpy topic pub -r 10 -s /scan_header std_msgs/Header 'stamp: now'
    """
    from catkinpy.ros.graph.name_rules import check_name

    check_name(topic, "topic")
    if rate is not None:
        positive(rate, "-r", "a rate in Hz", "10")
        if once:
            raise UsageError("give -r or -1 (--once), not both", hint="catkinpy topic pub --help")
    if file is not None and values:
        raise UsageError("give YAML values or -f FILE, not both",
                         hint=f"catkinpy topic pub -f {file} {topic} {msg_type}")  # fmt: skip
    # The file is the CLI's (the daemon may not see it): its text goes as is.
    file_text = read_message_file(file) if file is not None else None
    talk("topic_pub", {"topic": topic, "type": msg_type, "values": list(values or []),
                       "rate": rate, "once": once, "file": None if file is None else str(file),
                       "file_text": file_text, "substitute": substitute, "verbose": verbose},
         no_daemon)  # fmt: skip


def read_message_file(file: Path) -> str:
    """The text of `topic pub -f FILE`: a regular file of at most 16 MB."""
    from catkinpy.fsutil import ReadRefused, read_bounded

    hint = "give a YAML file of messages, one a document, --- between them"
    try:
        data = read_bounded(file, 16 * 2**20)
    except ReadRefused as refused:
        raise UsageError(f"cannot read {refused}", hint=hint) from None
    except OSError as error:
        raise UsageError(f"cannot read {file}: {error.strerror or error}", hint=hint) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise UsageError(f"{file} is not UTF-8 text", hint=hint) from None


def register(root: typer.Typer) -> None:
    from catkinpy.cli.topic_delay_cmd import topic_delay

    app.command("delay")(topic_delay)
    root.add_typer(app, name="topic")
