"""The view commands themselves against a live graph (rqt_image_view [TOPIC]
and rqt_console; test_views.py reaches the views through `graph --serve`):
each prints its address, serves on the `--port` asked for, opens its own
view, and opens the default browser ($BROWSER, as python's webbrowser reads
it) unless `--no-browser`. The graph: the camera (constant brightness) and
a second, smaller camera /zcam whose topic sorts after the camera's, so
only image_view's TOPIC argument can make the page show it."""

from __future__ import annotations

import os
import re
import signal
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, urlsplit

import pytest

from tests.support.bundled import camera_argv
from tests.support.procs import Proc, wait_for
from tests.web.conftest import (
    System,
    free_port,
    mean_of,
    start_command,
    start_system,
    stats,
    stop_system,
)

# One worker runs the whole module (pyproject: --dist loadgroup): one graph.
pytestmark = [pytest.mark.ros, pytest.mark.timeout(300),
              pytest.mark.xdist_group("web_commands")]

ZCAM_TOPIC = "/zcam/rgb/image_raw"
ZCAM_BRIGHTNESS = 200
CHOSEN_PORT: list[int] = []  # the --port given to the module's image_view


@pytest.fixture(scope="module")
def system(tmp_path_factory: pytest.TempPathFactory) -> Iterator[System]:
    zcam = camera_argv("-r", "__node:=zcam", pattern="constant", brightness=ZCAM_BRIGHTNESS,
                       width=160, height=120, rate=10.0)
    CHOSEN_PORT.append(free_port())
    running = start_system(tmp_path_factory.mktemp("web-commands"),
                           ["image_view", ZCAM_TOPIC, "--port", str(CHOSEN_PORT[0])],
                           more=[zcam])
    try:
        yield running
    finally:
        stop_system(running)


@pytest.fixture
def page(browser: Any) -> Iterator[Any]:
    page = browser.new_page()
    page.set_default_timeout(60000)  # a deadline, not a measure: twice playwright's 30 s
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        yield page
    finally:
        page.close()
    assert not errors, errors


def fake_browser(folder: Path) -> tuple[dict[str, str], Path]:
    """A `fake-browser` on PATH that writes each address it is given to a
    file, and the environment naming it as $BROWSER; that file."""
    folder.mkdir()
    record = folder / "opened.txt"
    script = folder / "fake-browser"
    script.write_text(f'#!/bin/sh\nprintf "%s\\n" "$1" >> "{record}"\n', encoding="utf-8")
    script.chmod(0o755)
    path = f"{folder}{os.pathsep}{os.environ.get('PATH', '')}"
    return {"BROWSER": "fake-browser", "PATH": path}, record


def start_late_node(system: System, name: str) -> tuple[Proc, str]:
    """A small camera /NAME started now, and the line it logs once. (rcl
    keeps /rosout lines for late joiners 10 s only: a console opened later
    shows what nodes log from then on, as the nodes started here do.)"""
    node = system.procs.start(camera_argv("-r", f"__node:={name}", pattern="constant",
                                          width=8, height=8, rate=2.0))
    return node, "publishing 8x8 rgb8"


def shown_view(page: Any) -> str:
    visible: list[str] = page.eval_on_selector_all(
        "section.view", "sections => sections.filter(s => !s.hidden).map(s => s.id)")
    assert len(visible) == 1, visible
    return visible[0]


def catkinpy_live(page: Any) -> bool:
    """The page holds its event stream (the server knows it)."""
    return bool(page.evaluate("catkinpy.client !== null"))


def console_texts(page: Any) -> list[str]:
    found: list[str] = page.locator("#console-table tbody tr").all_inner_texts()
    return found


def test_image_view_shows_its_topic_argument_on_the_chosen_port(page: Any,
                                                                system: System) -> None:
    assert system.port == CHOSEN_PORT[0]
    output = system.server.output()
    assert re.search(rf"^image_view: serving the image view at http://127\.0\.0\.1:"
                     rf"{system.port}/image\?token=", output, re.MULTILINE), output
    parts = urlsplit(system.url)
    assert parse_qs(parts.query)["topic"] == [ZCAM_TOPIC]
    page.goto(system.url)  # the printed address as it is
    assert shown_view(page) == "view-image"
    wait_for(lambda: stats(page, "image")["shown"] >= 5, 30, what="5 frames of /zcam shown")
    assert page.input_value("#image-topic") == ZCAM_TOPIC
    # The camera's topic is offered too (it is first in the list).
    offered = page.eval_on_selector_all("#image-topic option",
                                        "options => options.map(o => o.value)")
    assert offered[0] == "/camera/rgb/image_raw" and ZCAM_TOPIC in offered, offered
    info = page.text_content("#image-info") or ""
    assert "160×120 rgb8" in info, info
    assert stats(page, "image")["header"]["topic"] == ZCAM_TOPIC
    assert abs(mean_of(page.locator("#image").screenshot()) - ZCAM_BRIGHTNESS) <= 2


def test_console_command_opens_the_console_on_its_port(page: Any, system: System) -> None:
    port = free_port()
    console, url, bound = start_command(system, ["console", "--port", str(port),
                                                 "--no-browser"])
    try:
        assert bound == port
        assert url.startswith(f"http://127.0.0.1:{port}/console?token=")
        assert re.search(r"^console: serving the console view at ", console.output(),
                         re.MULTILINE)
        page.goto(url)
        assert shown_view(page) == "view-console"
        wait_for(lambda: catkinpy_live(page), 30, what="the page live")
        late, line = start_late_node(system, "late_console")
        wait_for(lambda: any("/late_console" in t and line in t for t in console_texts(page)),
                 30, what="/late_console's log line in the console")
        late.stop()
    finally:
        console.signal(signal.SIGINT)
        assert console.wait(timeout=15) == 0, console.output()


def test_without_no_browser_the_default_browser_gets_the_address(
        page: Any, system: System, tmp_path: Path) -> None:
    env, record = fake_browser(tmp_path / "bin")
    console, url, _port = start_command(system, ["console"], env=env)
    try:
        wait_for(record.exists, 30, what="the fake browser started")
        assert record.read_text(encoding="utf-8").splitlines() == [url]
        # What the browser was given opens the console, live.
        page.goto(url)
        assert shown_view(page) == "view-console"
        wait_for(lambda: catkinpy_live(page), 30, what="the page live")
        late, line = start_late_node(system, "late_browser")
        wait_for(lambda: any("/late_browser" in t and line in t for t in console_texts(page)),
                 30, what="/late_browser's log line in the console")
        late.stop()
    finally:
        console.signal(signal.SIGINT)
        assert console.wait(timeout=15) == 0, console.output()
    assert record.read_text(encoding="utf-8").splitlines() == [url]  # once only


def test_no_browser_opens_none(page: Any, system: System, tmp_path: Path) -> None:
    env, record = fake_browser(tmp_path / "bin")
    viewer, url, _port = start_command(system, ["image_view", "--no-browser"], env=env)
    try:
        page.goto(url)
        # No TOPIC: the first image topic (of the graph once discovered).
        wait_for(lambda: page.input_value("#image-topic") == "/camera/rgb/image_raw", 30,
                 what="/camera/rgb/image_raw chosen")  # fmt: skip
        wait_for(lambda: stats(page, "image")["shown"] >= 3, 30, what="3 frames shown")
        assert page.input_value("#image-topic") == "/camera/rgb/image_raw"
    finally:
        viewer.signal(signal.SIGINT)
        assert viewer.wait(timeout=15) == 0, viewer.output()
    # The command has run its course (served a page, ended): it never started the browser.
    assert not record.exists()
