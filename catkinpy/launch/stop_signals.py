"""SIGINT (Ctrl-C), SIGTERM and SIGHUP (the terminal closed) ask a running
launch to stop, for as long as it runs; the previous handlers come back
afterwards. Only the main thread can set handlers: elsewhere the caller
stops the launch another way (SupervisorOptions.should_stop)."""

from __future__ import annotations

import signal
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


@contextmanager
def stop_signals(on_signal: Callable[[], None], enabled: bool = True) -> Iterator[None]:
    previous: dict[signal.Signals, Any] = {}

    def handler(signum: int, frame: FrameType | None) -> None:
        on_signal()

    try:
        if enabled:
            for sig in STOP_SIGNALS:
                previous[sig] = signal.signal(sig, handler)
    except ValueError:  # not the main thread
        pass
    try:
        yield
    finally:
        for number, old in previous.items():
            signal.signal(number, old)
