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
