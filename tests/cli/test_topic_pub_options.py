"""rostopic pub's -f, -s and -v (issue 14 item 3) against real processes:
the messages of a YAML file reach a talker's subscriber in order, `now`
stamps made anew for each message with -s (once without), rostopic's
lines with -v, and bad files refused before joining."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

import pytest

from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, catkinpy, start_talker, wait_in_graph
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]


def test_pub_file_sends_each_document_in_order(procs: ProcessGroup, graph: GraphProbe,
                                               ros_env: dict[str, str], tmp_path: Path) -> None:
    node = start_talker(procs)
    wait_in_graph(graph, "/talker")
    messages = tmp_path / "three.yaml"
    messages.write_text("data: 7\n---\ndata: 8\n---\ndata: 9\n---\n")
    result = catkinpy(ros_env, "topic", "pub", "-f", str(messages), "/listen", "std_msgs/UInt8")
    assert result.code == 0, result.err
    assert result.out == "publishing and latching message for 3.0 seconds\n" * 3
    for value in (7, 8, 9):
        node.wait_output(rf"^heard {value}$", timeout=10)

    verbose = catkinpy(ros_env, "topic", "pub", "-1", "-v", "-f", str(messages), "/listen",
                       "std_msgs/UInt8")
    assert verbose.code == 0, verbose.err
    assert verbose.out == "publishing and latching [data: 7] for 3.0 seconds\n"


def _stamps(graph: GraphProbe, env: dict[str, str], *options: str) -> list[Any]:
    from std_msgs.msg import Header

    pub = subprocess.Popen(
        [*CATKINPY, "topic", "pub", "-r", "20", *options, "/stamped", "std_msgs/Header",
         "{stamp: now, frame_id: cam}"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        start_new_session=True,
    )  # fmt: skip
    try:
        received = graph.collect("/stamped", Header, 3, timeout=30)
    finally:
        pub.send_signal(2)
        out, err = pub.communicate(timeout=10)
    assert "Traceback" not in err
    if "-v" in options:
        assert out.startswith("publishing stamp: \n  sec: "), out
    return [(m.stamp.sec, m.stamp.nanosec, m.frame_id) for m in received]


def test_substitute_keywords_stamps_each_message(graph: GraphProbe,
                                                 ros_env: dict[str, str]) -> None:
    fixed = _stamps(graph, ros_env)
    assert len(set(fixed)) == 1 and fixed[0][2] == "cam"  # `now` once, when the message was made
    fresh = _stamps(graph, ros_env, "-s", "-v")
    assert len(set(fresh)) == 3 and fresh == sorted(fresh)


def test_auto_header_and_one_file_message_at_a_rate(graph: GraphProbe, ros_env: dict[str, str],
                                                     tmp_path: Path) -> None:
    from sensor_msgs.msg import Image

    one = tmp_path / "image.yaml"
    one.write_text("header: auto\nheight: 1\nwidth: 1\nencoding: mono8\nstep: 1\ndata: [5]\n")
    pub = subprocess.Popen(
        [*CATKINPY, "topic", "pub", "-f", str(one), "/auto_image", "sensor_msgs/Image"],
        env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        start_new_session=True,
    )  # fmt: skip
    try:
        (image,) = graph.collect("/auto_image", Image, 1, timeout=30)
    finally:
        pub.send_signal(2)
        out, err = pub.communicate(timeout=10)
    assert out.startswith("Got one message and a rate, publishing repeatedly\n"), err
    assert image.header.stamp.sec > 0 and list(image.data) == [5]


@pytest.mark.parametrize(("content", "extra", "expected"), [
    ("data: 1\n---\n  - [\n", [], "malformed YAML in "),
    ("", [], "the file holds no message"),
    ("data: 300\n", [], "field 'data' wants uint8"),
    ("data: 1\n", ["data: 2"], "give YAML values or -f FILE, not both"),
])
def test_a_bad_file_is_refused_before_joining(tmp_path: Path, content: str, extra: list[str],
                                              expected: str) -> None:
    messages = tmp_path / "bad.yaml"
    messages.write_text(content)
    result = subprocess.run(
        [*CATKINPY, "topic", "pub", "-f", str(messages), "/x", "std_msgs/UInt8", *extra],
        capture_output=True, text=True, timeout=30,
    )  # fmt: skip
    assert result.returncode in (1, 2) and result.stdout == ""
    assert result.stderr.startswith("catkinpy topic pub: error: ")
    assert expected in result.stderr and "Traceback" not in result.stderr


def test_a_folder_is_no_message_file(tmp_path: Path) -> None:
    result = subprocess.run(
        [*CATKINPY, "topic", "pub", "-f", str(tmp_path), "/x", "std_msgs/UInt8"],
        capture_output=True, text=True, timeout=30,
    )  # fmt: skip
    assert result.returncode == 2 and "not a regular file" in result.stderr, result.stderr
