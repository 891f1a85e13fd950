"""Package discovery below src/: depth, CATKIN_IGNORE, duplicates, errors."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from catkinpy.errors import PackageError
from catkinpy.workspace.discovery import discover_packages, scan_packages
from catkinpy.workspace.model import Executable, Package
from tests.support.trees import make_tree, package_files, package_xml


def names(packages: list[Package]) -> list[str]:
    return [package.name for package in packages]


def test_packages_at_any_depth_sorted_by_name(tmp_path: Path) -> None:
    src = make_tree(
        tmp_path / "src",
        {
            **package_files("zeta"),
            **package_files("group/deeper/alpha"),
            **package_files("folder_name", name="middle"),
            "CMakeLists.txt": "# toplevel marker\n",
            "not_a_package/readme.txt": "nothing here",
        },
    )
    packages = discover_packages(src)
    assert names(packages) == ["alpha", "middle", "zeta"]
    assert packages[0].path == src / "group/deeper/alpha"
    assert packages[1].path == src / "folder_name"
    assert not any(package.bundled for package in packages)


def test_package_contents_come_from_both_files(tmp_path: Path) -> None:
    src = make_tree(
        tmp_path / "src",
        package_files("tutorial_pkg", depends=["rclpy"], executables={"node": "src/node.py"}),
    )
    [package] = discover_packages(src, bundled=True)
    assert package.bundled
    assert package.project == "tutorial_pkg"
    assert package.manifest.depend_names() == ["catkin", "rclpy"]
    assert package.executables == (
        Executable("node", src / "tutorial_pkg/src/node.py", "CMakeLists.txt:3"),
    )
    assert package.executable("node") is package.executables[0]


def test_no_descent_into_a_package(tmp_path: Path) -> None:
    src = make_tree(
        tmp_path / "src", {**package_files("outer"), **package_files("outer/test/inner")}
    )
    assert names(discover_packages(src)) == ["outer"]


def test_catkin_ignore_and_hidden_folders_are_skipped(tmp_path: Path) -> None:
    src = make_tree(
        tmp_path / "src",
        {
            **package_files("kept"),
            **package_files("ignored/sub/skipped"),
            "ignored/CATKIN_IGNORE": "",
            **package_files("colcon/skipped_too"),
            "colcon/skipped_too/COLCON_IGNORE": "",
            **package_files(".hidden/secret"),
        },
    )
    assert names(discover_packages(src)) == ["kept"]


def test_a_workspace_root_yields_its_sources_not_devel_copies(tmp_path: Path) -> None:
    ws = make_tree(
        tmp_path / "ws",
        {
            **package_files("src/real"),
            "devel/.catkin": "",
            "devel/share/real/package.xml": package_xml("real"),
            "build/CATKIN_IGNORE": "",
            "build/real/package.xml": package_xml("real"),
        },
    )
    [package] = discover_packages(ws)
    assert package.path == ws / "src" / "real"


def test_src_itself_may_be_a_package(tmp_path: Path) -> None:
    folder = make_tree(tmp_path / "pkg", package_files(".", name="solo"))
    assert names(discover_packages(folder)) == ["solo"]


def test_missing_src_has_no_packages(tmp_path: Path) -> None:
    assert discover_packages(tmp_path / "nowhere") == []


def test_symlink_loops_are_visited_once(tmp_path: Path) -> None:
    src = make_tree(tmp_path / "src", package_files("a/pkg"))
    os.symlink(src, src / "a" / "loop")
    os.symlink(src / "a" / "pkg", src / "alias")
    assert names(discover_packages(src)) == ["pkg"]


def test_duplicate_names_name_both_paths(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    make_tree(
        tmp_path / "src", {**package_files("one", name="same"), **package_files("two", name="same")}
    )
    monkeypatch.chdir(tmp_path)
    with pytest.raises(PackageError) as info:
        discover_packages(Path("src"))
    assert info.value.message == (
        "two packages are named 'same': src/one/package.xml and src/two/package.xml"
    )
    assert info.value.hint is not None and "CATKIN_IGNORE" in info.value.hint


def test_a_duplicate_through_a_link_names_the_real_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The link's target is the folder to rename or ignore (issue 19 item 19).
    make_tree(
        tmp_path, {**package_files("src/one", name="same"), **package_files("old/two", name="same")}
    )
    os.symlink(tmp_path / "old" / "two", tmp_path / "src" / "two")
    # A workspace reached through a link above src is not worth a remark.
    os.symlink(tmp_path, tmp_path / "ws")
    monkeypatch.chdir(tmp_path / "ws")
    with pytest.raises(PackageError) as info:
        discover_packages(Path("src"))
    assert info.value.message == (
        "two packages are named 'same': src/one/package.xml and src/two/package.xml "
        "(a link to old/two/package.xml)"
    )


def test_one_broken_package_raises_its_own_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    make_tree(
        tmp_path / "src",
        {**package_files("good"), "bad/package.xml": package_xml("bad", version="1")},
    )
    monkeypatch.chdir(tmp_path)
    with pytest.raises(PackageError) as info:
        discover_packages(Path("src"))
    assert info.value.message == "src/bad/package.xml has 1 problem"
    assert info.value.details == ["src/bad/package.xml:4: version '1' is not X.Y.Z (e.g. 0.1.0)"]


def test_all_broken_packages_are_reported_together(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    make_tree(
        tmp_path / "src",
        {
            **package_files("good"),
            "bad/package.xml": package_xml("bad", version="1"),
            "worse/package.xml": "<package>",
            **package_files("cmake"),
            "cmake/CMakeLists.txt": "project(cmake\n",
        },
    )
    monkeypatch.chdir(tmp_path)
    with pytest.raises(PackageError) as info:
        discover_packages(Path("src"))
    assert info.value.message == "3 packages in src have problems"
    assert info.value.details[0] == "src/bad/package.xml:4: version '1' is not X.Y.Z (e.g. 0.1.0)"
    assert info.value.details[1].startswith("src/cmake/CMakeLists.txt:1: unbalanced parentheses")
    assert info.value.details[2].startswith("src/worse/package.xml:1: malformed XML")
    good, broken = scan_packages(Path("src"))
    assert names(good) == ["good"]
    assert [item.folder.name for item in broken] == ["bad", "cmake", "worse"]


def test_hundred_packages_are_read_quickly(tmp_path: Path) -> None:
    files: dict[str, str] = {}
    for index in range(100):
        files.update(
            package_files(
                f"group{index % 10}/pkg_{index:03d}",
                depends=["rclpy", "std_msgs", f"pkg_{(index + 1) % 100:03d}"],
                executables={f"node_{index}": f"src/node_{index}.py"},
            )
        )
    src = make_tree(tmp_path / "src", files)
    best = float("inf")
    for _ in range(3):
        started = time.process_time()  # this process's CPU: neighbours do not count
        packages = discover_packages(src)
        best = min(best, time.process_time() - started)
    assert len(packages) == 100
    assert best < 0.25, f"100 packages took {best:.3f} s of CPU"
