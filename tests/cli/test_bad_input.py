"""Hostile input to the graph verbs gives the two-line error, never an
internal error (issue 19 items 9 and 19): invalid graph names, YAML nested
past any message, numbers rclpy cannot hold, binary and device files,
options no deadline or rate can use, type names that are not interface
packages, output that cannot be written. Each command is a real `catkinpy`
process on the test's own domain; most fail before joining the graph."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, catkinpy, start_talker, wait_in_graph
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(180)]

DEEP = "[" * 5000 + "]" * 5000
BAD_NAMES = {
    "a space": ("/a b", "invalid topic name [/a b]: a space (character 3) is not allowed"),
    "empty": ("", "invalid topic name []: it is empty"),
    "double slash": ("//x", "invalid topic name [//x]: it repeats '/' (character 2)"),
    "digit": ("/1abc", "invalid topic name [/1abc]: its part '1abc' starts with a digit"),
    "long": ("/" + "a" * 10_000, "(10001 characters)]: it is 10001 characters long; ROS 2"),
    "unicode": ("/ü", "invalid topic name [/ü]: 'ü' (character 2) is not allowed"),
}


def _refused(result: subprocess.CompletedProcess[str], verb: str, first: str,
             code: int = 1) -> None:  # fmt: skip
    """Exit `code`, nothing on stdout, an error line holding `first` and a hint."""
    lines = result.stderr.splitlines()
    assert (result.returncode, result.stdout) == (code, ""), result
    assert len(lines) == 2, result.stderr
    assert lines[0].startswith(f"catkinpy {verb}: error: "), result.stderr
    assert first in lines[0], result.stderr
    assert lines[1].startswith("hint: ")
    assert "internal error" not in result.stderr


def _run(env: dict[str, str], *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*CATKINPY, *args], env=env, capture_output=True, text=True, timeout=60,
        stdin=subprocess.DEVNULL, check=False,
    )  # fmt: skip


@pytest.mark.parametrize("case", sorted(BAD_NAMES))
@pytest.mark.parametrize(
    "argv",
    [
        ["topic", "pub", "{}", "std_msgs/String", "data: hi"],
        ["topic", "pub", "-1", "{}", "std_msgs/String", "data: hi"],
        ["topic", "echo", "{}"],
        ["topic", "hz", "{}"],
    ],
    ids=["pub", "pub -1", "echo", "hz"],
)
def test_invalid_topic_names(ros_env: dict[str, str], argv: list[str], case: str) -> None:
    name, expected = BAD_NAMES[case]
    result = _run(ros_env, *[name if arg == "{}" else arg for arg in argv])
    # `pub` says nothing about publishing either.
    _refused(result, f"topic {argv[1]}", expected)


@pytest.mark.parametrize(
    ("argv", "verb"),
    [
        (["topic", "pub", "-1", "/x", "std_msgs/String", DEEP], "topic pub"),
        (["param", "set", "/some_node/p", DEEP], "param set"),
        (["service", "call", "/some_node/srv", DEEP], "service call"),
    ],
    ids=["pub", "param set", "service call"],
)
def test_deep_yaml_on_the_command_line(ros_env: dict[str, str], argv: list[str], verb: str) -> None:
    _refused(_run(ros_env, *argv), verb, "it nests deeper than 64 levels")


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        (b"a: " + DEEP.encode() + b"\n", "it nests deeper than 64 levels"),
        (bytes(range(256)) * 8, "is not UTF-8 text (byte 128 is not): a binary file?"),
        (b"a: " + b"9" * 5000 + b"\n", "a number in it has more than 4300 digits"),
    ],
    ids=["deep", "binary", "long number"],
)
def test_param_load_of_files_no_parameter_comes_from(
    ros_env: dict[str, str], tmp_path: Path, content: bytes, expected: str
) -> None:
    file = tmp_path / "params.yaml"
    file.write_bytes(content)
    _refused(_run(ros_env, "param", "load", str(file), "/some_node"), "param load", expected)


def test_param_load_of_a_device(ros_env: dict[str, str]) -> None:
    for device in ("/dev/zero", "/dev/urandom"):
        result = _run(ros_env, "param", "load", device)
        _refused(result, "param load", f"{device} is a character device, not a regular file")


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (
            ["topic", "pub", "-r", "-5", "/x", "std_msgs/String"],
            "-r must be a rate in Hz greater than zero, not -5",
        ),
        (
            ["topic", "pub", "-r", "nan", "/x", "std_msgs/String"],
            "-r must be a rate in Hz greater than zero, not nan",
        ),
        (
            ["topic", "pub", "-r", "0", "/x", "std_msgs/String"],
            "-r must be a rate in Hz greater than zero, not 0",
        ),
        (
            ["topic", "echo", "--timeout", "-1", "/x"],
            "--timeout must be a number of seconds, 0 or more, not -1",
        ),
        (
            ["topic", "echo", "--timeout", "nan", "/x"],
            "--timeout must be a number of seconds, 0 or more, not nan",
        ),
        (
            ["topic", "hz", "--timeout", "inf", "/x"],
            "--timeout must be a number of seconds, 0 or more, not inf",
        ),
        (
            ["service", "call", "--timeout", "nan", "/s"],
            "--timeout must be a number of seconds greater than zero, not nan",
        ),
    ],  # fmt: skip
    ids=["pub -r -5", "pub -r nan", "pub -r 0", "echo -1", "echo nan", "hz inf", "call nan"],
)
def test_options_no_rate_or_deadline_can_use(
    ros_env: dict[str, str], argv: list[str], expected: str
) -> None:
    # Usage errors (exit 2), not latch mode or a wait that never ends.
    _refused(_run(ros_env, *argv), f"{argv[0]} {argv[1]}", expected, code=2)


@pytest.mark.parametrize("type_name", ["this/X", "antigravity/msg/X", "os/X", "../x"])
def test_type_names_import_interface_packages_only(ros_env: dict[str, str],
                                                   type_name: str) -> None:  # fmt: skip
    # `import this` would print the Zen of Python, `antigravity` open a browser.
    for argv in (["msg", "show", type_name], ["topic", "pub", "-1", "/x", type_name, "{}"]):
        result = _run(ros_env, *argv)
        _refused(result, " ".join(argv[:2]), "unknown msg type")
        assert "Beautiful is better" not in result.stdout + result.stderr


def test_a_full_disk_on_standard_output(ros_env: dict[str, str]) -> None:
    with open("/dev/full", "w") as full:
        result = subprocess.run(
            [*CATKINPY, "msg", "list"], env=ros_env, stdout=full, stderr=subprocess.PIPE,
            text=True, timeout=60, check=False,
        )  # fmt: skip
    assert result.returncode == 1
    assert result.stderr.splitlines() == [
        "catkinpy msg list: error: cannot write standard output: No space left on device",
        "hint: free some space where the output goes, or send it elsewhere",
    ]


@pytest.mark.parametrize("verb", ["graph", "param dump"])
def test_output_files_go_into_existing_folders_only(
    ros_env: dict[str, str], tmp_path: Path, verb: str
) -> None:
    missing = tmp_path / "no" / "such"
    name = "g.svg" if verb == "graph" else "p.yaml"
    argv = ["graph", "-o"] if verb == "graph" else ["param", "dump"]
    _refused(_run(ros_env, *argv, str(missing / name)), verb,
             f"cannot write {missing / name}: folder {missing} does not exist")  # fmt: skip
    assert not (tmp_path / "no").exists()
    _refused(_run(ros_env, *argv, f"/proc/{name}"), verb,
             f"cannot write /proc/{name}: /proc takes no new files")  # fmt: skip
    (tmp_path / name).mkdir()
    _refused(_run(ros_env, *argv, str(tmp_path / name)), verb, "it is a folder")


def test_pub_of_a_type_the_topic_does_not_carry(
    procs: ProcessGroup, graph: GraphProbe, ros_env: dict[str, str]
) -> None:
    # DDS matches endpoints of one type: a String on the Image topic would reach no one.
    start_talker(procs, "rate:=5.0", "image:=true", "width:=8", "height:=2")
    wait_in_graph(graph, "/talker")
    for argv in (["-1"], ["-r", "5"], []):
        result = catkinpy(ros_env, "topic", "pub", *argv, "/image_raw", "std_msgs/String",
                          "data: hi")  # fmt: skip
        assert (result.code, result.out) == (1, ""), result
        assert result.err.splitlines() == [
            "catkinpy topic pub: error: topic [/image_raw] carries sensor_msgs/Image, not "
            "std_msgs/String (published by /talker): its subscribers would never get the message",
            "hint: publish a sensor_msgs/Image (catkinpy msg show sensor_msgs/Image), or "
            "another topic",
        ]
    # Its own type is published as ever.
    fine = catkinpy(ros_env, "topic", "pub", "-1", "/listen", "std_msgs/UInt8", "data: 7")
    assert fine.code == 0, fine
