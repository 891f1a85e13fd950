"""When a fresh view of the graph may be trusted: the rules of
`Graph.names_complete` (live.py) as a pure function of what discovery has
found, so that each rule is tested without a graph."""

from __future__ import annotations

from collections.abc import Set
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Found:
    """What discovery has found so far (participants by GUID prefix)."""

    writers: Set[Any]  # live participants, by their ros_discovery_info writer
    readers: Set[Any]  # participants whose ros_discovery_info reader is known
    expected: int | None  # participants alive on this host (bound ports); None: unknown
    localhost: bool  # ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: this host is the graph
    names: int  # node names known, leftovers of ended participants left out
    named: Set[Any]  # participants an endpoint of which carries its node's name (named.py)


@dataclass(frozen=True)
class Verdict:
    complete: bool
    missing: bool  # something is known to be missing (worth waiting past a deadline)


def judge(found: Found) -> Verdict:
    """Complete when discovery found every participant running here, each
    has a node whose endpoints arrived, and the node names cover them.

    The per-participant rule matters: counting names alone is fooled when one
    participant holds two nodes (a launch-like process, the graph daemon with
    a job's node) while another's endpoints are still on their way (seen under
    load: a non-spinning node's name and endpoints more than a second late,
    so it was left out of `node kill -a` and `param list`)."""
    unnamed = bool(found.writers - found.named)
    short = found.expected is not None and len(found.writers) < found.expected
    missing = short or found.names < len(found.writers) or unnamed
    if found.expected is not None:
        # Localhost-only, the counts must be equal (a participant just
        # ended may still be counted, so the count says nothing yet).
        if short or (found.localhost and len(found.writers) != found.expected):
            return Verdict(False, missing)
    if not found.writers <= found.readers or unnamed:
        return Verdict(False, missing)
    return Verdict(found.names >= len(found.writers), missing)
