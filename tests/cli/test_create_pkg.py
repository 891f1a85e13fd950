"""`catkinpy create_pkg` as the learner types it: output like
catkin_create_pkg's, golden package.xml / CMakeLists.txt, bad input, and the
same command run from a built wheel.

Regenerate the golden files with `CATKINPY_UPDATE_GOLDEN=1 pytest tests/cli/test_create_pkg.py`.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from catkinpy.stages import STAGES
from tests.support.cli import run_here

REPO = Path(__file__).resolve().parents[2]
GOLDEN = REPO / "tests" / "golden" / "create_pkg"
ADA = "Ada Lovelace <ada@example.com>"
TUTORIAL_ARGV = ["create_pkg", "tutorial_pkg", "roscpp", "-a", ADA, "-m", ADA]
ROSCPP_NOTE = (
    "note: roscpp is ROS 1's C++ client library; catkinpy nodes are Python on ROS 2, "
    "so tutorial_pkg depends on rclpy instead\n"
)


@pytest.fixture
def src(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A workspace's src/ as the current folder, with a private git identity."""
    home = tmp_path / "home"
    home.mkdir()
    (home / ".gitconfig").write_text(
        "[user]\n\tname = Grace Hopper\n\temail = grace@example.com\n", encoding="utf-8"
    )
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.setenv("GIT_CONFIG_GLOBAL", str(home / ".gitconfig"))
    monkeypatch.setenv("GIT_CONFIG_NOSYSTEM", "1")
    monkeypatch.setenv("USER", "learner")
    folder = tmp_path / "ros_workspace" / "src"
    folder.mkdir(parents=True)
    monkeypatch.chdir(folder)
    return folder



def _check_golden(name: str, text: str) -> None:
    path = GOLDEN / name
    if os.environ.get("CATKINPY_UPDATE_GOLDEN") == "1":
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    assert path.is_file(), f"missing golden file {path}; run with CATKINPY_UPDATE_GOLDEN=1"
    assert text == path.read_text(encoding="utf-8"), f"{name} differs from {path}"


def test_tutorial_command_output_and_files(src: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run_here(capsys, *TUTORIAL_ARGV)
    assert code == 0
    assert out == (
        "Created file tutorial_pkg/package.xml\n"
        "Created file tutorial_pkg/CMakeLists.txt\n"
        "Created folder tutorial_pkg/src\n"
        "Created folder tutorial_pkg/launch\n"
        f"Successfully created files in {src / 'tutorial_pkg'}. "
        "Please adjust the values in package.xml.\n"
    )
    assert err == ROSCPP_NOTE
    pkg = src / "tutorial_pkg"
    _check_golden("tutorial_pkg/package.xml", (pkg / "package.xml").read_text(encoding="utf-8"))
    _check_golden(
        "tutorial_pkg/CMakeLists.txt", (pkg / "CMakeLists.txt").read_text(encoding="utf-8")
    )


def test_tutorial_lines_are_there_to_uncomment(
    src: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run_here(capsys, *TUTORIAL_ARGV)[0] == 0
    lines = (src / "tutorial_pkg" / "CMakeLists.txt").read_text(encoding="utf-8").splitlines()
    # The tutorial's "find line ... and uncomment it" steps, in Python terms.
    for line in (
        "# add_compile_options(-std=c++11)",
        "# add_executable(${PROJECT_NAME}_node src/tutorial_pkg_node.py)",
        "# target_link_libraries(${PROJECT_NAME}_node",
        "#   ${catkin_LIBRARIES}",
        "# )",
    ):
        assert line in lines
    assert "project(tutorial_pkg)" in lines


def test_node_option_writes_the_node_and_its_line(
    src: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # The basic stage imports rclpy only: the golden files do not follow the
    # imports of the later stages' templates.
    argv = [*TUTORIAL_ARGV, "--node", "tutorial_pkg_node", "--stage", "basic"]
    code, out, err = run_here(capsys, *argv)
    assert (code, err) == (0, ROSCPP_NOTE)
    assert out.splitlines()[2:5] == [
        "Created folder tutorial_pkg/src",
        "Created file tutorial_pkg/src/tutorial_pkg_node.py",
        "Created folder tutorial_pkg/launch",
    ]
    pkg = src / "tutorial_pkg"
    node = pkg / "src" / "tutorial_pkg_node.py"
    assert os.access(node, os.X_OK)
    assert "generated from catkinpy/templates/nodes/basic.py.j2" in node.read_text("utf-8")
    _check_golden(
        "tutorial_pkg_node/CMakeLists.txt", (pkg / "CMakeLists.txt").read_text(encoding="utf-8")
    )
    _check_golden(
        "tutorial_pkg_node/package.xml", (pkg / "package.xml").read_text(encoding="utf-8")
    )


def test_later_stage_adds_what_its_node_imports(
    src: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["create_pkg", "pk", "rospy", "--node", "pk_node", "--stage", "publish", "-m", ADA]
    code, _, err = run_here(capsys, *argv)
    assert code == 0
    notes = err.splitlines()
    assert len(notes) == 2 and notes[0].startswith("note: rospy is ROS 1's Python")
    assert notes[1].startswith("note: the publish node imports ")
    assert notes[1].endswith("; added to the dependencies of pk")
    xml = (src / "pk" / "package.xml").read_text(encoding="utf-8")
    for dep in ("rclpy", "sensor_msgs", "std_msgs"):
        assert f"<exec_depend>{dep}</exec_depend>" in xml
        assert dep == "rclpy" or dep in notes[1]


def test_rosdistro_is_accepted_like_catkin(src: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run_here(capsys, "create_pkg", "pk", "--rosdistro", "noetic", "-m", ADA)[0] == 0
    assert (src / "pk" / "package.xml").is_file()


def test_default_stage_is_basic_and_alias_works(
    src: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, _ = run_here(capsys, "create-pkg", "talker_pkg", "--node", "talker")
    assert code == 0
    text = (src / "talker_pkg" / "src" / "talker.py").read_text(encoding="utf-8")
    assert "generated from catkinpy/templates/nodes/basic.py.j2" in text


def test_maintainer_defaults_to_git_identity(src: Path, capsys: pytest.CaptureFixture[str]) -> None:
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    assert run_here(capsys, "create_pkg", "p1")[0] == 0
    xml = (src / "p1" / "package.xml").read_text(encoding="utf-8")
    assert '<maintainer email="grace@example.com">Grace Hopper</maintainer>' in xml
    assert '<author email="grace@example.com">Grace Hopper</author>' in xml
    # A name given without email takes git's email when it is the same person.
    assert run_here(capsys, "create_pkg", "p2", "-m", "Grace Hopper", "-a", "Alan Turing")[0] == 0
    xml = (src / "p2" / "package.xml").read_text(encoding="utf-8")
    assert '<maintainer email="grace@example.com">Grace Hopper</maintainer>' in xml
    assert "  <author>Alan Turing</author>\n" in xml


def test_options_reach_package_xml(src: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["create_pkg", "pk", "std_msgs", "-V", "1.2.3", "-D", "Counts <things> & more"]
    argv += ["-l", "BSD", "--license", "MIT", "-m", ADA, "--maintainer", "Bob <bob@example.com>"]
    assert run_here(capsys, *argv)[0] == 0
    xml = (src / "pk" / "package.xml").read_text(encoding="utf-8")
    for expected in (
        "<version>1.2.3</version>",
        "<description>Counts &lt;things&gt; &amp; more</description>",
        "<license>BSD</license>\n  <license>MIT</license>",
        '<maintainer email="ada@example.com">Ada Lovelace</maintainer>\n'
        '  <maintainer email="bob@example.com">Bob</maintainer>',
        "<exec_depend>std_msgs</exec_depend>",
    ):
        assert expected in xml


@pytest.mark.parametrize(
    ("argv", "first_line", "hint"),
    [
        (
            ["Tutorial-Pkg"],
            'error: "Tutorial-Pkg" is not a valid package name: REP 144 names are lower case',
            'hint: use "tutorial_pkg" instead',
        ),
        (["tutorialPkg"], '"tutorialPkg" is not a valid package name', "tutorial_pkg"),
        (["1st_pkg"], '"1st_pkg" is not a valid package name', '"st_pkg"'),
        (["my.pkg"], '"my.pkg" is not a valid package name', '"my_pkg"'),
        # REP 144's rules beyond the characters (issue 19 item 19)
        (["a"], '"a" is not a valid package name: REP 144 names are at least two', '"a_pkg"'),
        (["a__b"], "REP 144 names never hold two '_' in a row", '"a_b"'),
        (["a_"], "'_' separates words, so a name does not end with it", '"a_pkg"'),
        (["pk", "Bad-Dep"], 'invalid dependency name "Bad-Dep"', '"bad_dep"'),
        (["pk", "-V", "1.0"], 'version "1.0" is not of the form X.Y.Z', "-V 0.1.0"),
        (["pk", "-m", "Ada <nope>"], 'maintainer "Ada <nope>" is not a name', "Jane Doe"),
        (["pk", "--node", "my-node"], '"my-node" is not a valid node name', "--node pk_node"),
    ],
)
def test_bad_input_is_a_two_line_error_and_writes_nothing(
    src: Path, capsys: pytest.CaptureFixture[str], argv: list[str], first_line: str, hint: str
) -> None:
    code, out, err = run_here(capsys, "create_pkg", *argv)
    assert (code, out) == (1, "")
    lines = err.splitlines()
    assert len(lines) == 2, err
    assert lines[0].startswith("catkinpy create_pkg: error: ") and first_line in lines[0]
    assert lines[1].startswith("hint: ") and hint in lines[1]
    assert os.listdir(src) == []


def test_existing_folder_is_refused_and_unchanged(
    src: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run_here(capsys, *TUTORIAL_ARGV)[0] == 0
    pkg = src / "tutorial_pkg"
    (pkg / "src" / "tutorial_pkg_node.py").write_text("print('mine')\n", encoding="utf-8")
    before = {p: p.read_bytes() for p in pkg.rglob("*") if p.is_file()}
    code, out, err = run_here(capsys, *TUTORIAL_ARGV, "--node", "tutorial_pkg_node")
    assert (code, out) == (1, "")
    assert err.splitlines() == [
        f'catkinpy create_pkg: error: "{pkg}" already exists; create_pkg changes nothing in an '
        "existing folder",
        "hint: choose another package name, or remove that folder first",
    ]
    assert {p: p.read_bytes() for p in pkg.rglob("*") if p.is_file()} == before
    assert sorted(os.listdir(src)) == ["tutorial_pkg"]


def test_unknown_stage_is_a_usage_error(src: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run_here(capsys, "create_pkg", "pk", "--node", "n", "--stage", "nope")
    assert (code, out) == (2, "")
    assert err.splitlines() == [
        'catkinpy create_pkg: error: unknown stage "nope"',
        f"hint: choose one of: {', '.join(STAGES)}",
    ]
    assert os.listdir(src) == []


def test_missing_name_is_a_usage_error(src: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run_here(capsys, "create_pkg")
    assert code == 2 and "NAME" in err
    assert os.listdir(src) == []


def test_help_lists_stages_and_an_example_and_hides_aliases(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, _ = run_here(capsys, "create_pkg", "--help")
    assert code == 0
    assert "Example: cd ~/ros_workspace/src && catkinpy create_pkg tutorial_pkg roscpp" in out
    flat = " ".join(out.split())
    assert ", ".join(STAGES) in flat
    code, out, _ = run_here(capsys, "--help")
    assert "create_pkg" in out and "init_workspace" in out
    assert "create-pkg" not in out and "init-workspace" not in out


def test_create_pkg_subprocess_does_not_import_rclpy(src: Path) -> None:
    code = (
        "import sys\n"
        "from catkinpy.cli.app import run\n"
        "assert run(['create_pkg', 'pk', 'rospy', '--node', 'pk_node', '--stage', "
        f"'service_server', '-m', {ADA!r}]) == 0\n"
        "loaded = sorted(m for m in sys.modules if m.split('.')[0] == 'rclpy')\n"
        "assert not loaded, loaded\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == 0, done.stderr
    assert (src / "pk" / "src" / "pk_node.py").is_file()


def _build_wheel(outdir: Path) -> Path:
    """Build catkinpy's wheel: without isolation when hatchling is importable,
    else with pip fetching it (skips when that is impossible offline)."""
    argv = [sys.executable, "-m", "build", "--wheel", "--outdir", str(outdir)]
    probe = subprocess.run([sys.executable, "-c", "import hatchling"], capture_output=True)
    if probe.returncode == 0:
        argv.append("--no-isolation")
    done = subprocess.run(
        [*argv, str(REPO)], capture_output=True, text=True, timeout=120, check=False
    )
    offline = "--no-isolation" not in argv and "hatchling" in done.stdout + done.stderr
    if done.returncode != 0 and offline:
        pytest.skip(f"cannot get hatchling to build the wheel:\n{done.stdout[-800:]}")
    assert done.returncode == 0, done.stdout + done.stderr
    wheels = sorted(outdir.glob("catkinpy-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


@pytest.mark.timeout(60)
def test_create_pkg_from_the_built_wheel(tmp_path: Path) -> None:
    wheel = _build_wheel(tmp_path / "dist")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as archive:
        names = archive.namelist()
        archive.extractall(site)
    for template in ("package.xml.j2", "CMakeLists.txt.j2", "toplevel_CMakeLists.txt.j2"):
        assert f"catkinpy/_data/templates/{template}" in names
    for stage in STAGES:
        assert f"catkinpy/_data/templates/nodes/{stage}.py.j2" in names

    work = tmp_path / "ws" / "src"
    work.mkdir(parents=True)
    code = (
        "import sys\n"
        "import catkinpy\n"
        "from catkinpy.resources import templates_dir\n"
        "from catkinpy.cli.app import run\n"
        "print(catkinpy.__file__)\n"
        "print(templates_dir())\n"
        f"assert run(['init_workspace']) == 0\n"
        f"assert run({[*TUTORIAL_ARGV, '--node', 'n', '--stage', 'service_client']!r}) == 0\n"
        f"assert run({[*TUTORIAL_ARGV[:1], 'golden_pkg', *TUTORIAL_ARGV[2:]]!r}) == 0\n"
    )
    env = dict(os.environ, PYTHONPATH=str(site))
    done = subprocess.run(
        [sys.executable, "-c", code],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.splitlines()
    assert lines[0] == str(site / "catkinpy" / "__init__.py")
    assert lines[1] == str(site / "catkinpy" / "_data" / "templates")
    assert (work / "CMakeLists.txt").is_file()
    assert (work / "tutorial_pkg" / "src" / "n.py").is_file()
    # The installed templates give the same package as the source tree's.
    expected = (GOLDEN / "tutorial_pkg" / "CMakeLists.txt").read_text(encoding="utf-8")
    got = (work / "golden_pkg" / "CMakeLists.txt").read_text(encoding="utf-8")
    assert got == expected.replace("tutorial_pkg", "golden_pkg")


def test_what_create_pkg_writes_make_accepts(
    src: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """One email rule for both: a git email make would refuse is not copied."""
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    gitconfig = Path(os.environ["GIT_CONFIG_GLOBAL"])
    gitconfig.write_text("[user]\n\tname = Jo Local\n\temail = jo@localhost\n", encoding="utf-8")
    assert run_here(capsys, "create_pkg", "p1")[0] == 0
    xml = (src / "p1" / "package.xml").read_text(encoding="utf-8")
    assert '<maintainer email="Local@todo.todo">Jo Local</maintainer>' in xml
    code, _, err = run_here(capsys, "create_pkg", "p2", "-a", "A <a@b>")
    assert code == 1 and 'author "A <a@b>"' in err and not (src / "p2").exists()
    assert run_here(capsys, "create_pkg", "p3", "-a", "A <a@b.cc>")[0] == 0
    assert run_here(capsys, "make", "-C", str(src.parent))[0] == 0
