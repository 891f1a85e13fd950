"""Files a command writes where the user said (`graph -o FILE`, `param dump
FILE`) and its standard output: a folder that does not exist, a full disk
or a place that takes no files is a message, never a traceback, and never
a folder created on the way (no tool makes `/nonexistent/dir` for `-o`)."""

from __future__ import annotations

import errno
import io
import os
import stat
from pathlib import Path
from typing import Any

from catkinpy.errors import CatkinpyError

_FULL = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG)
_DENIED = (errno.EACCES, errno.EPERM, errno.EROFS)


def check_output_path(path: Path) -> None:
    """CatkinpyError unless `path` can be a new or replaced file: its folder
    exists (and is one) and `path` is no folder. Checked before the work
    (joining the graph) so a typo fails at once."""
    folder = path.parent
    try:
        if not stat.S_ISDIR(folder.stat().st_mode):
            raise CatkinpyError(
                f"cannot write {path}: {folder} is not a folder",
                hint="give a path inside an existing folder",
            )
    except FileNotFoundError:
        raise CatkinpyError(
            f"cannot write {path}: folder {folder} does not exist",
            hint=f"create it first (mkdir -p {folder}) or give a path inside an existing folder",
        ) from None
    except OSError as error:
        raise output_error(path, error) from None
    if path.is_dir():
        raise CatkinpyError(
            f"cannot write {path}: it is a folder", hint="give a file name, e.g. graph.svg"
        )


def output_error(path: Path | str, error: OSError) -> CatkinpyError:
    """The message for an OSError writing `path` (a file, or a stream's name)."""
    reason = error.strerror or str(error)
    if error.errno in _FULL:
        return CatkinpyError(
            f"cannot write {path}: {reason}",
            hint="free some space on that disk, or write to another one",
        )
    if error.errno in _DENIED:
        return CatkinpyError(
            f"cannot write {path}: {reason}", hint="write it to a folder you can write to"
        )
    if error.errno == errno.ENOENT:  # /proc, /sys: folders that take no new files
        folder = Path(path).parent
        return CatkinpyError(
            f"cannot write {path}: {folder} takes no new files ({reason})",
            hint="write it to a folder of yours, e.g. the current one",
        )
    return CatkinpyError(f"cannot write {path}: {reason}", hint="write it somewhere else")


def write_output(path: Path, data: str | bytes) -> None:
    """Write the file the user asked for, atomically, into an existing folder."""
    from catkinpy.fsutil import atomic_write

    check_output_path(path)
    try:
        atomic_write(path, data, parents=False)
    except OSError as error:
        raise output_error(path, error) from None


class _TrackedStdout(io.FileIO):
    """Standard output's file descriptor, remembering a failed write: the
    one way to tell later that an OSError came from stdout (a buffered
    writer drops what it could not write, so flushing again succeeds)."""

    failure: OSError | None = None

    def write(self, data: Any) -> int:
        try:
            return super().write(data)
        except OSError as error:
            if not isinstance(error, BlockingIOError):
                self.failure = error
            raise


def track_stdout() -> None:
    """Make sys.stdout a stream like Python's own over fd 1 whose failed
    writes stdout_failure can recognise (the `catkinpy` program only; a
    caller of app.run in-process keeps its own stdout)."""
    import sys

    old = sys.stdout
    try:
        fd = old.fileno()
    except (OSError, ValueError):
        return
    old.flush()
    raw = _TrackedStdout(fd, "w", closefd=False)
    sys.stdout = io.TextIOWrapper(
        io.BufferedWriter(raw), encoding=old.encoding, errors=old.errors,
        line_buffering=bool(old.line_buffering),
    )  # fmt: skip


def stdout_failure(error: BaseException) -> CatkinpyError | None:
    """The message when `error` came from writing standard output (a full
    disk under `> file`, /dev/full, an I/O error), else None. What could not
    be written is dropped, so that the exit does not fail on it again."""
    import sys

    raw = getattr(getattr(sys.stdout, "buffer", None), "raw", None)
    if not isinstance(raw, _TrackedStdout) or raw.failure is None:
        return None
    if isinstance(raw.failure, BrokenPipeError):
        return None
    failure = output_error("standard output", raw.failure)
    failure.hint = "free some space where the output goes, or send it elsewhere"
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), raw.fileno())
        sys.stdout.flush()
    except (OSError, ValueError):
        pass
    return failure
