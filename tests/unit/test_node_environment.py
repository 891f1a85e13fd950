"""The environment node processes get: glibc's allocator keeps image-sized
buffers on the heap (MALLOC_TUNABLES), without overriding the user's own."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from catkinpy.ros.nodes.environment import MALLOC_TUNABLES, TUNABLES_VAR, node_environment

LOADER = Path("/lib64/ld-linux-x86-64.so.2")


def test_nodes_get_the_allocator_tunables() -> None:
    env = node_environment({"PATH": "/usr/bin"})
    assert env[TUNABLES_VAR].split(":") == [f"{k}={v}" for k, v in MALLOC_TUNABLES.items()]


def test_the_users_own_tunables_win() -> None:
    mine = "glibc.malloc.trim_threshold=0:glibc.malloc.arena_max=2"
    env = node_environment({"PATH": "/usr/bin", TUNABLES_VAR: mine})
    assert env[TUNABLES_VAR] == mine + ":glibc.malloc.mmap_threshold=4194304"
    assert node_environment(env)[TUNABLES_VAR] == env[TUNABLES_VAR]  # applied once


@pytest.mark.skipif(not LOADER.exists(), reason="needs the x86-64 glibc loader")
def test_glibc_takes_them() -> None:
    # A misspelt tunable is ignored silently: the loader lists what it took.
    listed = subprocess.run([str(LOADER), "--list-tunables"], capture_output=True, text=True,
                            env=node_environment({"PATH": "/usr/bin"}), check=False).stdout
    if not listed:
        pytest.skip("this loader cannot list its tunables (glibc < 2.33)")
    values = dict(line.split(": ", 1) for line in listed.splitlines() if ": " in line)
    for name, value in MALLOC_TUNABLES.items():
        assert values[name].split()[0] == hex(int(value))
