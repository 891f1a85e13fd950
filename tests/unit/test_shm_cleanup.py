"""catkinpy/ros/dds/shm.py: which Fast DDS files count as ownerless, on
files laid out as Fast DDS lays them (in a folder of the test's own, so that
no other run's /dev/shm is touched): a segment whose `_el` lock nobody holds
(as /proc/locks tells) once it is old enough, or that has none; a port of a
domain without participants, with no lock held, that no process maps; only
this user's regular files; nothing that blocks (a FIFO named like a lock);
and no lock of theirs ever taken."""

from __future__ import annotations

import fcntl
import mmap
import os
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from catkinpy.ros.dds import shm as shm_rules
from catkinpy.ros.dds.shm import SETTLE, Removed, usage

LATER = 10 * SETTLE  # seconds after the files were made: old enough to judge


def remove_ownerless(folder: Path, busy_domains: frozenset[int] = frozenset()) -> Removed:
    """The clean-up as it runs LATER seconds after the test made its files,
    with no participant of `busy_domains`' complement on this machine."""
    return shm_rules.remove_ownerless(folder, time.time() + LATER, set(busy_domains))

SEGMENT = "fastrtps_0123456789abcdef"
OTHER_SEGMENT = "fastrtps_fedcba9876543210"
PORT = "fastrtps_port7411"


@pytest.fixture
def shm(tmp_path: Path) -> Path:
    folder = tmp_path / "shm"
    folder.mkdir()
    return folder


@pytest.fixture
def held() -> Iterator[list[int]]:
    """File descriptors holding locks; closed (released) at the end."""
    fds: list[int] = []
    yield fds
    for fd in fds:
        os.close(fd)


def make(shm: Path, *names: str, size: int = 4096) -> None:
    for name in names:
        (shm / name).write_bytes(b"\1" * (0 if name.endswith(("_el", "_sl")) else size))


def lock(path: Path, held: list[int], mode: int = fcntl.LOCK_EX) -> None:
    fd = os.open(path, os.O_RDONLY)
    fcntl.flock(fd, mode | fcntl.LOCK_NB)
    held.append(fd)


def names(shm: Path) -> set[str]:
    return {p.name for p in shm.iterdir()}


def test_a_segment_whose_lock_is_free_goes_and_a_held_one_stays(
    shm: Path, held: list[int]
) -> None:
    make(shm, SEGMENT, SEGMENT + "_el", OTHER_SEGMENT, OTHER_SEGMENT + "_el")
    lock(shm / (OTHER_SEGMENT + "_el"), held)
    removed = remove_ownerless(shm)
    assert removed.segments == 1 and removed.bytes >= 4096
    assert names(shm) == {OTHER_SEGMENT, OTHER_SEGMENT + "_el"}


def test_a_segment_without_its_lock_has_lost_its_owner(shm: Path) -> None:
    make(shm, SEGMENT)
    assert remove_ownerless(shm).segments == 1
    assert names(shm) == set()


def test_a_port_goes_with_its_locks_and_semaphore_once_nobody_holds_or_maps_it(
    shm: Path,
) -> None:
    files = {PORT, PORT + "_el", f"sem.{PORT}_mutex"}
    make(shm, *files)
    assert usage(shm)[0] == 3
    removed = remove_ownerless(shm)
    assert (removed.segments, removed.ports) == (0, 1) and removed.bytes >= 8192
    assert names(shm) == set()


@pytest.mark.parametrize("lock_name", ["_el", "_sl"])
def test_a_port_with_a_reader_stays(shm: Path, held: list[int], lock_name: str) -> None:
    make(shm, PORT, PORT + lock_name)
    mode = fcntl.LOCK_SH if lock_name == "_sl" else fcntl.LOCK_EX
    lock(shm / (PORT + lock_name), held, mode)
    assert remove_ownerless(shm) == Removed()
    assert names(shm) == {PORT, PORT + lock_name}


@pytest.mark.parametrize("mapped", [PORT, f"sem.{PORT}_mutex"])
def test_a_port_a_process_maps_stays_though_no_lock_is_held(shm: Path, mapped: str) -> None:
    # A writer maps a port without locking it; an opener maps its semaphore.
    make(shm, PORT, PORT + "_el", f"sem.{PORT}_mutex")
    with open(shm / mapped, "r+b") as handle, mmap.mmap(handle.fileno(), 0):
        assert remove_ownerless(shm) == Removed()
    assert names(shm) == {PORT, PORT + "_el", f"sem.{PORT}_mutex"}
    assert remove_ownerless(shm).ports == 1  # unmapped now


def test_the_semaphore_of_a_port_unlinked_but_still_mapped_stays(shm: Path) -> None:
    # Fast DDS resets a zombie port by unlinking it; whoever still maps the
    # old one removes the semaphore when it closes the port.
    make(shm, PORT, f"sem.{PORT}_mutex")
    with open(shm / PORT, "r+b") as handle, mmap.mmap(handle.fileno(), 0):
        (shm / PORT).unlink()
        assert remove_ownerless(shm) == Removed()
        assert names(shm) == {f"sem.{PORT}_mutex"}
    assert remove_ownerless(shm).bytes > 0  # an orphan semaphore once unmapped
    assert names(shm) == set()


def test_links_and_fifos_named_like_fast_dds_files_are_left_alone(
    shm: Path, tmp_path: Path
) -> None:
    target = tmp_path / "precious"
    target.write_text("keep")
    (shm / SEGMENT).symlink_to(target)
    os.symlink(target, shm / (OTHER_SEGMENT + "_el"))
    os.mkfifo(shm / (PORT + "_el"))  # opening it for reading would block
    make(shm, PORT)
    assert remove_ownerless(shm) == Removed()
    assert target.read_text() == "keep"
    assert names(shm) == {SEGMENT, OTHER_SEGMENT + "_el", PORT + "_el", PORT}


@pytest.mark.skipif(os.geteuid() != 0, reason="needs root to give a file to another user")
def test_another_users_files_are_left_alone(shm: Path) -> None:
    make(shm, SEGMENT, SEGMENT + "_el", PORT, PORT + "_el")
    for name in (SEGMENT, SEGMENT + "_el", PORT):
        os.chown(shm / name, 65534, 65534)
    assert remove_ownerless(shm) == Removed()
    assert len(names(shm)) == 4


def test_nothing_there_is_nothing_removed(tmp_path: Path) -> None:
    assert remove_ownerless(tmp_path / "missing") == Removed()
    assert usage(tmp_path / "missing") == (0, 0)


def test_young_files_wait_and_are_counted(shm: Path) -> None:
    make(shm, SEGMENT, SEGMENT + "_el", PORT, PORT + "_el")
    young = shm_rules.remove_ownerless(shm, time.time(), set())
    assert young == Removed(waiting=1)
    assert len(names(shm)) == 4
    assert remove_ownerless(shm) == Removed(segments=1, ports=1, bytes=young.bytes + 8192)


def test_a_last_look_waits_for_young_files_and_judges_them(shm: Path) -> None:
    # A launch killed just after its node started: the watchdog's only look.
    make(shm, SEGMENT, SEGMENT + "_el")
    removed = shm_rules.remove_ownerless_at_last(shm)
    assert removed.segments == 1 and removed.waiting == 0
    assert names(shm) == set()


def test_a_port_of_a_domain_with_a_participant_here_stays(shm: Path) -> None:
    make(shm, PORT, PORT + "_el", f"sem.{PORT}_mutex")  # port 7411: domain 0
    assert remove_ownerless(shm, busy_domains=frozenset({0})) == Removed()
    odd = "fastrtps_port7399"  # outside the default port mapping: never judged
    make(shm, odd)
    assert remove_ownerless(shm).ports == 1
    assert names(shm) == {odd}


def test_no_lock_is_ever_taken(shm: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    taken: list[int] = []
    monkeypatch.setattr(fcntl, "flock", lambda fd, op: taken.append(op))
    make(shm, SEGMENT, SEGMENT + "_el", PORT, PORT + "_el")
    assert remove_ownerless(shm) == Removed(segments=1, ports=1, bytes=8192)
    assert taken == []
