"""The tutorial checks' view of the graph: `python -m catkinpy.ros.tutorial_probe`.

A child process of `tutorial check`, started on the check's private
ROS_DOMAIN_ID (so the checking CLI itself never loads rclpy). It reads one
JSON request a line on stdin and answers each with one JSON line on stdout:

    {"op": "wait_node", "name": "/example_node", "timeout": 8}
    {"op": "node_endpoints", "name": "/example_node"}
    {"op": "topic", "name": "/example_node/brightness", "type": "std_msgs/msg/UInt8",
     "timeout": 5}
    {"op": "topic", "name": "/example_node/brightness", "type": "tutorial_msgs/msg/Brightness",
     "header_of": "/camera/rgb/image_raw", "timeout": 5}
    {"op": "param", "node": "/example_node", "name": "print_brightness", "timeout": 3}
    {"op": "set_param", "node": "/example_node", "name": "print_brightness", "value": true}
    {"op": "call", "name": "/example_node/saved_images", "type": "std_srvs/srv/Trigger",
     "timeout": 5}
    {"op": "ping", "node": "/example_node", "timeout": 1}
    {"op": "watch_saves", "folder": "/tmp/x/images", "camera": "/camera/rgb/image_raw",
     "count": 1, "last_save": 1234, "stall_frames": 1000, "timeout": 15,
     "saves_log": "/tmp/x/saves.log"}

Every answer has "ok" and, when not ok, "error" saying what was missing.
A request may carry "pid", the learner's node process: waiting then stops
as soon as that process has ended (its answer has "ended": true).
The graph, parameter, service and message-type code is catkinpy.ros's own
(graph/live.py, params/client.py, services/call.py, messages/catalog.py).
"""

from __future__ import annotations

import json
import os
import queue
import struct
import sys
import threading
import time
from collections import OrderedDict, deque
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from catkinpy.errors import RosError
from catkinpy.ros.tutorial_probe_robot import robot_settles


def _scalars(message: Any) -> dict[str, Any]:
    """The top-level bool/int/float/str fields of a message (an image's
    data stays out of the answer), and its header when it has one."""
    from catkinpy.ros.messages.convert import to_value

    values = to_value(message)
    kept = {k: v for k, v in values.items() if isinstance(v, bool | int | float | str)}
    if isinstance(values.get("header"), dict):
        kept["header"] = values["header"]
    return kept


def _stamp(message: Any) -> tuple[int, int] | None:
    header = getattr(message, "header", None)
    stamp = getattr(header, "stamp", None)
    if stamp is None:
        return None
    return (int(stamp.sec), int(stamp.nanosec))


# A message whose header is no image's proves something only once the
# probe's own camera subscription gets images too (the first messages may be
# of images sent before it was matched): this many messages that arrived
# after it had counted FRAMES_BEFORE images, none of a counted image, say
# the node does not copy the image's header (at 200 Hz: a twentieth of a second).
HEADER_EVIDENCE = 10
FRAMES_BEFORE = 3
FRAMES_KEPT = 4000  # image headers remembered: 20 s of the check's camera at 200 Hz
# A save whose line in image_saver's saves log has not come this long after
# its file: counted at the frame the probe had when the file appeared.
LOG_WAIT = 0.3


class Probe:
    def __init__(self) -> None:
        from catkinpy.ros.graph.live import Graph

        self.graph = Graph("tutorial_probe")  # its own context, no log file
        # Any: rclpy's own annotations are incomplete for mypy --strict.
        self.node: Any = self.graph.node
        self.frame_counts: dict[str, list[int]] = {}
        # The header stamps and frame_ids of the images counted, newest last.
        self.frame_headers: dict[str, deque[tuple[tuple[int, int], str]]] = {}
        self.frame_ordinals: dict[str, OrderedDict[tuple[int, int], int]] = {}  # stamp -> count

    def close(self) -> None:
        self.graph.close()

    def nodes(self) -> list[str]:
        return list(self.graph.snapshot().nodes)

    def _wait(self, condition: Callable[[], object], request: dict[str, Any]) -> bool:
        """Spin until `condition()`, the request's timeout, or the end of its pid."""
        self.graph.wait_until(lambda: condition() or request_ended(request), _timeout(request))
        return bool(condition())

    def wait_node(self, request: dict[str, Any]) -> dict[str, Any]:
        name = request["name"]
        found = self._wait(lambda: name in self.nodes(), request)
        return {"ok": found, "nodes": self.nodes(), "error": None if found else "not found",
                "ended": request_ended(request)}  # fmt: skip

    def node_endpoints(self, request: dict[str, Any]) -> dict[str, Any]:
        namespace, _, base = str(request["name"]).rpartition("/")
        namespace = namespace or "/"
        try:
            subs = self.node.get_subscriber_names_and_types_by_node(base, namespace)
            pubs = self.node.get_publisher_names_and_types_by_node(base, namespace)
            services = self.node.get_service_names_and_types_by_node(base, namespace)
            clients = self.node.get_client_names_and_types_by_node(base, namespace)
        except Exception as error:  # noqa: BLE001 - node gone: say so
            return {"ok": False, "error": str(error)}
        return {
            "ok": True,
            "subscriptions": dict(subs),
            "publishers": dict(pubs),
            "services": dict(services),
            "clients": dict(clients),
        }

    def topic(self, request: dict[str, Any]) -> dict[str, Any]:
        """A message of the topic; with "header_of" (a camera topic), one
        whose header is that of an image the camera sent, if one comes."""
        from catkinpy.ros.messages.catalog import message_class

        camera = request.get("header_of")
        frames = self._frame_counter(str(camera)) if camera else [0]
        if request.get("count_frames"):  # the camera's frames counted from now on
            self._frame_counter(str(request["name"]))
        received: list[Any] = []
        late = [0]  # messages that arrived once FRAMES_BEFORE images were counted

        def arrived(message: Any) -> None:
            received.append(message)
            late[0] += frames[0] >= FRAMES_BEFORE

        subscription = self.node.create_subscription(
            message_class(request["type"]), request["name"], arrived, 10
        )
        try:
            got = self._wait(lambda: bool(received), request)
            if got and camera:
                self._wait(
                    lambda: late[0] >= HEADER_EVIDENCE
                    or self._image_header(received, str(camera)) is not None,
                    request,
                )
        finally:
            self.node.destroy_subscription(subscription)
        if not got:
            topics = self.graph.snapshot().topics
            return {"ok": False, "error": "no message", "topics": topics,
                    "ended": request_ended(request)}  # fmt: skip
        answer: dict[str, Any] = {"ok": True, "message": _scalars(received[0]),
                                  "count": len(received)}  # fmt: skip
        if camera:
            matching = self._image_header(received, str(camera))
            answer["image_header"] = matching is not None
            if matching is not None:
                answer["message"] = _scalars(matching)
            headers = self.frame_headers.get(str(camera))
            answer["camera_frame_id"] = headers[-1][1] if headers else None
        return answer

    def _image_header(self, received: list[Any], camera: str) -> Any:
        """The first message of `received` whose header (stamp and frame_id)
        is that of an image of `camera`, or None."""
        headers = set(self.frame_headers.get(camera, ()))
        for message in received:
            stamp = _stamp(message)
            if stamp is not None and (stamp, str(message.header.frame_id)) in headers:
                return message
        return None

    def _params(self, request: dict[str, Any]) -> Any:
        """A ParamClient once discovery shows the node's parameter services
        (a ParamClient works on the graph as it is when created)."""
        from catkinpy.ros.params.client import ParamClient

        service = f"{str(request['node']).rstrip('/')}/list_parameters"
        self._wait(lambda: service in self.graph.snapshot().services, request)
        return ParamClient(self.graph)

    def param(self, request: dict[str, Any]) -> dict[str, Any]:
        node, name = request["node"], request["name"]
        params = self._params(request)
        try:
            names = params.names_of([node]).get(node)
            if names is None:
                return {"ok": False, "error": "no parameter services", "names": []}
            if name not in names:
                return {"ok": False, "error": "not declared", "names": names}
            value = params.values_of({node: [name]})[node][name]
        except RosError as error:
            return {"ok": False, "error": error.message, "names": []}
        return {"ok": True, "value": value}

    def set_param(self, request: dict[str, Any]) -> dict[str, Any]:
        node = str(request["node"])
        params = self._params(request)
        try:
            params.set_many({f"{node.rstrip('/')}/{request['name']}": request["value"]})
        except RosError as error:
            return {"ok": False, "error": error.message}
        return {"ok": True, "error": None}

    def call(self, request: dict[str, Any]) -> dict[str, Any]:
        from catkinpy.ros.messages.catalog import service_class
        from catkinpy.ros.services.call import call

        srv = service_class(request["type"])
        try:
            reply = call(
                self.graph, request["name"], srv, srv.Request(), _timeout(request),
                abandon=lambda: request_ended(request),
            )  # fmt: skip
        except RosError as error:
            services = self.graph.snapshot().services
            return {"ok": False, "error": error.message, "services": services,
                    "ended": request_ended(request)}  # fmt: skip
        return {"ok": True, "response": _scalars(reply)}

    def ping(self, request: dict[str, Any]) -> dict[str, Any]:
        """Whether the node answers a request of its own parameter services:
        a node whose only thread is stuck in a callback answers none."""
        from catkinpy.ros.services.call import ping

        try:
            return {"ok": True, "ms": ping(self.graph, request["node"], _timeout(request))}
        except RosError as error:
            return {"ok": False, "error": error.message}

    def _frame_counter(self, topic: str) -> list[int]:
        """A count of the images on `topic`, kept from its first use on (a
        subscription made per request would miss the frames while it is
        being matched). The images are taken serialized and only their
        header is read: converting each 900 KB frame to Python made the
        probe fall behind the camera on a busy machine and lose frames from
        the camera's 10-deep queue (87 counted where the node had counted
        100+, once in a full run)."""
        from catkinpy.ros.messages.catalog import message_class
        from catkinpy.ros.messages.cdr_header import header_frame_id, header_stamp

        if topic not in self.frame_counts:
            count = [0]
            headers: deque[tuple[tuple[int, int], str]] = deque(maxlen=FRAMES_KEPT)
            self.frame_headers[topic] = headers
            ordinals: OrderedDict[tuple[int, int], int] = OrderedDict()
            self.frame_ordinals[topic] = ordinals

            def counted(data: bytes) -> None:
                count[0] += 1
                try:
                    stamp = header_stamp(data)
                    headers.append((stamp, header_frame_id(data)))
                except (ValueError, struct.error):
                    return  # no header: counted, never matched against a node's
                ordinals[stamp] = count[0]
                if len(ordinals) > FRAMES_KEPT:
                    ordinals.popitem(last=False)

            # Deep enough that frames arriving between two requests wait to be counted.
            self.node.create_subscription(
                message_class("sensor_msgs/msg/Image"), topic, counted, 100, raw=True
            )
            self.frame_counts[topic] = count
        return self.frame_counts[topic]

    def watch_saves(self, request: dict[str, Any]) -> dict[str, Any]:
        """Count the camera's frames while image files appear in `folder`:
        the frame count (since the first request) at each new file, until
        `count` new files, `stall_frames` frames after the last one (at
        `last_save`, when there was one), or `timeout`. With `logged_from`,
        the saves are the lines of the saves log from that one on, made
        before the request too (a node run kept from an earlier step's check)."""
        count, stall = int(request["count"]), int(request["stall_frames"])
        camera = str(request["camera"])
        frames = self._frame_counter(camera)
        if request.get("logged_from") is not None:
            return self._logged_saves(request, frames, count, stall)
        folder = str(request["folder"])
        ordinals = self.frame_ordinals[camera]
        log = request.get("saves_log")
        start = frames[0]
        before = {name for name in os.listdir(folder) if not name.startswith(".")}
        logged_before = len(_saves_logged(log))
        saves: list[int] = []
        first_seen: list[tuple[float, int]] = []  # each new file: when, and the count then

        def done() -> bool:
            files = {name for name in os.listdir(folder) if not name.startswith(".")}
            new = len(files - before)
            while len(first_seen) < new:
                first_seen.append((time.monotonic(), frames[0]))
            stamps = _saves_logged(log)[logged_before:] if len(saves) < new else []
            # A save is counted at the camera frame it saved (its stamp, from
            # image_saver's log), however late its file came; without its line,
            # at the frame count when the file appeared.
            while len(saves) < new:
                seen_at, count_then = first_seen[len(saves)]
                if len(saves) < len(stamps):
                    saves.append(ordinals.get(stamps[len(saves)], count_then))
                elif log is None or time.monotonic() - seen_at > LOG_WAIT:
                    saves.append(count_then)
                else:
                    break
            last = saves[-1] if saves else request.get("last_save")
            return len(saves) >= count or (last is not None and frames[0] - int(last) > stall)

        self._wait(done, request)
        return {"ok": True, "saves": saves, "start": start, "frames": frames[0],
                "before": len(before), "ended": request_ended(request)}  # fmt: skip


    def _logged_saves(
        self, request: dict[str, Any], frames: list[int], count: int, stall: int
    ) -> dict[str, Any]:
        """watch_saves by the saves log alone: each line from `logged_from`
        on is a save, counted at the frame it saved. Saves of frames from
        before the probe counted any are left out ("before": how many): the
        node may have started before the probe and saved already."""
        ordinals = self.frame_ordinals[str(request["camera"])]
        first = int(request["logged_from"])
        saves: list[int] = []
        before = [0]

        def done() -> bool:
            stamps = _saves_logged(request.get("saves_log"))[first + before[0] + len(saves):]
            for stamp in stamps:
                if len(saves) >= count:
                    break
                ordinal = _ordinal(ordinals, stamp)
                if ordinal is None:
                    break  # a frame not counted yet: its line again at the next look
                if ordinal < 0 and not saves:
                    before[0] += 1  # a frame from before the probe counted
                else:
                    saves.append(max(ordinal, 0))
            last = saves[-1] if saves else request.get("last_save")
            return len(saves) >= count or (last is not None and frames[0] - int(last) > stall)

        self._wait(done, request)
        return {"ok": True, "saves": saves, "frames": frames[0], "before": before[0],
                "ended": request_ended(request)}  # fmt: skip


def _ordinal(ordinals: Mapping[tuple[int, int], int], stamp: tuple[int, int]) -> int | None:
    """The count of the camera's frame with `stamp`: -1 for a frame from
    before the first one counted, None for one newer than the last one
    counted (not counted yet); a frame the probe lost (the camera's queue is
    10 deep) counts as the next one it has."""
    if stamp in ordinals:
        return ordinals[stamp]
    if not ordinals or stamp > max(ordinals):
        return None
    later = [count for counted, count in ordinals.items() if counted > stamp]
    return min(later) if stamp > min(ordinals) else -1


def _saves_logged(path: object) -> list[tuple[int, int]]:
    """The frame stamps in image_saver's saves log (FILE SEC NANOSEC lines),
    in order; none when there is no log (yet)."""
    if not path:
        return []
    try:
        with open(str(path), encoding="utf-8") as log:
            lines = log.read().split("\n")[:-1]  # the last one may still be being written
    except OSError:
        return []
    stamps = []
    for line in lines:
        words = line.rsplit(" ", 2)
        if len(words) == 3 and words[1].isdigit() and words[2].isdigit():
            stamps.append((int(words[1]), int(words[2])))
    return stamps


def _timeout(request: dict[str, Any]) -> float:
    return float(request.get("timeout", 5.0))


def request_ended(request: dict[str, Any]) -> bool:
    """Whether the request's "pid" (when it has one) has ended."""
    from catkinpy.ros.dds.procfs import alive

    pid = request.get("pid")
    return isinstance(pid, int) and not alive(pid)


OPS: dict[str, Callable[[Probe, dict[str, Any]], dict[str, Any]]] = {
    "wait_node": Probe.wait_node,
    "node_endpoints": Probe.node_endpoints,
    "topic": Probe.topic,
    "param": Probe.param,
    "set_param": Probe.set_param,
    "call": Probe.call,
    "ping": Probe.ping,
    "watch_saves": Probe.watch_saves,
    "robot_settles": robot_settles,  # the simulated ROSbot (tutorial_probe_robot.py)
}


def handle(probe: Probe, request: dict[str, Any]) -> dict[str, Any]:
    op = OPS.get(str(request.get("op")))
    if op is None:
        return {"ok": False, "error": f"unknown op {request.get('op')!r}"}
    return op(probe, request)


def _requests(probe: Probe) -> Iterator[str]:
    """The request lines on stdin as they come, the probe's node spinning
    meanwhile: the camera's frames are counted between requests too (a
    probe blocked on stdin lost frames from the camera's 10-deep queue, and
    a node run kept from an earlier step's check saves some of them)."""
    lines: queue.SimpleQueue[str | None] = queue.SimpleQueue()
    wake = probe.node.create_guard_condition(lambda: None)

    def read() -> None:
        for line in sys.stdin:
            lines.put(line)
            wake.trigger()
        lines.put(None)
        wake.trigger()

    threading.Thread(target=read, name="requests", daemon=True).start()
    while True:
        probe.graph.wait_until(lambda: not lines.empty(), None)
        line = lines.get()
        if line is None:
            return
        yield line


def main() -> int:
    started = time.monotonic()
    probe = Probe()
    print(json.dumps({"ok": True, "ready": True, "s": time.monotonic() - started}), flush=True)
    try:
        for line in _requests(probe):
            if not line.strip():
                continue
            request = json.loads(line)
            if request.get("op") == "quit":
                break
            try:
                answer = handle(probe, request)
            except Exception as error:  # noqa: BLE001 - report, keep serving
                answer = {"ok": False, "error": f"{type(error).__name__}: {error}"}
            print(json.dumps(answer, default=str), flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        probe.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
