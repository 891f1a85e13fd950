"""The interface stages' cheap parts (which packages they apply to, what
their fingerprints read), the job tokens, and which devel spaces a process
gets custom types from. The stages' real work runs in
tests/integration/test_make_interfaces.py."""

from __future__ import annotations

import os
import threading
import time
from pathlib import Path

import pytest

from catkinpy.interfaces.bundled_cache import CACHE_VAR
from catkinpy.interfaces.devels import interface_devels
from catkinpy.interfaces.fingerprint import compiler_identity, interface_paths
from catkinpy.interfaces.layout import DevelLayout, packages_in
from catkinpy.ros.nodes.environment import node_environment, workspace_node_environment
from catkinpy.workspace.discovery import load_package
from catkinpy.workspace.pipeline.inputs import PackageFiles
from catkinpy.workspace.pipeline.tokens import JobTokens
from catkinpy.workspace.stages.interface_build import remove_stale_interfaces
from catkinpy.workspace.stages.interfaces import (
    CompileInterfacesStage,
    GenerateInterfacesStage,
    has_interfaces,
)
from tests.support.trees import cmake_lists, make_tree, package_xml


def _package(root: Path, files: dict[str, str], cmake: str | None = None) -> Path:
    folder = root / "pkg_msgs"
    make_tree(
        folder,
        {
            "package.xml": package_xml("pkg_msgs", ["std_msgs"]),
            "CMakeLists.txt": cmake or cmake_lists("pkg_msgs"),
            **files,
        },
    )
    return folder


@pytest.mark.parametrize(
    ("files", "calls", "expected"),
    [
        ({"msg/Num.msg": "int32 num\n"}, "", True),
        ({"srv/Add.srv": "int32 a\n---\nint32 b\n"}, "", True),
        ({"action/Go.action": "int32 a\n---\n---\n"}, "", True),
        ({"msg/": ""}, "", False),  # an empty msg/ folder
        ({"msg/.Hidden.msg": "int32 x\n", "msg/notes.txt": "x"}, "", False),
        ({"Num.msg": "int32 num\n"}, "", False),  # not in msg/
        ({}, "add_message_files(FILES Num.msg)\n", True),  # named, missing: an error later
        ({}, "generate_messages(DEPENDENCIES std_msgs)\n", False),  # names nothing
        ({}, "# add_message_files(FILES Num.msg)\n", False),  # commented, as the template has it
    ],
)
def test_which_packages_have_interfaces(
    tmp_path: Path, files: dict[str, str], calls: str, expected: bool
) -> None:
    folder = _package(tmp_path, files, cmake_lists("pkg_msgs") + calls)
    assert has_interfaces(load_package(folder)) is expected


def test_interface_paths_are_the_files_in_the_kind_folders(tmp_path: Path) -> None:
    folder = _package(
        tmp_path,
        {
            "srv/Add.srv": "",
            "msg/B.msg": "",
            "msg/A.msg": "",
            "action/Go.action": "",
            "msg/sub/C.msg": "",  # not directly in msg/
            "msg/Add.srv": "",  # wrong suffix for its folder
            "msg/.D.msg": "",
        },
    )
    found = interface_paths(folder, PackageFiles(folder).listing())
    assert [path.relative_to(folder).as_posix() for path in found] == [
        "msg/A.msg",
        "msg/B.msg",
        "srv/Add.srv",
        "action/Go.action",
    ]


def test_the_fingerprints_read_the_definitions_and_the_tools(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    plain = PackageFiles(_package(tmp_path / "plain", {}))
    generate, compile_ = GenerateInterfacesStage(), CompileInterfacesStage()
    assert generate.inputs(plain).stamps == () and compile_.inputs(plain).values == ()
    folder = _package(tmp_path / "with", {"msg/Num.msg": "int32 num\n"})
    files = PackageFiles(folder)
    inputs = generate.inputs(files)
    assert folder / "msg" / "Num.msg" in inputs.contents
    assert folder / "package.xml" in inputs.contents
    assert any("rosidl_generator_py" in str(path) for path in inputs.stamps)
    monkeypatch.setenv("CC", "clang")
    monkeypatch.setenv("CXX", "clang++")
    with_clang = compile_.inputs(files).values
    monkeypatch.setenv("CC", "gcc")
    monkeypatch.setenv("CXX", "g++")
    assert compile_.inputs(files).values != with_clang


def test_compiler_identity_follows_find_compilers_order(tmp_path: Path) -> None:
    assert compiler_identity({"CC": "clang", "CXX": "clang++"}) == "env:clang\0clang++"
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for name in ("cc", "c++"):
        (bin_dir / name).write_text("#!/bin/sh\n")
        (bin_dir / name).chmod(0o755)
    assert compiler_identity({"PATH": str(bin_dir)}).startswith(f"system:{bin_dir}/cc\0")
    assert compiler_identity({"PATH": str(tmp_path / "none")}) in ("zig", "none")


def test_job_tokens_bound_the_processes_of_every_job() -> None:
    tokens = JobTokens(2)
    running, most = 0, 0
    lock = threading.Lock()

    def process() -> None:
        nonlocal running, most
        with tokens.token():
            with lock:
                running += 1
                most = max(most, running)
            time.sleep(0.01)
            with lock:
                running -= 1

    threads = [threading.Thread(target=process) for _ in range(12)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert most <= 2


def _devel(root: Path, packages: tuple[str, ...] = ("demo_msgs",), catkinpy: bool = True) -> Path:
    devel = root / "devel"
    index = devel / "share" / "ament_index" / "resource_index" / "rosidl_interfaces"
    index.mkdir(parents=True)
    for name in packages:
        (index / name).write_text("msg/A.idl\n")
    if catkinpy:
        (devel / ".built_by").write_text("catkinpy make")
    (root / "src").mkdir(exist_ok=True)
    (root / "src" / "CMakeLists.txt").write_text("# toplevel\n")
    return devel


def test_devels_come_from_the_workspace_then_the_sourced_setup_files(tmp_path: Path) -> None:
    here = _devel(tmp_path / "here")
    under = _devel(tmp_path / "under")
    sourced = _devel(tmp_path / "sourced")
    ros2 = _devel(tmp_path / "opt_ros", catkinpy=False)  # a ROS 2 install's prefix
    empty = _devel(tmp_path / "empty", packages=())
    env = {
        "ROS_PACKAGE_PATH": os.pathsep.join([str(under.parent / "src"), str(here.parent / "src")]),
        "AMENT_PREFIX_PATH": os.pathsep.join([str(sourced), str(ros2), str(empty), str(here)]),
    }
    found = interface_devels(cwd=here.parent / "src", env=env)
    assert found == [here, under, sourced]
    assert interface_devels(cwd=tmp_path, env={}) == []
    node_folder = under.parent / "src" / "pkg" / "src"
    node_folder.mkdir(parents=True)
    assert interface_devels(cwd=tmp_path, env={}, starts=[node_folder]) == [under]


def test_nodes_get_the_devel_paths_without_a_sourced_setup(tmp_path: Path) -> None:
    devel = _devel(tmp_path / "ws")
    base = {"PATH": "/usr/bin", "LD_LIBRARY_PATH": "/x", CACHE_VAR: str(tmp_path / "cache")}
    env = workspace_node_environment(base, cwd=tmp_path / "ws" / "src")
    layout = DevelLayout(devel)
    assert env["LD_LIBRARY_PATH"].split(os.pathsep)[0] == str(layout.lib)
    assert env["PYTHONPATH"] == str(layout.python)
    assert env["AMENT_PREFIX_PATH"] == str(devel)
    assert workspace_node_environment(base, cwd=tmp_path) == node_environment(base)


def test_stale_interfaces_are_uninstalled(tmp_path: Path) -> None:
    devel = _devel(tmp_path / "ws", packages=("kept_msgs", "gone_msgs"))
    layout = DevelLayout(devel)
    for name in ("kept_msgs", "gone_msgs"):
        layout.python_package(name).mkdir(parents=True)
        layout.library(name, "rosidl_generator_c").write_text("lib")
    assert remove_stale_interfaces(devel, ["kept_msgs", "node_pkg"]) == ["gone_msgs"]
    assert packages_in(layout) == ["kept_msgs"]
    assert not layout.python_package("gone_msgs").exists()
    assert not layout.library("gone_msgs", "rosidl_generator_c").exists()
    assert layout.library("kept_msgs", "rosidl_generator_c").exists()
