"""Where a job's text goes (no rclpy here: the CLI's daemon path imports it).

A job writes whole pieces of text, newlines included: `out` for what the
command prints on stdout, `err` for its warnings on stderr. The CLI's
Output prints them; the daemon's sends them to its client as frames.
"""

from __future__ import annotations

from typing import Protocol


class OutputClosed(Exception):
    """Nobody reads the output any more (a closed pipe: `| head`)."""


class Output(Protocol):
    def out(self, text: str) -> None: ...

    def err(self, text: str) -> None: ...


class CapturedOutput:
    """Keeps stdout's text (to write it to a file), passes stderr's on."""

    def __init__(self, warnings: Output) -> None:
        self.warnings = warnings
        self.parts: list[str] = []

    def out(self, text: str) -> None:
        self.parts.append(text)

    def err(self, text: str) -> None:
        self.warnings.err(text)

    def text(self) -> str:
        return "".join(self.parts)
