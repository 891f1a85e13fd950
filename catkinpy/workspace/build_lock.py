"""One `make` at a time per workspace: an exclusive `flock` on
`build/.catkinpy_make.lock`. A second make waits for the first (after telling
the user once) instead of writing the devel space at the same time."""

from __future__ import annotations

import fcntl
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from catkinpy.errors import BuildError

LOCK_NAME = ".catkinpy_make.lock"


@contextmanager
def build_lock(build_dir: Path, on_wait: Callable[[], None] | None = None) -> Iterator[None]:
    """Hold the workspace's make lock for the `with` body. Calls `on_wait`
    once if another process holds it, then blocks until it is released.
    Raises BuildError when the lock file cannot be created.
    The kernel drops the lock when the holder exits, even on a crash."""
    path = build_dir / LOCK_NAME
    try:
        build_dir.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    except OSError as error:
        raise BuildError(
            f"cannot open the build lock {path}: {error.strerror or error}",
            hint=f"check that you may write to {build_dir} (or remove it), then run make again",
        ) from error
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if on_wait is not None:
                on_wait()
            fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)
