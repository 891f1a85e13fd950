"""Fast DDS and Linux facts (catkinpy/ros/dds/): the GUID prefix layout, the
RTPS port mapping and what /proc tells, each checked once here."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from collections.abc import Iterator

import pytest

from catkinpy.ros.dds import participants, procfs
from catkinpy.ros.dds.guid import GuidPrefix
from catkinpy.ros.dds.participants import (
    domain_ports,
    domain_socket_inodes,
    local_participants,
    metatraffic_unicast_ports,
    process_gone,
)
from tests.support.ros_domain import next_domain_id, release_domain

# vendor 01 0f, host 5a 7c, pid 0x3039 (12345) little endian, random 9e 21, participant 1
FASTDDS = bytes.fromhex("010f5a7c39309e2101000000")


def test_a_fast_dds_prefix_tells_host_pid_and_process() -> None:
    prefix = GuidPrefix.of_gid(FASTDDS + bytes(4))  # a GID: prefix + entity id
    assert prefix.raw == FASTDDS
    assert prefix.is_fastdds and prefix.vendor == b"\x01\x0f"
    assert prefix.host == bytes.fromhex("5a7c")
    assert prefix.pid16 == 12345
    sibling = GuidPrefix(FASTDDS[:8] + bytes.fromhex("02000000"))  # same process, participant 2
    assert prefix.same_process(sibling) and prefix.same_host(sibling) and prefix != sibling
    other_process = GuidPrefix(FASTDDS[:6] + b"\x00\x00" + FASTDDS[8:])
    assert not prefix.same_process(other_process)
    assert GuidPrefix.from_hex(prefix.hex()) == prefix


def test_other_vendors_have_no_pid() -> None:
    cyclone = GuidPrefix(bytes.fromhex("0110") + FASTDDS[2:])
    assert not cyclone.is_fastdds
    assert cyclone.pid16 is None
    assert not process_gone(cyclone)  # unknown owner: never taken for dead


def test_the_rtps_port_mapping() -> None:
    assert domain_ports(0) == range(7400, 7650)
    assert domain_ports(3) == range(8150, 8400)
    # participant i of domain d: 7400 + 250 d + 10 + 2 i
    assert list(metatraffic_unicast_ports(3))[:3] == [8160, 8162, 8164]
    assert len(metatraffic_unicast_ports(3)) == 120


@pytest.fixture
def domain() -> Iterator[int]:
    claimed = next_domain_id()
    yield claimed
    release_domain(claimed)


def test_a_bound_metatraffic_port_counts_as_a_participant(domain: int) -> None:
    before = local_participants(domain)
    assert before == 0  # next_domain_id hands out unused domains
    port = metatraffic_unicast_ports(domain)[0]
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", port))
        assert local_participants(domain) == 1
        inode = str(os.fstat(sock.fileno()).st_ino)
        assert (port, inode) in (procfs.udp_sockets() or [])
        assert domain_socket_inodes(domain) == {inode}
        assert inode in (procfs.socket_inodes(os.getpid()) or set())
    assert local_participants(domain) == 0


def test_in_the_ephemeral_range_a_port_counts_only_with_its_pair(
    domain: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Linux hands ports of that range to any socket bound to port 0: a stray
    one on a metatraffic port made domain 101 look a participant short, and
    each `node list` waited out its deadline. As if the test's domain lay
    there (domains from 101 up do)."""
    ports = domain_ports(domain)
    monkeypatch.setattr(participants, "ephemeral_ports", lambda: ports)
    port = metatraffic_unicast_ports(domain)[3]
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as stray:
        stray.bind(("127.0.0.1", port))
        assert local_participants(domain) == 0
        assert domain_socket_inodes(domain) == set()
        assert domain not in (participants.participants_by_domain() or {})
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as user:
            user.bind(("127.0.0.1", port + 1))  # a participant binds both
            assert local_participants(domain) == 1
            assert len(domain_socket_inodes(domain) or ()) == 2
            assert (participants.participants_by_domain() or {}).get(domain) == 1


def test_the_ephemeral_range_is_the_kernel_s() -> None:
    low, high = (int(word) for word in
                 open("/proc/sys/net/ipv4/ip_local_port_range").read().split())  # fmt: skip
    assert participants.ephemeral_ports() == range(low, high + 1)


def test_proc_knows_this_process() -> None:
    me = os.getpid()
    assert procfs.alive(me) and procfs.exists(me)
    assert me in procfs.pids_ending_in(me & 0xFFFF)
    assert all(pid & 0xFFFF == me & 0xFFFF for pid in procfs.pids_ending_in(me & 0xFFFF))
    assert (procfs.environ(me) or {}).get("PATH") == os.environ.get("PATH")
    assert (procfs.program_name(me) or "").startswith("python")
    assert procfs.pid_max() >= me
    mine = FASTDDS[:4] + (me & 0xFFFF).to_bytes(2, "little") + FASTDDS[6:]
    assert not process_gone(GuidPrefix(mine))


def test_a_zombie_counts_as_ended_and_a_reaped_child_is_gone() -> None:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    os.waitid(os.P_PID, child.pid, os.WEXITED | os.WNOWAIT)  # ended, not reaped: a zombie
    assert procfs.exists(child.pid) and not procfs.alive(child.pid)
    child.wait()
    assert not procfs.exists(child.pid) and not procfs.alive(child.pid)
    assert procfs.environ(child.pid) is None and procfs.program_name(child.pid) is None


def test_peer_credentials_name_the_other_end() -> None:
    left, right = socket.socketpair(socket.AF_UNIX)
    with left, right:
        assert procfs.peer_credentials(left) == (os.getpid(), os.getuid())
