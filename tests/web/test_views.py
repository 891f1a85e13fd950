"""The four views in real headless chromium against a real graph: the camera
(constant brightness), the tutorial's final node and `catkinpy graph
--serve`, one of each for the whole module (one browser for the session)."""

from __future__ import annotations

import signal
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.support.procs import wait_for
from tests.web.conftest import BRIGHTNESS, System, mean_of, save_screenshot, stats

# One worker runs the whole module (pyproject: --dist loadgroup), so its
# system and page are set up once.
pytestmark = [pytest.mark.ros, pytest.mark.timeout(300), pytest.mark.xdist_group("web_views")]

NODES = Path(__file__).resolve().parent.parent / "support" / "nodes"
PUBLISHER = NODES / "publisher.py"
WRONG_TYPES = NODES / "wrong_types.py"
NODE = "/tutorial_pkg_node"
BRIGHTNESS_TOPIC = "/tutorial_pkg_node/brightness"


@pytest.fixture(scope="module")
def page(browser: Any, system: System) -> Iterator[Any]:
    page = browser.new_page()
    page.set_default_timeout(60000)  # a deadline, not a measure: twice playwright's 30 s
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        yield page
    finally:
        page.close()
    assert not errors, errors


def names(page: Any) -> list[str]:
    found: list[str] = page.eval_on_selector_all(
        "#graph-viewport g.node text", "elements => elements.map(e => e.textContent)")
    return found


def show_graph(page: Any, system: System) -> None:
    page.goto(system.page_url("graph"))
    wanted = {"/camera", NODE, "/camera/rgb/image_raw", BRIGHTNESS_TOPIC}
    wait_for(lambda: wanted <= set(names(page)), 30, what=f"{wanted} in the graph")


def test_the_graph_shows_the_camera_the_node_and_the_image_topic(page: Any,
                                                                 system: System) -> None:
    show_graph(page, system)
    assert page.text_content("#status") == "live"


def test_a_node_started_later_appears_and_goes_keeping_the_zoom(
        page: Any, system: System) -> None:
    show_graph(page, system)
    limit = 30.0  # a deadline (how fast the page follows: benchmarks/bench_webview.py)
    svg = page.locator("#graph-svg")
    svg.hover()
    page.mouse.wheel(0, -300)  # zoom in
    zoomed = page.get_attribute("#graph-viewport", "transform")
    newcomer = system.procs.start([sys.executable, str(PUBLISHER), "--ros-args",
                                   "-r", "__node:=newcomer"])
    newcomer.wait_output(r"^ready", timeout=60)
    wait_for(lambda: "/newcomer" in names(page), limit, what="/newcomer on the page")
    assert page.get_attribute("#graph-viewport", "transform") == zoomed
    newcomer.signal(signal.SIGINT)
    wait_for(lambda: "/newcomer" not in names(page), limit, what="/newcomer gone from the page")
    assert page.get_attribute("#graph-viewport", "transform") == zoomed
    page.click("#graph-fit")


def test_clicking_a_topic_or_a_node_shows_what_it_is_and_rates_label_edges(
        page: Any, system: System) -> None:
    show_graph(page, system)
    page.click(f'g.node[id="topic:{BRIGHTNESS_TOPIC}"]')
    wait_for(lambda: f"data: {BRIGHTNESS}" in (page.text_content("#details pre.echo") or ""),
             20, what="the last message in the details panel")
    details = page.text_content("#details") or ""
    assert "Type: std_msgs/UInt8" in details, details
    assert NODE in details and "reliable" in details, details
    page.click("#opt-rates")
    rates = page.locator("#graph-viewport text.rate")
    wait_for(lambda: rates.count() >= 2, 20, what="rate labels on the edges")

    def hertz() -> list[float]:
        return [float(text.split()[0]) for text in rates.all_text_contents()]

    # The labels are the rates received over the last seconds: on a machine
    # whose two cores are busy the camera and the node publish slower for a
    # while (3.3 Hz once for a 30 Hz camera); the camera's own rate comes back.
    wait_for(lambda: max(hertz(), default=0.0) > 5.0, 20, what="a rate label over 5 Hz")
    save_screenshot(page, "web-graph")
    page.click(f'g.node[id="node:{NODE}"]')
    wait_for(lambda: "Pid:" in (page.text_content("#details pre.info") or ""), 20,
             what="node info in the details panel")
    info = page.text_content("#details pre.info") or ""
    assert f"Node [{NODE}]" in info and f" * {BRIGHTNESS_TOPIC} [std_msgs/UInt8]" in info, info


def test_the_image_view_shows_frames_of_the_camera_brightness_and_saves_one(
        page: Any, system: System) -> None:
    page.goto(system.page_url("image"))
    wait_for(lambda: stats(page, "image")["shown"] >= 10, 30, what="10 frames shown")
    info = page.text_content("#image-info") or ""
    assert "640×480 rgb8" in info, info
    assert page.input_value("#image-topic") == "/camera/rgb/image_raw"
    assert abs(mean_of(page.locator("#image").screenshot()) - BRIGHTNESS) <= 2
    save_screenshot(page, "web-image")
    page.click("#image-save")
    wait_for(lambda: "Saved" in (page.text_content("#image-saved") or ""), 20, what="saved")
    saved = system.folder / "frame0000.jpg"
    assert str(saved) in (page.text_content("#image-saved") or "")
    assert abs(mean_of(saved.read_bytes(), margin=0) - BRIGHTNESS) <= 2


def test_the_plot_receives_the_brightness(page: Any, system: System) -> None:
    path = f"{BRIGHTNESS_TOPIC}/data"
    page.goto(system.page_url("plot", f"field={path}&field=/camera/rgb/image_raw/height"))
    wait_for(lambda: stats(page, "plot")["samples"].get(path, 0) >= 10, 30,
             what=f"10 samples of {path}")
    plotted = stats(page, "plot")
    assert plotted["last"][path] == BRIGHTNESS
    wait_for(lambda: stats(page, "plot")["last"].get("/camera/rgb/image_raw/height") == 480,
             30, what="the image height plotted")
    page.fill("#plot-field", "/camera/rgb/image_raw/encoding")
    page.click("#plot-form button")
    wait_for(lambda: "not a number" in (page.text_content("#plot-fields") or ""), 20,
             what="a string field refused")
    # A field's status redraws the list without asking again (a loop of wants
    # and statuses once kept the page too busy to take a click).
    wants = page.evaluate("catkinpy.stats.wants")
    seen = stats(page, "plot")["samples"][path]
    wait_for(lambda: stats(page, "plot")["samples"][path] >= seen + 30, 30,
             what="30 more samples")
    assert page.evaluate("catkinpy.stats.wants") == wants
    save_screenshot(page, "web-plot")
    page.click("#plot-pause")
    assert page.text_content("#plot-pause") == "Resume"


def test_the_console_shows_the_nodes_log_lines_filtered(page: Any, system: System) -> None:
    page.goto(system.page_url("console"))
    rows = page.locator("#console-table tbody tr")

    def texts() -> list[str]:
        found: list[str] = rows.all_inner_texts()
        return found

    wait_for(lambda: any("/camera" in t and "publishing 640x480 rgb8" in t for t in texts()),
             30, what="the camera's log line")
    warning = "service /image_saver/save is not available"
    wait_for(lambda: any(NODE in t and warning in t for t in texts()), 60,
             what="the tutorial node's warning")
    page.select_option("#console-severity", "WARN")
    assert all("INFO" not in t for t in texts()) and any(warning in t for t in texts())
    page.select_option("#console-severity", "INFO")
    page.select_option("#console-node", "/camera")
    assert texts() and all("/camera" in t for t in texts())
    page.select_option("#console-node", "")
    save_screenshot(page, "web-console")


def vertex_ids(page: Any) -> set[str]:
    """The drawn vertices as `kind:name` (node:/camera, topic:/rosout, service:...)."""
    found: list[str] = page.eval_on_selector_all("#graph-viewport g.node",
                                                 "groups => groups.map(g => g.id)")
    return set(found)


def edges(page: Any) -> dict[str, str]:
    """The drawn edges, `source->target` (vertex ids) -> their class."""
    found: dict[str, str] = page.eval_on_selector_all(
        "#graph-viewport g.edge",
        "groups => Object.fromEntries(groups.map(g => [g.querySelector('title').textContent,"
        " g.getAttribute('class')]))")
    return found


def test_each_graph_option_changes_what_is_drawn(page: Any, system: System) -> None:
    show_graph(page, system)
    service = f"service:{NODE}/saved_images"
    image_topic = "topic:/camera/rgb/image_raw"
    unheard = f"topic:{BRIGHTNESS_TOPIC}"  # published, subscribed by nobody
    drawn = vertex_ids(page)
    assert service not in drawn and "topic:/rosout" not in drawn, drawn
    assert {image_topic, unheard} <= drawn, drawn

    def toggle(option: str, condition: Any, what: str) -> None:
        page.click(f"#opt-{option}")
        wait_for(lambda: condition(vertex_ids(page)), 20, what=what)

    toggle("services", lambda ids: service in ids, "the node's service drawn")
    assert "services=1" in page.url  # the address keeps the option
    toggle("services", lambda ids: service not in ids, "the service gone again")
    assert "services=1" not in page.url

    toggle("nodes_only", lambda ids: not any(i.startswith("topic:") for i in ids),
           "the topics gone (nodes only)")
    assert {"node:/camera", f"node:{NODE}"} <= vertex_ids(page)
    assert f"/camera->{NODE}" in edges(page)  # node to node, named by the topic
    labels = page.eval_on_selector_all("#graph-viewport text.label",
                                       "texts => texts.map(t => t.textContent)")
    assert "/camera/rgb/image_raw" in labels, labels
    toggle("nodes_only", lambda ids: image_topic in ids, "the topics back")

    toggle("active", lambda ids: unheard not in ids, "the unheard topic dropped (active)")
    assert image_topic in vertex_ids(page)  # the camera's topic has a subscriber: it stays
    toggle("active", lambda ids: unheard in ids, "the unheard topic back")

    toggle("all", lambda ids: {"topic:/rosout", "topic:/parameter_events"} <= ids,
           "the debug topics drawn (all)")
    toggle("all", lambda ids: "topic:/rosout" not in ids, "the debug topics hidden again")
    # An option in the address (what `graph --serve --services` prints) starts set.
    page.goto(system.page_url("graph", "services=1"))
    wait_for(lambda: service in vertex_ids(page), 30, what="the service drawn from the address")
    assert page.is_checked("#opt-services")
    page.click("#opt-services")
    wait_for(lambda: service not in vertex_ids(page), 20, what="the service gone")


def test_a_subscriber_of_the_wrong_type_is_marked_on_the_graph(page: Any,
                                                              system: System) -> None:
    image = "/camera/rgb/image_raw"
    wrong = system.procs.start([sys.executable, str(WRONG_TYPES), "--ros-args",
                                "-r", f"/image_raw:={image}"])
    try:
        wrong.wait_output(r"^ready", timeout=60)
        show_graph(page, system)
        mismatched = f"{image}->/wrong_types"
        wait_for(lambda: mismatched in edges(page), 30, what="the /wrong_types edge drawn")
        drawn = edges(page)
        assert drawn[mismatched] == "edge ros-mismatch", drawn
        assert drawn[f"/camera->{image}"] == "edge", drawn  # the right one stays plain
        assert drawn[f"{image}->{NODE}"] == "edge", drawn
        edge = page.locator(f'#graph-viewport g.edge:has(title:text-is("{mismatched}")) path')
        assert edge.get_attribute("stroke") == "#c00000"
        assert edge.get_attribute("stroke-dasharray") == "6,4"
        label = page.locator("#graph-viewport text.label", has_text="type mismatch")
        assert label.count() == 1 and label.get_attribute("fill") == "#c00000"
        # The topic's panel shows it as `topic info` does.
        page.click(f'g.node[id="topic:{image}"]')
        warning = ("WARNING: type mismatch on [/camera/rgb/image_raw]: /wrong_types subscribes "
                   "sensor_msgs/CompressedImage, /camera publishes sensor_msgs/Image: no message "
                   "flows between them")  # fmt: skip
        wait_for(lambda: warning in page.locator("#details p.warning").all_text_contents(), 20,
                 what="the mismatch warning in the topic's panel")
        details = page.text_content("#details") or ""
        assert "Type: sensor_msgs/Image" in details, details
        assert "/wrong_types [sensor_msgs/CompressedImage]" in details, details
        # The panel listens with the topic's type, not the mismatched subscriber's.
        wait_for(lambda: "height: 480" in (page.text_content("#details pre.echo") or ""), 20,
                 what="the camera's last message in the topic's panel")
        save_screenshot(page, "web-graph-type-mismatch")
        # And the node's, as `node info` does.
        page.click('g.node[id="node:/wrong_types"]')
        wait_for(lambda: "Node [/wrong_types]" in (page.text_content("#details pre.info") or ""),
                 20, what="the node's panel")
        info = page.text_content("#details pre.info") or ""
        assert f" * {image} [sensor_msgs/CompressedImage]  (type mismatch)" in info, info
        assert warning in page.locator("#details p.warning").all_text_contents()
        # Nodes only: the node to node edge is marked too.
        page.click("#opt-nodes_only")
        wait_for(lambda: edges(page).get("/camera->/wrong_types") == "edge ros-mismatch", 20,
                 what="the nodes-only edge marked")
        page.click("#opt-nodes_only")
        # The plot too subscribes with the topic's type (CompressedImage has no height).
        field = f"{image}/height"
        page.goto(system.page_url("plot", f"field={field}"))
        wait_for(lambda: stats(page, "plot")["last"].get(field) == 480, 30,
                 what=f"{field} plotted")
    finally:
        wrong.signal(signal.SIGINT)
        wrong.wait(timeout=20)
    show_graph(page, system)
    wait_for(lambda: "node:/wrong_types" not in vertex_ids(page), 30, what="/wrong_types gone")


def canvas_pixels(page: Any) -> str:
    found: str = page.evaluate("document.getElementById('plot-canvas').toDataURL()")
    return found


def test_plot_pause_freezes_the_picture_while_samples_still_come(page: Any,
                                                                system: System) -> None:
    # The frames' stamps change with every message: the line moves on its own.
    path = "/camera/rgb/image_raw/header/stamp/nanosec"
    page.goto(system.page_url("plot", f"field={path}"))
    wait_for(lambda: stats(page, "plot")["samples"].get(path, 0) >= 10, 30,
             what=f"10 samples of {path}")
    page.click("#plot-pause")
    assert page.text_content("#plot-pause") == "Resume"
    wait_for(lambda: stats(page, "plot")["drawn"]["count"] >= 1, 10, what="a paused picture")
    frozen, picture = stats(page, "plot")["drawn"], canvas_pixels(page)
    seen = stats(page, "plot")["samples"][path]
    wait_for(lambda: stats(page, "plot")["samples"][path] >= seen + 20, 30,
             what="20 more samples while paused")
    assert stats(page, "plot")["drawn"] == frozen
    assert canvas_pixels(page) == picture
    page.click("#plot-pause")
    assert page.text_content("#plot-pause") == "Pause"
    wait_for(lambda: stats(page, "plot")["drawn"]["end"] > frozen["end"], 20,
             what="a picture drawn after Resume")
    wait_for(lambda: canvas_pixels(page) != picture, 20, what="the picture moving again")


def test_plot_an_array_element_over_the_window_chosen(page: Any, system: System) -> None:
    path = "/camera/rgb/image_raw/data[0]"  # the first byte of each frame: the brightness
    page.goto(system.page_url("plot", "field=" + path.replace("[", "%5B").replace("]", "%5D")))
    wait_for(lambda: stats(page, "plot")["samples"].get(path, 0) >= 10, 30,
             what=f"10 samples of {path}")
    assert stats(page, "plot")["last"][path] == BRIGHTNESS
    assert "not a number" not in (page.text_content("#plot-fields") or "")

    def span() -> float:
        drawn = stats(page, "plot")["spans"].get(path)
        return float(drawn[1] - drawn[0]) if drawn else 0.0

    # 30 s shown (the default): wait for more than 10 s of samples on the picture.
    assert page.input_value("#plot-window") == "30"
    wait_for(lambda: span() > 12, 60, what="more than 12 s of samples drawn")
    page.select_option("#plot-window", "10")
    # The picture keeps the last 10 s (and the sample just before, where the line enters).
    wait_for(lambda: 0 < span() <= 11, 20, what="10 s of samples drawn")
    drawn = stats(page, "plot")["drawn"]
    assert "window=10" in page.url
    page.reload()  # the address keeps the window
    assert page.input_value("#plot-window") == "10"
    assert drawn["count"] > 0
