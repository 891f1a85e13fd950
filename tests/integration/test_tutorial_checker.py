"""Several steps checked in a row by one Checker (`tutorial next`, `list
--check`) share the probe, the camera and image_saver, started once, and
after a step that passed its node runs too; each step still gets the
results it gets in a session of its own: step 8 after step 7 (the node's
count of saves matches image_saver's), and a wrong node's ✗ line and hint
after a step that passed with it (checked again with runs of its own)."""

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


def node_pids(checker: Checker) -> list[int]:
    session = checker.open_session
    assert session is not None
    return [started.popen.pid for started in session.started if started.label.startswith("node_")]


def test_steps_in_one_checker_pass_as_alone_and_share_its_processes(
    home: Path, ros_env: dict[str, str]
) -> None:
    workspace = workspace_at(find_step("08", STEPS), home)
    steps = [find_step(step_id, STEPS) for step_id in ("06", "07", "08")]
    with Checker(workspace, check_env(ros_env), BRIGHTNESS) as checker:
        for step in steps:
            results = run_checks(step, workspace, checker=checker)
            assert all(result.ok for result in results), f"step {step.id}\n{report(results)}"
        started = labels(checker)
        probe = checker.open_session.probe if checker.open_session else None
        assert probe is not None and probe.poll() is None
    # one camera, one image_saver (started by step 7); step 6's run had no
    # image_saver, so step 7 started its own, which step 8 took
    assert started.count("camera") == 1, started
    assert started.count("image_saver") == 1, started
    assert len([label for label in started if label.startswith("node_")]) == 3, started


def test_steps_planned_in_one_checker_share_one_run_of_the_node(
    home: Path, ros_env: dict[str, str]
) -> None:
    """`tutorial next` after a change of the node: steps 3-8 in the runs
    step 3 and 4 started (image_saver from the start: step 7 is planned),
    the saves step 7 counts made while steps 4-6 were checked."""
    workspace = workspace_at(find_step("08", STEPS), home)
    steps = [find_step(f"0{number}", STEPS) for number in range(3, 9)]
    with Checker(workspace, check_env(ros_env), BRIGHTNESS, steps=steps) as checker:
        for step in steps:
            results = run_checks(step, workspace, checker=checker)
            assert all(result.ok for result in results), f"step {step.id}\n{report(results)}"
        started = labels(checker)
        pids = node_pids(checker)
    assert started.count("image_saver") == 1, started
    # the default run (from step 3 on) and the _print_brightness:=true one (steps 4-6)
    assert len(pids) == 2, started
    saves = next(r for r in results if "image_saver saved" in r.label)
    assert saves.ok, saves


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
        kept = node_pids(checker)
        results = run_checks(find_step(wanted.step, STEPS), workspace, checker=checker)
        # failed with step 7's run, then checked again with a run of its own
        assert len(node_pids(checker)) == len(kept) + 1, (kept, node_pids(checker))
    failing = [result for result in results if not result.ok]
    assert len(failing) == len(wanted.failures), report(results)
    for result, line in zip(failing, wanted.failures, strict=True):
        assert _matches(result, line, source), report(results)
