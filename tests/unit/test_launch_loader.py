"""Launch semantics the --dump-params/--nodes corpus cannot show: remaps,
env, node attributes, anon names, clear_params, rosparam commands, files."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import pytest

from catkinpy.errors import LaunchError
from catkinpy.launch import dump
from catkinpy.launch.loader import load_launch, parse_cli_args
from catkinpy.launch.plan import LaunchPlan
from catkinpy.launch.spawn import launch_argv, node_spec
from catkinpy.workspace.index import find_package
from catkinpy.workspace.model import Package

CORPUS = Path(__file__).resolve().parent.parent / "launch_corpus"


def find(package: str) -> Path:
    path = CORPUS / "pkgs" / package
    if not path.is_dir():
        raise LookupError(package)
    return path


def load_text(tmp_path: Path, xml: str, *args: str, name: str = "t.launch") -> LaunchPlan:
    path = tmp_path / name
    path.write_text(xml)
    return load_launch(path, list(args), find, environ={"HOME": "/home/learner"})


def test_remaps_and_env_flow_to_later_nodes_and_later_remap_replaces() -> None:
    plan = load_launch(CORPUS / "cases" / "remaps_env.launch", [], find, environ={})
    first, second, third = plan.nodes
    assert first.remaps == (("image", "/camera/rgb/image_raw"), ("chatter", "talk"))
    assert first.env == (("GLOBAL_ENV", "g"), ("NODE_ENV", "n"))
    assert second.remaps == (("image", "/other/image"), ("scan", "/base_scan"))
    assert second.env == (("GLOBAL_ENV", "g"),)
    assert third.remaps == (("image", "/other/image"),)
    assert third.launch_prefix == "nice -n 5"


def corpus_package(name: str) -> Package:
    return find_package(name, env={"ROS_PACKAGE_PATH": str(CORPUS / "pkgs")})


def test_args_is_the_command_the_supervisor_runs(tmp_path: Path) -> None:
    """`--args NODE`: the node's <env> entries not already set, then the argv
    spawn.node_spec gives the supervisor (with the run's params file)."""
    path = tmp_path / "t.launch"
    path.write_text('<launch><env name="GLOBAL_ENV" value="g h"/>\n'
                    '<node pkg="demo_pkg" type="talker" name="a"/>\n'
                    '<group ns="grp"><node pkg="demo_pkg" type="talker" name="b" '
                    'launch-prefix="nice -n 5" args="--flag _rate:=5">'
                    '<remap from="in" to="/out"/><param name="folder" value=""/></node>'
                    "</group></launch>")
    plan = load_launch(path, [], find, environ={})
    program = [sys.executable, str(CORPUS / "pkgs" / "demo_pkg" / "scripts" / "talker")]
    environ = {"HOME": "/home/learner", "GLOBAL_ENV": "g h"}
    assert dump.node_args(plan, "a", corpus_package, environ) == shlex.join(
        [*program, "--ros-args", "-r", "__node:=a"]
    ) + "\n"
    params = "/home/learner/.ros/log/<run_id>/grp-b-2-params.yaml"
    text = dump.node_args(plan, "/grp/b", corpus_package, {"HOME": "/home/learner"})
    assert text == (
        "GLOBAL_ENV='g h' nice -n 5 " + shlex.join(program) + " --ros-args -r __node:=b "
        f"-r __ns:=/grp -r in:=/out --params-file '{params}' -- --flag --ros-args -p rate:=5\n"
    )
    node = plan.nodes[1]
    spec = node_spec(plan, node, "grp/b-2", program, {"HOME": str(tmp_path)}, tmp_path,
                     Path(params))
    assert launch_argv(plan, node, program, Path(params)) == spec.argv
    assert shlex.split(text)[1:] == spec.argv  # what the shell reads back


def test_args_of_unknown_node_lists_the_names() -> None:
    plan = load_launch(CORPUS / "cases" / "remaps_env.launch", [], find, environ={})
    with pytest.raises(LaunchError) as caught:
        dump.node_args(plan, "/nope", corpus_package, {})
    assert "cannot find node named [/nope]" in caught.value.message
    assert "* /grp/second" in caught.value.details


def test_node_attributes() -> None:
    plan = load_launch(CORPUS / "cases" / "node_attrs.launch", [], find, environ={})
    screen, needed, cleared = plan.nodes
    assert (screen.output, screen.respawn, screen.respawn_delay) == ("screen", True, 2.5)
    assert (needed.required, needed.cwd, needed.machine, needed.output) == (
        True, "node", "local", "log",
    )  # fmt: skip
    assert cleared.clear_params and plan.clear_params == ["/space/cleared/"]
    assert cleared.full_name == "/space/cleared"


def test_anon_same_id_same_name(tmp_path: Path) -> None:
    plan = load_text(
        tmp_path,
        '<launch><node pkg="demo_pkg" type="talker" name="$(anon cam)"/>'
        '<param name="who" value="$(anon cam)"/>'
        '<node pkg="demo_pkg" type="talker" name="$(anon other)"/></launch>',
    )
    first, second = plan.nodes
    assert first.name.startswith("cam_") and second.name.startswith("other_")
    assert plan.param_values()["/who"] == first.name


def test_rosparam_dump_and_delete_are_commands_not_params() -> None:
    plan = load_launch(CORPUS / "cases" / "rosparam.launch", [], find, environ={})
    assert [(c.command, c.param) for c in plan.rosparam_commands] == [
        ("dump", "/"), ("delete", "/gone"),
    ]  # fmt: skip


def test_binfile_is_bytes_and_node_params_are_relative(tmp_path: Path) -> None:
    (tmp_path / "blob.bin").write_bytes(b"\x00\x01")
    plan = load_text(
        tmp_path,
        '<launch><param name="g" value="1"/><node pkg="demo_pkg" type="talker" name="n">'
        '<param name="blob" binfile="$(dirname)/blob.bin"/>'
        '<rosparam>{a: {b: 2}}</rosparam></node></launch>',
    )
    node = plan.nodes[0]
    assert plan.node_params(node) == {"blob": b"\x00\x01", "a/b": 2}
    assert plan.global_params() == {"/g": 1}


def test_files_in_load_order(tmp_path: Path) -> None:
    plan = load_launch(CORPUS / "cases" / "tutorial_2.launch", [], find, environ={"HOME": "/h"})
    assert dump.file_list(plan).splitlines() == [
        str(CORPUS / "cases" / "tutorial_2.launch"),
        str(CORPUS / "pkgs/tutorial_pkg/launch/tutorial_2.launch"),
        str(CORPUS / "pkgs/astra_launch/launch/astra.launch"),
        str(CORPUS / "pkgs/tutorial_pkg/launch/tutorial_pkg_node.launch"),
        str(CORPUS / "pkgs/tutorial_pkg/launch/image_saver.launch"),
    ]


def test_command_line_arg_not_declared_warns(tmp_path: Path) -> None:
    plan = load_text(tmp_path, '<launch><arg name="a" default="1"/></launch>', "b:=2")
    assert plan.warnings == [f"{tmp_path / 't.launch'}: arg 'b' given on the command line "
                             "is not declared by the file"]


def test_cli_args_must_be_name_value() -> None:
    assert parse_cli_args(["a:=1", "b:=x:=y", "c:="]) == {"a": "1", "b": "x:=y", "c": ""}
    with pytest.raises(LaunchError):
        parse_cli_args(["nonsense"])


def test_self_include_is_found_before_reading_the_file_again(tmp_path: Path) -> None:
    with pytest.raises(LaunchError) as caught:
        load_text(tmp_path, '<launch>\n<include file="$(dirname)/t.launch"/></launch>')
    assert caught.value.message == (
        f"{tmp_path / 't.launch'}:2: <include>: t.launch includes itself"
    )


def test_include_cycle_names_its_files(tmp_path: Path) -> None:
    (tmp_path / "b.launch").write_text('<launch>\n\n<include file="$(dirname)/c.launch"/>'
                                       "</launch>")
    (tmp_path / "c.launch").write_text('<launch><include file="$(dirname)/a.launch"/></launch>')
    with pytest.raises(LaunchError) as caught:
        load_text(tmp_path, '<launch>\n<include file="$(dirname)/b.launch"/></launch>',
                  name="a.launch")
    a, b, c = (tmp_path / f"{n}.launch" for n in "abc")
    assert caught.value.message == (
        f"{c}:1 included from {b}:3 included from {a}:2: <include>: "
        "a.launch includes b.launch which includes c.launch which includes a.launch"
    )


def test_a_long_include_chain_prints_its_ends(tmp_path: Path) -> None:
    """40 files each including the next: the error in the last names the two
    nearest includes and the two outermost, not all 39."""
    for i in range(40):
        (tmp_path / f"d{i}.launch").write_text(
            f'<launch><include file="$(dirname)/d{i + 1}.launch"/></launch>'
        )
    (tmp_path / "d30.launch").write_text('<launch>\n<node name="x"/></launch>')
    with pytest.raises(LaunchError) as caught:
        load_launch(tmp_path / "d0.launch", [], find, environ={})
    d = [tmp_path / f"d{i}.launch:1" for i in range(30)]
    assert caught.value.message.startswith(
        f"{tmp_path / 'd30.launch'}:2 included from {d[29]} included from {d[28]} "
        f"... (26 more includes) included from {d[1]} included from {d[0]}: <node>: "
    )


def test_duplicate_node_from_an_include_names_both_places(tmp_path: Path) -> None:
    (tmp_path / "inner.launch").write_text(
        '<launch>\n<node pkg="demo_pkg" type="talker" name="n"/>\n</launch>'
    )
    with pytest.raises(LaunchError) as caught:
        load_text(tmp_path, '<launch>\n<node pkg="demo_pkg" type="talker" name="n"/>\n'
                            '<include file="$(dirname)/inner.launch"/>\n</launch>')
    message = caught.value.message
    inner, outer = tmp_path / "inner.launch", tmp_path / "t.launch"
    assert message.startswith(f"{inner}:2 included from {outer}:3")
    assert f"at {tmp_path / 't.launch'}:2" in message


def test_entities_are_not_expanded(tmp_path: Path) -> None:
    xml = ('<?xml version="1.0"?><!DOCTYPE launch [<!ENTITY x "expanded">]>'
           '<launch><param name="p" value="a&x;b"/></launch>')
    with pytest.raises(LaunchError) as caught:
        load_text(tmp_path, xml)
    assert caught.value.message.startswith(f"{tmp_path / 't.launch'}:1: <!DOCTYPE>")


def test_deep_yaml_is_a_launch_error(tmp_path: Path) -> None:
    deep = "[" * 600 + "]" * 600
    for xml in (f'<launch><param name="p" type="yaml" value="{deep}"/></launch>',
                f"<launch><rosparam param='p'>{deep}</rosparam></launch>"):
        with pytest.raises(LaunchError, match="nested too deeply"):
            load_text(tmp_path, xml)


def test_private_params_of_an_included_file_stay_in_it(tmp_path: Path) -> None:
    """A deliberate difference: roslaunch 1.15 leaks an included file's
    `~param` to the including file's later nodes when that file had a
    `~param` of its own (the list is shared), and not otherwise; catkinpy
    keeps an include's ~params, like a group's, to itself."""
    (tmp_path / "inner.launch").write_text(
        '<launch><param name="~inner" value="1"/>'
        '<node pkg="demo_pkg" type="talker" name="in"/></launch>'
    )
    plan = load_text(tmp_path, '<launch><param name="~outer" value="1"/>'
                               '<include file="$(dirname)/inner.launch"/>'
                               '<node pkg="demo_pkg" type="talker" name="after"/></launch>')
    assert plan.param_values() == {"/in/inner": 1, "/in/outer": 1, "/after/outer": 1}
