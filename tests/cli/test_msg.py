"""`catkinpy msg show / list` and `srv show / list` (rosmsg/rossrv), and the
verbs' --help staying fast (no rclpy, no yaml imported)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.support.cli import run_here

HEADER = """builtin_interfaces/Time stamp
  int32 sec
  uint32 nanosec
string frame_id
"""


@pytest.mark.parametrize("name", ["std_msgs/Header", "std_msgs/msg/Header"])
def test_msg_show_both_spellings(capsys: pytest.CaptureFixture[str], name: str) -> None:
    assert run_here(capsys, "msg", "show", name) == (0, HEADER, "")


def test_msg_show_nested_arrays_and_constants(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_here(capsys, "msg", "show", "sensor_msgs/Range")
    assert code == 0
    assert out.startswith("uint8 ULTRASOUND=0\nuint8 INFRARED=1\nstd_msgs/Header header\n"
                          "  builtin_interfaces/Time stamp\n    int32 sec\n")
    assert out.endswith("uint8 radiation_type\nfloat32 field_of_view\nfloat32 min_range\n"
                        "float32 max_range\nfloat32 range\nfloat32 variance\n")
    _, camera, _ = run_here(capsys, "msg", "show", "sensor_msgs/CameraInfo")
    assert "\nfloat64[] d\nfloat64[9] k\n" in camera
    assert "\nsensor_msgs/RegionOfInterest roi\n  uint32 x_offset\n" in camera
    _, path, _ = run_here(capsys, "msg", "show", "nav_msgs/Path")
    assert "\ngeometry_msgs/PoseStamped[] poses\n  std_msgs/Header header\n" in path


def test_srv_show(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_here(capsys, "srv", "show", "std_srvs/Trigger") == (
        0, "---\nbool success\nstring message\n", ""
    )
    assert run_here(capsys, "srv", "show", "std_srvs/srv/Empty") == (0, "---\n", "")
    assert run_here(capsys, "srv", "show", "std_srvs/SetBool")[1] == (
        "bool data\n---\nbool success\nstring message\n"
    )


def test_lists_hold_the_tutorial_types(capsys: pytest.CaptureFixture[str]) -> None:
    _, msgs, _ = run_here(capsys, "msg", "list")
    wanted = {"sensor_msgs/Image", "sensor_msgs/JointState", "sensor_msgs/LaserScan",
              "sensor_msgs/Range", "nav_msgs/OccupancyGrid", "nav_msgs/Odometry",
              "nav_msgs/Path", "geometry_msgs/Twist", "std_msgs/UInt8"}
    assert wanted <= set(msgs.splitlines())
    _, srvs, _ = run_here(capsys, "srv", "list")
    assert {"std_srvs/Trigger", "std_srvs/Empty", "std_srvs/SetBool"} <= set(srvs.splitlines())


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (["msg", "show", "sensor_msgs/Imag"],
         "catkinpy msg show: error: unknown msg type 'sensor_msgs/Imag'\n"
         "hint: did you mean sensor_msgs/Image?\n"),
        (["msg", "show", "Image"],
         "catkinpy msg show: error: 'Image' is not a msg type name\n"
         "hint: write it as package/Name, e.g. std_msgs/UInt8\n"),
        (["srv", "show", "std_srvs/Trigge"],
         "catkinpy srv show: error: unknown srv type 'std_srvs/Trigge'\n"
         "hint: did you mean std_srvs/Trigger"),
        (["msg", "show", "std_srvs/Trigger"],
         "catkinpy msg show: error: unknown msg type 'std_srvs/Trigger'\n"),
    ],
)
def test_bad_type_names(
    capsys: pytest.CaptureFixture[str], args: list[str], expected: str
) -> None:
    code, out, err = run_here(capsys, *args)
    assert (code, out) == (1, "")
    assert err.startswith(expected), err


def test_verb_help_imports_no_rclpy() -> None:
    code = (
        "import sys\nfrom catkinpy.cli.app import run\n"
        "for verb in ('node', 'topic', 'service', 'msg', 'srv'):\n"
        "    run([verb, '--help'])\n"
        "run(['topic', 'echo', '--help'])\n"
        "bad = [m for m in ('rclpy', 'yaml', 'numpy') if m in sys.modules]\n"
        "assert not bad, bad\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
    # How fast each verb's --help is: benchmarks/bench_help.py.


def test_show_raw_prints_the_installed_file(capsys: pytest.CaptureFixture[str]) -> None:
    from catkinpy.ros.messages.catalog import interface_prefixes

    def installed(package: str, kind: str, name: str) -> str:
        for prefix in interface_prefixes():
            path = prefix / "share" / package / kind / f"{name}.{kind}"
            if path.is_file():
                return path.read_text(encoding="utf-8")
        raise AssertionError(f"no {package}/{name}.{kind} installed")

    # rosmsg's print(spec.text): the file as written, comments included, and a newline.
    header = installed("std_msgs", "msg", "Header")
    assert header.startswith("# ")
    assert run_here(capsys, "msg", "show", "-r", "std_msgs/Header") == (0, header + "\n", "")
    trigger = installed("std_srvs", "srv", "Trigger")
    assert run_here(capsys, "srv", "show", "--raw", "std_srvs/Trigger") == (0, trigger + "\n", "")
    code, _, err = run_here(capsys, "msg", "show", "-r", "std_msgs/Nope")
    assert code == 1 and "unknown msg type 'std_msgs/Nope'" in err


def test_show_a_type_as_a_bag_stored_it(capsys: pytest.CaptureFixture[str],
                                        tmp_path: Path) -> None:
    from tests.support.bags import write_bag
    from tests.support.ros1_bags import write_ros1_bag

    mcap, ros1 = tmp_path / "run.mcap", tmp_path / "old.bag"
    write_bag(mcap, count=20)
    write_ros1_bag(ros1, frames=2)
    _, installed, _ = run_here(capsys, "msg", "show", "sensor_msgs/Image")
    assert run_here(capsys, "msg", "show", "-b", str(mcap), "sensor_msgs/Image") == (
        0, installed, "")
    code, raw, _ = run_here(capsys, "msg", "show", "-r", "-b", str(mcap), "sensor_msgs/msg/Image")
    assert code == 0 and raw.startswith("# This message contains an uncompressed image\n")
    assert "\nMSG: std_msgs/Header\n" in raw  # the full text, with the types it uses
    # A ROS 1 bag keeps ROS 1's Header: seq, and time as a primitive.
    code, old, _ = run_here(capsys, "msg", "show", "-b", str(ros1), "sensor_msgs/Image")
    assert code == 0
    assert old.startswith("std_msgs/Header header\n  uint32 seq\n  time stamp\n"), old
    code, _, err = run_here(capsys, "msg", "show", "-b", str(ros1), "std_msgs/String")
    assert code == 1 and f"no topic of {ros1} has the type std_msgs/String" in err
