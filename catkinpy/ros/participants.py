"""How many RTPS participants of a domain run on this machine, before DDS
has told us anything.

RTPS participants bind well-known UDP ports: 7400 + 250 * domain + 10 +
2 * participant id is a participant's metatraffic unicast port (the spec's
default port mapping, which Fast DDS uses). /proc/net/udp lists every bound
socket of this machine's network namespace, so counting those ports counts
the live participants of a domain, catkinpy's own included. A participant
that is still starting counts as soon as it has bound its ports.
"""

from __future__ import annotations

import os
from pathlib import Path

EPROSIMA = b"\x01\x0f"


def local_participants(domain_id: int) -> int | None:
    """How many RTPS participants of `domain_id` run on this machine (counted
    by their bound metatraffic unicast ports), or None when unknown."""
    base = 7400 + 250 * domain_id
    ports: set[int] = set()
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            lines = Path(table).read_text(encoding="ascii").splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            fields = line.split()
            if len(fields) > 1:
                ports.add(int(fields[1].rsplit(":", 1)[1], 16))
    if not ports:
        return None
    return sum(1 for offset in range(10, 250, 2) if base + offset in ports)


def localhost_only() -> bool:
    """Whether discovery stays on this machine (so the port count is the
    whole graph): ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, or the older
    ROS_LOCALHOST_ONLY=1 that Jazzy still honours."""
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE", "").upper() == "LOCALHOST":
        return True
    return os.environ.get("ROS_LOCALHOST_ONLY", "") == "1"


def pid_bits(prefix: bytes) -> int | None:
    """The low 16 bits of the pid in a Fast DDS GUID prefix (bytes 4-5,
    little endian; see node_kill.py); None for other vendors."""
    if len(prefix) < 8 or prefix[:2] != EPROSIMA:
        return None
    return int.from_bytes(prefix[4:6], "little")


def process_gone(prefix: bytes) -> bool:
    """Whether no process at all could own the participant `prefix` of this
    host: none has a pid with its low 16 bits. (Any candidate counts as its
    owner: a live node must never be taken for a dead one.)"""
    bits = pid_bits(prefix)
    if bits is None:
        return False
    try:
        limit = int(Path("/proc/sys/kernel/pid_max").read_text())
    except (OSError, ValueError):
        limit = 1 << 22
    for pid in range(bits or 1 << 16, limit + 1, 1 << 16):
        if os.path.exists(f"/proc/{pid}"):
            return False
    return True
