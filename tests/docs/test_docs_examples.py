"""Every ```sh example of docs/ runs as written (one shell per page, in a
fresh HOME, after `eval "$(catkinpy shell-init)"`), and docs/steps/ holds
exactly the step texts `tutorial show` renders."""

from __future__ import annotations

import contextlib
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from catkinpy.tutorial.render_docs import rendered_docs
from tests.conftest import REPO
from tests.support.cli import Result

DOCS = REPO / "docs"
SH_BLOCK = re.compile(r"^```sh\n(.*?)^```$", re.MULTILINE | re.DOTALL)
PAGES = sorted(p for p in DOCS.rglob("*.md") if SH_BLOCK.search(p.read_text(encoding="utf-8")))
# Seconds a page's examples may take: building custom messages compiles C,
# a minute or more on a busy machine.
PAGE_SECONDS = {"custom-messages.md": 420}


def sh_blocks(page: Path) -> list[str]:
    return SH_BLOCK.findall(page.read_text(encoding="utf-8"))


def _run_page(script: str, home: Path, env: dict[str, str], seconds: float) -> Result:
    """The page's shell, in a session of its own that is killed whatever
    happens (a timeout, an interrupted run): a page's example that starts a
    launch in the background leaves nothing behind."""
    shell = subprocess.Popen(
        ["bash", "-c", script], cwd=home, env=env, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True, start_new_session=True,
    )  # fmt: skip
    try:
        out, err = shell.communicate(timeout=seconds)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(shell.pid, signal.SIGKILL)
        shell.communicate()
    return Result(shell.returncode, out, err)


def test_the_pages_with_examples_are_found() -> None:
    names = {page.name for page in PAGES}
    assert {"getting-started.md", "ros1-to-catkinpy.md"} <= names


@pytest.mark.ros
@pytest.mark.timeout(max(PAGE_SECONDS.values()) + 10)
@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(DOCS)))
def test_shell_examples_run(page: Path, home: Path, ros_env: dict[str, str]) -> None:
    script = 'set -e\neval "$(catkinpy shell-init)"\n' + "\n".join(sh_blocks(page))
    env = {
        **ros_env,
        "CATKINPY_TUTORIAL_DOMAIN_ID": ros_env["ROS_DOMAIN_ID"],
        "PATH": os.path.dirname(sys.executable) + os.pathsep + ros_env.get("PATH", ""),
    }
    done = _run_page(script, home, env, PAGE_SECONDS.get(page.name, 110))
    shown = f"{page}:\n{script}\n--- stdout\n{done.out}\n--- stderr\n{done.err}"
    assert done.code == 0, shown
    if page.name == "getting-started.md":
        assert "/example_node" in done.out
        assert done.out.count(" done: all ") == 3
    if page.name == "record-and-replay.md":
        assert "topics:      /camera/rgb/image_raw" in done.out
        assert "Brightness: " in done.out and "Done." in done.out
    if page.name == "custom-messages.md":
        for line in ("] Generated tutorial_msgs (2 messages, 1 service, 1 action)",
                     "histogram: [10, 20, 30, 40]", "tutorial_msgs/Frame", "previous: 128",
                     "uint32[] histogram", "bool success", "result: counted=3"):
            assert line in done.out, shown
    if page.name == "driving-the-rosbot.md":
        assert "Wrote rosbot_world.png: default.yaml, a path of " in done.out, shown
        assert f"{home}/my_world.yaml" in done.out, shown
        assert "bad_world.yaml:2: walls[0] colour: unknown colour 'pink'" in done.err, shown
    if page.name == "ros1-to-catkinpy.md":
        assert f"{home}/catkin_ws/src/my_pkg" in done.out
        assert "uint8 data" in done.out


def test_step_docs_are_the_rendered_step_texts() -> None:
    expected = rendered_docs()
    present = {p.name: p.read_text(encoding="utf-8") for p in (DOCS / "steps").glob("*.md")}
    assert sorted(present) == sorted(expected), "run: python -m catkinpy.tutorial.render_docs"
    for name, text in expected.items():
        stale = f"docs/steps/{name} is stale: python -m catkinpy.tutorial.render_docs"
        assert present[name] == text, stale


def test_the_steps_readme_lists_every_check_kind() -> None:
    from catkinpy.tutorial.render_docs import readme_with_kinds

    readme = (REPO / "tutorial_steps" / "README.md").read_text(encoding="utf-8")
    assert readme_with_kinds(readme) == readme, "run: python -m catkinpy.tutorial.render_docs"
