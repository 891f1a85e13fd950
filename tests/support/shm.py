"""Fast DDS shared-memory segments left by processes the tests killed.

Every participant maps a segment `/dev/shm/fastrtps_<id>` (16 MB with
catkinpy's profile) and holds a lock on `fastrtps_<id>_el` while it lives.
A SIGKILLed process cannot remove them, so a suite that kills nodes on
purpose would leave hundreds of MB of RAM-backed files behind each run. A
segment whose lock can be taken has no owner any more (Fast DDS's own
`fastdds shm clean` uses the same test).
"""

from __future__ import annotations

import fcntl
import os
import time
from pathlib import Path

SHM = Path("/dev/shm")


# A process creates a segment's files, then locks them: never touch younger ones.
SETTLING = 5.0


def remove_dead_segments(since: float, now: float | None = None) -> int:
    """Remove the ownerless segments created at or after `since` (a time.time())
    and at least SETTLING seconds ago; how many were removed. Older ones may
    belong to someone else's run."""
    now = time.time() if now is None else now
    removed = 0
    for lock in SHM.glob("fastrtps_*_el"):
        segment = lock.with_name(lock.name[: -len("_el")])
        if segment.name.startswith("fastrtps_port"):
            continue  # port files are shared by every participant of the machine
        try:
            created = lock.stat().st_mtime
            if created < since or now - created < SETTLING:
                continue
            fd = os.open(lock, os.O_RDWR)
        except OSError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            continue  # its owner lives
        else:
            for path in (segment, lock):
                try:
                    path.unlink()
                except OSError:
                    pass
            removed += 1
        finally:
            os.close(fd)
    return removed
