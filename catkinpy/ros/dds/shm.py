"""Fast DDS's shared-memory files on Linux, and the removal of those nobody
owns any more (what `fastdds shm clean` does, limited to files of this user
that no live process holds). No rclpy here.

What Fast DDS (2.x names them `fastrtps_*`, 3.x `fastdds_*`) keeps in
/dev/shm, read from its src/cpp/rtps/transport/shared_mem/ and
src/cpp/utils/shared_memory/:

- A participant's data segment `<p>_<16 hex digits>` (16 MB with catkinpy's
  profile, one of the default 512 KB too) and its lock `<p>_<hex>_el`. The
  owner creates the lock and flock()s it exclusively *before* it creates the
  segment, and holds it while it lives (SharedMemManager's
  generate_segment_id_and_name). A lock that can be taken, or a segment
  without its lock, has no owner: its readers keep their mapping after an
  unlink, as Fast DDS's own watchdog assumes when it removes such segments.
- A port `<p>_port<N>` (52 KB: the ring of descriptors that writers push to
  the port's readers), the named semaphore `sem.<p>_port<N>_mutex` held
  while a port is opened, and a reader's lock: `<p>_port<N>_el` (exclusive,
  a unicast port) or `<p>_port<N>_sl` (shared, a multicast one). Writers
  map the port but take no lock, so a free lock alone does not make a port
  ownerless (unlike a segment): a port is removed only when no lock of it
  is held *and* no process maps the port or its semaphore. The map check
  comes first: a reader maps the port before it locks it, so a port being
  opened is seen mapped and never has its lock probed by us mid-opening.

Nothing here ever takes a lock of Fast DDS's: a participant that opens a
port flock()s its lock with LOCK_NB and gives the port up when that fails
("Failed init_port ...: open_and_lock_file failed"), so even a brief probe
breaks whoever opens the port at that moment (seen in parallel test runs).
Who holds a lock is read from /proc/locks instead. And since Fast DDS opens
a lock file, then locks it, a lock file is judged only once it is SETTLE
seconds old: a young unlocked one may be a participant's between those two
calls (the clean-up says how many it left for later: `waiting`).

A port is shared by every participant of its domain and reused by the next
one, so unlike segments ports do not pile up; one is removed only when its
domain has no participant left on this machine (no UDP socket in the
domain's RTPS port range) as well as no lock held and no mapping: a port
being opened by a participant that is starting is never pulled away from it.

Only regular files of this user are touched (/dev/shm is shared by every
user; names there can be planted), opened without following links.
"""

from __future__ import annotations

import os
import re
import stat
import time
from contextlib import suppress
from dataclasses import dataclass, replace
from pathlib import Path

from catkinpy.ros.dds import procfs
from catkinpy.ros.dds.participants import DOMAIN_GAIN, PORT_BASE, domain_ports

SHM_DIR = Path("/dev/shm")
SEGMENT = re.compile(r"^(?P<base>(?:fastrtps|fastdds)_[0-9a-f]{16})(?P<lock>_el)?$")
PORT = re.compile(r"^(?P<base>(?:fastrtps|fastdds)_port\d{1,5})(?P<lock>_el|_sl)?$")
PORT_MUTEX = re.compile(r"^sem\.(?P<base>(?:fastrtps|fastdds)_port\d{1,5})_mutex$")
# Bits that would let another user's process write (so use) one of our files.
OTHERS_WRITE = stat.S_IWGRP | stat.S_IWOTH
# A lock file younger than this may be between Fast DDS's open and its flock.
SETTLE = 1.0


@dataclass(frozen=True)
class Removed:
    """What one clean-up removed: participants' segments, ports, and the RAM
    the removed files held (their allocated blocks, not their sizes)."""

    segments: int = 0
    ports: int = 0
    bytes: int = 0
    waiting: int = 0  # unowned-looking segments too young to judge yet (see SETTLE)

    def __add__(self, other: Removed) -> Removed:
        return Removed(
            self.segments + other.segments, self.ports + other.ports,
            self.bytes + other.bytes, self.waiting + other.waiting,
        )  # fmt: skip


@dataclass
class _Group:
    """The files of one segment or one port, by role."""

    files: dict[str, Path]
    port: Path | None = None  # a port's segment, whether it exists or not


def remove_ownerless(
    shm_dir: Path = SHM_DIR,
    now: float | None = None,
    busy_domains: set[int] | None = None,
    remove: bool = True,
) -> Removed:
    """Remove the Fast DDS segments and ports of `shm_dir` that belong to
    this user and that no live process owns; what was removed. Never raises
    for a file that vanished or cannot be read: it is left alone. (`now`
    and `busy_domains` default to the clock and this machine's sockets.)
    With `remove` false nothing is removed: what would be (doctor's look)."""
    try:
        names = os.listdir(shm_dir)
    except OSError:
        return Removed()
    locked = procfs.locked_inodes()
    if locked is None:
        return Removed()  # who holds what cannot be told: touch nothing
    now = time.time() if now is None else now
    segments: dict[str, _Group] = {}
    ports: dict[str, _Group] = {}
    for name in names:
        if match := SEGMENT.match(name):
            role = "lock" if match["lock"] else "data"
            segments.setdefault(match["base"], _Group({})).files[role] = shm_dir / name
        elif match := PORT.match(name):
            role = match["lock"] or "data"
            port = ports.setdefault(match["base"], _Group({}, shm_dir / match["base"]))
            port.files[role] = shm_dir / name
        elif match := PORT_MUTEX.match(name):
            port = ports.setdefault(match["base"], _Group({}, shm_dir / match["base"]))
            port.files["mutex"] = shm_dir / name
    removed = Removed()
    for group in segments.values():
        removed += _remove_segment(group, locked, now, remove)
    busy = _busy_domains() if busy_domains is None else busy_domains
    candidates = [
        g for g in ports.values()
        if _all_mine(g) and _idle_port(g, busy) and not _held(g, locked, now)
    ]  # fmt: skip
    if candidates:
        mapped, unseen_others = _mapped_files(shm_dir)
        for group in candidates:
            removed += _remove_port(group, mapped, unseen_others, remove)
    return removed


def _busy_domains() -> set[int] | None:
    """The domains with a participant on this machine (a UDP socket bound in
    their RTPS port range); None when that cannot be told."""
    sockets = procfs.udp_sockets()
    if sockets is None:
        return None
    return {(port - PORT_BASE) // DOMAIN_GAIN for port, _ in sockets if port >= PORT_BASE}


def _idle_port(group: _Group, busy: set[int] | None) -> bool:
    """Whether the port's domain has no participant here (ports outside the
    default RTPS port mapping are never judged idle)."""
    assert group.port is not None
    number = int(group.port.name.rsplit("port", 1)[1])
    domain = (number - PORT_BASE) // DOMAIN_GAIN
    if busy is None or number < PORT_BASE or number not in domain_ports(domain):
        return False
    return domain not in busy


def _held(group: _Group, locked: set[tuple[int, int]], now: float) -> bool:
    """Whether a lock of the group is held, or too young to tell."""
    for role in ("lock", "_el", "_sl"):
        path = group.files.get(role)
        if path is None:
            continue
        status = _mine(path)
        if status is None or (status.st_dev, status.st_ino) in locked:
            return True
        if now - status.st_mtime < SETTLE:
            return True
    return False


def _mine(path: Path) -> os.stat_result | None:
    """`path`'s status when it is a regular file of this user, else None."""
    try:
        status = path.lstat()
    except OSError:
        return None
    if not stat.S_ISREG(status.st_mode) or status.st_uid != os.geteuid():
        return None
    return status


def _all_mine(group: _Group) -> bool:
    return all(_mine(path) is not None for path in group.files.values())


def _unlink(paths: list[Path], remove: bool = True) -> int:
    """Unlink `paths` (only count them unless `remove`); the bytes their blocks held."""
    freed = 0
    for path in paths:
        status = _mine(path)
        if status is None:
            continue
        with suppress(OSError):
            if remove:
                path.unlink()
            freed += status.st_blocks * 512
    return freed


def remove_ownerless_at_last(shm_dir: Path = SHM_DIR) -> Removed:
    """remove_ownerless for a last look (nothing will look later: a launch's
    watchdog after the launch was killed): files too young to judge are
    waited for, SETTLE seconds, and judged once more."""
    first = remove_ownerless(shm_dir)
    if not first.waiting:
        return first
    time.sleep(SETTLE)
    second = remove_ownerless(shm_dir)
    return replace(first + second, waiting=second.waiting)


def _remove_segment(
    group: _Group, locked: set[tuple[int, int]], now: float, remove: bool
) -> Removed:
    data, lock = group.files.get("data"), group.files.get("lock")
    if data is not None and _mine(data) is None:
        return Removed()  # another user's (or not a file): not ours to judge
    judged = lock if lock is not None else data
    assert judged is not None
    status = _mine(judged)
    if status is None or (status.st_dev, status.st_ino) in locked:
        return Removed()  # its owner lives (or it is not ours)
    if now - status.st_mtime < SETTLE:
        # The lock comes before the segment (and a segment without one has
        # lost its owner), but a young file may be a participant's that is
        # about to lock it.
        return Removed(waiting=1)
    freed = _unlink([data] if data is not None else [], remove)
    freed += _unlink([lock] if lock is not None else [], remove)
    return Removed(segments=1 if data is not None else 0, bytes=freed)


def _remove_port(group: _Group, mapped: set[str], unseen_others: bool, remove: bool) -> Removed:
    files = group.files
    if str(group.port) in mapped:
        # Mapped, even once unlinked ("(deleted)" in the maps): the process
        # removes the port's semaphore itself when it closes the port.
        return Removed()
    for role in ("data", "mutex"):
        path = files.get(role)
        if path is None:
            continue
        if str(path) in mapped:
            return Removed()  # a writer, a reader or an opener has it mapped
        status = _mine(path)
        if status is None or (unseen_others and status.st_mode & OTHERS_WRITE):
            return Removed()  # a process we could not look into may use it
    others = [files[r] for r in ("data", "mutex") if r in files]
    freed = _unlink(others, remove)
    freed += _unlink([files[r] for r in ("_el", "_sl") if r in files], remove)
    return Removed(ports=1 if "data" in files else 0, bytes=freed)


def _mapped_files(shm_dir: Path) -> tuple[set[str], bool]:
    """The files of `shm_dir` that some process maps (named under `shm_dir`),
    and whether the maps of some other user's process could not be read."""
    paths, unseen_others = procfs.mapped_files(os.path.realpath(shm_dir))
    return {os.path.join(shm_dir, os.path.basename(p)) for p in paths}, unseen_others


def usage(shm_dir: Path = SHM_DIR) -> tuple[int, int]:
    """(how many Fast DDS files, the bytes their blocks hold) in `shm_dir`."""
    count = used = 0
    try:
        names = os.listdir(shm_dir)
    except OSError:
        return 0, 0
    for name in names:
        if SEGMENT.match(name) or PORT.match(name) or PORT_MUTEX.match(name):
            with suppress(OSError):
                used += (shm_dir / name).lstat().st_blocks * 512
                count += 1
    return count, used
