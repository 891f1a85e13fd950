"""The domain of init_workspace and create_pkg: names, dependencies, people,
the files of a new package, and that a failure leaves nothing behind."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from catkinpy.errors import PackageError, UsageError, WorkspaceError
from catkinpy.stages import STAGES
from catkinpy.workspace.cmake_lists import read_cmake_lists
from catkinpy.workspace.create import (
    CreateResult,
    Entry,
    PackageRequest,
    create_package,
    plan_package,
)
from catkinpy.workspace.init import init_workspace, is_initialised, marker_text
from catkinpy.workspace.model import Person, find_workspace_root
from catkinpy.workspace.naming import (
    PACKAGE_NAME_RE,
    check_package_name,
    check_version,
    suggest_package_name,
)
from catkinpy.workspace.package_deps import package_dependencies, ros_imports
from catkinpy.workspace.package_xml import parse_package_xml
from catkinpy.workspace.people import default_person, parse_person, todo_email

ADA = Person("Ada Lovelace", "ada@example.com")
TUTORIAL_EXE_LINE = "add_executable(${PROJECT_NAME}_node src/tutorial_pkg_node.py)"


def _ada() -> Person:
    return ADA


def _tree(folder: Path) -> dict[str, bytes | None]:
    """Every path below `folder` with its content (None for folders, the
    target for symlinks)."""

    def content(path: Path) -> bytes | None:
        if path.is_symlink():
            return os.readlink(path).encode()
        return None if path.is_dir() else path.read_bytes()

    return {str(path.relative_to(folder)): content(path) for path in sorted(folder.rglob("*"))}


def _create(parent: Path, name: str = "tutorial_pkg", **fields: object) -> CreateResult:
    request = PackageRequest(name=name, **fields)  # type: ignore[arg-type]
    return create_package(parent, request, fallback_person=ADA)


# --- names ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("given_name", "suggested"),
    [
        ("Tutorial-Pkg", "tutorial_pkg"),
        ("TutorialPkg", "tutorial_pkg"),
        ("tutorial pkg", "tutorial_pkg"),
        ("tutorial--pkg", "tutorial_pkg"),
        ("2pkg", "pkg"),
        ("_pkg_", "pkg"),
        ("---", "my_package"),
        ("ROS", "ros"),
        # REP 144 beyond the characters (issue 19 item 19)
        ("a", "a_pkg"),
        ("a__b", "a_b"),
        ("a_", "a_pkg"),
        ("pkg_", "pkg"),
    ],
)
def test_suggested_name_fixes_common_mistakes(given_name: str, suggested: str) -> None:
    # create_pkg refuses the name and its hint offers one REP 144 accepts
    with pytest.raises(PackageError) as caught:
        check_package_name(given_name)
    assert "REP 144" in caught.value.message
    assert f'"{given_name}"' in caught.value.message
    assert caught.value.hint == f'use "{suggested}" instead'


@given(st.text(max_size=40))
def test_suggested_name_is_always_valid(text: str) -> None:
    assert PACKAGE_NAME_RE.match(suggest_package_name(text))
    try:
        check_package_name(text)
    except PackageError as refused:  # the name its hint offers passes every rule
        assert refused.hint is not None
        check_package_name(refused.hint.removeprefix('use "').removesuffix('" instead'))


@pytest.mark.parametrize("name", ["tutorial_pkg", "ab", "pkg2", "a_b_c", "a1_2b"])
def test_valid_names_pass(name: str) -> None:
    check_package_name(name)


@pytest.mark.parametrize("version", ["0.0.0", "1.2.3", "10.0.11"])
def test_good_versions(version: str) -> None:
    check_version(version)


@pytest.mark.parametrize("version", ["1.0", "1.2.3.4", "01.2.3", "v1.2.3", "1.2.x", ""])
def test_bad_versions(version: str) -> None:
    with pytest.raises(PackageError, match="X.Y.Z"):
        check_version(version)


# --- dependencies --------------------------------------------------------


def test_ros1_client_libraries_become_rclpy_once() -> None:
    deps, notes = package_dependencies("tutorial_pkg", ["roscpp", "std_msgs", "rospy", "std_msgs"])
    assert deps == ["rclpy", "std_msgs"]
    assert notes == [
        "note: roscpp is ROS 1's C++ client library; catkinpy nodes are Python on ROS 2, "
        "so tutorial_pkg depends on rclpy instead",
        "note: rospy is ROS 1's Python client library; catkinpy nodes are Python on ROS 2, "
        "so tutorial_pkg depends on rclpy instead",
    ]


def test_catkin_is_not_repeated_as_a_dependency() -> None:
    assert package_dependencies("p", ["catkin", "rclpy"]) == (["rclpy"], [])


def test_every_bad_dependency_is_named() -> None:
    with pytest.raises(PackageError) as caught:
        package_dependencies("p", ["Bad-Dep", "rclpy", "X"])
    assert caught.value.message.startswith('invalid dependency names "Bad-Dep", "X": REP 144')
    assert caught.value.hint == 'use "bad_dep", "x" instead'


def test_a_package_cannot_depend_on_itself() -> None:
    with pytest.raises(PackageError, match="cannot depend on itself"):
        package_dependencies("p", ["p"])


def test_ros_imports_finds_client_library_and_interface_packages() -> None:
    source = (
        "import sys\nimport numpy\nimport rclpy\nfrom rclpy.node import Node\n"
        "from sensor_msgs.msg import Image\nimport std_srvs.srv\n"
        "from .local import x\nfrom json import dumps\n"
    )
    assert ros_imports(source) == ["rclpy", "sensor_msgs", "std_srvs"]


# --- people --------------------------------------------------------------


def test_person_with_email() -> None:
    assert parse_person("Ada Lovelace <ada@example.com>", "maintainer", None) == ADA


def test_maintainer_without_email_gets_catkins_placeholder() -> None:
    other = Person("Someone Else", "else@example.com")
    assert parse_person("Ada Lovelace", "maintainer", other) == Person(
        "Ada Lovelace", "Lovelace@todo.todo"
    )
    assert todo_email("") == "user@todo.todo"


def test_person_without_email_takes_it_from_git_identity_of_the_same_name() -> None:
    assert parse_person("Ada Lovelace", "maintainer", ADA) == ADA
    assert parse_person("Ada Lovelace", "author", ADA) == ADA
    assert parse_person("Charles Babbage", "author", ADA) == Person("Charles Babbage", None)


@pytest.mark.parametrize("text", ["", "Ada <not-an-email>", "<ada@example.com>", "Ada & co"])
def test_bad_people_are_refused(text: str) -> None:
    with pytest.raises(PackageError, match="is not a name"):
        parse_person(text, "maintainer", None)


def _git_env(home: Path, config: str | None) -> dict[str, str]:
    env = {"PATH": os.environ["PATH"], "HOME": str(home), "USER": "learner"}
    env["GIT_CONFIG_NOSYSTEM"] = "1"
    if config is not None:
        (home / ".gitconfig").write_text(config, encoding="utf-8")
    return env


def test_default_person_comes_from_git_config(tmp_path: Path) -> None:
    env = _git_env(tmp_path, "[user]\n\tname = Ada Lovelace\n\temail = ada@example.com\n")
    assert default_person(tmp_path, env) == ADA


def test_default_person_falls_back_to_login_name(tmp_path: Path) -> None:
    env = _git_env(tmp_path, None)
    assert default_person(tmp_path, env) == Person("learner", "learner@todo.todo")


# --- init_workspace ------------------------------------------------------


def test_init_workspace_writes_the_marker_once(tmp_path: Path) -> None:
    src = tmp_path / "ws" / "src"
    src.mkdir(parents=True)
    first = init_workspace(src)
    assert first.created and first.marker == src / "CMakeLists.txt"
    assert first.marker.read_text(encoding="utf-8") == marker_text()
    assert marker_text().startswith(
        "# generated from catkinpy/templates/toplevel_CMakeLists.txt.j2\n"
    )
    assert is_initialised(src)
    assert find_workspace_root(src) == tmp_path / "ws"
    before = first.marker.stat()

    again = init_workspace(src)
    assert not again.created and again.notes == ()
    after = first.marker.stat()
    assert (after.st_mtime_ns, after.st_ino) == (before.st_mtime_ns, before.st_ino)


def test_init_workspace_keeps_an_existing_file(tmp_path: Path) -> None:
    (tmp_path / "CMakeLists.txt").write_text("# mine\n", encoding="utf-8")
    assert not init_workspace(tmp_path).created
    assert (tmp_path / "CMakeLists.txt").read_text(encoding="utf-8") == "# mine\n"


def test_init_workspace_replaces_a_dangling_catkin_symlink(tmp_path: Path) -> None:
    src = tmp_path / "src"
    src.mkdir()
    (src / "CMakeLists.txt").symlink_to("/opt/ros/noetic/share/catkin/cmake/toplevel.cmake")
    result = init_workspace(src)
    assert result.created and result.replaced_dangling_link
    assert not result.marker.is_symlink()
    assert result.marker.read_text(encoding="utf-8") == marker_text()


def test_init_workspace_notes_a_folder_not_named_src(tmp_path: Path) -> None:
    folder = tmp_path / "sources"
    folder.mkdir()
    result = init_workspace(folder)
    assert result.created
    assert result.notes and "not named src" in result.notes[0]


@pytest.mark.parametrize("kind", ["missing", "file", "package"])
def test_init_workspace_refuses_what_is_no_src_folder(tmp_path: Path, kind: str) -> None:
    target = tmp_path / "src"
    if kind == "file":
        target.write_text("x", encoding="utf-8")
    elif kind == "package":
        target.mkdir()
        (target / "package.xml").write_text("<package/>", encoding="utf-8")
    before = _tree(tmp_path)
    with pytest.raises(WorkspaceError) as caught:
        init_workspace(target)
    assert str(target) in caught.value.message and caught.value.hint
    assert _tree(tmp_path) == before


# --- create_package ------------------------------------------------------


def test_new_package_layout_and_what_is_reported(tmp_path: Path) -> None:
    result = _create(tmp_path, dependencies=("roscpp",))
    pkg = tmp_path / "tutorial_pkg"
    assert result.path == pkg
    assert result.entries == (
        Entry("file", "tutorial_pkg/package.xml"),
        Entry("file", "tutorial_pkg/CMakeLists.txt"),
        Entry("folder", "tutorial_pkg/src"),
        Entry("folder", "tutorial_pkg/launch"),
    )
    assert sorted(os.listdir(tmp_path)) == ["tutorial_pkg"]  # no staging folder left
    assert sorted(os.listdir(pkg)) == ["CMakeLists.txt", "launch", "package.xml", "src"]
    assert os.listdir(pkg / "src") == [] and os.listdir(pkg / "launch") == []
    assert result.executable is None and len(result.notes) == 1


def test_new_package_reads_back_with_the_workspace_parsers(tmp_path: Path) -> None:
    _create(
        tmp_path,
        dependencies=("rospy", "std_msgs"),
        version="1.2.3",
        description="Brightness <of> images & more",
        licenses=("BSD", "MIT"),
        maintainers=("Ada Lovelace <ada@example.com>",),
        authors=("Charles Babbage",),
    )
    pkg = tmp_path / "tutorial_pkg"
    manifest = parse_package_xml(pkg / "package.xml")
    assert (manifest.format, manifest.name, manifest.version) == (2, "tutorial_pkg", "1.2.3")
    assert manifest.description == "Brightness <of> images & more"
    assert manifest.maintainers == (ADA,)
    assert manifest.authors == (Person("Charles Babbage", None),)
    assert manifest.licenses == ("BSD", "MIT")
    assert manifest.depend_names() == ["catkin", "rclpy", "std_msgs"]
    tags = {(dep.tag, dep.name) for dep in manifest.dependencies}
    for tag in ("build_depend", "build_export_depend", "exec_depend"):
        assert (tag, "rclpy") in tags and (tag, "std_msgs") in tags
    assert ("buildtool_depend", "catkin") in tags

    cmake = read_cmake_lists(pkg / "CMakeLists.txt")
    assert cmake.project == "tutorial_pkg"
    assert cmake.executables == ()
    assert "tutorial_pkg_node" in [exe.name for exe in cmake.commented_executables]


def test_message_generation_becomes_ros2s_with_a_note() -> None:
    deps, notes = package_dependencies(
        "tutorial_msgs", ["std_msgs", "message_generation", "message_runtime"]
    )
    assert deps == ["rosidl_default_generators", "rosidl_default_runtime", "std_msgs"]
    assert notes == [
        "note: message_generation is ROS 1's message generator; catkinpy builds messages "
        "with ROS 2's, so tutorial_msgs depends on rosidl_default_generators instead "
        "(catkinpy make accepts either name)",
        "note: message_runtime is ROS 1's message runtime; catkinpy builds messages with "
        "ROS 2's, so tutorial_msgs depends on rosidl_default_runtime instead (catkinpy make "
        "accepts either name)",
    ]


def test_an_interface_package_declares_its_generators_as_ros_2_does(tmp_path: Path) -> None:
    """rosidl_default_generators as a buildtool, its runtime at run time only;
    the CMakeLists.txt has catkin's commented interface calls, naming the
    *_msgs dependencies, and no interface folders (catkin_create_pkg makes none)."""
    _create(
        tmp_path,
        name="tutorial_msgs",
        dependencies=("std_msgs", "geometry_msgs", "rosidl_default_generators", "message_runtime"),
    )
    pkg = tmp_path / "tutorial_msgs"
    tags = {(dep.tag, dep.name) for dep in parse_package_xml(pkg / "package.xml").dependencies}
    assert {name for tag, name in tags if tag == "buildtool_depend"} == {
        "catkin",
        "rosidl_default_generators",
    }
    assert {name for tag, name in tags if tag == "build_depend"} == {"geometry_msgs", "std_msgs"}
    assert {name for tag, name in tags if tag == "exec_depend"} == {
        "geometry_msgs",
        "rosidl_default_runtime",
        "std_msgs",
    }
    text = (pkg / "CMakeLists.txt").read_text()
    for line in ("# add_message_files(", "# add_service_files(", "# add_action_files(",
                 "# generate_messages(", "#   geometry_msgs\n#   std_msgs\n# )"):
        assert line in text, line
    assert read_cmake_lists(pkg / "CMakeLists.txt").interfaces == ()  # all commented
    assert not any((pkg / kind).exists() for kind in ("msg", "srv", "action"))


def test_defaults_follow_catkin(tmp_path: Path) -> None:
    _create(tmp_path)
    manifest = parse_package_xml(tmp_path / "tutorial_pkg" / "package.xml")
    assert manifest.version == "0.0.0"
    assert manifest.licenses == ("TODO",)
    assert manifest.description == "The tutorial_pkg package"
    assert manifest.maintainers == (ADA,)
    assert manifest.authors == (ADA,)  # no -a: the maintainer


def test_fallback_person_is_not_asked_when_every_person_is_complete() -> None:
    def refuse() -> Person:
        raise AssertionError("git identity looked up although not needed")

    plan = plan_package(
        PackageRequest(name="pk", maintainers=("Ada Lovelace <ada@example.com>",)), refuse
    )
    assert "ada@example.com" in plan.files[0][1]


@pytest.mark.parametrize(
    ("node", "line", "commented_tutorial_line"),
    [
        ("tutorial_pkg_node", TUTORIAL_EXE_LINE, 0),
        ("${PROJECT_NAME}_node", TUTORIAL_EXE_LINE, 0),
        ("tutorial_pkg_node.py", TUTORIAL_EXE_LINE, 0),
        ("talker", "add_executable(talker src/talker.py)", 1),
    ],
)
def test_node_gets_an_executable_line(
    tmp_path: Path, node: str, line: str, commented_tutorial_line: int
) -> None:
    result = _create(tmp_path, node=node)
    pkg = tmp_path / "tutorial_pkg"
    text = (pkg / "CMakeLists.txt").read_text(encoding="utf-8")
    assert line in text.splitlines()
    tutorial_line = "# add_executable(${PROJECT_NAME}_node src/tutorial_pkg_node.py)"
    assert text.splitlines().count(tutorial_line) == commented_tutorial_line
    exe = result.executable
    assert exe is not None
    source = pkg / "src" / f"{exe}.py"
    assert result.entries[2:4] == (
        Entry("folder", "tutorial_pkg/src"),
        Entry("file", f"tutorial_pkg/src/{exe}.py"),
    )
    assert source.stat().st_mode & stat.S_IXUSR
    executables = read_cmake_lists(pkg / "CMakeLists.txt").executables
    assert [(e.name, e.source) for e in executables] == [(exe, source)]


@pytest.mark.parametrize("stage", STAGES)
def test_every_stage_renders_a_node_that_compiles(tmp_path: Path, stage: str) -> None:
    result = _create(tmp_path, dependencies=("roscpp",), node="tutorial_pkg_node", stage=stage)
    source = tmp_path / "tutorial_pkg" / "src" / "tutorial_pkg_node.py"
    text = source.read_text(encoding="utf-8")
    compile(text, str(source), "exec")
    assert text.startswith("#!/usr/bin/env python3\n")
    assert f"generated from catkinpy/templates/nodes/{stage}.py.j2" in text
    assert "example_node" in text
    assert "{{" not in text and "{%" not in text
    # What the node imports is declared, so `make` finds every dependency.
    manifest = parse_package_xml(tmp_path / "tutorial_pkg" / "package.xml")
    assert set(ros_imports(text)) <= set(manifest.depend_names())
    added = [note for note in result.notes if "imports" in note]
    assert bool(added) == (set(ros_imports(text)) != {"rclpy"})


def test_unknown_stage_is_a_usage_error(tmp_path: Path) -> None:
    with pytest.raises(UsageError) as caught:
        _create(tmp_path, node="n", stage="nope")
    assert caught.value.hint is not None and all(s in caught.value.hint for s in STAGES)
    with pytest.raises(UsageError, match="--stage needs --node"):
        _create(tmp_path, stage="basic")
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize(
    "fields",
    [
        {"name": "Tutorial-Pkg"},
        {"name": "tutorial_pkg", "version": "1.0"},
        {"name": "tutorial_pkg", "dependencies": ("Bad-Dep",)},
        {"name": "tutorial_pkg", "node": "9lives"},
        {"name": "tutorial_pkg", "maintainers": ("<nobody>",)},
        {"name": "tutorial_pkg", "licenses": (" ",)},
    ],
)
def test_bad_input_writes_nothing(tmp_path: Path, fields: dict[str, object]) -> None:
    with pytest.raises(PackageError):
        create_package(tmp_path, PackageRequest(**fields), fallback_person=ADA)  # type: ignore[arg-type]
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("existing", ["package", "empty folder", "file", "dangling link"])
def test_existing_target_is_refused_and_left_alone(tmp_path: Path, existing: str) -> None:
    target = tmp_path / "tutorial_pkg"
    if existing == "package":
        target.mkdir()
        (target / "package.xml").write_text("<package/>", encoding="utf-8")
    elif existing == "empty folder":
        target.mkdir()
    elif existing == "file":
        target.write_text("notes", encoding="utf-8")
    else:
        target.symlink_to(tmp_path / "nowhere")
    before = _tree(tmp_path)
    with pytest.raises(PackageError) as caught:
        _create(tmp_path)
    assert caught.value.message.startswith(f'"{target}" already exists')
    assert ("rmdir" in (caught.value.hint or "")) == (existing == "empty folder")
    assert _tree(tmp_path) == before
    assert os.path.lexists(target)


def test_parent_that_is_a_file_gives_a_clear_error(tmp_path: Path) -> None:
    parent = tmp_path / "src"
    parent.write_text("not a folder", encoding="utf-8")
    with pytest.raises(PackageError, match=f'cannot create package tutorial_pkg in "{parent}"'):
        _create(parent)
    assert os.listdir(tmp_path) == ["src"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write to read-only folders")
def test_unwritable_parent_gives_a_clear_error(tmp_path: Path) -> None:
    parent = tmp_path / "src"
    parent.mkdir(mode=0o555)
    try:
        with pytest.raises(PackageError, match="Permission denied"):
            _create(parent)
        assert os.listdir(parent) == []
    finally:
        parent.chmod(0o755)


def test_failure_while_writing_removes_everything(tmp_path: Path) -> None:
    # A node name the file system cannot hold fails after package.xml and
    # CMakeLists.txt were written: the staging folder must go with them.
    node = "n" * 253  # src/<253 chars>.py is one character over the 255 limit
    with pytest.raises(PackageError) as caught:
        _create(tmp_path, node=node)
    assert "File name too long" in caught.value.message
    assert str(tmp_path / "tutorial_pkg") in caught.value.message
    assert ".catkinpy-" not in caught.value.message
    assert os.listdir(tmp_path) == []


def test_location_notes_for_a_workspace_root_and_a_package(tmp_path: Path) -> None:
    ws = tmp_path / "ws"
    (ws / "src").mkdir(parents=True)
    init_workspace(ws / "src")
    assert _create(ws / "src").notes == ()
    in_root = _create(ws, name="lost_pkg").notes
    assert len(in_root) == 1 and "workspace's root" in in_root[0]
    nested = _create(ws / "src" / "tutorial_pkg" / "src", name="inner_pkg").notes
    assert len(nested) == 1 and "inside the package tutorial_pkg" in nested[0]
