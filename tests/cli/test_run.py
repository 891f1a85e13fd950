"""`catkinpy run PKG EXE [ARGS]`: lookup, errors, argument translation, exec.

Error paths run in-process (`run(argv)`, they never exec); paths that exec
run catkinpy as a subprocess. The nodes here are plain scripts (no rclpy):
what is tested is what catkinpy hands them. tests/integration/test_run_node.py
runs real ROS nodes.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.cli.app import run
from tests.support.cli import Result, catkinpy
from tests.support.trees import package_xml

PROFILE_VARS = ("FASTRTPS_DEFAULT_PROFILES_FILE", "FASTDDS_DEFAULT_PROFILES_FILE")

CMAKE_LISTS = """cmake_minimum_required(VERSION 3.0.2)
project(demo_pkg)

add_executable(${PROJECT_NAME}_echo src/echo_args.py)
# add_executable(${PROJECT_NAME}_node src/demo_pkg_node.py)
add_executable(missing_node src/missing.py)
"""

# Prints what the node received, then exits with the status given as `exit=N`.
ECHO_NODE = """import json, os, sys
print(json.dumps({"argv": sys.argv[1:],
                  "profile": os.environ.get("FASTRTPS_DEFAULT_PROFILES_FILE"),
                  "bootstrap": os.environ.get("_ROS_WHEELS_BOOTSTRAP_COMPLETE"),
                  "t": __import__("time").time()}), flush=True)
codes = [a[5:] for a in sys.argv if a.startswith("exit=")]
sys.exit(int(codes[0]) if codes else 0)
"""


@pytest.fixture
def workspace(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    ws = tmp_path / "ws"
    pkg = ws / "src" / "demo_pkg"
    (pkg / "src").mkdir(parents=True)
    (ws / "src" / "CMakeLists.txt").write_text("# toplevel\n", encoding="utf-8")
    (pkg / "package.xml").write_text(package_xml("demo_pkg"), encoding="utf-8")
    (pkg / "CMakeLists.txt").write_text(CMAKE_LISTS, encoding="utf-8")
    (pkg / "src" / "echo_args.py").write_text(ECHO_NODE, encoding="utf-8")
    scripts = pkg / "scripts"
    scripts.mkdir()
    shell = scripts / "hello.sh"
    shell.write_text('#!/bin/sh\necho "shell got: $*"\n', encoding="utf-8")
    shell.chmod(0o755)
    plain = scripts / "notes.txt"
    plain.write_text("not a program\n", encoding="utf-8")
    undeclared = scripts / "tool.py"
    undeclared.write_text(ECHO_NODE, encoding="utf-8")
    monkeypatch.chdir(ws)
    for key in ("ROS_PACKAGE_PATH", "CATKINPY_WORKSPACES", *PROFILE_VARS):
        monkeypatch.delenv(key, raising=False)
    return ws


def _run_sub(ws: Path, *args: str, env: dict[str, str] | None = None) -> Result:
    return catkinpy(env if env is not None else dict(os.environ), "run", *args, cwd=ws)


def test_unknown_package(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["run", "demo_pkk", "x"]) == 1
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith("catkinpy run: error: ")
    assert "demo_pkk" in err
    assert "demo_pkg" in err  # the close match
    assert "Traceback" not in err


def test_commented_executable_names_the_line(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["run", "demo_pkg", "demo_pkg_node"]) == 1
    out, err = capsys.readouterr()
    assert out == ""
    cmake = workspace / "src" / "demo_pkg" / "CMakeLists.txt"
    assert f"{cmake}:5" in err
    hint = [line for line in err.splitlines() if line.startswith("hint: ")]
    assert hint and "uncomment line 5" in hint[0] and "catkinpy make" in hint[0]


def test_unknown_executable_lists_available(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["run", "demo_pkg", "nope"]) == 1
    _, err = capsys.readouterr()
    assert "no executable 'nope'" in err
    available = next(line for line in err.splitlines() if "available:" in line)
    assert "demo_pkg_echo" in available and "hello.sh" in available
    assert "notes.txt" not in available


def test_declared_source_missing(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["run", "demo_pkg", "missing_node"]) == 1
    _, err = capsys.readouterr()
    assert "src/missing.py does not exist" in err
    assert "CMakeLists.txt:6" in err


def test_file_neither_executable_nor_python(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["run", "demo_pkg", "notes.txt"]) == 1
    _, err = capsys.readouterr()
    assert "neither executable nor a Python source" in err
    assert "chmod +x" in err


def test_help_has_example(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["run", "--help"]) == 0
    out, _ = capsys.readouterr()
    assert "Example: catkinpy run" in out


def test_missing_arguments_is_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["run", "demo_pkg"]) == 2


def test_node_gets_translated_args_env_and_exit_code(workspace: Path) -> None:
    result = _run_sub(
        workspace, "demo_pkg", "demo_pkg_echo", "file.txt", "_rate:=30", "__name:=renamed",
        "image:=/camera/rgb/image_raw", "exit=3",
    )
    assert result.code == 3, result.err
    got = json.loads(result.out)
    assert got["argv"] == [
        "file.txt", "exit=3", "--ros-args", "-p", "rate:=30", "-r", "__node:=renamed",
        "-r", "image:=/camera/rgb/image_raw",
    ]
    assert got["profile"].endswith("fastdds_profile.xml")
    assert got["bootstrap"] == "1"


def test_native_ros_args_and_help_reach_the_node(workspace: Path) -> None:
    result = _run_sub(workspace, "demo_pkg", "demo_pkg_echo", "--help", "--ros-args", "-p", "x:=1")
    assert result.code == 0, result.err
    assert json.loads(result.out)["argv"] == ["--help", "--ros-args", "-p", "x:=1"]


def test_user_profile_is_kept(workspace: Path) -> None:
    env = dict(os.environ, FASTRTPS_DEFAULT_PROFILES_FILE="/tmp/mine.xml")
    result = _run_sub(workspace, "demo_pkg", "demo_pkg_echo", env=env)
    assert json.loads(result.out)["profile"] == "/tmp/mine.xml"


def test_undeclared_python_file_and_shell_script(workspace: Path) -> None:
    python = _run_sub(workspace, "demo_pkg", "tool.py", "a")
    assert python.code == 0, python.err
    assert json.loads(python.out)["argv"] == ["a"]
    shell = _run_sub(workspace, "demo_pkg", "hello.sh", "x", "_p:=1")
    assert shell.code == 0, shell.err
    assert shell.out == "shell got: x --ros-args -p p:=1\n"


def test_dropped_ros1_key_is_noted(workspace: Path) -> None:
    result = _run_sub(workspace, "demo_pkg", "demo_pkg_echo", "__master:=http://h:11311")
    assert result.code == 0
    assert json.loads(result.out)["argv"] == []
    assert "catkinpy run: note: __master:=http://h:11311" in result.err


def test_start_imports_no_rclpy(workspace: Path) -> None:
    """(How fast `run` starts a node: benchmarks/bench_programs.py and bench_launch.py.)"""
    env = dict(os.environ, PYTHONPROFILEIMPORTTIME="1")
    result = _run_sub(workspace, "demo_pkg", "demo_pkg_echo", env=env)
    assert result.code == 0, result.err
    imported = {line.rsplit("|", 1)[-1].strip() for line in result.err.splitlines()}
    assert "catkinpy.workspace.node_lookup" in imported  # the catkinpy process is logged
    heavy = {"rclpy", "numpy", "jinja2", "yaml"}  # lxml is fine: package.xml is read
    assert not {name.split(".")[0] for name in imported} & heavy


def _imported(err: str) -> set[str]:
    """The top-level modules a PYTHONPROFILEIMPORTTIME run logged."""
    return {line.rsplit("|", 1)[-1].strip().split(".")[0] for line in err.splitlines()}


def test_plain_run_skips_typer_with_typers_errors(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """`run PKG EXE ...` with no option first runs without typer (~35 ms of
    the wait for `rosrun astra_launch camera`), from `catkinpy` and from the
    `rosrun` program; its errors are those of typer's path, line for line."""
    env = dict(os.environ, PYTHONPROFILEIMPORTTIME="1")
    plain = _run_sub(workspace, "demo_pkg", "demo_pkg_echo", "--", "--help", env=env)
    assert plain.code == 0, plain.err
    assert json.loads(plain.out.splitlines()[-1])["argv"] == ["--", "--help"]
    assert "typer" not in _imported(plain.err)
    rosrun = subprocess.run(
        [str(Path(sys.executable).parent / "rosrun"), "demo_pkg", "demo_pkg_echo", "r"],
        env=env, cwd=workspace, capture_output=True, text=True, timeout=30, check=False,
    )  # fmt: skip
    assert rosrun.returncode == 0, rosrun.stderr
    assert json.loads(rosrun.stdout)["argv"] == ["r"]
    assert "typer" not in _imported(rosrun.stderr)
    # An option before PKG goes through typer, and hands the node the same words.
    debug = _run_sub(workspace, "--debug", "demo_pkg", "demo_pkg_echo", "--", "--help", env=env)
    assert debug.code == 0, debug.err
    assert json.loads(debug.out.splitlines()[-1])["argv"] == ["--", "--help"]
    assert "typer" in _imported(debug.err)
    for argv in (["demo_pkk", "x"], ["demo_pkg", "nope"], ["demo_pkg", "missing_node"]):
        direct = _run_sub(workspace, *argv)
        assert direct.err.startswith("catkinpy run: error: "), argv
        assert run(["run", *argv]) == direct.code  # typer's path, in this process
        assert capsys.readouterr().err == direct.err


def test_program_that_cannot_be_executed(workspace: Path) -> None:
    """No #! line: run by sh as rosrun's shell would; a #! naming no program: two lines."""
    scripts = workspace / "src" / "demo_pkg" / "scripts"
    bare = scripts / "bare"
    bare.write_text('echo "sh ran: $*"\n', encoding="utf-8")
    bare.chmod(0o755)
    ran = _run_sub(workspace, "demo_pkg", "bare", "x")
    assert (ran.code, ran.out) == (0, "sh ran: x\n"), ran.err
    broken = scripts / "broken"
    broken.write_text("#!/no/such/interpreter\n", encoding="utf-8")
    broken.chmod(0o755)
    failed = _run_sub(workspace, "demo_pkg", "broken")
    assert failed.code == 1
    lines = failed.err.splitlines()
    assert lines[0].startswith("catkinpy run: error: cannot run ") and "broken" in lines[0]
    assert lines[1].startswith("hint: ") and len(lines) == 2


def test_prefix_runs_the_node_under_another_command(workspace: Path, tmp_path: Path) -> None:
    wrapper = tmp_path / "wrapper"
    wrapper.write_text('#!/bin/sh\necho "wrapper got: $*" >&2\nshift\nexec "$@"\n')
    wrapper.chmod(0o755)
    source = workspace / "src" / "demo_pkg" / "src" / "echo_args.py"
    result = _run_sub(workspace, "--prefix", f"{wrapper} X", "demo_pkg", "demo_pkg_echo", "a")
    assert result.code == 0, result.err
    assert json.loads(result.out)["argv"] == ["a"]
    assert f"wrapper got: X {sys.executable} {source} a" in result.err
    # A Python prefix (python3 -m pdb, -m cProfile) gets catkinpy's interpreter.
    script = "import sys; print(sys.executable, sys.argv[1:])"
    python = _run_sub(workspace, "-p", f"python3 -c '{script}'", "demo_pkg", "demo_pkg_echo", "b")
    assert python.code == 0, python.err
    assert python.out == f"{sys.executable} ['{source}', 'b']\n"


def test_debug_prints_where_and_what_it_runs(workspace: Path) -> None:
    result = _run_sub(workspace, "--debug", "demo_pkg", "demo_pkg_echo", "a")
    assert result.code == 0, result.err
    pkg = workspace / "src" / "demo_pkg"
    lines = result.out.splitlines()
    assert lines[:2] == [
        f"[rosrun] Looking in package dir: {pkg}",
        f"[rosrun] Running {sys.executable} {pkg / 'src' / 'echo_args.py'} a",
    ]
    assert json.loads(lines[2])["argv"] == ["a"]


def test_a_missing_prefix_program_is_named(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["run", "--prefix", "no-such-gdb --args", "demo_pkg", "demo_pkg_echo"]) == 1
    err = capsys.readouterr().err
    assert err.splitlines()[:2] == [
        "catkinpy run: error: cannot run the prefix no-such-gdb: no such program",
        "hint: install no-such-gdb, or give its path in --prefix",
    ]
    assert run(["run", "--prefix", "'unclosed", "demo_pkg", "demo_pkg_echo"]) == 2
