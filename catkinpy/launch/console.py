"""Where a launch run's lines go: the supervisor's own messages (roslaunch's
wording) and the output of output="screen" nodes. The domain never prints:
the CLI gives writers for its stdout and stderr, tests give lists."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TextIO

Writer = Callable[[str], object]


@dataclass
class Console:
    """`out` and `err` each take text ending in a newline; `log` writers get
    the supervisor's messages too (the run's roslaunch-*.log)."""

    out: Writer
    err: Writer
    log: list[Writer] = field(default_factory=list)

    @classmethod
    def streams(cls, out: TextIO, err: TextIO) -> Console:
        def writer(stream: TextIO) -> Writer:
            def write(text: str) -> None:
                # A closed console (`catkinpy launch ... | head`) must not
                # stop the supervision: the nodes still need stopping.
                try:
                    stream.write(text)
                    stream.flush()
                except (OSError, ValueError):
                    pass

            return write

        return cls(writer(out), writer(err))
