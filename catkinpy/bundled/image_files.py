"""How image_saver names and writes its files (no rclpy: tests import this).

`filename_format` works as ROS 1's boost::format use does; files are encoded
in memory and written through a temporary name and a rename, so a reader
never sees half an image.
"""

from __future__ import annotations

import io
import os
import re
from pathlib import Path
from typing import TYPE_CHECKING

from catkinpy.fsutil import atomic_write

if TYPE_CHECKING:
    from PIL import Image as PillowImage

_SPEC = re.compile(r"%(%|[-+ #0]*\d*(?:\.\d+)?[a-zA-Z])")
EXTENSION = "jpg"  # what %s becomes, as in ROS 1
JPEG_QUALITY = 95  # OpenCV's default for cv::imwrite
# The formats of Pillow's own JPEG and PNG plugins, which always write: the
# node checks its filename_format at start, and asking Pillow loads all of
# its ~45 plugins (0.1-0.35 s of image_saver's start on the 2-core machine).
COMMON_FORMATS = {".jpg": "JPEG", ".jpeg": "JPEG", ".png": "PNG"}


def format_filename(filename_format: str, count: int) -> str:
    """ROS 1's boost::format use: no field, one field (the count), or two
    fields (the count and the extension jpg)."""
    fields = [m.group(1) for m in _SPEC.finditer(filename_format) if m.group(1) != "%"]
    if len(fields) > 2 or any(f[-1] not in "diuxXos" for f in fields):
        raise ValueError(f"filename_format {filename_format!r} must have at most %04i and %s")
    values: tuple[object, ...] = (count, EXTENSION)[: len(fields)]
    try:
        return filename_format % values
    except (TypeError, ValueError):
        raise ValueError(
            f"filename_format {filename_format!r} cannot be filled with the count and "
            f"{EXTENSION!r} (use e.g. left%04i.%s)"
        ) from None


def has_count(filename_format: str) -> bool:
    """Whether the count changes the file name (without it every save writes
    the same file, as ROS 1 does)."""
    return format_filename(filename_format, 0) != format_filename(filename_format, 1)


_BASES = {"d": 10, "i": 10, "u": 10, "s": 10, "x": 16, "X": 16, "o": 8}


def highest_saved_count(filename_format: str) -> int | None:
    """The highest count among the files that exist and that `filename_format`
    writes (7 for left%04i.%s when left0007.jpg is the last), None when there
    is none. Only the names in the format's folder are looked at: a count in
    the folder's name (run%02d/image.jpg) is not searched for."""
    folder_text, slash, name_format = filename_format.rpartition("/")
    in_folder = any(m.group(1) != "%" for m in _SPEC.finditer(folder_text))
    if in_folder or not has_count(filename_format):
        return None
    pattern, end, base, fields = "", 0, 10, 0
    for match in _SPEC.finditer(name_format):
        pattern += re.escape(name_format[end : match.start()])
        end = match.end()
        spec = match.group(1)
        if spec == "%":
            pattern += "%"
        elif fields == 0:  # the count
            pattern += "(.+)"
            base = _BASES[spec[-1]]
            fields += 1
        else:  # the extension
            pattern += re.escape(f"%{spec}" % EXTENSION)
    regex = re.compile(pattern + re.escape(name_format[end:]))
    folder = Path(folder_text.replace("%%", "%") + slash) if slash else Path(".")
    try:
        names = os.listdir(folder)
    except OSError:
        return None
    highest: int | None = None
    for name in names:
        found = regex.fullmatch(name)
        if found is None:
            continue
        try:
            count = int(found.group(1).strip(), base)
        except ValueError:
            continue
        # Only names the format writes: left7.jpg is not one of left%04i.%s's.
        if count >= 0 and Path(format_filename(filename_format, count)).name == name:
            highest = count if highest is None else max(highest, count)
    return highest


def unused_count(filename_format: str, count: int) -> int:
    """`count`, or the first count after it whose file does not exist (a file
    that appeared since the node looked is never overwritten either)."""
    if not has_count(filename_format):
        return count
    while os.path.lexists(format_filename(filename_format, count)):
        count += 1
    return count


def file_format_of(filename: str) -> str:
    """The Pillow format writing `filename` (from its extension)."""
    suffix = Path(filename).suffix.lower()
    if suffix in COMMON_FORMATS:
        return COMMON_FORMATS[suffix]
    from PIL import Image as PillowImage

    file_format = PillowImage.registered_extensions().get(suffix)
    if file_format is None or file_format not in PillowImage.SAVE:
        raise ValueError(
            f"cannot write {filename!r}: unknown image type {suffix or '(no extension)'}; "
            "use .jpg or .png"
        )
    return file_format


def write_problem(error: OSError) -> str:
    """Why a file could not be written, in words (mkdir of a folder whose
    name is taken by a file says only "File exists")."""
    if isinstance(error, FileExistsError | NotADirectoryError) and error.filename:
        return f"{error.filename} is a file, not a folder"
    return error.strerror or str(error)


def _file_mode() -> int:
    """The mode a plain open() would give a new file (0o666 less the umask);
    the temporary file of atomic_write is private (0o600) until renamed."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


FILE_MODE = _file_mode()


def write_image(path: Path, picture: PillowImage.Image, file_format: str) -> None:
    """Encode first, then write through a temporary file and a rename."""
    buffer = io.BytesIO()
    options = {"quality": JPEG_QUALITY} if file_format == "JPEG" else {}
    picture.save(buffer, format=file_format, **options)
    atomic_write(path, buffer.getvalue(), mode=FILE_MODE)
