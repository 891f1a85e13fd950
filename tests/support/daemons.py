"""Ending the graph daemons a test's commands started (by their pids)."""

from __future__ import annotations

from catkinpy.ros.daemon_client import address_domain, running_addresses, stop_daemon


def domain_daemons(domain: int) -> list[str]:
    """This user's daemon addresses on `domain` (any discovery settings)."""
    return [a for a in running_addresses() if address_domain(a) == str(domain)]


def stop_domain_daemons(domain: int) -> list[int]:
    """Stop every daemon of ours on `domain` (each test has its own); their pids."""
    stopped = []
    for address in domain_daemons(domain):
        pid = stop_daemon(address)
        if pid is not None:
            stopped.append(pid)
    return stopped
