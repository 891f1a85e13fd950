"""`catkinpy graph` on the tutorial's final system: the camera, the
tutorial node (service_server stage, as /tutorial_pkg_node) and image_saver."""

from __future__ import annotations

import io
import os
import sys
from pathlib import Path

import pytest

from tests.support.bundled import TOPIC, camera_argv, render_stage, saver_argv, stage_argv
from tests.support.graph import GraphProbe
from tests.support.inspect_graph import catkinpy, wait_in_graph
from tests.support.procs import ProcessGroup
from tests.unit.test_graph_layout import svg_groups

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]

NODE = "/tutorial_pkg_node"
BRIGHTNESS = f"{NODE}/brightness"


@pytest.fixture
def tutorial_system(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path, ros_env: dict[str, str]
) -> dict[str, str]:
    procs.start(camera_argv(width=64, height=48), cwd=tmp_path)
    procs.start(saver_argv(save_all_image=False), cwd=tmp_path)
    source = render_stage("service_server", tmp_path, node_name="tutorial_pkg_node")
    procs.start(stage_argv(source), cwd=tmp_path)
    wait_in_graph(graph, "/camera", "/image_saver", NODE)
    graph.wait_for_condition(
        lambda: BRIGHTNESS in graph.topics(), timeout=10, what=f"{BRIGHTNESS} in the graph"
    )
    # Graphviz may or may not be installed here; the built-in layout must not need it.
    return {**ros_env, "PATH": os.path.dirname(sys.executable)}


def test_text_view_reads_like_the_tutorial(
    tutorial_system: dict[str, str], ros_env: dict[str, str]
) -> None:
    result = catkinpy(ros_env, "graph")
    assert result.code == 0, result.err
    assert result.err == ""
    lines = result.out.splitlines()
    assert f"/camera --> {TOPIC} [sensor_msgs/Image] --> /image_saver, {NODE}" in lines
    assert f"{NODE} --> {BRIGHTNESS} [std_msgs/UInt8] --> (no subscriber)" in lines
    assert not any("/rosout" in line or "/parameter_events" in line for line in lines)
    assert not any("_catkinpy_" in line for line in lines)  # the CLI's own node


def test_svg_without_graphviz_has_the_tutorial_edges(
    tutorial_system: dict[str, str], tmp_path: Path
) -> None:
    out = tmp_path / "graph.svg"
    result = catkinpy(tutorial_system, "graph", "-o", str(out))
    assert result.code == 0, result.err
    assert result.out.startswith(f"Wrote {out} (")
    assert "built-in layout" in result.out
    groups = svg_groups(out.read_bytes())
    assert {"/camera", "/image_saver", NODE} <= set(groups["node"])
    assert {TOPIC, BRIGHTNESS} <= set(groups["topic"])
    assert {
        f"/camera->{TOPIC}",
        f"{TOPIC}->{NODE}",
        f"{TOPIC}->/image_saver",
        f"{NODE}->{BRIGHTNESS}",
    } <= set(groups["edge"])
    assert "/rosout" not in groups["topic"]
    assert "service" not in groups


def test_services_and_all_topics_on_request(
    tutorial_system: dict[str, str], tmp_path: Path
) -> None:
    out = tmp_path / "all.svg"
    assert catkinpy(tutorial_system, "graph", "--services", "--all", "-o", str(out)).code == 0
    groups = svg_groups(out.read_bytes())
    assert {"/rosout", "/parameter_events"} <= set(groups["topic"])
    assert {"/image_saver/save", f"{NODE}/saved_images"} <= set(groups["service"])
    assert f"{NODE}->{NODE}/saved_images" in groups["edge"]

    services = tmp_path / "services.dot"
    assert catkinpy(tutorial_system, "graph", "--services", "-o", str(services)).code == 0
    text = services.read_text()
    assert f'"{NODE}" -> "{NODE}/saved_images";' in text
    assert "get_parameters" not in text


def test_png_html_and_dot_outputs(tutorial_system: dict[str, str], tmp_path: Path) -> None:
    from PIL import Image

    png, html, dot = tmp_path / "g.png", tmp_path / "g.html", tmp_path / "g.dot"
    for path in (png, html, dot):
        result = catkinpy(tutorial_system, "graph", "-o", str(path))
        assert result.code == 0, result.err
    image = Image.open(io.BytesIO(png.read_bytes()))
    assert image.format == "PNG"
    assert 400 < image.size[0] < 5000 and 100 < image.size[1] < 3000
    page = html.read_text()
    assert page.startswith("<!DOCTYPE html>") and "<svg " in page and TOPIC in page
    source = dot.read_text()
    assert source.startswith("digraph ros_graph {")
    assert f'"/camera" -> "{TOPIC}";' in source
    assert f'"{TOPIC}" -> "/image_saver";' in source


def test_unknown_format_is_a_usage_error(ros_env: dict[str, str], tmp_path: Path) -> None:
    result = catkinpy(ros_env, "graph", "-o", str(tmp_path / "graph.jpg"))
    assert result.code == 2
    assert result.err.startswith("catkinpy graph: error: cannot tell the format of")
    assert not (tmp_path / "graph.jpg").exists()
