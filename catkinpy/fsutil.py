"""File writing that never leaves a half-written file behind."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def atomic_write(path: Path, data: str | bytes, mode: int | None = None) -> None:
    """Write `data` to `path` through a temporary file in the same folder and
    a rename, so readers see the old content or the new one, never a part."""
    path.parent.mkdir(parents=True, exist_ok=True)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(raw)
        if mode is not None:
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
