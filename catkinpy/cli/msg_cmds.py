"""`msg show / list / package / packages / md5` and the same for `srv`
(rosmsg, rossrv)."""

from __future__ import annotations

from pathlib import Path

import typer

from catkinpy.cli.inspect_cmds import group

msg_app = group(
    "msg", "Show message types, like rosmsg.\n\nExample: catkinpy msg show sensor_msgs/Image"
)
srv_app = group(
    "srv", "Show service types, like rossrv.\n\nExample: catkinpy srv show std_srvs/Trigger"
)


RAW_HELP = "The {kind} file as written, comments included."


@msg_app.command("show")
def msg_show(
    msg_type: str = typer.Argument(..., metavar="TYPE"),
    raw: bool = typer.Option(False, "-r", "--raw", help=RAW_HELP.format(kind=".msg")),
    bag: Path | None = typer.Option(  # noqa: B008
        None, "-b", "--bag", metavar="BAGFILE", show_default=False,
        help="The type as stored in a bag (.mcap, ROS 1 .bag), not as installed.",
    ),
) -> None:
    """Print the fields of a message type, nested types expanded.

    Example: catkinpy msg show sensor_msgs/Image

    Example: catkinpy msg show -r std_msgs/Header

    Example: catkinpy msg show -b run.mcap sensor_msgs/Image
    """
    if bag is not None:
        print(_bag_definition(bag, msg_type, raw))
        return
    from catkinpy.ros.messages.catalog import raw_definition, show_message

    print(raw_definition(msg_type, "msg") if raw else show_message(msg_type))


def _bag_definition(bag: Path, msg_type: str, raw: bool) -> str:
    from catkinpy.bag.stored_types import short_name, shown_definition, stored_definition
    from catkinpy.errors import RosError

    text = stored_definition(bag, msg_type)
    if text is None:
        raise RosError(f"no topic of {bag} has the type {short_name(msg_type)}",
                       hint=f"its topics and types: catkinpy bag info {bag}")  # fmt: skip
    return text if raw else shown_definition(text, msg_type)


@msg_app.command("list")
def msg_list() -> None:
    """List the installed message types.

    Example: catkinpy msg list
    """
    from catkinpy.ros.messages.catalog import installed_interfaces

    print("\n".join(installed_interfaces()["msg"]))


@srv_app.command("show")
def srv_show(
    srv_type: str = typer.Argument(..., metavar="TYPE"),
    raw: bool = typer.Option(False, "-r", "--raw", help=RAW_HELP.format(kind=".srv")),
) -> None:
    """Print the request and response fields of a service type.

    Example: catkinpy srv show std_srvs/Trigger
    """
    from catkinpy.ros.messages.catalog import raw_definition, show_service

    print(raw_definition(srv_type, "srv") if raw else show_service(srv_type))


@srv_app.command("list")
def srv_list() -> None:
    """List the installed service types.

    Example: catkinpy srv list
    """
    from catkinpy.ros.messages.catalog import installed_interfaces

    print("\n".join(installed_interfaces()["srv"]))


HASH_NOTE = (
    "note: ROS 2 has no md5sum: this is the type's ROS 2 hash (RIHS01), which ROS 2 "
    "compares as ROS 1 compared md5sums"
)


def _add_common(app: typer.Typer, kind: str, example_type: str, example_pkg: str) -> None:
    """`package`, `packages` and `md5` of `kind` (msg or srv)."""

    @app.command("package")
    def package_types(
        package: str = typer.Argument(..., metavar="PKG", help="An installed package."),
    ) -> None:
        from catkinpy.ros.messages.catalog import package_interfaces

        print("\n".join(package_interfaces(package, kind)))

    package_types.__doc__ = (
        f"List the {kind} types of a package.\n\nExample: catkinpy {kind} package {example_pkg}"
    )

    @app.command("packages")
    def packages() -> None:
        from catkinpy.ros.messages.catalog import interface_packages

        print("\n".join(interface_packages(kind)))

    packages.__doc__ = (
        f"List the packages that define {kind} types.\n\nExample: catkinpy {kind} packages"
    )

    @app.command("md5")
    def md5(type_name: str = typer.Argument(..., metavar="TYPE")) -> None:
        from catkinpy.ros.messages.catalog import type_hash

        print(type_hash(type_name, kind))
        typer.echo(HASH_NOTE, err=True)

    md5.__doc__ = (
        f"Print the type's ROS 2 hash (RIHS01), where rosmsg printed an md5sum.\n\n"
        f"Example: catkinpy {kind} md5 {example_type}"
    )


_add_common(msg_app, "msg", "std_msgs/String", "std_msgs")
_add_common(srv_app, "srv", "std_srvs/Trigger", "std_srvs")


def register(root: typer.Typer) -> None:
    root.add_typer(msg_app, name="msg")
    root.add_typer(srv_app, name="srv")
