"""A parameter request whose answer never comes is sent again
(catkinpy/ros/params/resend.py wait_for_answers): rmw_fastrtps drops a
server's answer to a client it has not yet discovered, which a client made
for the call, on a busy machine, can be."""

from __future__ import annotations

import time
from collections.abc import Callable
from concurrent.futures import Future

import pytest

from catkinpy.ros.params import resend as params_client


class _Graph:
    def wait_until(self, condition: Callable[[], object], timeout: float) -> bool:
        end = time.monotonic() + timeout
        while not condition():
            if time.monotonic() >= end:
                return False
            time.sleep(0.005)
        return True


class _Client:
    """Drops the answers to its first `dropped` requests."""

    def __init__(self, dropped: int) -> None:
        self.dropped, self.sent = dropped, 0

    def call_async(self, request: object) -> Future[object]:
        self.sent += 1
        future: Future[object] = Future()
        if self.sent > self.dropped:
            future.set_result(("answer", request))
        return future


def _run(dropped: int, timeout: float) -> tuple[_Client, list[Future[object]], float]:
    client = _Client(dropped)
    sends = [[client.call_async("req")]]
    start = time.monotonic()
    params_client.wait_for_answers(_Graph(), [("/n/get_parameters", client)],
                                   [("/n", "get_parameters", "req")], sends, timeout)  # fmt: skip
    return client, sends[0], time.monotonic() - start


def test_a_lost_answer_is_asked_for_again() -> None:
    client, sent, _ = _run(dropped=1, timeout=3.0)
    assert client.sent == 2 and sent[-1].result() == ("answer", "req")


def test_an_answered_request_is_sent_once() -> None:
    client, _, took = _run(dropped=0, timeout=3.0)
    assert client.sent == 1 and took < params_client.RESEND_AFTER[0]


def test_a_node_that_never_answers_costs_the_timeout_and_each_resend_once(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(params_client, "RESEND_AFTER", (0.05, 0.1))
    client, sent, took = _run(dropped=99, timeout=0.3)
    assert client.sent == 3 and not any(f.done() for f in sent)
    assert 0.3 <= took < 2.0
