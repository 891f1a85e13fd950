"""What the last successful `make` saw, so an unchanged workspace is a no-op.

`build/catkinpy_state.json` holds one fingerprint for the environment (the
catkinpy version, the interpreter, the workspace path, the templates, the
package folders) and a record per package: the fingerprint of its folder
(package.xml and CMakeLists.txt content, the list of its Python files with
mtimes and sizes), its executables and their sources, and the notes make
printed for it.

Everything here works on folders, without parsing a package.xml: a no-op
make walks src/, compares fingerprints and is done (no XML parser loaded).
"""

from __future__ import annotations

import json
import os
import zlib
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

from catkinpy import __version__

STATE_NAME = "catkinpy_state.json"
STATE_FORMAT = 3
_SKIP_DIRS = {"__pycache__", "build", "devel", "venv", "node_modules"}  # and hidden ones


@dataclass(frozen=True)
class PackageRecord:
    folder: str
    fingerprint: str
    executables: tuple[str, ...] = ()
    sources: tuple[str, ...] = ()  # of each executable, in the same order
    notes: tuple[str, ...] = ()


@dataclass
class BuildState:
    environment: str = ""
    order: list[str] = field(default_factory=list)  # every package, topologically
    packages: dict[str, PackageRecord] = field(default_factory=dict)

    def is_unchanged(self, environment: str, name: str, fingerprint: str) -> bool:
        record = self.packages.get(name)
        return (
            self.environment == environment
            and record is not None
            and record.fingerprint == fingerprint
        )


def _record(data: object) -> PackageRecord | None:
    if not isinstance(data, dict):
        return None
    try:
        return PackageRecord(
            folder=str(data["folder"]),
            fingerprint=str(data["fingerprint"]),
            executables=tuple(str(x) for x in data.get("executables", ())),
            sources=tuple(str(x) for x in data.get("sources", ())),
            notes=tuple(str(x) for x in data.get("notes", ())),
        )
    except (KeyError, TypeError):
        return None


def load_state(build_dir: Path) -> BuildState:
    """The saved state, or an empty one when missing or unreadable (which
    simply makes the next make a full one)."""
    try:
        data = json.loads((build_dir / STATE_NAME).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return BuildState()
    if not isinstance(data, dict) or data.get("format") != STATE_FORMAT:
        return BuildState()
    packages, environment, order = data.get("packages"), data.get("environment"), data.get("order")
    if not isinstance(packages, dict) or not isinstance(environment, str):
        return BuildState()
    if not isinstance(order, list):
        return BuildState()
    records = {str(name): _record(value) for name, value in packages.items()}
    if any(record is None for record in records.values()):
        return BuildState()
    return BuildState(
        environment,
        [str(name) for name in order],
        {name: record for name, record in records.items() if record is not None},
    )


def save_state(build_dir: Path, state: BuildState) -> None:
    # fsutil pulls in tempfile: only a make that writes needs it.
    from catkinpy.fsutil import atomic_write

    data = {
        "format": STATE_FORMAT,
        "environment": state.environment,
        "order": state.order,
        "packages": {name: asdict(record) for name, record in state.packages.items()},
    }
    atomic_write(build_dir / STATE_NAME, json.dumps(data, indent=1, sort_keys=True) + "\n")


class _Digest:
    """CRC-32 and Adler-32 of everything fed in, and its length: a 64-bit
    change detector from zlib, which is loaded anyway (hashlib's OpenSSL
    binding costs ~3 ms of every no-op make). Only ever compared with the
    digest of the previous make, where a collision would need an edit that
    keeps both checksums and the length."""

    def __init__(self, data: bytes = b"") -> None:
        self._crc = zlib.crc32(data)
        self._adler = zlib.adler32(data)
        self._length = len(data)

    def update(self, data: bytes) -> None:
        self._crc = zlib.crc32(data, self._crc)
        self._adler = zlib.adler32(data, self._adler)
        self._length += len(data)

    def hexdigest(self) -> str:
        return f"{self._crc:08x}{self._adler:08x}-{self._length}"


def _content(path: Path) -> bytes:
    try:
        return path.read_bytes() + b"\0"
    except OSError:
        return b"<missing>\0"


def _stamp(path: str) -> bytes:
    try:
        info = os.stat(path)
    except OSError:
        return f"{path}\0<missing>\0".encode()
    return f"{path}\0{info.st_mtime_ns}\0{info.st_size}\0".encode()


def package_fingerprint(folder: Path, sources: Sequence[str] = ()) -> str:
    """A digest of what `make` reads from the package in `folder`: its
    manifest files' content, each Python file's path, mtime and size, and
    those of its executables' `sources` (which may lack the .py suffix, as
    `catkin_install_python(PROGRAMS scripts/talker)` allows). Node sources
    are compiled, so an edit re-checks the package."""
    hasher = _Digest(str(folder).encode() + b"\0")
    hasher.update(_content(folder / "package.xml"))
    hasher.update(_content(folder / "CMakeLists.txt"))
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if d not in _SKIP_DIRS and not d.startswith("."))
        for name in sorted(files):
            if name.endswith(".py"):
                hasher.update(_stamp(os.path.join(root, name)))
    for source in sources:
        hasher.update(b"source\0" + _stamp(source))
    return hasher.hexdigest()


def environment_fingerprint(
    root: Path, settings: Iterable[str], templates: Iterable[Path], folders: Iterable[Path]
) -> str:
    """A digest of what every package's result depends on: catkinpy's
    version, the workspace, the generated files' settings and templates, and
    the package folders (a package may appear or go)."""
    hasher = _Digest(f"{__version__}\0{root}\0".encode())
    for value in settings:
        hasher.update(value.encode() + b"\0")
    for template in templates:
        hasher.update(str(template).encode() + b"\0")
        hasher.update(_content(template))
    for folder in sorted(str(folder) for folder in folders):
        hasher.update(folder.encode() + b"\0")
    return hasher.hexdigest()
