"""`catkinpy find PKG` and `catkinpy list` (rospack find / list)."""

from __future__ import annotations

from pathlib import Path

import pytest

from catkinpy.cli.app import run
from catkinpy.resources import bundled_dir
from tests.support.trees import cmake_lists, make_tree, package_xml


@pytest.fixture
def workspace(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    ws = make_tree(
        tmp_path / "ws",
        {
            "src/CMakeLists.txt": "# toplevel\n",
            "src/tutorial_pkg/package.xml": package_xml("tutorial_pkg", ["rclpy"]),
            "src/tutorial_pkg/CMakeLists.txt": cmake_lists("tutorial_pkg"),
            "src/deeper/other_pkg/package.xml": package_xml("other_pkg"),
            "src/deeper/other_pkg/CMakeLists.txt": cmake_lists("other_pkg"),
            "src/broken/package.xml": "<package><name>broken</nam></package>\n",
        },
    )
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("CATKINPY_WORKSPACES", raising=False)
    monkeypatch.chdir(ws / "src" / "tutorial_pkg")
    return ws


def test_find_prints_the_package_folder(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["find", "tutorial_pkg"]) == 0
    out, err = capsys.readouterr()
    assert (out, err) == (f"{workspace / 'src' / 'tutorial_pkg'}\n", "")
    assert run(["find", "astra_launch"]) == 0
    assert capsys.readouterr().out == f"{bundled_dir() / 'astra_launch'}\n"


def test_find_unknown_package_names_close_ones(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["find", "tutorial_pk"]) == 1
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith(
        "catkinpy find: error: package 'tutorial_pk' not found (did you mean tutorial_pkg?)"
    )
    assert "hint: " in err


def test_list_prints_name_and_path_per_package(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["list"]) == 0
    out, err = capsys.readouterr()
    lines = out.splitlines()
    assert f"tutorial_pkg {workspace / 'src' / 'tutorial_pkg'}" in lines
    assert f"other_pkg {workspace / 'src' / 'deeper' / 'other_pkg'}" in lines
    assert f"image_view {bundled_dir() / 'image_view'}" in lines
    assert [line.split(" ")[0] for line in lines] == sorted(line.split(" ")[0] for line in lines)
    # the broken package is skipped, and said so on stderr
    assert not any(line.startswith("broken ") for line in lines)
    assert err.startswith("catkinpy list: warning: skipped ")
    assert "broken" in err


def test_help_has_examples(capsys: pytest.CaptureFixture[str]) -> None:
    for command in ("find", "list"):
        assert run([command, "--help"]) == 0
        assert "Example: catkinpy " in capsys.readouterr().out
