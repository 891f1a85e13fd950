"""`param set` / `param load` under hostile values, against the real bundled
camera and the test talker (issue 19 items 4 and 9): a load is all or
nothing per node and says which nodes took theirs; an integer beyond int64
is a message, not rclpy's SystemError."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.support.bundled import camera_argv
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy, start_talker, wait_in_graph
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(180)]


@pytest.fixture
def camera_and_talker(procs: ProcessGroup, graph: GraphProbe) -> None:
    procs.start(camera_argv(rate=5.0, width=64, height=48))
    start_talker(procs, "rate:=10.0")
    wait_in_graph(graph, "/camera", "/talker")


def _size(ros_env: dict[str, str]) -> tuple[str, str]:
    width = catkinpy(ros_env, "param", "get", "/camera/width")
    height = catkinpy(ros_env, "param", "get", "/camera/height")
    assert width.code == 0 and height.code == 0, (width, height)
    return width.out, height.out


def test_a_load_too_big_together_changes_nothing(
    camera_and_talker: None, ros_env: dict[str, str], tmp_path: Path
) -> None:
    # Each value alone fits the camera's cap (100000 x 48 pixels); both at once do not.
    both = tmp_path / "both.yaml"
    both.write_text("/camera:\n  width: 100000\n  height: 100000\n", encoding="utf-8")
    loaded = catkinpy(ros_env, "param", "load", str(both))
    assert (loaded.code, loaded.out) == (1, ""), loaded
    first, hint = loaded.err.splitlines()
    assert first.startswith(
        "catkinpy param load: error: node [/camera] refused [/camera/width, /camera/height] "
        "together: "
    ), loaded.err
    assert hint.startswith("hint: none of them was set")
    assert _size(ros_env) == ("64\n", "48\n")
    # One value past the cap with the other's current value: refused by the camera.
    wide = catkinpy(ros_env, "param", "set", "/camera/width", "1000000")
    assert (wide.code, wide.out) == (1, ""), wide
    assert wide.err.startswith("catkinpy param set: error: cannot set [/camera/width]: "), wide
    assert _size(ros_env) == ("64\n", "48\n")


def test_a_load_across_nodes_says_which_were_set(
    camera_and_talker: None, ros_env: dict[str, str], tmp_path: Path
) -> None:
    both = tmp_path / "two_nodes.yaml"
    both.write_text(
        "/talker:\n  rate: 4.0\n/camera:\n  width: 100000\n  height: 100000\n", encoding="utf-8"
    )
    loaded = catkinpy(ros_env, "param", "load", str(both))
    assert (loaded.code, loaded.out) == (1, ""), loaded
    lines = loaded.err.splitlines()
    assert lines[0].startswith("catkinpy param load: error: node [/camera] refused"), lines
    assert "set: [/talker/rate]" in loaded.err
    assert "not set: [/camera/width, /camera/height]" in loaded.err
    assert "the nodes listed as set keep their new values" in loaded.err
    assert catkinpy(ros_env, "param", "get", "/talker/rate").out == "4.0\n"
    assert _size(ros_env) == ("64\n", "48\n")


def test_a_value_of_the_wrong_type_is_refused_before_any_node_is_set(
    camera_and_talker: None, ros_env: dict[str, str], tmp_path: Path
) -> None:
    # The talker declares its types statically: checked before anything is sent.
    mixed = tmp_path / "mixed.yaml"
    mixed.write_text("/camera:\n  width: 32\n/talker:\n  rate: fast\n", encoding="utf-8")
    loaded = catkinpy(ros_env, "param", "load", str(mixed))
    assert (loaded.code, loaded.out) == (1, ""), loaded
    assert loaded.err.startswith("catkinpy param load: error: "), loaded.err
    assert "/talker/rate" in loaded.err.splitlines()[0], loaded.err
    assert "set: [" not in loaded.err
    assert _size(ros_env) == ("64\n", "48\n")


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (
            "99999999999999999999999999",
            "cannot set [/camera/width] to 99999999999999999999999999: a ROS 2 integer parameter "
            "holds -9223372036854775808 to 9223372036854775807",
        ),
        (
            "9" * 400,
            "cannot set [/camera/width] to 999999999999... (400 digits): a ROS 2 integer "
            "parameter holds -9223372036854775808 to 9223372036854775807, and a double at most "
            "about 1.8e308",
        ),
    ],
)
def test_an_integer_beyond_int64_is_a_message(
    camera_and_talker: None, ros_env: dict[str, str], value: str, expected: str
) -> None:
    done = catkinpy(ros_env, "param", "set", "/camera/width", value)
    assert (done.code, done.out) == (1, ""), done
    assert done.err.splitlines()[0] == f"catkinpy param set: error: {expected}"
    assert done.err.splitlines()[1].startswith("hint: give a smaller number")
    # A double parameter takes the number as a double.
    rate = catkinpy(ros_env, "param", "set", "/talker/rate", "99999999999999999999999999")
    assert rate.code == 0, rate
    assert float(catkinpy(ros_env, "param", "get", "/talker/rate").out) == 1e26
    assert _size(ros_env) == ("64\n", "48\n")
