"""The RTPS participants of a domain on this machine, before DDS has told us
anything, and whether one of them has ended.

RTPS participants bind well-known UDP ports (the spec's default port
mapping, which Fast DDS uses): domain d owns the 250 ports from
7400 + 250 * d, and 7400 + 250 * d + 10 + 2 * i is the metatraffic unicast
port of its participant i. /proc/net/udp lists every bound socket of this
machine's network namespace, so counting those ports counts the live
participants of a domain, catkinpy's own included. A participant that is
still starting counts as soon as it has bound its ports.

The ports of domains from 101 up reach into Linux's ephemeral range
(32768-60999 by default), which the kernel hands to any program binding port 0
(Fast DDS's own sending sockets among them): there a port counts as a
participant's only with its pair, metatraffic and user unicast (the next
port), both bound. One stray socket on 32834 made domain 101 look one
participant short forever, and every `node list` waited out its deadline.
"""

from __future__ import annotations

import os
from functools import cache

from catkinpy.ros.dds import procfs
from catkinpy.ros.dds.guid import GuidPrefix

PORT_BASE = 7400
DOMAIN_GAIN = 250
PARTICIPANT_GAIN = 2
METATRAFFIC_UNICAST_OFFSET = 10


def domain_ports(domain_id: int) -> range:
    """Every port participants of `domain_id` may bind."""
    base = PORT_BASE + DOMAIN_GAIN * domain_id
    return range(base, base + DOMAIN_GAIN)


def metatraffic_unicast_ports(domain_id: int) -> range:
    """The metatraffic unicast port of each possible participant of `domain_id`."""
    base = PORT_BASE + DOMAIN_GAIN * domain_id
    return range(base + METATRAFFIC_UNICAST_OFFSET, base + DOMAIN_GAIN, PARTICIPANT_GAIN)


@cache
def ephemeral_ports() -> range:
    """The ports Linux hands to a program that binds port 0
    (net.ipv4.ip_local_port_range; its default when that cannot be read)."""
    raw = procfs.read_proc("sys/net/ipv4/ip_local_port_range")
    try:
        low, high = (int(word) for word in (raw or b"").split())
    except ValueError:
        low, high = 32768, 60999
    return range(low, high + 1)


def is_participant_port(port: int, bound: set[int]) -> bool:
    """Whether the bound metatraffic unicast port `port` is a participant's:
    where any program may be given it (the ephemeral range), only with the
    participant's user unicast port, the next one, bound too."""
    return port in bound and (port not in ephemeral_ports() or port + 1 in bound)


def _participant_ports(domain_id: int, bound: set[int]) -> set[int]:
    """The ports of `domain_id` that its participants here hold: below the
    ephemeral range every bound one, within it the pairs of participants."""
    ports = domain_ports(domain_id)
    held = {port for port in bound if port in ports and port not in ephemeral_ports()}
    for port in metatraffic_unicast_ports(domain_id):
        if port in ephemeral_ports() and is_participant_port(port, bound):
            held |= {port, port + 1}
    return held


def local_participants(domain_id: int) -> int | None:
    """How many RTPS participants of `domain_id` run on this machine (counted
    by their bound metatraffic unicast ports), or None when unknown."""
    sockets = procfs.udp_sockets()
    if sockets is None:
        return None
    bound = {port for port, _ in sockets}
    return sum(1 for port in metatraffic_unicast_ports(domain_id)
               if is_participant_port(port, bound))  # fmt: skip


def domain_socket_inodes(domain_id: int) -> set[str] | None:
    """Inodes of the UDP sockets bound to `domain_id`'s ports (every
    participant of the domain binds some); None when that cannot be read."""
    sockets = procfs.udp_sockets()
    if sockets is None:
        return None
    held = _participant_ports(domain_id, {port for port, _ in sockets})
    return {inode for port, inode in sockets if port in held}


def participants_by_domain() -> dict[int, int] | None:
    """How many participants each domain has on this machine (domains with
    none left out); None when the sockets cannot be read."""
    sockets = procfs.udp_sockets()
    if sockets is None:
        return None
    bound = {port for port, _ in sockets}
    counts: dict[int, int] = {}
    for port in bound:
        domain, offset = divmod(port - PORT_BASE, DOMAIN_GAIN)
        if port < PORT_BASE or offset < METATRAFFIC_UNICAST_OFFSET or offset % PARTICIPANT_GAIN:
            continue
        if is_participant_port(port, bound):
            counts[domain] = counts.get(domain, 0) + 1
    return counts


def domain_processes(domain_id: int) -> list[int] | None:
    """The pids of this machine's processes holding a socket of `domain_id`
    (those whose sockets can be seen: all of this user's); None when the
    sockets cannot be read."""
    inodes = domain_socket_inodes(domain_id)
    if inodes is None:
        return None
    if not inodes:
        return []
    found = []
    for entry in os.listdir(procfs.PROC):
        if entry.isdigit() and (held := procfs.socket_inodes(int(entry))) and held & inodes:
            found.append(int(entry))
    return sorted(found)


def localhost_only() -> bool:
    """Whether discovery stays on this machine (so the port count is the
    whole graph): ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, or the older
    ROS_LOCALHOST_ONLY=1 that Jazzy still honours."""
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE", "").upper() == "LOCALHOST":
        return True
    return os.environ.get("ROS_LOCALHOST_ONLY", "") == "1"


def process_gone(prefix: GuidPrefix) -> bool:
    """Whether no process at all could own the participant `prefix` of this
    host: none has a pid with its low 16 bits. (Any candidate counts as its
    owner: a live node must never be taken for a dead one.)"""
    bits = prefix.pid16
    if bits is None:
        return False
    return next(procfs.pids_ending_in(bits), None) is None
