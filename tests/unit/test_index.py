"""Package lookup: current workspace, ROS_PACKAGE_PATH, bundled underlay."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.errors import PackageError
from catkinpy.resources import bundled_dir
from catkinpy.workspace.discovery import discover_packages
from catkinpy.workspace.index import find_package, list_packages, package_roots, search_packages
from tests.support.trees import make_tree, package_files, package_xml


def workspace(root: Path, *packages: str) -> Path:
    files: dict[str, str] = {"src/CMakeLists.txt": "# toplevel\n"}
    for name in packages:
        files.update(package_files(f"src/{name}", name=name))
    return make_tree(root, files)


def bundled_names() -> list[str]:
    return [package.name for package in discover_packages(bundled_dir(), bundled=True)]


def test_current_workspace_from_any_folder_below_it(tmp_path: Path) -> None:
    ws = workspace(tmp_path / "ws", "tutorial_pkg", "helpers")
    deep = ws / "src" / "tutorial_pkg" / "launch"
    deep.mkdir()
    package = find_package("tutorial_pkg", cwd=deep, env={})
    assert package.path == ws / "src" / "tutorial_pkg"
    assert not package.bundled


def test_ros_package_path_entries_src_or_package_folders(tmp_path: Path) -> None:
    other = workspace(tmp_path / "other", "lib_a")
    single = make_tree(tmp_path / "single", package_files(".", name="lib_b"))
    env = {"ROS_PACKAGE_PATH": f"{other / 'src'}::{single}:{tmp_path / 'missing'}"}
    cwd = tmp_path / "elsewhere"
    cwd.mkdir()
    assert find_package("lib_a", cwd=cwd, env=env).path == other / "src" / "lib_a"
    assert find_package("lib_b", cwd=cwd, env=env).path == single
    names = [package.name for package in list_packages(cwd=cwd, env=env)]
    assert names == sorted(["lib_a", "lib_b", *bundled_names()])


def test_a_workspace_root_on_ros_package_path(tmp_path: Path) -> None:
    other = workspace(tmp_path / "other", "lib_a")
    copy = package_xml("lib_a")
    make_tree(other, {"devel/.catkin": str(other / "src"), "devel/share/lib_a/package.xml": copy})
    cwd = tmp_path / "elsewhere"
    cwd.mkdir()
    found = find_package("lib_a", cwd=cwd, env={"ROS_PACKAGE_PATH": str(other)})
    assert found.path == other / "src" / "lib_a"


def test_first_found_wins(tmp_path: Path) -> None:
    here = workspace(tmp_path / "here", "shared")
    there = workspace(tmp_path / "there", "shared", "image_view")
    env = {"ROS_PACKAGE_PATH": str(there / "src")}
    assert find_package("shared", cwd=here, env=env).path == here / "src" / "shared"
    # A workspace package shadows a bundled one, as an overlay does.
    shadow = find_package("image_view", cwd=here, env=env)
    assert shadow.path == there / "src" / "image_view" and not shadow.bundled
    packages = list_packages(cwd=here, env=env)
    assert [package.path for package in packages if package.name == "shared"] == [
        here / "src" / "shared"
    ]


def test_the_search_order(tmp_path: Path) -> None:
    ws = workspace(tmp_path / "ws")
    other = tmp_path / "other" / "src"
    env = {"ROS_PACKAGE_PATH": f"{other}:{ws / 'src'}"}
    assert package_roots(cwd=ws, env=env) == [
        (ws / "src", False),
        (other, False),
        (bundled_dir(), True),
    ]


def test_bundled_packages_are_the_underlay(tmp_path: Path) -> None:
    found = list_packages(cwd=tmp_path, env={})
    assert [package.name for package in found] == bundled_names()
    assert {"astra_launch", "image_view", "rosbot_description"} <= set(bundled_names())
    assert all(package.bundled for package in found)
    assert find_package("image_view", cwd=tmp_path, env={}).executable("image_saver")


def test_unknown_package_suggests_close_names(tmp_path: Path) -> None:
    ws = workspace(tmp_path / "ws", "tutorial_pkg")
    with pytest.raises(PackageError) as info:
        find_package("tutorial_pk", cwd=ws, env={})
    assert info.value.message == "package 'tutorial_pk' not found (did you mean tutorial_pkg?)"
    assert info.value.hint is not None
    assert "catkinpy list" in info.value.hint and "source devel/setup.sh" in info.value.hint
    assert info.value.details == []


def test_broken_packages_elsewhere_do_not_hide_good_ones(tmp_path: Path) -> None:
    ws = workspace(tmp_path / "ws", "good")
    make_tree(ws / "src", {"broken/package.xml": "<package>"})
    other = workspace(tmp_path / "other", "far")
    make_tree(other / "src", {"bad/package.xml": package_xml("bad", version="x")})
    env = {"ROS_PACKAGE_PATH": str(other / "src")}
    assert find_package("good", cwd=ws, env=env).name == "good"
    assert find_package("far", cwd=ws, env=env).name == "far"
    packages, skipped = search_packages(cwd=ws, env=env)
    assert "good" in [package.name for package in packages]
    assert [item.folder.name for item in skipped] == ["broken", "bad"]
    with pytest.raises(PackageError) as info:
        find_package("nothing", cwd=ws, env=env)
    assert [line.split(" has ")[0] for line in info.value.details] == [
        f"skipped: {ws / 'src/broken/package.xml'}",
        f"skipped: {other / 'src/bad/package.xml'}",
    ]


def test_a_broken_package_asked_for_by_folder_name_shows_its_problems(tmp_path: Path) -> None:
    ws = workspace(tmp_path / "ws")
    make_tree(ws / "src", {"tutorial_pkg/package.xml": package_xml("tutorial_pkg", version="1")})
    with pytest.raises(PackageError) as info:
        find_package("tutorial_pkg", cwd=ws, env={})
    assert info.value.message.endswith("tutorial_pkg/package.xml has 1 problem")
    assert info.value.details[0].endswith(":4: version '1' is not X.Y.Z (e.g. 0.1.0)")


def test_no_workspace_and_a_vanished_cwd_are_fine(tmp_path: Path) -> None:
    gone = tmp_path / "gone"
    assert [package.name for package in list_packages(cwd=gone, env={})] == bundled_names()


def test_the_workspace_domain_never_imports_rclpy() -> None:
    modules = ["index", "discovery", "validate", "ordering", "package_xml", "cmake_lists"]
    code = (
        "import sys\n"
        + "".join(f"import catkinpy.workspace.{name}\n" for name in modules)
        + "from catkinpy.workspace.index import list_packages\n"
        "from catkinpy.workspace.validate import known_ros_packages, is_importable\n"
        "list_packages(); known_ros_packages(); is_importable('std_msgs')\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('rclpy', 'std_msgs')))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert result.stdout.strip() == "[]"
    assert result.stderr == ""
