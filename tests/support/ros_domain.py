"""A ROS_DOMAIN_ID unique per test and per xdist worker."""

from __future__ import annotations

import itertools
import os

from catkinpy.ros.graph import local_participants

# Start at a pid-derived offset: several pytest runs share this machine at
# once, and each starting at domain 1 would put their nodes in one graph.
_counter = itertools.count(os.getpid())
# Domain ids 1..100 stay clear of the ports Linux hands out as ephemeral.
_MAX_DOMAIN = 100


def next_domain_id() -> int:
    worker = os.environ.get("PYTEST_XDIST_WORKER", "gw0")
    count = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    index = int(worker[2:]) if worker.startswith("gw") and worker[2:].isdigit() else 0
    span = max(1, _MAX_DOMAIN // max(1, count))
    domain = 1 + index * span + next(_counter) % span
    for _ in range(span):  # skip domains another run's participants already use
        if not local_participants(domain):
            break
        domain = 1 + index * span + next(_counter) % span
    return domain
