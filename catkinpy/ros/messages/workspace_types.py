"""Custom types of the workspace in this running process (the CLI's own
topic echo / pub, service call, msg show): the Python packages that
`catkinpy make` built into devel/ put on sys.path, and their typesupport
libraries loaded before the first publisher, subscription or client of such
a type (the dispatch opens them by bare name, which LD_LIBRARY_PATH as this
process started with cannot find; a loaded library is found by its soname).

The devel spaces are those of interfaces/devels.py (the workspace holding
the current folder, then those of the sourced setup files), then catkinpy's
cache (interfaces/bundled_cache.py), found once per process.
"""

from __future__ import annotations

import sys
import threading
from functools import cache
from pathlib import Path

_lock = threading.Lock()
_ready: list[bool] = []


@cache
def workspace_devels() -> tuple[Path, ...]:
    """The devel spaces with custom interfaces this process sees (and,
    last, catkinpy's cache of the interfaces it builds itself: tf2_msgs)."""
    from catkinpy.interfaces.bundled_cache import cached_devels
    from catkinpy.interfaces.devels import interface_devels

    devels = interface_devels()
    return (*devels, *cached_devels(devels))


def workspace_packages() -> frozenset[str]:
    from catkinpy.interfaces.layout import DevelLayout, packages_in

    devels = workspace_devels()
    return frozenset(name for devel in devels for name in packages_in(DevelLayout(devel)))


def use_workspace_types(package: str) -> bool:
    """Make the types of every workspace devel space usable here when
    `package` is one of theirs (once per process); whether it is."""
    if package not in workspace_packages():
        return False
    with _lock:
        if not _ready:
            from catkinpy.interfaces.layout import DevelLayout, preload_typesupports

            devels = workspace_devels()
            for devel in reversed(devels):  # the first devel ends up first on sys.path
                folder = str(DevelLayout(devel).python)
                if folder in sys.path:
                    sys.path.remove(folder)
                sys.path.insert(0, folder)
            preload_typesupports(list(devels))
            _ready.append(True)
    return True
