"""Shell completion: the candidates for each position, read from the
workspace (and, for live names, the graph), and the shell functions that ask
for them in bash, zsh and dash."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.cli.command_tree import TyperCommandTree
from catkinpy.completion import ARGUMENT_KINDS, candidates
from catkinpy.shell_functions import render_shell_functions
from tests.support.bundled import camera_argv
from tests.support.graph import GraphProbe
from tests.support.procs import ProcessGroup
from tests.support.system_packages import require
from tests.support.trees import cmake_lists, make_tree, package_xml

TREE = TyperCommandTree()


@pytest.fixture
def workspace(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    ws = tmp_path / "ws"
    make_tree(
        ws,
        {
            "src/CMakeLists.txt": "# toplevel\n",
            "src/tutorial_pkg/package.xml": package_xml("tutorial_pkg"),
            "src/tutorial_pkg/CMakeLists.txt": cmake_lists(
                "tutorial_pkg", {"tutorial_pkg_node": "src/tutorial_pkg_node.py"}
            ),
            "src/tutorial_pkg/src/tutorial_pkg_node.py": "print('hi')\n",
            "src/tutorial_pkg/launch/tutorial_2.launch": "<launch/>\n",
            "src/tutorial_pkg/launch/image_saver.launch": "<launch/>\n",
        },
    )
    monkeypatch.chdir(ws)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    return ws


def test_commands_subcommands_and_options_come_from_the_cli() -> None:
    # No hidden spelling (init-workspace, create-pkg, shell_init) nor option.
    assert candidates(["catkinpy", ""], 1, TREE) == [
        "bag", "console", "cp", "create_pkg", "daemon", "doctor", "edit", "find", "graph",
        "image_view", "init_workspace", "launch", "list", "ls", "make", "msg", "multicast", "node",
        "pack", "param", "plot", "run", "service", "shell-init", "srv", "topic", "tutorial",
    ]  # fmt: skip
    assert candidates(["rqt_graph", "--se"], 1, TREE) == ["--serve", "--services"]
    assert candidates(["rosnode", ""], 1, TREE) == ["cleanup", "info", "kill", "list", "ping"]
    assert candidates(["catkinpy", "-"], 1, TREE) == ["--debug", "--help", "--version", "-h"]
    assert candidates(["catkinpy", "topic", "echo", "--"], 3, TREE) == [
        "--clear", "--filter", "--help", "--no-daemon", "--noarr", "--nostr", "--offset",
        "--timeout",
    ]  # fmt: skip
    assert candidates(["catkinpy", "topic", "hz", "--"], 3, TREE) == [
        "--filter", "--help", "--no-daemon", "--timeout", "--wall-time", "--window",
    ]  # fmt: skip
    assert "--rosdistro" not in candidates(["catkinpy", "create_pkg", "-"], 2, TREE)  # hidden
    assert candidates(["catkinpy", "make", ""], 2, TREE) == []  # a command: no subcommands


def test_option_values_are_not_arguments(workspace: Path) -> None:
    asked: list[str] = []

    def live(kind: str) -> list[str]:
        asked.append(kind)
        return ["/camera/rgb/image_raw"]

    assert candidates(["rostopic", "echo", "-n", "5", "/ca"], 4, TREE, live=live) == [
        "/camera/rgb/image_raw",
    ]  # fmt: skip
    assert candidates(["rostopic", "echo", "--noarr", "/ca"], 3, TREE, live=live) == [
        "/camera/rgb/image_raw",
    ]  # fmt: skip
    assert candidates(["rostopic", "echo", "-n", ""], 3, TREE, live=live) == []  # a count
    assert candidates(["catkin_make", "--only-pkg-with-deps", "tu"], 2, TREE) == ["tutorial_pkg"]
    assert candidates(["catkinpy", "--debug", "make", "--pkg", "tu"], 4, TREE) == ["tutorial_pkg"]
    assert candidates(["rosrun", "tutorial_pkg", "tutorial_pkg_node", "-"], 3, TREE) == []
    assert asked == ["topics", "topics"]


def test_argument_kinds_name_commands_of_the_cli() -> None:
    for group, command in ARGUMENT_KINDS:
        assert command in (TREE.subcommands([group], command) or []), (group, command)


def test_commands_packages_executables_and_launch_files(workspace: Path) -> None:
    assert candidates(["catkinpy", "tu"], 1, TREE) == ["tutorial"]
    assert candidates(["rosrun", "tut"], 1, TREE) == ["tutorial_pkg"]
    assert "astra_launch" in candidates(["rosrun", ""], 1, TREE)  # the bundled underlay too
    assert candidates(["rosrun", "tutorial_pkg", ""], 2, TREE) == ["tutorial_pkg_node"]
    assert candidates(["catkinpy", "run", "astra_launch", ""], 3, TREE) == ["camera"]
    assert candidates(["roslaunch", "tutorial_pkg", "i"], 2, TREE) == ["image_saver.launch"]
    assert candidates(["roslaunch", "tutorial_pkg", "tutorial_2.launch", ""], 3, TREE) == []
    assert candidates(["rospack", "f"], 1, TREE) == ["find"]
    assert candidates(["rospack", "find", "tutorial_p"], 2, TREE) == ["tutorial_pkg"]
    assert candidates(["rospack", "depends-on1", "tutorial_p"], 2, TREE) == ["tutorial_pkg"]
    assert candidates(["rospack", "list", "tutorial_p"], 2, TREE) == []
    assert candidates(["rosls", "tutorial_p"], 1, TREE) == ["tutorial_pkg"]
    assert candidates(["rosed", "tutorial_p"], 1, TREE) == ["tutorial_pkg"]
    assert candidates(["roscp", "tutorial_pkg", ""], 2, TREE) == []  # a file: the shell's
    assert candidates(["roscd", "tutorial_p"], 1, TREE) == ["tutorial_pkg"]
    assert candidates(["catkinpy", "make", "--pkg", "tu"], 3, TREE) == ["tutorial_pkg"]
    assert candidates(["catkinpy", "create_pkg", "new_pkg", "tut"], 3, TREE) == ["tutorial_pkg"]
    assert candidates(["catkinpy", "create_pkg", "tut"], 2, TREE) == []


def test_groups_steps_interfaces_and_live_names(workspace: Path) -> None:
    assert candidates(["rostopic", "e"], 1, TREE) == ["echo"]
    assert candidates(["catkinpy", "tutorial", "check", "05"], 3, TREE) == ["05_param"]
    assert candidates(["rosmsg", "show", "sensor_msgs/Im"], 2, TREE) == [
        "sensor_msgs/Image", "sensor_msgs/Imu",
    ]  # fmt: skip
    assert "std_srvs/Trigger" in candidates(["rossrv", "show", "std_srvs/"], 2, TREE)
    asked: list[str] = []

    def live(kind: str) -> list[str]:
        asked.append(kind)
        return {"topics": ["/camera/rgb/image_raw", "/rosout"], "services": ["/a/save"]}[kind]

    assert candidates(["rostopic", "echo", "/ca"], 2, TREE, live=live) == ["/camera/rgb/image_raw"]
    assert candidates(["rosservice", "call", ""], 2, TREE, live=live) == ["/a/save"]
    assert candidates(["rostopic", "echo", "/camera/rgb/image_raw", ""], 3, TREE, live=live) == []
    assert asked == ["topics", "services"]


def test_rosbag_record_topics_and_play_files_then_topics() -> None:
    def live(kind: str) -> list[str]:
        return {"topics": ["/camera/rgb/image_raw", "/rosout"]}[kind]

    assert candidates(["rosbag", ""], 1, TREE) == ["info", "play", "record", "reindex"]
    assert candidates(["rosbag", "record", "/c"], 2, TREE, live=live) == ["/camera/rgb/image_raw"]
    assert candidates(["rosbag", "record", "-O", "x", "/rosout", "/c"], 5, TREE, live=live) == [
        "/camera/rgb/image_raw",
    ]  # fmt: skip
    assert candidates(["rosbag", "record", "-O", ""], 3, TREE, live=live) == []  # a file name
    assert candidates(["rosbag", "play", "x.mcap", ""], 3, TREE, live=live) == []  # files: shell
    assert candidates(["rosbag", "play", "x.mcap", "--topics", "/r"], 4, TREE, live=live) == [
        "/rosout",
    ]  # fmt: skip
    assert "--wait-for-subscribers" in candidates(["rosbag", "play", "--w"], 2, TREE)


def _complete_in(shell: list[str], script: str, cwd: Path, first: str = "") -> str:
    """Run `first`, then the setup text, then `script` in `shell`."""
    setup = first + render_shell_functions(f"{sys.executable} -m catkinpy")
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    done = subprocess.run(
        [*shell, setup + script], cwd=cwd, env=env, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_bash_completes_rosrun(workspace: Path) -> None:
    out = _complete_in(
        ["bash", "-c"],
        'COMP_WORDS=(rosrun tutorial_pkg ""); COMP_CWORD=2; _catkinpy_complete\n'
        'printf "<%s>\\n" "${COMPREPLY[@]}"; complete -p roslaunch\n',
        workspace,
    )
    assert out == (
        "<tutorial_pkg_node>\ncomplete -o default -F _catkinpy_complete roslaunch\n"
    )


def test_zsh_completes_with_its_completion_system(workspace: Path) -> None:
    require("zsh", "zsh")
    out = _complete_in(
        ["zsh", "-c"],
        'COMP_WORDS=(roslaunch tutorial_pkg t); COMP_CWORD=2; _catkinpy_complete\n'
        "print -l $COMPREPLY\n",
        workspace,
        first="autoload -U compinit && compinit -u\n",  # as a ~/.zshrc does before
    )
    assert out == "tutorial_2.launch\n"


def test_dash_reads_the_same_file(workspace: Path) -> None:
    assert _complete_in(["dash", "-c"] if shutil.which("dash") else ["sh", "-c"],
                        "type rosrun >/dev/null && echo ok\n", workspace) == "ok\n"  # fmt: skip


@pytest.mark.ros
@pytest.mark.timeout(60)
def test_live_topic_names_come_from_the_graph(procs: ProcessGroup, graph: GraphProbe) -> None:
    procs.start(camera_argv(rate=5, width=8, height=6))
    graph.wait_for_node("/camera")
    done = subprocess.run(
        [sys.executable, "-m", "catkinpy", "_complete", "rostopic", "echo", "/cam"],
        env={**procs.env, "CATKINPY_COMP_CWORD": "2"}, capture_output=True, text=True,
        timeout=30,
    )  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "/camera/rgb/image_raw\n", "")
