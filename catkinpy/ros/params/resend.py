"""Parameter requests sent again while unanswered.

A server answers only a client whose response reader it has discovered, and
rmw_fastrtps drops the answer after waiting 100 ms for that: a client made
for the call, on a busy machine, can lose its first answer for good
(`param get` of a plain ROS 2 camera failed so, once in a full test run).
The parameter services are idempotent: a request twice is the same request.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, Protocol

# A request unanswered this long (s after the first send) is sent again.
RESEND_AFTER = (0.5, 1.5)


class Waiting(Protocol):
    """What wait_for_answers needs of a graph (a Graph, or a test's stand-in)."""

    def wait_until(self, condition: Callable[[], object], timeout: float) -> bool: ...


def wait_for_answers(
    graph: Waiting, clients: list[tuple[str, Any]], requests: list[tuple[str, str, Any]],
    sends: list[list[Any]], timeout: float,
) -> None:  # fmt: skip
    """Spin `graph` until every request sent (each `sends` entry: the futures
    of one request) has an answer or `timeout` passes, sending an unanswered
    one again at each RESEND_AFTER."""
    start = time.monotonic()

    def answered() -> bool:
        return all(any(f.done() for f in sent) for sent in sends if sent)

    for until in (*[t for t in RESEND_AFTER if t < timeout], timeout):
        left = start + until - time.monotonic()
        if graph.wait_until(answered, max(0.0, left)) or until >= timeout:
            return
        for (_s, client), (_n, _x, request), sent in zip(clients, requests, sends, strict=True):
            if sent and not any(f.done() for f in sent):
                sent.append(client.call_async(request))
