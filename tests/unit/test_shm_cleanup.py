"""The suite's clean-up of shared memory left by nodes it killed: only
segments nobody holds, created during the run, are removed."""

from __future__ import annotations

import fcntl
import os
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.support.shm import SHM, remove_dead_segments


@pytest.fixture
def segments() -> Iterator[list[Path]]:
    made: list[Path] = []
    yield made
    for path in made:
        path.unlink(missing_ok=True)


def _segment(made: list[Path]) -> tuple[Path, Path]:
    segment = SHM / f"fastrtps_catkinpytest{uuid.uuid4().hex[:12]}"
    lock = segment.with_name(segment.name + "_el")
    segment.write_bytes(b"\0" * 64)
    lock.touch()
    made += [segment, lock]
    return segment, lock


@pytest.mark.skipif(not SHM.is_dir(), reason="no /dev/shm")
def test_only_ownerless_segments_of_the_run_are_removed(segments: list[Path]) -> None:
    since = time.time() - 1.0
    dead, dead_lock = _segment(segments)
    alive, alive_lock = _segment(segments)
    old, old_lock = _segment(segments)
    past = since - 100
    os.utime(old_lock, (past, past))
    held = os.open(alive_lock, os.O_RDWR)
    try:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        # Just created: not yet (its owner may be about to lock it).
        assert remove_dead_segments(since) == 0
        assert remove_dead_segments(since, now=time.time() + 10) >= 1
        assert not dead.exists() and not dead_lock.exists()
        assert alive.exists() and alive_lock.exists()  # its owner holds the lock
        assert old.exists() and old_lock.exists()  # from before the run
    finally:
        os.close(held)
