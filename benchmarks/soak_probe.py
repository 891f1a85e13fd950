"""What benchmarks/soak_launch.py measures of a running launch, read from
/proc and /dev/shm: every process of the soak (found by a marker variable in
its environment, so that the graph daemon, a watchdog or an escaped child
count too, wherever they were reparented), their memory, descriptors and
threads, the Fast DDS files they hold, and the images image_saver wrote."""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from catkinpy.process_tree import descendants, process_info

PROC = Path("/proc")
SHM_DIR = Path("/dev/shm")
FAST_DDS_PREFIXES = ("fastrtps_", "fastdds_", "sem.fastrtps_", "sem.fastdds_")


@dataclass(frozen=True)
class SoakProcess:
    pid: int
    starttime: int
    command: str  # its argv, joined, for the report
    rss_kib: int
    fds: int
    threads: int
    shm_files: frozenset[str]  # Fast DDS files of /dev/shm it maps or holds open


def _status_field(status: str, key: str) -> int:
    for line in status.splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1])
    return 0


def _shm_names(pid: int) -> set[str]:
    """The Fast DDS files of /dev/shm that `pid` maps (segments, ports, the
    ports' semaphores) or has open (the locks)."""
    names: set[str] = set()
    try:
        maps = (PROC / str(pid) / "maps").read_text(errors="replace")
    except OSError:
        maps = ""
    for line in maps.splitlines():
        path = line.split(None, 5)[5] if len(line.split(None, 5)) == 6 else ""
        if path.startswith(f"{SHM_DIR}/") and not path.endswith(" (deleted)"):
            names.add(path.removeprefix(f"{SHM_DIR}/"))
    try:
        fds = os.listdir(PROC / str(pid) / "fd")
    except OSError:
        fds = []
    for fd in fds:
        try:
            target = os.readlink(PROC / str(pid) / "fd" / fd)
        except OSError:
            continue
        if target.startswith(f"{SHM_DIR}/") and not target.endswith(" (deleted)"):
            names.add(target.removeprefix(f"{SHM_DIR}/"))
    return {name for name in names if name.startswith(FAST_DDS_PREFIXES)}


def _read(pid: int) -> SoakProcess | None:
    info = process_info(pid)
    base = PROC / str(pid)
    try:
        status = (base / "status").read_text()
        fds = len(os.listdir(base / "fd"))
        command = (base / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return None  # it ended meanwhile
    if info is None or not info.running:
        return None
    return SoakProcess(
        pid=pid, starttime=info.starttime, command=command.strip(),
        rss_kib=_status_field(status, "VmRSS"), fds=fds,
        threads=_status_field(status, "Threads"), shm_files=frozenset(_shm_names(pid)),
    )  # fmt: skip


def marked_pids(marker: str) -> set[int]:
    """This user's running processes whose environment holds `marker`
    (`NAME=value`), this one apart (it may hold it: a caller chose the tag);
    others' environments cannot be read and are skipped."""
    wanted = marker.encode() + b"\0"
    found: set[int] = set()
    for entry in os.listdir(PROC):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            environ = (PROC / entry / "environ").read_bytes()
        except OSError:
            continue
        if environ.startswith(wanted) or b"\0" + wanted in environ:
            found.add(int(entry))
    return found


def soak_processes(launch_pid: int, marker: str) -> tuple[list[SoakProcess], list[SoakProcess]]:
    """The launch's tree (it and its descendants) and the soak's other
    processes (marked, outside that tree: the graph daemon, a watchdog, an
    escaped child), as read now."""
    tree_pids = {launch_pid} | {info.pid for info in descendants(launch_pid)}
    other_pids = marked_pids(marker) - tree_pids
    tree = [p for pid in sorted(tree_pids) if (p := _read(pid)) is not None]
    others = [p for pid in sorted(other_pids) if (p := _read(pid)) is not None]
    return tree, others


def still_running(processes: Iterable[SoakProcess]) -> list[SoakProcess]:
    """Those of `processes` that still run (the same process: same start time)."""
    left = []
    for process in processes:
        info = process_info(process.pid)
        if info is not None and info.running and info.starttime == process.starttime:
            left.append(process)
    return left


def shm_files(names: Iterable[str]) -> tuple[int, frozenset[tuple[str, int]]]:
    """The RAM that those of the /dev/shm files `names` which exist hold
    (allocated blocks: a 16 MB segment holds what was written to it), and
    those files as (name, inode): Fast DDS reuses a port's name, in another
    domain too, so a name seen again later may be someone else's file."""
    size = 0
    found: set[tuple[str, int]] = set()
    for name in names:
        try:
            info = os.lstat(SHM_DIR / name)
        except OSError:
            continue
        found.add((name, info.st_ino))
        size += info.st_blocks * 512
    return size, frozenset(found)


def shm_snapshot() -> frozenset[tuple[str, int]]:
    """Every Fast DDS file in /dev/shm now, as (name, inode)."""
    try:
        names = [n for n in os.listdir(SHM_DIR) if n.startswith(FAST_DDS_PREFIXES)]
    except OSError:
        return frozenset()
    return shm_files(names)[1]


def shm_still_there(files: Iterable[tuple[str, int]]) -> tuple[list[str], list[str]]:
    """Those of `files` (name, inode) that still exist, the same files: those
    no process maps or holds open (left), and those another process uses (a
    port's name recurs across domains: other domains' participants share it)."""
    there = []
    for name, inode in files:
        try:
            if os.lstat(SHM_DIR / name).st_ino == inode:
                there.append(name)
        except OSError:
            continue
    users = _shm_users()
    used = sorted(name for name in there if _base(name) in users)
    return sorted(set(there) - set(used)), used


def _base(name: str) -> str:
    """The segment or port a file belongs to: itself, its lock, its semaphore."""
    base = name.removeprefix("sem.").removesuffix("_mutex")
    return base.removesuffix("_el").removesuffix("_sl")


def _shm_users() -> set[str]:
    """The segments and ports (by _base) that some process now maps or holds open."""
    return {
        _base(name) for entry in os.listdir(PROC) if entry.isdigit()
        for name in _shm_names(int(entry))
    }  # fmt: skip


@dataclass(frozen=True)
class Images:
    count: int
    invalid: tuple[str, ...]  # names of files Pillow could not decode


def saved_images(folder: Path, checked: dict[str, bool], final: bool = False) -> Images:
    """The images image_saver wrote in `folder` (image0000.jpg, ...), each
    decoded once by Pillow (`checked` remembers the verdicts between calls).
    While the launch runs the newest is left for later (it may be being
    written); `final`: every one, once the launch has ended."""
    from PIL import Image

    files = sorted(folder.glob("image[0-9]*.*"))
    for path in files if final else files[:-1]:
        if path.name not in checked:
            try:
                with Image.open(path) as image:
                    image.load()
                checked[path.name] = image.width > 0 and image.height > 0
            except (OSError, SyntaxError, ValueError):
                checked[path.name] = False
    invalid = tuple(name for name, valid in checked.items() if not valid)
    return Images(count=len(files), invalid=invalid)
