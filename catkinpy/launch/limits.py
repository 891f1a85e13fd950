"""Bounds on the work and memory one launch load may take, for the whole
tree of files, not for each piece: a file included twice per level, a
YAML alias bomb (`b: &b [*a, *a, ...]`) or a nested `$(eval)` list are each
small as written and huge once unrolled. Imports only value_weight.py of catkinpy.

A value's weight (YAML aliases and shared lists counted each time they are
used) is catkinpy/value_weight.py's.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from catkinpy.value_weight import LimitError, value_weight

MAX_FILES = 1000  # launch files read, includes counted each time
MAX_TAGS = 200_000  # tags handled
MAX_SCOPE_COPIES = 20_000_000  # args, remaps, env and ~params copied into groups and nodes
MAX_READ_BYTES = 128 * 1024 * 1024  # launch, textfile, binfile, YAML files and command output
MAX_FILE_BYTES = 16 * 1024 * 1024  # any one of those
MAX_TEXT = 64 * 1024 * 1024  # characters produced by substitutions
MAX_VALUE_WEIGHT = 64 * 1024 * 1024  # parameter values, as written out
MAX_PARAMS = 100_000
COMMAND_TIMEOUT = 60.0  # one <param command=...>
MAX_COMMAND_TIME = 180.0  # all of them

LIMIT_HINT = (
    "the launch tree is far larger than any real one: look for a file that includes "
    "itself through args, a YAML alias that repeats itself, or an unbounded command or file"
)


@dataclass
class LoadBudget:
    """What one load has used so far; each `charge_*` raises LimitError
    once its bound is passed."""

    files: int = 0
    tags: int = 0
    scope_copies: int = 0
    read_bytes: int = 0
    text: int = 0
    value_weight: int = 0
    params: int = 0
    command_time: float = 0.0

    def charge_file(self) -> None:
        self.files += 1
        if self.files > MAX_FILES:
            raise LimitError(f"more than {MAX_FILES} launch files read (includes counted "
                             "each time)")  # fmt: skip

    def charge_tag(self, scope_size: int) -> None:
        """One tag, in a scope of `scope_size` args, remaps, env entries and
        ~params (what a group or a node inside it copies)."""
        self.tags += 1
        self.scope_copies += scope_size
        if self.tags > MAX_TAGS:
            raise LimitError(f"more than {MAX_TAGS:,} tags handled in the launch tree")
        if self.scope_copies > MAX_SCOPE_COPIES:
            raise LimitError(f"more than {MAX_SCOPE_COPIES:,} args, remaps and params copied "
                             "into groups and nodes")  # fmt: skip

    def charge_read(self, size: int) -> None:
        self.read_bytes += size
        if self.read_bytes > MAX_READ_BYTES:
            raise LimitError(f"more than {MAX_READ_BYTES // 2**20} MiB read from files and "
                             "commands in all")  # fmt: skip

    def charge_text(self, size: int) -> None:
        self.text += size
        if self.text > MAX_TEXT:
            raise LimitError(f"substitutions produced more than {MAX_TEXT // 2**20} Mi "
                             "characters in all")  # fmt: skip

    def charge_value(self, value: Any) -> None:
        """A parameter value (or a YAML document) about to be kept."""
        self.value_weight += value_weight(value, MAX_VALUE_WEIGHT - self.value_weight)

    def charge_params(self, count: int) -> None:
        self.params += count
        if self.params > MAX_PARAMS:
            raise LimitError(f"more than {MAX_PARAMS:,} parameters set in the launch tree")

    def command_timeout(self) -> float:
        """How long the next `<param command=...>` may run."""
        return max(min(COMMAND_TIMEOUT, MAX_COMMAND_TIME - self.command_time), 0.0)

    def charge_command(self, started: float) -> None:
        """A command that ran from `started` (time.monotonic()) until now."""
        self.command_time += time.monotonic() - started
