"""What every bundled node (camera, image_saver) shares: a quiet end on
Ctrl-C and SIGTERM at any moment, one clear line for a bad configuration,
and parameters that accept ROS 1 typing and changes at runtime.

Import this module FIRST in a node file (before rclpy): importing it installs
signal handlers so that a signal arriving while rclpy and the message
packages are still loading (a few hundred ms) ends the process with status 0
instead of a traceback (SIGINT) or death by signal (SIGTERM). `run` then
hands the signals to rclpy.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from collections.abc import Callable, Iterable
from types import FrameType
from typing import TYPE_CHECKING, Any, NoReturn

if TYPE_CHECKING:
    from rclpy.executors import Executor
    from rclpy.node import Node
    from rclpy.parameter import Parameter


class NodeConfigError(Exception):
    """A parameter or argument the node cannot work with; `run` prints it as
    one line `<program>: error: <message>` and exits 1."""


def _exit_quietly(signum: int, frame: FrameType | None) -> NoReturn:
    # Nothing to tidy while modules load (no DDS participant yet), and an
    # exception raised here could land in importlib's internals, which
    # ignore it: leave at once.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def install_quiet_signals() -> None:
    """SIGINT/SIGTERM → exit 0 at once, until `run` hands signals to rclpy."""
    signal.signal(signal.SIGINT, _exit_quietly)
    signal.signal(signal.SIGTERM, _exit_quietly)


install_quiet_signals()


def run(make_node: Callable[[], Node], program: str) -> NoReturn:
    """Init rclpy with this process's arguments, create the node and spin it
    until Ctrl-C or SIGTERM (exit 0). A NodeConfigError or bad arguments
    print one line on stderr and exit 1."""
    import rclpy
    from rclpy.exceptions import NotInitializedException
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.utilities import ok

    # rclpy.init() installs its own handlers, which shut ROS down from a thread
    # of rclpy's, and chains to the ones before. Ours only note the signal: a
    # KeyboardInterrupt, raised wherever the main thread is, can strike inside
    # rclpy's code and fail there (a traceback after 4 of 250 Ctrl-Cs of a
    # subscribing node). A signal before rclpy's handlers are in place is
    # acted on once rclpy.init returns.
    stops: list[int] = []

    def note_stop(signum: int, frame: FrameType | None) -> None:
        stops.append(signum)

    signal.signal(signal.SIGINT, note_stop)
    signal.signal(signal.SIGTERM, note_stop)
    try:
        rclpy.init(args=sys.argv)
    except (RuntimeError, ValueError) as error:
        first_line = (str(error).strip().splitlines() or ["invalid arguments"])[0]
        first_line = first_line.split(", at /")[0]  # drop rcl's source locations
        print(f"{program}: error: invalid arguments: {first_line}", file=sys.stderr)
        sys.exit(1)
    if stops:
        _shutdown()
        sys.exit(0)

    def report_unless_stopping(unraisable: Any) -> None:
        # A stop while rclpy builds the executor can leave a half-made one
        # whose __del__ fails: no traceback for that once we are stopping.
        if ok():
            sys.__unraisablehook__(unraisable)

    sys.unraisablehook = report_unless_stopping
    node: Node | None = None
    try:
        executor = SingleThreadedExecutor()
        _watch_for_stuck_shutdown(executor, stops)
        node = make_node()
        executor.add_node(node)
        executor.spin()
    except NodeConfigError as error:
        print(f"{program}: error: {error}", file=sys.stderr)
        _shutdown()
        sys.exit(1)
    except ExternalShutdownException:
        pass
    except (NotInitializedException, RuntimeError):
        # A stop signal just after rclpy.init makes rclpy refuse to create the
        # node (NotInitializedException); one while the node is being created
        # (or publishes) fails that ROS call with an RCLError ("context is not
        # valid"): a quiet end either way.
        if ok():
            raise
    finally:
        _shutdown()
    _exit_at_once(node)


STUCK_SHUTDOWN = 5.0
SHUTDOWN_POLL = 0.1


def _watch_for_stuck_shutdown(executor: Executor, stops: list[int]) -> None:
    """Once a stop signal has shut the context down, wake the executor until
    it notices, and end the process within STUCK_SHUTDOWN seconds even if
    the ROS teardown hangs. A stop noted (`stops`, by run's handler) while
    the context still runs is acted on too: once in CI a camera sent
    SIGTERM 0.3 s into its start published on for 10 s (the signal reached
    a handler that shut nothing down, e.g. rclpy's, installed by rclpy.init
    before the context it shuts down exists).

    rclpy's signal handling can lose the executor's wake-up: the context is
    shut down just after the executor checked it, and the executor goes back
    to rcl_wait with nothing left to wake it (seen about 1 SIGTERM in 30 on a
    loaded machine: the camera, whose executor serves only parameter
    services, then sat in rcl_wait until this watch ended it with os._exit,
    without telling the graph it left)."""
    import threading

    from rclpy.utilities import ok

    def watch() -> None:
        pause = threading.Event()
        while ok() and not stops:
            pause.wait(SHUTDOWN_POLL)
        if ok():
            _shutdown()
        deadline = time.monotonic() + STUCK_SHUTDOWN
        while time.monotonic() < deadline:
            try:
                executor.wake()
            except Exception:  # noqa: BLE001 - the executor is being torn down
                pass
            pause.wait(SHUTDOWN_POLL)
        os._exit(0)

    threading.Thread(target=watch, name="stuck-shutdown-watch", daemon=True).start()


def _shutdown() -> None:
    from rclpy.utilities import try_shutdown

    try:
        try_shutdown()
    except RuntimeError:
        # rclpy's signal handler shuts the context down from its own thread,
        # outside try_shutdown's lock: both can try at the same moment.
        pass


def _exit_at_once(node: Node | None) -> NoReturn:
    """Exit 0 without the interpreter's teardown of every module, which takes
    ~0.2 s here and over 1 s on a busy machine. The ROS side is torn down
    first: destroying the node (the context's last) deletes the DDS
    participant, so other nodes see it leave at once."""
    if node is not None:
        try:
            node.destroy_node()  # type: ignore[no-untyped-call]
        except RuntimeError:
            pass
    else:
        sys.exit(0)  # something half-made may hold a participant: the slow, full exit
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def declare(node: Node, name: str, default: Any, description: str) -> Any:
    """Declare `name` accepting any type, as ROS 1 did (`_rate:=30` is an
    int for a float parameter) and return its value, converted to the type
    of `default` (NodeConfigError when that is impossible)."""
    from catkinpy.ros.params.ros1_types import declare_dynamic

    value = declare_dynamic(node, name, default, description)
    return convert(name, value, type(default))


def convert(name: str, value: object, kind: type) -> Any:
    """`value` as a `kind` (bool, int, float or str), the ROS 1 way."""
    from catkinpy.ros.params.ros1_types import as_bool, as_float, as_int, as_str

    converters: dict[type, Callable[[object, str], Any]] = {
        bool: as_bool,
        int: as_int,
        float: as_float,
        str: as_str,
    }
    try:
        return converters[kind](value, name)
    except ValueError as error:
        raise NodeConfigError(str(error)) from None


def on_parameter_change(
    node: Node,
    defaults: dict[str, Any],
    apply: Callable[[dict[str, Any]], None],
) -> None:
    """Call `apply({name: converted value})` when parameters in `defaults` are
    set at runtime (`catkinpy param set`), each converted to the type of its
    default. A deleted one (`catkinpy param delete`) reads as its default, as
    in ROS 1: rclpy undeclares it and `apply` gets the default. If a value
    cannot be converted or `apply` raises NodeConfigError, the change is
    refused with that reason and the node keeps its current settings."""
    from rcl_interfaces.msg import SetParametersResult
    from rclpy.parameter import Parameter

    def callback(parameters: Iterable[Parameter]) -> SetParametersResult:
        changes: dict[str, Any] = {}
        try:
            for parameter in parameters:
                if parameter.name not in defaults:
                    continue
                default = defaults[parameter.name]
                if parameter.type_ == Parameter.Type.NOT_SET:  # a delete
                    changes[parameter.name] = default
                else:
                    changes[parameter.name] = convert(
                        parameter.name, parameter.value, type(default)
                    )
            if changes:
                apply(changes)
        except NodeConfigError as error:
            return SetParametersResult(successful=False, reason=str(error))
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(callback)


def logger(node: Node) -> Any:
    """The node's logger (RcutilsLogger has no type hints in rclpy 7)."""
    return node.get_logger()  # type: ignore[no-untyped-call]


class OnceLog:
    """Logs each distinct problem once (a folder that stays unwritable should
    not print a line for every frame)."""

    def __init__(self, node: Node) -> None:
        self._node = node
        self._seen: set[str] = set()

    def error(self, message: str) -> None:
        if message not in self._seen:
            self._seen.add(message)
            logger(self._node).error(message)

    def warning(self, message: str) -> None:
        if message not in self._seen:
            self._seen.add(message)
            logger(self._node).warning(message)


def stop_spinning() -> None:
    """End the node's spin from one of its callbacks: `run` then exits with
    status 0 (for nodes that do a job and end, like rosbot_description's
    picture)."""
    _shutdown()
