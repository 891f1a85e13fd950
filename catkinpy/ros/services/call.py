"""`service call` and `node ping`: a request and its round trip."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.graph.live import Graph, resolve_name
from catkinpy.ros.messages.catalog import service_class
from catkinpy.ros.messages.convert import fill_message


def call(
    graph: Graph,
    service: str,
    srv_type: Any,
    request: Any,
    timeout: float,
    abandon: Callable[[], bool] | None = None,
) -> Any:
    """The response of `service` to `request`; RosError on timeout, or as
    soon as `abandon()` is true (e.g. the server's process ended)."""
    give_up = abandon or (lambda: False)
    client = graph.service_client(srv_type, service)
    try:
        if not graph.wait_until(lambda: client.service_is_ready() or give_up(), timeout) or (
            not client.service_is_ready()
        ):
            raise RosError(
                f"service [{service}] did not become available within {timeout:.1f} s",
                hint="check that the node serving it is running: catkinpy service info " + service,
            )
        future = client.call_async(request)
        # A server whose process ended while answering leaves the graph: say so at once.
        def server_gone() -> bool:
            return not client.service_is_ready()

        answered = graph.wait_until(lambda: future.done() or server_gone() or give_up(), timeout)
        if not answered or (not future.done() and not server_gone()):
            raise RosError(
                f"no response from [{service}] within {timeout:.1f} s",
                hint="the node serving it may be busy or stuck",
            )
        if not future.done():
            raise RosError(
                f"the node serving [{service}] ended before it answered",
                hint="its output says why (an error in its service callback?)",
            )
        return future.result()
    finally:
        graph.release_client(client)


def _service_type(graph: Graph, name: str) -> tuple[str, str]:
    """(service, ROS 2 type) as soon as discovery shows the service: a call
    needs its server, not the whole graph settled (~0.5 s less). When the
    settled graph has no such service, the unknown-name error comes then,
    not after the settling deadline."""
    service = resolve_name(name)

    def known() -> list[str] | None:
        return dict(graph.node.get_service_names_and_types()).get(service)

    settled = graph.settle(until=known)
    types = known()
    if types:
        return service, types[0]
    from catkinpy.ros.graph.view import view_of

    return view_of(graph, settled=settled).find_service(name)


def call_service(
    graph: Graph, name: str, values: Any, *, timeout: float = 5.0
) -> tuple[str, Any, Any]:
    """(service, request, response) for a call of `name` with request fields
    `values`; the request is built (and checked) before calling."""
    service, ros2_type = _service_type(graph, name)
    srv = service_class(ros2_type)
    request = fill_message(srv.Request, values)
    return service, request, call(graph, service, srv, request, timeout)


def ping(graph: Graph, node: str, timeout: float = 3.0) -> float:
    """Round trip in ms of the node's `get_parameters` service (ROS 2 nodes
    have no ping; every rclpy/rclcpp node serves its parameter services)."""
    from rcl_interfaces.srv import GetParameters

    service = node.rstrip("/") + "/get_parameters"
    client = graph.service_client(GetParameters, service)
    try:
        if not graph.wait_until(client.service_is_ready, timeout):
            raise RosError(
                f"cannot ping [{node}]: it serves no {service}",
                hint="nodes started with parameter services disabled cannot be pinged",
            )
        start = time.perf_counter()
        future = client.call_async(GetParameters.Request(names=[]))
        if not graph.wait_until(future.done, timeout):
            raise RosError(f"connection to [{node}] timed out")
        return (time.perf_counter() - start) * 1000.0
    finally:
        graph.release_client(client)
