"""The daemon's address tells network namespaces apart: processes of two
namespaces (two "hosts" of tests/integration/test_two_hosts.py) share the
socket folder but not the graph, so each namespace has its own daemon."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from catkinpy.ros.daemon import address


def test_the_address_holds_the_network_namespace(monkeypatch: pytest.MonkeyPatch) -> None:
    env = {"ROS_DOMAIN_ID": "7"}
    here = address.daemon_address(env)
    assert address.network_namespace() == os.readlink("/proc/self/ns/net")
    assert address.daemon_address(env) == here  # the same namespace, the same daemon
    monkeypatch.setattr(address, "network_namespace", lambda: "net:[1]")
    elsewhere = address.daemon_address(env)
    assert elsewhere != here
    assert address.address_domain(elsewhere) == address.address_domain(here) == "7"
    assert os.path.dirname(elsewhere) == os.path.dirname(here)


@pytest.mark.skipif(os.geteuid() != 0 or shutil.which("unshare") is None,
                    reason="needs root and unshare for a network namespace")  # fmt: skip
def test_a_process_in_another_network_namespace_has_another_address() -> None:
    code = ("from catkinpy.ros.daemon.address import daemon_address; "
            "print(daemon_address({'ROS_DOMAIN_ID': '7'}))")  # fmt: skip
    here = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, timeout=60).stdout.strip()  # fmt: skip
    other = subprocess.run(["unshare", "--net", sys.executable, "-c", code],
                           capture_output=True, text=True, check=True, timeout=60)  # fmt: skip
    assert here == address.daemon_address({"ROS_DOMAIN_ID": "7"})
    assert other.stdout.strip() not in ("", here)
