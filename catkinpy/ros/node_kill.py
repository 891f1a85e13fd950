"""`node kill`: end a running node's process (ROS 2 has no remote shutdown).

Which process hosts a node? Fast DDS (2.14) builds each participant's GUID
prefix as: bytes 0-1 vendor (01 0f), 2-3 host id, 4-5 the process id's low
16 bits (little endian), 6-7 random per process, 8-11 participant counter.
rclpy exposes endpoint GIDs (`get_publishers_info_by_topic(...)
.endpoint_gid`, whose first 12 bytes are that prefix), and every node
publishes /rosout and /parameter_events. So the pid is known modulo 65536,
and the host by its id. The process is then looked for in /proc, and only
signalled when exactly one process fits: pid matching, owned by us, a
Python interpreter running with the ROS wheels' environment on our
ROS_DOMAIN_ID, holding a UDP socket on that domain's RTPS ports (seen
through /proc/PID/fd and /proc/net/udp). Anything else is refused, so an
unrelated process is never signalled. Verified against real node processes
with known pids.
"""

from __future__ import annotations

import os
import signal
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from catkinpy.errors import RosError
from catkinpy.ros.graph import Graph, not_found, resolve_name
from catkinpy.ros.participants import pid_bits
from catkinpy.ros.process import BOOTSTRAP_VAR
from catkinpy.ros.procfs import alive

PROC = Path("/proc")
INT_WAIT = 2.0
TERM_WAIT = 2.0


@dataclass(frozen=True)
class NodeProcess:
    node: str
    pid: int
    prefix: bytes
    # Other nodes living in the same process (they end with it).
    siblings: tuple[str, ...] = ()


def _read(path: Path) -> bytes | None:
    try:
        return path.read_bytes()
    except OSError:
        return None


def _environ(pid: int) -> dict[str, str] | None:
    raw = _read(PROC / str(pid) / "environ")
    if raw is None:
        return None
    pairs = (item.split(b"=", 1) for item in raw.split(b"\0") if b"=" in item)
    return {k.decode(errors="replace"): v.decode(errors="replace") for k, v in pairs}


def _domain_socket_inodes(domain: str) -> set[str] | None:
    """Inodes of the UDP sockets bound to `domain`'s RTPS ports (7400 +
    250 * domain, the next 250 ports: every participant of the domain binds
    some); None when that cannot be read."""
    try:
        base = 7400 + 250 * int(domain)
    except ValueError:
        return None
    inodes: set[str] = set()
    readable = False
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        raw = _read(PROC / "net" / table.rsplit("/", 1)[-1])
        if raw is None:
            continue
        readable = True
        for line in raw.decode(errors="replace").splitlines()[1:]:
            fields = line.split()
            if len(fields) > 9 and base <= int(fields[1].rsplit(":", 1)[1], 16) < base + 250:
                inodes.add(fields[9])
    return inodes if readable else None


def holds_domain_socket(pid: int, domain: str) -> bool | None:
    """Whether process `pid` has a socket bound to `domain`'s RTPS ports,
    i.e. runs a DDS participant there; None when that cannot be told."""
    inodes = _domain_socket_inodes(domain)
    if inodes is None:
        return None
    try:
        links = [os.readlink(fd) for fd in (PROC / str(pid) / "fd").iterdir()]
    except OSError:
        return None
    held = {link[8:-1] for link in links if link.startswith("socket:[")}
    return bool(held & inodes)


def is_node_process(pid: int, domain: str) -> bool:
    """Whether `pid` looks like a ROS node of this installation on `domain`:
    a python interpreter whose environment has the ROS wheels' bootstrap
    flag and the same ROS_DOMAIN_ID (unset counts as 0), holding a socket
    on that domain's RTPS ports (where the system lets us see sockets)."""
    cmdline = _read(PROC / str(pid) / "cmdline")
    if not cmdline:
        return False
    program = os.path.basename(cmdline.split(b"\0", 1)[0].decode(errors="replace"))
    if not program.startswith("python"):
        return False
    env = _environ(pid)
    if env is None or env.get(BOOTSTRAP_VAR) != "1":
        return False
    if (env.get("ROS_DOMAIN_ID") or "0") != domain:
        return False
    return holds_domain_socket(pid, domain) is not False


def candidate_pids(low_bits: int, domain: str, exclude: int) -> list[int]:
    """Processes whose pid ends in `low_bits` and that look like a node."""
    found = []
    pid = low_bits
    limit = _pid_max()
    while pid <= limit:
        if pid != exclude and pid > 0 and (PROC / str(pid)).is_dir() and is_node_process(
            pid, domain
        ):
            found.append(pid)
        pid += 1 << 16
    return found


def local_pid(prefix: bytes, host: bytes | None, domain: str) -> int | None:
    """The pid of the local process whose participant has GUID `prefix`
    (`host`: this machine's host id bytes, from a participant of ours), or
    None when it runs elsewhere, is not Fast DDS, or no single process fits."""
    bits = pid_bits(prefix)
    if bits is None or host is None or prefix[2:4] != host:
        return None
    pids = candidate_pids(bits, domain, os.getpid())
    return pids[0] if len(pids) == 1 else None


def _pid_max() -> int:
    raw = _read(PROC / "sys" / "kernel" / "pid_max")
    try:
        return int(raw.decode()) if raw else 1 << 22
    except ValueError:
        return 1 << 22


class NodeKiller:
    """Finds node processes through the graph of one CLI command."""

    def __init__(self, graph: Graph) -> None:
        self.graph = graph
        self.domain = os.environ.get("ROS_DOMAIN_ID") or "0"
        self.nodes = list(graph.settle().nodes)

    def _prefixes(self) -> dict[str, bytes]:
        """Every node's participant GUID prefix (this CLI's own included)."""
        return self.graph.node_prefixes()

    def locate(self, name: str) -> NodeProcess:
        fqn = resolve_name(name)
        if fqn not in self.nodes:
            from catkinpy.ros.graph_view import view_of

            fqn = view_of(self.graph).find_node(name)  # waits; close matches if unknown
        prefixes = self._prefixes()
        if fqn not in prefixes:
            self.graph.wait_until(lambda: fqn in self._prefixes(), 1.0)
            prefixes = self._prefixes()
        prefix = prefixes.get(fqn)
        own = prefixes.get(self.graph.own_name)
        if prefix is None:
            raise RosError(
                f"cannot find the process of [{fqn}]: it publishes neither /rosout nor "
                "/parameter_events",
                hint="stop it where it was started (Ctrl-C in its terminal)",
            )
        bits = pid_bits(prefix)
        if bits is None or own is None or prefix[2:4] != own[2:4]:
            raise RosError(
                f"[{fqn}] does not run on this machine under Fast DDS; catkinpy can only "
                "end local nodes",
                hint="stop it where it was started",
            )
        pids = candidate_pids(bits, self.domain, os.getpid())
        if len(pids) != 1:
            what = "no" if not pids else f"{len(pids)} ({', '.join(map(str, pids))})"
            raise RosError(
                f"cannot tell which process runs [{fqn}]: {what} node processes fit",
                hint="stop it where it was started (Ctrl-C in its terminal)",
            )
        siblings = tuple(
            sorted(n for n, p in prefixes.items() if p[:8] == prefix[:8] and n != fqn)
        )
        siblings = tuple(n for n in siblings if n in self.nodes)
        return NodeProcess(fqn, pids[0], prefix, siblings)

    def unknown(self, names: list[str]) -> RosError:
        return not_found("node", names[0], self.nodes, "list the nodes: catkinpy node list")

    def end(self, target: NodeProcess) -> bool:
        """SIGINT, then SIGTERM after INT_WAIT; True once the process ended
        (or its node left the graph)."""
        for sig, wait in ((signal.SIGINT, INT_WAIT), (signal.SIGTERM, TERM_WAIT)):
            if not alive(target.pid):
                return True
            # Checked again right before signalling: the pid must still be a node process.
            if not is_node_process(target.pid, self.domain):
                return not alive(target.pid)
            try:
                os.kill(target.pid, sig)
            except ProcessLookupError:
                return True
            if self._wait(lambda: not alive(target.pid), wait):
                return True
        return not alive(target.pid)

    def _wait(self, condition: Callable[[], bool], timeout: float) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if condition():
                return True
            time.sleep(0.02)
        return condition()
