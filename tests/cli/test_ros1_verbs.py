"""The ROS 1 verbs and options of issue 14 on rosmsg/rossrv (offline),
rosservice find/uri and rosparam get -p / set -t (against real nodes)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from tests.support.cli import run_here
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy, start_server, wait_in_graph
from tests.support.procs import ProcessGroup

SHARE = Path(sys.prefix) / "share"


def test_msg_package_and_packages(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run_here(capsys, "msg", "package", "std_msgs")
    assert (code, err) == (0, "")
    names = out.splitlines()
    assert names == sorted(names) and {"std_msgs/String", "std_msgs/UInt8"} <= set(names)
    assert all(name.startswith("std_msgs/") for name in names)
    code, out, _ = run_here(capsys, "srv", "package", "std_srvs")
    assert code == 0 and "std_srvs/Trigger" in out.splitlines()
    code, out, _ = run_here(capsys, "msg", "packages")
    packages = out.splitlines()
    assert code == 0 and packages == sorted(packages) and "sensor_msgs" in packages
    assert "std_srvs" not in packages  # only services
    assert "std_srvs" in run_here(capsys, "srv", "packages")[1].splitlines()
    code, out, err = run_here(capsys, "msg", "package", "std_msg")
    assert (code, out) == (1, "")
    assert err.splitlines() == [
        "catkinpy msg package: error: package std_msg has no msg types (or is not installed)",
        "hint: did you mean std_msgs?",
    ]


def test_md5_prints_the_ros2_type_hash_and_says_so(capsys: pytest.CaptureFixture[str]) -> None:
    description = json.loads((SHARE / "std_msgs" / "msg" / "String.json").read_text())
    expected = description["type_hashes"][0]["hash_string"]
    code, out, err = run_here(capsys, "msg", "md5", "std_msgs/String")
    assert (code, out) == (0, expected + "\n") and expected.startswith("RIHS01_")
    assert err.startswith("note: ROS 2 has no md5sum: this is the type's ROS 2 hash (RIHS01)")
    code, out, _ = run_here(capsys, "srv", "md5", "std_srvs/srv/Trigger")
    assert code == 0 and out.startswith("RIHS01_") and out != expected + "\n"
    code, out, err = run_here(capsys, "msg", "md5", "std_msgs/Strin")
    assert (code, out) == (1, "")
    assert "unknown msg type 'std_msgs/Strin'" in err and "did you mean std_msgs/String" in err


@pytest.fixture
def server(procs: ProcessGroup, graph: GraphProbe) -> None:
    start_server(procs)
    wait_in_graph(graph, "/server")


@pytest.mark.ros
@pytest.mark.timeout(120)
def test_service_find_and_uri(server: None, ros_env: dict[str, str]) -> None:
    found = catkinpy(ros_env, "service", "find", "std_srvs/Trigger")
    assert (found.code, found.out, found.err) == (0, "/server/saved_images\n", "")
    assert catkinpy(ros_env, "service", "find", "std_srvs/srv/SetBool").out == "/server/set_flag\n"
    none = catkinpy(ros_env, "service", "find", "std_srvs/SetBoolx")
    assert none.code == 1 and "did you mean std_srvs/SetBool" in none.err
    uri = catkinpy(ros_env, "service", "uri", "/server/save")
    assert (uri.code, uri.out) == (1, "")
    assert uri.err.splitlines() == [
        "catkinpy service uri: error: /server/save has no URI: in ROS 2 a client finds the node "
        "serving it through DDS discovery, not at a rosrpc:// address",
        "hint: `catkinpy service info /server/save` shows the node serving it (/server)",
    ]
    unknown = catkinpy(ros_env, "service", "uri", "/server/sav")
    assert unknown.code == 1 and "has no URI" not in unknown.err


@pytest.mark.ros
@pytest.mark.timeout(120)
def test_param_set_from_a_text_file_and_get_pretty(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    params = tmp_path / "globals.yaml"
    params.write_text(
        "/catkinpy_param_server:\n  ros__parameters:\n"
        "    robot:\n      name: rosbot\n      size:\n        w: 2\n        ok: true\n"
    )
    procs.start([sys.executable, "-m", "catkinpy.ros.params.server", "--params-file", str(params)])
    wait_in_graph(graph, "/catkinpy_param_server")
    notes = tmp_path / "notes.txt"
    notes.write_text("first line\nsecond: line\n")
    done = catkinpy(ros_env, "param", "set", "-t", str(notes), "/robot/notes")
    assert (done.code, done.err) == (0, "")
    plain = catkinpy(ros_env, "param", "get", "/robot/notes").out
    assert plain == "'first line\n\n  second: line\n\n  '\n"  # YAML, as rosparam prints
    pretty = catkinpy(ros_env, "param", "get", "-p", "/robot")
    assert (pretty.code, pretty.err) == (0, "")
    assert pretty.out == (
        "name: rosbot\nnotes: |\n  first line\n  second: line\n  \n"
        "size:\n  ok: true\n  w: 2\n"
    )
    assert catkinpy(ros_env, "param", "get", "-p", "/robot/name").out == "rosbot\n"
    both = catkinpy(ros_env, "param", "set", "-t", str(notes), "/robot/notes", "x")
    assert both.code == 2 and "give VALUE, -t FILE or -b FILE (one of them)" in both.err
    missing = catkinpy(ros_env, "param", "set", "-t", str(tmp_path / "none.txt"), "/robot/x")
    assert missing.code == 2 and "cannot read" in missing.err


@pytest.mark.parametrize("flag", ["-u", "-a", "--all"])
def test_node_list_uri_flags_explain_there_is_none(
    capsys: pytest.CaptureFixture[str], flag: str
) -> None:
    code, out, err = run_here(capsys, "node", "list", flag)
    assert (code, out) == (2, "")
    shown = "-u" if flag == "-u" else "-a"
    assert err.splitlines()[0] == (
        f"catkinpy node list: error: {shown}: ROS 2 nodes have no URI: they find each other "
        "through DDS discovery, not at an http:// address"
    )


@pytest.mark.timeout(120)
def test_param_set_from_a_binary_file(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str], tmp_path: Path
) -> None:
    import yaml

    procs.start([sys.executable, "-m", "catkinpy.ros.params.server"])
    wait_in_graph(graph, "/catkinpy_param_server")
    blob = tmp_path / "blob.bin"
    blob.write_bytes(b"\x00\x01\xff\n")
    # rosparam set -b: the file's bytes as a binary value; in ROS 2 a byte array.
    done = catkinpy(ros_env, "param", "set", "-b", str(blob), "/robot/blob")
    assert (done.code, done.err) == (0, "")
    got = catkinpy(ros_env, "param", "get", "/robot/blob")
    assert got.code == 0 and yaml.safe_load(got.out) == [0, 1, 255, 10], got.err
    both = catkinpy(ros_env, "param", "set", "-b", str(blob), "-t", str(blob), "/robot/blob")
    assert both.code == 2 and "only one of -t FILE or -b FILE" in both.err, both.err
    missing = catkinpy(ros_env, "param", "set", "-b", str(tmp_path / "none.bin"), "/robot/x")
    assert missing.code == 2 and "cannot read" in missing.err
