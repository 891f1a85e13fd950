"""`param list/get/set/dump/load/delete` on live nodes' parameters.

Each node serves rcl_interfaces' parameter services (`<node>/list_parameters`,
`get_parameters`, `set_parameters`, `describe_parameters`); a round trip is
1-2 ms. Requests to several nodes go out together and are awaited together,
so `param list` over the whole graph costs about one round trip.
Name mapping (ROS 1 tree <-> per-node dotted names) is in names.py.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.graph.live import Graph, Snapshot
from catkinpy.ros.params.names import (
    RCLPY_OWN,
    ParamTarget,
    global_param,
    matches_prefix,
    nest,
    nodes_under,
    normalize,
    ros1_param_name,
    split_name,
)
from catkinpy.ros.params.resend import wait_for_answers
from catkinpy.ros.params.values import to_python
from catkinpy.suggest import suggestion

CALL_TIMEOUT = 3.0
NODE_WAIT = 2.5
# Asking many nodes at once: one that does not answer by then is skipped.
BULK_TIMEOUT = 1.5

def _close(word: str, candidates: Iterable[str]) -> str | None:
    return suggestion(word, candidates, paths=True)


def param_server_node() -> str:
    """The node that holds a launch's global parameters (server.py)."""
    from catkinpy.ros.params.server import NODE_FQN

    return NODE_FQN


class ParamClient:
    """Parameter services of the graph's nodes, for one command."""

    def __init__(self, graph: Graph) -> None:
        self.graph = graph
        self._clients: dict[str, Any] = {}
        # Nodes that did not answer a request to many nodes (skipped, not fatal).
        self.silent: list[str] = []
        self._take(graph.settle())

    def _take(self, snapshot: Snapshot) -> None:
        self.services = snapshot.services
        self.server: str | None = param_server_node()
        if f"{self.server}/get_parameters" not in self.services:
            self.server = None
        self.nodes = [n for n in snapshot.nodes if n != param_server_node()]

    def _wait_for_owner(self, name: str) -> ParamTarget | None:
        """The owner of `name`, waiting up to NODE_WAIT for it to be
        discovered: a CLI that just joined may not see every node yet."""

        def found() -> bool:
            self._take(self.graph.snapshot())
            return split_name(name, self.nodes) is not None

        if split_name(name, self.nodes) is None:
            self.graph.wait_until(found, NODE_WAIT)
        return split_name(name, self.nodes)

    # ------------------------------------------------------------ services

    def _calls(self, requests: list[tuple[str, str, Any]], tolerant: bool = False) -> list[Any]:
        """Responses to (node, service suffix, request) triples, sent at once.
        `tolerant`: a node that does not answer (stopped, or not spinning)
        gets None and is remembered in `silent`, instead of failing all."""
        from rcl_interfaces import srv

        kinds = {
            "list_parameters": srv.ListParameters,
            "get_parameters": srv.GetParameters,
            "set_parameters": srv.SetParameters,
            "set_parameters_atomically": srv.SetParametersAtomically,
            "describe_parameters": srv.DescribeParameters,
        }
        clients = []
        for node, suffix, _request in requests:
            service = f"{node.rstrip('/')}/{suffix}"
            if service not in self._clients:
                self._clients[service] = self.graph.service_client(kinds[suffix], service)
            clients.append((service, self._clients[service]))
        timeout = BULK_TIMEOUT if tolerant else CALL_TIMEOUT
        self.graph.wait_until(lambda: all(c.service_is_ready() for _s, c in clients), timeout)
        late = [s for s, c in clients if not c.service_is_ready()]
        if late and not tolerant:
            raise RosError(
                f"no answer from {', '.join(late)} within {timeout:.0f} s",
                hint="the node may have stopped: catkinpy node list",
            )
        sends = [
            [c.call_async(r)] if c.service_is_ready() else []
            for (_s, c), (_n, _x, r) in zip(clients, requests, strict=True)
        ]
        wait_for_answers(self.graph, clients, requests, sends, timeout)
        results = []
        for (node, _x, _r), sent in zip(requests, sends, strict=True):
            future = next((f for f in sent if f.done()), sent[0] if sent else None)
            for other in sent:
                if other is not future:
                    other.cancel()  # its answer, if it comes, is dropped
            if future is not None and future.done():
                results.append(future.result())
                continue
            if not tolerant:
                raise RosError(
                    f"node [{node}] did not answer a parameter request within {timeout:.0f} s",
                    hint="the node may be busy or stuck",
                )
            if future is not None:
                future.cancel()
            if node not in self.silent:
                self.silent.append(node)
            results.append(None)
        return results

    def serves_params(self, node: str) -> bool:
        return f"{node.rstrip('/')}/list_parameters" in self.services

    # ------------------------------------------------------------ reading

    def names_of(self, nodes: list[str]) -> dict[str, list[str]]:
        """Every node's parameter names (dotted), sorted."""
        from rcl_interfaces.srv import ListParameters

        asked = [n for n in nodes if self.serves_params(n)]
        replies = self._calls(
            [(n, "list_parameters", ListParameters.Request()) for n in asked],
            tolerant=len(asked) > 1,
        )
        return {
            n: sorted(r.result.names)
            for n, r in zip(asked, replies, strict=True)
            if r is not None
        }

    def values_of(self, wanted: Mapping[str, list[str]]) -> dict[str, dict[str, Any]]:
        """{node: {param: value}} for the given names of each node."""
        from rcl_interfaces.srv import GetParameters

        asked = [(n, names) for n, names in wanted.items() if names]
        replies = self._calls(
            [(n, "get_parameters", GetParameters.Request(names=names)) for n, names in asked],
            tolerant=len(asked) > 1,
        )
        return {
            n: {p: to_python(v) for p, v in zip(names, r.values, strict=True)}
            for (n, names), r in zip(asked, replies, strict=True)
            if r is not None
        }

    def _owned(self, node: str) -> list[str] | None:
        names = self.names_of([node]).get(node)
        if names is not None and node == self.server:
            names = [n for n in names if n not in RCLPY_OWN]
        return names

    def all_names(self) -> list[str]:
        """Every parameter as a ROS 1 name (`/node/param`, globals `/foo`), sorted."""
        owners = self.nodes + ([self.server] if self.server else [])
        names: list[str] = []
        for node, params in self.names_of(owners).items():
            base = "/" if node == self.server else node
            own = [p for p in params if base != "/" or p not in RCLPY_OWN]
            names += [ros1_param_name(base, p) for p in own]
        return sorted(names)

    def resolve(self, name: str) -> ParamTarget:
        """The node holding ROS 1 name `name` (globals: the parameter server)."""
        full = normalize(name)
        target = split_name(full, self.nodes)
        if target is not None:
            return target
        if self.server is not None:
            held = self.names_of([self.server]).get(self.server, [])
            if any(matches_prefix(p, global_param(full)) for p in held):
                return ParamTarget(self.server, global_param(full))
        target = self._wait_for_owner(full)
        if target is not None:
            return target
        if self.server is not None:
            return ParamTarget(self.server, global_param(full))
        first = "/" + full.strip("/").split("/")[0]
        hint = _close(first, self.nodes) if full.count("/") > 1 else None
        hint = hint or _close(full, self.nodes)
        raise RosError(
            f"no running node holds parameter [{full}]"
            + ("" if full.count("/") < 2 else f" (no node [{first}])"),
            hint=hint
            or "list the nodes: catkinpy node list (global parameters need a running launch)",
        )

    def get(self, name: str) -> Any:
        """The value of `name`, or the nested tree of a node or namespace."""
        full = normalize(name)
        if full == "/" or (split_name(full, self.nodes) is None and nodes_under(full, self.nodes)):
            return self.tree(full)
        target = self.resolve(full)
        names = self._owned(target.node)
        if names is None:
            raise RosError(f"node [{target.node}] serves no parameters")
        inside = [p for p in names if matches_prefix(p, target.param)]
        if not inside:
            raise self._unknown(target, names)
        flat = self.values_of({target.node: inside})[target.node]
        return nest(flat, target.param)

    def tree(self, namespace: str = "/") -> dict[str, Any]:
        """All parameters under `namespace` as rosparam dumps them: nested by
        name, keys without the leading `/`."""
        full = normalize(namespace)
        target = split_name(full, self.nodes)
        if target is not None:
            result = self.get(full)
            return result if isinstance(result, dict) else {target.param: result}
        nodes = nodes_under(full, self.nodes)
        owners = nodes + ([self.server] if self.server and full == "/" else [])
        names = {
            n: [p for p in params if n != self.server or p not in RCLPY_OWN]
            for n, params in self.names_of(owners).items()
        }
        values = self.values_of(names)
        flat: dict[str, Any] = {}
        for node, params in values.items():
            base = "/" if node == self.server else node
            for param, value in params.items():
                flat[ros1_param_name(base, param)[1:].replace("/", ".")] = value
        if not owners and full != "/":
            if self.server is not None:  # a global namespace, e.g. /robot
                held = self.get(full)
                return held if isinstance(held, dict) else {full.rsplit("/", 1)[-1]: held}
            raise RosError(
                f"no node or parameter under [{full}]",
                hint=_close(full, self.nodes)
                or "list the nodes: catkinpy node list (to write a file, name it FILE.yaml)",
            )
        prefix = full.strip("/").replace("/", ".")
        return dict(nest(flat, prefix)) if prefix else dict(nest(flat))

    def _unknown(self, target: ParamTarget, names: list[str]) -> RosError:
        base = "/" if target.node == self.server else target.node
        wanted = ros1_param_name(base, target.param)
        known = [ros1_param_name(base, p) for p in names]
        return RosError(
            f"parameter [{wanted}] is not set",
            hint=_close(wanted, known) or f"list them: catkinpy param list {base}",
        )

    # ------------------------------------------------------------ writing

    def set_many(self, values: Mapping[str, Any]) -> list[str]:
        """Set each ROS 1 name to its value; returns the names set."""
        by_node: dict[str, dict[str, Any]] = {}
        for name, value in values.items():
            target = self.resolve(name)
            if not target.param:
                raise RosError(
                    f"[{normalize(name)}] is a node, not a parameter",
                    hint=f"set one of its parameters: catkinpy param set {target.node}/NAME VALUE",
                )
            by_node.setdefault(target.node, {})[target.param] = value
        from catkinpy.ros.params.setting import set_by_node

        set_by_node(self, by_node)
        return [normalize(n) for n in values]

    def _descriptors(self, node: str, names: list[str]) -> dict[str, Any]:
        from rcl_interfaces.srv import DescribeParameters

        (reply,) = self._calls(
            [(node, "describe_parameters", DescribeParameters.Request(names=names))]
        )
        return {d.name: d for d in reply.descriptors}

    def delete(self, name: str) -> None:
        """Undeclare a parameter (nodes refuse for statically typed ones)."""
        from rcl_interfaces.msg import Parameter as ParameterMsg
        from rcl_interfaces.srv import SetParameters

        target = self.resolve(name)
        names = self._owned(target.node) or []
        if target.param not in names:
            raise self._unknown(target, names)
        unset = ParameterMsg(name=target.param)  # value type 0: PARAMETER_NOT_SET
        (reply,) = self._calls(
            [(target.node, "set_parameters", SetParameters.Request(parameters=[unset]))]
        )
        result = reply.results[0]
        if not result.successful:
            hint = None
            if "Static" in result.reason or "static" in result.reason:
                hint = "the node declared it with a fixed type; it can only be changed, not deleted"
            raise RosError(
                f"node [{target.node}] refused to delete [{target.param}]: {result.reason}",
                hint=hint,
            )
