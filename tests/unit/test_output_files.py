"""Messages for files a command writes where the user said (issue 19 item
9): a full disk, a denied folder, a place that takes no new files."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest

from catkinpy.cli.output_files import check_output_path, output_error
from catkinpy.errors import CatkinpyError


@pytest.mark.parametrize(
    ("code", "message", "hint"),
    [
        (errno.ENOSPC, "cannot write /full/g.svg: No space left on device",
         "free some space on that disk, or write to another one"),
        (errno.EDQUOT, "cannot write /full/g.svg: Disk quota exceeded",
         "free some space on that disk, or write to another one"),
        (errno.EROFS, "cannot write /full/g.svg: Read-only file system",
         "write it to a folder you can write to"),
        (errno.ENOENT, "cannot write /full/g.svg: /full takes no new files "
         "(No such file or directory)", "write it to a folder of yours, e.g. the current one"),
        (errno.EIO, "cannot write /full/g.svg: Input/output error", "write it somewhere else"),
    ],  # fmt: skip
)
def test_each_write_failure_has_its_message(code: int, message: str, hint: str) -> None:
    error = output_error("/full/g.svg", OSError(code, os.strerror(code)))
    assert (error.message, error.hint) == (message, hint)


def test_the_folder_is_checked_before_any_work(tmp_path: Path) -> None:
    (tmp_path / "file").write_text("x", encoding="utf-8")
    for path, expected in [
        (tmp_path / "no" / "g.svg", f"folder {tmp_path / 'no'} does not exist"),
        (tmp_path / "file" / "g.svg", f"{tmp_path / 'file'} is not a folder"),
        (tmp_path, "it is a folder"),
    ]:
        with pytest.raises(CatkinpyError) as caught:
            check_output_path(path)
        assert caught.value.message == f"cannot write {path}: {expected}"
    check_output_path(tmp_path / "g.svg")
    assert sorted(os.listdir(tmp_path)) == ["file"]
