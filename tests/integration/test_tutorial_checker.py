"""Several steps checked in a row by one Checker (`tutorial next`, `list
--check`) share the probe, the camera and image_saver, started once, and
each step still gets the results it gets in a session of its own: step 8
after step 7 (image_saver's folder emptied between them, or the node's
count of saves would not match the files), and a wrong node's ✗ line and
hint after a step that passed with it."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from catkinpy.tutorial.checker import Checker
from catkinpy.tutorial.checks import run_checks
from catkinpy.tutorial.steps import NODE_FILE, find_step
from tests.integration.test_tutorial_corpus import BRIGHTNESS, CASES, CORPUS, _matches, report
from tests.integration.test_tutorial_steps import STEPS, check_env, workspace_at

pytestmark = [pytest.mark.ros, pytest.mark.timeout(180)]


def labels(checker: Checker) -> list[str]:
    session = checker.open_session
    assert session is not None
    return [started.label for started in session.started]


def test_steps_in_one_checker_pass_as_alone_and_share_its_processes(
    home: Path, ros_env: dict[str, str]
) -> None:
    workspace = workspace_at(find_step("08", STEPS), home)
    with Checker(workspace, check_env(ros_env), BRIGHTNESS) as checker:
        for step_id in ("06", "07", "08"):
            results = run_checks(find_step(step_id, STEPS), workspace, checker=checker)
            assert all(result.ok for result in results), f"step {step_id}\n{report(results)}"
        started = labels(checker)
        probe = checker.open_session.probe if checker.open_session else None
        assert probe is not None and probe.poll() is None
    # one camera, one image_saver (started by step 7), a node run per step and run
    assert started.count("camera") == 1, started
    assert started.count("image_saver") == 1, started
    assert len([label for label in started if label.startswith("node_")]) == 4, started


def test_a_wrong_node_after_a_passing_step_gets_its_own_lines(
    home: Path, ros_env: dict[str, str]
) -> None:
    workspace = workspace_at(find_step("08", STEPS), home)
    wanted = CASES["3 a constant count of saved images"]
    shutil.copyfile(CORPUS / "wrong" / f"{wanted.file}.py",
                    workspace / "src" / "tutorial_pkg" / NODE_FILE)  # fmt: skip
    source = workspace / "src" / "tutorial_pkg" / NODE_FILE
    with Checker(workspace, check_env(ros_env), BRIGHTNESS) as checker:
        before = run_checks(find_step("07", STEPS), workspace, checker=checker)
        assert all(result.ok for result in before), report(before)
        results = run_checks(find_step(wanted.step, STEPS), workspace, checker=checker)
    failing = [result for result in results if not result.ok]
    assert len(failing) == len(wanted.failures), report(results)
    for result, line in zip(failing, wanted.failures, strict=True):
        assert _matches(result, line, source), report(results)
