"""rostopic echo's and hz's options (issue 14 item 3) against a real talker:
echo -p (rostopic's plot CSV), --filter, --offset, --nostr, -c, -w; hz
--filter and --wall-time. Formats from rostopic's source (_str_plot,
genpy's strify_message with fixed_numeric_width and time_offset)."""

from __future__ import annotations

import re
import subprocess

import pytest
import yaml

from tests.support.graph import GraphProbe
from tests.support.inspect_graph import CATKINPY, catkinpy, start_talker, wait_in_graph
from tests.support.procs import ProcessGroup

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]


@pytest.fixture
def talker(procs: ProcessGroup, graph: GraphProbe) -> None:
    start_talker(procs, "rate:=20.0", "image:=true", "width:=2", "height:=1")
    wait_in_graph(graph, "/talker")


def test_plot_csv_header_then_rows_with_time_in_ns(talker: None,
                                                   ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "topic", "echo", "-p", "-n", "2", "/image_raw")
    assert result.code == 0, result.err
    header, *rows = result.out.splitlines()
    assert header == (
        "%time,field.header.stamp,field.header.frame_id,field.height,field.width,"
        "field.encoding,field.is_bigendian,field.step,"
        + ",".join(f"field.data{i}" for i in range(6))
    )
    assert len(rows) == 2
    for row in rows:
        time_ns, stamp, frame, *rest = row.split(",")
        assert time_ns == stamp and int(stamp) > 10**18  # a stamped message: its stamp, in ns
        assert [frame, *rest] == ["camera", "1", "2", "rgb8", "0", "6"] + ["0"] * 6
    assert "---" not in result.out

    scalar = catkinpy(ros_env, "topic", "echo", "-p", "-n", "1", "/counter")
    assert scalar.code == 0, scalar.err
    header, row = scalar.out.splitlines()
    assert header == "%time,field.data"
    assert re.fullmatch(r"\d{19},\d+", row), row  # no header: the time it was printed


def test_plot_leaves_out_strings_and_arrays(talker: None, ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "topic", "echo", "-p", "--nostr", "--noarr", "-n", "1",
                      "/image_raw")
    assert result.code == 0, result.err
    assert result.out.splitlines()[0] == (
        "%time,field.header.stamp,field.height,field.width,field.is_bigendian,field.step"
    )
    field = catkinpy(ros_env, "topic", "echo", "-p", "-n", "1", "/image_raw/header")
    assert field.code == 0, field.err
    assert field.out.splitlines()[0] == "%time,field.stamp,field.frame_id"


def test_filter_keeps_matching_messages_and_counts_only_them(talker: None,
                                                             ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "topic", "echo", "-n", "3", "--filter",
                      "m.data % 2 == 0 and topic == '/counter'", "/counter")
    assert result.code == 0, result.err
    values = [yaml.safe_load(doc)["data"] for doc in result.out.split("---\n") if doc.strip()]
    assert len(values) == 3 and all(v % 2 == 0 for v in values), values

    # The whole message is `m` even when a field is echoed, as in rostopic.
    field = catkinpy(ros_env, "topic", "echo", "-n", "1", "--filter",
                     "m.header.frame_id == 'camera' and len(m.data) == 6", "/image_raw/width")
    assert (field.code, field.out) == (0, "2\n---\n"), field.err


@pytest.mark.parametrize(("expr", "said"), [
    ("m.data >", "invalid --filter expression"),
    ("__import__('os').system('true')", "double underscore"),
    ("open('/etc/passwd')", "only these functions may be called in --filter"),
])
def test_a_bad_filter_is_refused_before_subscribing(ros_env: dict[str, str], expr: str,
                                                    said: str) -> None:
    result = catkinpy(ros_env, "topic", "echo", "--filter", expr, "/counter")
    assert result.code == 2 and said in result.err, result.err
    assert "Traceback" not in result.err and result.out == ""


def test_a_filter_on_a_missing_field_names_the_fields(talker: None,
                                                      ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "topic", "echo", "-n", "1", "--filter", "m.value > 1", "/counter")
    assert result.code == 2, result.err
    assert "UInt8 has no field 'value' (fields: data)" in result.err
    assert "Traceback" not in result.err


def test_offset_nostr_width_and_clear(talker: None, ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "topic", "echo", "-n", "1", "--offset", "--nostr", "-w", "4",
                      "/image_raw")
    assert result.code == 0, result.err
    doc = yaml.safe_load(result.out.split("\n---\n")[0])
    # --offset: the stamp relative to now, a fraction of a second in the past
    # (genpy's negative time: sec -1, nanoseconds in 0..1e9).
    stamp = doc["header"]["stamp"]
    assert stamp["sec"] in (-1, 0) and 0 <= stamp["nanosec"] < 10**9
    assert doc["header"]["frame_id"] == "<string length: 6>"
    assert doc["encoding"] == "<string length: 4>"
    assert "\nheight:    1\n" in result.out and "\nstep:    6\n" in result.out  # -w 4
    assert "data: [   0,    0,    0,    0,    0,    0]" in result.out

    clear = catkinpy(ros_env, "topic", "echo", "-c", "-n", "2", "/counter")
    assert clear.code == 0, clear.err
    assert clear.out.count("\033[2J\033[;H") == 2 and clear.out.startswith("\033[2J\033[;Hdata: ")


def test_width_below_two_is_refused(ros_env: dict[str, str]) -> None:
    result = catkinpy(ros_env, "topic", "echo", "-w", "1", "/counter")
    assert result.code == 2 and "must be at least 2" in result.err, result.err


def _hz_lines(env: dict[str, str], *args: str, count: int) -> tuple[list[str], str]:
    hz = subprocess.Popen(
        [*CATKINPY, "topic", "hz", *args], env=env, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, text=True, start_new_session=True,
    )  # fmt: skip
    try:
        lines = [hz.stdout.readline() for _ in range(count)] if hz.stdout else []
    finally:
        hz.send_signal(2)
        _, err = hz.communicate(timeout=10)
    return lines, err


def test_hz_filter_counts_only_matching_messages(talker: None, ros_env: dict[str, str]) -> None:
    lines, err = _hz_lines(ros_env, "--filter", "m.data > 255", "/counter", count=3)
    assert lines == ["subscribed to [/counter]\n", "no new messages\n", "no new messages\n"], err

    lines, err = _hz_lines(ros_env, "--filter", "m.data % 2 == 0", "--wall-time", "/counter",
                           count=3)
    assert lines[0] == "subscribed to [/counter]\n", err
    assert lines[1].startswith("average rate: ") and lines[2].startswith("\tmin: "), lines
    assert "Traceback" not in err
