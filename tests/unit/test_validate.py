"""make's checks: REP 144 names, unknown dependencies, node sources."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.errors import BuildError
from catkinpy.workspace.discovery import discover_packages
from catkinpy.workspace.model import Package
from catkinpy.workspace.validate import (
    check_sources,
    is_importable,
    known_ros_packages,
    sources_error,
    validate_packages,
)
from tests.support.trees import cmake_lists, make_tree, package_files, package_xml

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def ws(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The workspace root, which is also the current folder (short paths)."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def discover(ws: Path, files: dict[str, str]) -> list[Package]:
    make_tree(ws / "src", files)
    return discover_packages(Path("src"))


def problems(packages: list[Package], known: set[str] | None = None) -> BuildError:
    with pytest.raises(BuildError) as info:
        validate_packages(packages, known_ros_packages() if known is None else known)
    return info.value


def test_a_good_workspace_passes(ws: Path) -> None:
    packages = discover(
        ws,
        {
            **package_files(
                "tutorial_pkg",
                depends=["roscpp", "rclpy", "std_msgs", "sensor_msgs", "helpers", "numpy"],
                executables={"tutorial_pkg_node": "src/tutorial_pkg_node.py"},
            ),
            **package_files("helpers", depends=["python3-yaml", "astra_launch"]),
        },
    )
    validate_packages(packages, known_ros_packages() | {"astra_launch"})


def test_known_ros_packages() -> None:
    known = known_ros_packages()
    assert {"rclpy", "std_msgs", "sensor_msgs", "std_srvs", "catkin", "roscpp", "rospy"} <= known
    assert {"astra_launch", "image_view", "rosbot_description"} <= known


def test_rep_144_names(ws: Path) -> None:
    packages = discover(
        ws, {**package_files("Upper", name="MyPkg"), **package_files("dash", name="my-pkg")}
    )
    error = problems(packages)
    assert error.message == "2 problems in MyPkg, my-pkg"
    assert error.details == [
        "src/Upper/package.xml:3: package name 'MyPkg' does not follow REP 144 (lowercase "
        "letters, digits and '_', starting with a letter)",
        "src/dash/package.xml:3: package name 'my-pkg' does not follow REP 144 (lowercase "
        "letters, digits and '_', starting with a letter)",
    ]
    assert error.hint is not None and "REP 144" in error.hint


def test_missing_dependency_names_the_package_asking_and_the_line(ws: Path) -> None:
    packages = discover(
        ws, package_files("tutorial_pkg", depends=["rclpy", "std_msg", "no_such_thing"])
    )
    error = problems(packages)
    assert error.message == "2 problems in tutorial_pkg"
    assert error.details == [
        "src/tutorial_pkg/package.xml:10: tutorial_pkg depends on 'std_msg' (<depend>), which "
        "is not in the workspace, not bundled with catkinpy and not an installed Python package "
        "(did you mean 'std_msgs'?)",
        "src/tutorial_pkg/package.xml:11: tutorial_pkg depends on 'no_such_thing' (<depend>), "
        "which is not in the workspace, not bundled with catkinpy and not an installed Python "
        "package",
    ]
    assert error.hint is not None and "remove the tag" in error.hint


def test_a_missing_dependency_named_by_several_tags_is_one_problem(ws: Path) -> None:
    files = package_files("p")
    files["p/package.xml"] = package_xml("p", ["ghost"], tag="build_depend").replace(
        "</package>", "  <exec_depend>ghost</exec_depend>\n  <test_depend>ghost</test_depend>\n"
        "</package>"
    )
    error = problems(discover(ws, files))
    assert error.details == [
        "src/p/package.xml:9: p depends on 'ghost' (<build_depend>; also lines 10, 11), which "
        "is not in the workspace, not bundled with catkinpy and not an installed Python package"
    ]


def test_known_names_and_bundled_packages_are_accepted(ws: Path) -> None:
    packages = discover(ws, package_files("a", depends=["elsewhere", "image_view"]))
    [problem] = problems(packages, set()).details
    assert "'elsewhere'" in problem
    validate_packages(packages, {"elsewhere"})


def test_importable_packages_without_importing_them() -> None:
    assert is_importable("numpy") and is_importable("python3-yaml")
    assert not is_importable("rcl")  # a namespace folder of the ROS wheels, not a package
    assert not is_importable("no_such_module_xyz") and not is_importable("not a name")


def test_missing_source_names_cmake_lists_line(ws: Path) -> None:
    files = package_files("p", executables={"p_node": "src/p_node.py"})
    del files["p/src/p_node.py"]
    [package] = discover(ws, files)
    assert check_sources(package) == [
        "src/p/CMakeLists.txt:3: executable 'p_node': src/p/src/p_node.py does not exist"
    ]
    error = problems([package])
    assert error.details == check_sources(package)
    assert error.hint is not None and "create it" in error.hint


def test_syntax_error_is_file_and_line(ws: Path) -> None:
    files = package_files("p", executables={"a": "src/a.py", "b": "src/b.py", "c": "src/c.py"})
    files["p/src/a.py"] = "import rclpy\n\ndef main(:\n    pass\n"
    files["p/src/b.py"] = "def main():\n  x = 1\n    y = 2\n"
    [package] = discover(ws, files)
    assert check_sources(package) == [
        "src/p/src/a.py:3: SyntaxError: invalid syntax",
        "src/p/src/b.py:3: IndentationError: unexpected indent",
    ]
    assert problems([package]).message == "2 problems in p"


def test_syntax_warnings_are_not_printed(ws: Path) -> None:
    # In a subprocess: pytest itself would catch the warning.
    files = package_files("p", executables={"a": "src/a.py"})
    files["p/src/a.py"] = "x = 1\nif x is 1:\n    pass\n"
    discover(ws, files)
    code = (
        "from pathlib import Path\n"
        "from catkinpy.workspace.discovery import load_package\n"
        "from catkinpy.workspace.validate import check_sources\n"
        "print(check_sources(load_package(Path('src/p'))))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True,
        env={**os.environ, "PYTHONPATH": str(REPO)},
    )
    assert (result.stdout, result.stderr) == ("[]\n", "")


def test_cpp_sources_get_advice(ws: Path) -> None:
    files = package_files("tutorial_pkg")
    files["tutorial_pkg/CMakeLists.txt"] = cmake_lists(
        "tutorial_pkg", {"${PROJECT_NAME}_node": "src/tutorial_pkg_node.cpp"}
    )
    [package] = discover(ws, files)
    assert check_sources(package) == [
        "src/tutorial_pkg/CMakeLists.txt:3: executable 'tutorial_pkg_node': "
        "src/tutorial_pkg/src/tutorial_pkg_node.cpp is C/C++, but catkinpy runs Python nodes: "
        "write the node in Python (src/tutorial_pkg/src/tutorial_pkg_node.py) and name that "
        "file here"
    ]


def test_sources_can_be_left_to_check_sources(ws: Path) -> None:
    files = package_files("p", executables={"a": "src/a.py"})
    files["p/src/a.py"] = "def (\n"
    packages = discover(ws, files)
    validate_packages(packages, known_ros_packages(), sources=False)
    results = [(package, check_sources(package)) for package in packages]
    error = sources_error(results)
    assert error is not None and error.details == ["src/p/src/a.py:1: SyntaxError: invalid syntax"]
    assert sources_error([(packages[0], [])]) is None


def test_duplicate_executable_names(ws: Path) -> None:
    files = package_files("p", executables={"a": "src/a.py"})
    files["p/CMakeLists.txt"] += "add_executable(a src/a.py)\n"
    error = problems(discover(ws, files))
    assert error.details == [
        "src/p/CMakeLists.txt:4: executable 'a' is declared again (first at CMakeLists.txt:3)"
    ]


def test_every_problem_of_every_package_at_once(ws: Path) -> None:
    files = {
        **package_files("good", executables={"n": "src/n.py"}),
        "Bad/package.xml": package_xml("Bad", ["ghost"]),
        "Bad/CMakeLists.txt": cmake_lists("Bad", {"x": "src/x.py"}),
    }
    error = problems(discover(ws, files))
    assert error.message == "3 problems in Bad"
    assert [line.split(": ", 1)[0] for line in error.details] == [
        "src/Bad/package.xml:3",
        "src/Bad/package.xml:9",
        "src/Bad/CMakeLists.txt:3",
    ]
