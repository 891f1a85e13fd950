"""File writing that never leaves a half-written file behind, and reading
that never takes more than asked for."""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

READ_CHUNK = 1024 * 1024


def umask() -> int:
    """This process's umask, read without changing it (os.umask sets it, for
    every thread at once)."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write(
    path: Path, data: str | bytes, mode: int | None = None, parents: bool = True
) -> None:
    """Write `data` to `path` through a temporary file in the same folder and
    a rename, so readers see the old content or the new one, never a part.
    Without `mode` the file gets the mode any program's new file gets (0666
    less the umask; mkstemp's own is 0600), or keeps the one it has.
    `parents`: create missing folders (catkinpy's own trees); a file the
    user named (`graph -o`) goes into an existing folder or fails, as with
    any tool."""
    if parents:
        path.parent.mkdir(parents=True, exist_ok=True)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    if mode is None:
        try:
            mode = path.stat().st_mode & 0o7777
        except FileNotFoundError:
            mode = 0o666 & ~umask()
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(raw)
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_if_changed(path: Path, data: str, mode: int | None = None) -> bool:
    """Atomically write `data` unless `path` already holds exactly it.
    Returns whether the file was (re)written."""
    try:
        if path.read_text(encoding="utf-8") == data and (
            mode is None or (path.stat().st_mode & 0o777) == mode
        ):
            return False
    except (FileNotFoundError, UnicodeDecodeError, IsADirectoryError):
        pass
    atomic_write(path, data, mode)
    return True


class ReadRefused(ValueError):
    """A path that is not a regular file, or that holds more than the limit:
    str() is `PATH is REASON`."""

    def __init__(self, path: Path, reason: str) -> None:
        super().__init__(f"{path} is {reason}")
        self.path = path
        self.reason = reason


def file_kind(mode: int) -> str:
    """What a file of `mode` (st_mode) is, for messages: `a folder`, ..."""
    kinds = (
        (stat.S_ISDIR, "a folder"), (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a named pipe"),
        (stat.S_ISSOCK, "a socket"), (stat.S_ISREG, "a regular file"),
    )  # fmt: skip
    return next((name for test, name in kinds if test(mode)), "not a regular file")


def read_bounded(path: Path, limit: int) -> bytes:
    """The bytes of regular file `path`, at most `limit` of them. ReadRefused
    for a folder, a device, a pipe or a socket (reading one may block or
    never end) and for a file longer than `limit`, counted as it is read,
    not as stat says (/proc files and devices say 0). OSError as open()."""
    # O_NONBLOCK: opening a named pipe must not wait for a writer.
    fd = os.open(path, os.O_RDONLY | os.O_CLOEXEC | os.O_NONBLOCK)
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise ReadRefused(path, f"{file_kind(mode)}, not a regular file")
        os.set_blocking(fd, True)
        chunks: list[bytes] = []
        size = 0
        while chunk := os.read(fd, min(READ_CHUNK, limit + 1 - size)):
            chunks.append(chunk)
            size += len(chunk)
            if size > limit:
                raise ReadRefused(path, f"larger than {limit:,} bytes")
        return b"".join(chunks)
    finally:
        os.close(fd)
