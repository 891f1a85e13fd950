"""`tutorial watch`: notice saved files under the workspace's src/ by
polling modification times (no inotify dependency)."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

POLL_INTERVAL = 0.3
Snapshot = dict[str, tuple[int, int]]


def snapshot(src: Path) -> Snapshot:
    """(mtime_ns, size) of every file under `src`, skipping editors' hidden
    and backup files and bytecode."""
    state: Snapshot = {}
    if not src.is_dir():
        return state
    for path in src.rglob("*"):
        name = path.name
        if name.startswith(".") or name.endswith("~") or "__pycache__" in path.parts:
            continue
        try:
            info = path.stat()
        except OSError:
            continue
        if path.is_file():
            state[str(path)] = (info.st_mtime_ns, info.st_size)
    return state


def wait_for_change(
    src: Path,
    previous: Snapshot,
    interval: float = POLL_INTERVAL,
    sleep: Callable[[float], None] = time.sleep,
) -> Snapshot:
    """Block until a file under `src` is saved, created or deleted; the new snapshot."""
    while True:
        sleep(interval)
        current = snapshot(src)
        if current != previous:
            return current
