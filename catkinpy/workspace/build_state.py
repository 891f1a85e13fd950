"""What the last successful `make` saw, so an unchanged workspace is a no-op.

`build/catkinpy_state.json` holds one fingerprint for the environment (the
catkinpy version, the interpreter, the workspace path, the templates, the set
of packages) and one per package (package.xml and CMakeLists.txt content, the
list of its Python files with their mtimes and sizes). A package whose
fingerprint and environment are unchanged needs neither checks nor writes.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from catkinpy import __version__
from catkinpy.fsutil import atomic_write

STATE_NAME = "catkinpy_state.json"
STATE_FORMAT = 1
_SKIP_DIRS = {"__pycache__", ".git", "build", "devel"}


@dataclass
class BuildState:
    environment: str = ""
    # package name -> fingerprint of its sources
    packages: dict[str, str] = field(default_factory=dict)

    def is_unchanged(self, environment: str, name: str, fingerprint: str) -> bool:
        return self.environment == environment and self.packages.get(name) == fingerprint


def load_state(build_dir: Path) -> BuildState:
    """The saved state, or an empty one when missing or unreadable (which
    simply makes the next make a full one)."""
    try:
        data = json.loads((build_dir / STATE_NAME).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return BuildState()
    if not isinstance(data, dict) or data.get("format") != STATE_FORMAT:
        return BuildState()
    packages = data.get("packages")
    environment = data.get("environment")
    if not isinstance(packages, dict) or not isinstance(environment, str):
        return BuildState()
    return BuildState(environment, {str(k): str(v) for k, v in packages.items()})


def save_state(build_dir: Path, state: BuildState) -> None:
    data = {"format": STATE_FORMAT, "environment": state.environment, "packages": state.packages}
    atomic_write(build_dir / STATE_NAME, json.dumps(data, indent=1, sort_keys=True) + "\n")


def _content(path: Path) -> bytes:
    try:
        return path.read_bytes() + b"\0"
    except OSError:
        return b"<missing>\0"


def package_fingerprint(folder: Path) -> str:
    """A digest of what `make` reads from the package in `folder`: its
    manifest files' content and each Python file's path, mtime and size
    (node sources are compiled, so an edit re-checks the package)."""
    hasher = hashlib.sha256(str(folder).encode())
    hasher.update(_content(folder / "package.xml"))
    hasher.update(_content(folder / "CMakeLists.txt"))
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if d not in _SKIP_DIRS and not d.startswith("."))
        for name in sorted(files):
            if name.endswith(".py"):
                path = os.path.join(root, name)
                try:
                    info = os.stat(path)
                except OSError:
                    continue
                hasher.update(f"{path}\0{info.st_mtime_ns}\0{info.st_size}\0".encode())
    return hasher.hexdigest()


def environment_fingerprint(
    root: Path, settings: Iterable[str], templates: Iterable[Path], packages: Iterable[str]
) -> str:
    """A digest of everything every package's result depends on: catkinpy's
    version, the workspace, the generated files' settings and templates, and
    the names and folders of all packages (a dependency may appear or go)."""
    hasher = hashlib.sha256(f"{__version__}\0{root}\0".encode())
    for value in settings:
        hasher.update(value.encode() + b"\0")
    for template in templates:
        hasher.update(str(template).encode() + b"\0")
        hasher.update(_content(template))
    for entry in sorted(packages):
        hasher.update(entry.encode() + b"\0")
    return hasher.hexdigest()
