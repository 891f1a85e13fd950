"""`service list / type / find / info / uri / call` (rosservice)."""

from __future__ import annotations

import typer

from catkinpy.cli.inspect_cmds import NO_DAEMON_HELP, group, positive, talk, warn

app = group("service", "Inspect and call services, like rosservice.\n\n"
            "Example: catkinpy service call /tutorial_pkg_node/saved_images")


@app.command("list")
def service_list(
    nodes: bool = typer.Option(False, "-n", "--nodes", help="Also print the nodes serving them."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """List the services of the running nodes.

    Example: catkinpy service list
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.view import open_view

    with open_view("service_list", no_daemon, squat_notice("service list")) as graph:
        snapshot = graph.settle()
        serving = {s: graph.service_nodes(s) for s in snapshot.services} if nodes else {}
    for service in sorted(snapshot.services):
        print(f"{service} {','.join(serving[service])}" if nodes else service)


@app.command("type")
def service_type(
    service: str = typer.Argument(..., metavar="SERVICE"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the type of a service.

    Example: catkinpy service type /tutorial_pkg_node/saved_images
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.messages.catalog import ros1_type_name

    check_name(service, "service")
    with open_view("service_type", no_daemon, squat_notice("service type")) as graph:
        _, ros2_type = graph.find_service(service)
    print(ros1_type_name(ros2_type))


@app.command("find")
def service_find(
    srv_type: str = typer.Argument(..., metavar="TYPE", help="e.g. std_srvs/Trigger"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the services of type TYPE.

    Example: catkinpy service find std_srvs/Trigger
    """
    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.messages.catalog import installed_interfaces, ros1_type_name, split_type_name

    package, name = split_type_name(srv_type, "srv")
    wanted = f"{package}/{name}"
    with open_view("service_find", no_daemon) as graph:
        services = graph.settle().services
    found = sorted(s for s, types in services.items() if wanted in map(ros1_type_name, types))
    if not found:
        installed = installed_interfaces()["srv"]
        if wanted not in installed:
            from catkinpy.ros.graph.unknown import not_found

            raise not_found("service type", wanted, installed, "list the types: catkinpy srv list")
    for service in found:
        print(service)


@app.command("uri")
def service_uri(
    service: str = typer.Argument(..., metavar="SERVICE"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Explain that ROS 2 services have no URI (rosservice uri printed rosrpc://...).

    Example: catkinpy service uri /tutorial_pkg_node/saved_images
    """
    from catkinpy.errors import RosError
    from catkinpy.ros.graph.view import open_view

    with open_view("service_uri", no_daemon) as graph:
        name, _ = graph.find_service(service)  # an unknown service: that error first
        serving = graph.service_nodes(name)
    raise RosError(
        f"{name} has no URI: in ROS 2 a client finds the node serving it through DDS "
        "discovery, not at a rosrpc:// address",
        hint=f"`catkinpy service info {name}` shows the node serving it"
        + (f" ({', '.join(serving)})" if serving else ""),
    )


@app.command("info")
def service_info(
    service: str = typer.Argument(..., metavar="SERVICE"),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Print the node serving a service, its type and its request fields.

    Example: catkinpy service info /tutorial_pkg_node/saved_images
    """
    from catkinpy.cli.inspect_cmds import squat_notice
    from catkinpy.errors import RosError
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.graph.view import open_view
    from catkinpy.ros.messages.catalog import ros1_type_name, service_class
    from catkinpy.ros.messages.convert import fields_of

    check_name(service, "service")
    with open_view("service_info", no_daemon, squat_notice("service info")) as graph:
        name, ros2_type = graph.find_service(service)
        serving = graph.service_nodes(name)
        mismatches = graph.mismatches(name)
    if mismatches:
        ros2_type = mismatches[0].expected
    print(f"Node: {', '.join(serving) or 'unknown'}")
    print(f"Type: {ros1_type_name(ros2_type)}")
    try:
        request = service_class(ros2_type).Request
        print(f"Args: {' '.join(n for n, _ in fields_of(request))}")
    except RosError as error:  # a custom type built in a workspace this shell does not see
        print("Args: (unknown)")
        warn(f"the request fields are not known here: {error.message}; {error.hint}")
    for mismatch in mismatches:
        print(mismatch.warning())


@app.command("call")
def service_call(
    service: str = typer.Argument(..., metavar="SERVICE"),
    values: list[str] | None = typer.Argument(  # noqa: B008
        None, metavar="YAML...", help="Request fields, e.g. 'data: true'.", show_default=False
    ),
    verbose: bool = typer.Option(False, "-v", "--verbose", help="Print the request too."),
    timeout: float = typer.Option(5.0, "--timeout", help="Seconds to wait for the service."),
    no_daemon: bool = typer.Option(False, "--no-daemon", help=NO_DAEMON_HELP),
) -> None:
    """Call a service and print its response as YAML.

    Example: catkinpy service call /tutorial_pkg_node/saved_images
    """
    from catkinpy.ros.graph.name_rules import check_name

    check_name(service, "service")
    positive(timeout, "--timeout", "a number of seconds", "5")
    talk("service_call", {"service": service, "values": list(values or []), "verbose": verbose,
                          "timeout": timeout}, no_daemon)  # fmt: skip


def register(root: typer.Typer) -> None:
    root.add_typer(app, name="service")
