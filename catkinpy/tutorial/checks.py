"""`tutorial check STEP`: run a step's checks (step.yaml) on the learner's
workspace and say, point by point, what works and what does not yet.

Each check is evaluated by its kind (kinds/, one module each). Static kinds
run in this process, in order; those judged after the node ran
(StaticKind.after_node_run) once the runtime checks are done. Runtime kinds
share one Session (session.py): the probe, the camera, the image saver when
a kind needs it, and the learner's node start together; the node runs once
per distinct argument list, and the checks of that run are evaluated in the
order of step.yaml. A failed check is a result, not an exception: only a
step that cannot be checked at all raises.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from pathlib import Path

from catkinpy.tutorial.check_support import (
    NODE_TIMEOUT,
    node_stopped,
    not_checked,
    stopped_result,
)
from catkinpy.tutorial.checker import Checker, NodeRun, early_runs, output_only, run_groups
from catkinpy.tutorial.kind import RunContext, RuntimeKind, StaticContext, StaticKind
from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.schema import Check
from catkinpy.tutorial.session import CAMERA_TOPIC, Session
from catkinpy.tutorial.steps import Step

DEFAULT_NODE = "/example_node"
CAMERA_TIMEOUT = 15.0


def _runtime_kind(check: Check) -> RuntimeKind:
    kind = check.spec
    assert isinstance(kind, RuntimeKind)
    return kind


def _static_kind(check: Check) -> StaticKind:
    kind = check.spec
    assert isinstance(kind, StaticKind)
    return kind


def node_source(workspace: Path, package: str, executable: str) -> Path | None:
    """The file the executable runs (its add_executable source), if known."""
    from catkinpy.errors import CatkinpyError
    from catkinpy.workspace.cmake_lists import read_cmake_lists

    try:
        info = read_cmake_lists(workspace / "src" / package / "CMakeLists.txt")
    except (CatkinpyError, OSError):
        return None
    return next((exe.source for exe in info.executables if exe.name == executable), None)


def _run_group(
    session: Session, run: NodeRun, node_name: str, source: Path | None,
    group: list[tuple[int, Check]], name_needed: bool,
) -> dict[int, CheckResult]:  # fmt: skip
    """The results of a run's checks; `name_needed`: a later run takes the
    node's graph name, so this one is stopped first (else close() ends it
    with the others, once the results are out)."""
    results: dict[int, CheckResult] = {}
    node = run.started
    if run.found is None:
        if output_only(group):  # not in the graph under node_name: its output is what counts
            run.found = {"ok": True, "nodes": []}
        else:
            run.found = session.wait_node(node_name, node, NODE_TIMEOUT)
        run.appeared = time.monotonic()
    found = run.found
    ctx = RunContext(
        session, node, node_name, bool(found.get("ok")), found.get("nodes", []), source,
        appeared=run.appeared, findings=session.findings,
        saves_logged_from=run.saves_from if run.kept else None, graph_name=run.graph_name,
    )  # fmt: skip
    told_stop = False  # a result of this run already says why the node stopped
    for index, check in group:
        kind = _runtime_kind(check)
        if not kind.names_the_node and not ctx.in_graph:
            results[index] = not_checked(check, node_name, f"{node_name} is not running")
            continue
        stop = node_stopped(ctx) if not kind.names_the_node else None
        if stop is not None:
            results[index] = (
                not_checked(check, node_name, "your node stopped (see above)") if told_stop
                else stopped_result(check, ctx, stop)
            )  # fmt: skip
            told_stop = True
            continue
        results[index] = kind.evaluate(check, ctx)
        told_stop = told_stop or (not results[index].ok and node.exited() is not None)
    if name_needed:
        session.stop(node)
    return results


def _runtime_results(
    ws: Path,
    checks: list[tuple[int, Check]],
    checker: Checker,
    finish: Callable[[dict[int, CheckResult]], list[CheckResult]],
) -> list[CheckResult]:
    """`finish(results)` of the runtime checks, called before the processes
    are stopped (stopping them takes a second the learner need not wait)."""
    results, kept = _evaluate_runs(ws, checks, checker)
    if kept and not all(result.ok for result in results.values()):
        # Not passed with runs kept from an earlier step: the step's own
        # runs say what this step's check alone would say.
        checker.step_done(False)
        results, _ = _evaluate_runs(ws, checks, checker)
    return finish(results)


def _evaluate_runs(
    ws: Path, checks: list[tuple[int, Check]], checker: Checker
) -> tuple[dict[int, CheckResult], bool]:
    """The results of the runtime checks, and whether a run kept from an
    earlier step served them."""
    results: dict[int, CheckResult] = {}
    node_name = next(
        (c.args["name"] for _, c in checks if _runtime_kind(c).names_the_node), DEFAULT_NODE
    )
    ordered = run_groups(checks)
    early_keys = early_runs(checks)
    session = checker.session(
        robot=any(_runtime_kind(c).needs_robot for _, c in checks),
        image_saver=any(_runtime_kind(c).needs_image_saver for _, c in checks),
        runs=set(early_keys.values()),
    )
    early = {position: checker.node_run(session, key) for position, key in early_keys.items()}
    camera = session.ask(
        "topic", name=CAMERA_TOPIC, type="sensor_msgs/msg/Image", timeout=CAMERA_TIMEOUT,
        count_frames=True,
    )  # fmt: skip
    for position, ((run, args), group) in enumerate(ordered):
        if not camera.get("ok"):
            why = "the simulated camera did not start"
            results.update({i: not_checked(c, node_name, why) for i, c in group})
            continue
        node = early.get(position) or NodeRun(
            session.start_node(run[0], run[1], args), with_image_saver=False, saves_from=0
        )
        source = node_source(ws, run[0], run[1])
        # A stop takes a node a few tenths of a second: only when a run after it needs the name.
        name_needed = not output_only(group) and any(
            later not in early for later in range(position + 1, len(ordered))
        )
        if name_needed:
            checker.forget(node)
        results.update(_run_group(session, node, node_name, source, group, name_needed))
    return results, any(run.kept for run in early.values())


def run_checks(
    step: Step,
    workspace: Path,
    env: Mapping[str, str] | None = None,
    brightness: int | None = None,
    on_results: Callable[[list[CheckResult]], None] | None = None,
    checker: Checker | None = None,
) -> list[CheckResult]:
    """The results of `step`'s checks on `workspace`, in the order of
    step.yaml. `brightness`: the camera's (default: random for each check).
    `on_results(results)` is called as soon as they are known, before the
    check's processes are stopped. With `checker` (several steps in a row)
    its processes are shared, and `env` and `brightness` are its own."""
    if checker is None:
        with Checker(workspace, env, brightness) as own:
            return run_checks(step, workspace, on_results=on_results, checker=own)
    results: dict[int, CheckResult] = {}
    runtime: list[tuple[int, Check]] = []
    later: list[tuple[int, Check]] = []
    blocked: str | None = None  # why runtime checks cannot run
    context = StaticContext(workspace, step)
    for index, check in enumerate(step.spec.checks):
        if check.runtime:
            runtime.append((index, check))
            continue
        kind = _static_kind(check)
        if kind.after_node_run:
            later.append((index, check))
            continue
        result = kind.evaluate(check, context)
        results[index] = result
        if not result.ok and kind.blocks_runtime:
            blocked = blocked or "fix the check above first"

    def finish(runtime_results: dict[int, CheckResult]) -> list[CheckResult]:
        results.update(runtime_results)
        named = [i for i, c in runtime if _runtime_kind(c).names_the_node]
        node_ran = all(results[i].ok for i in named) if named else None
        context = StaticContext(workspace, step, node_ran, node_blocked=bool(runtime and blocked))
        for index, check in later:
            results[index] = _static_kind(check).evaluate(check, context)
        ordered = [results[index] for index in range(len(step.spec.checks))]
        if on_results is not None:
            on_results(ordered)
        return ordered

    if runtime and not blocked:
        ordered = _runtime_results(workspace, runtime, checker, finish)
        checker.step_done(all(result.ok for result in ordered))
        return ordered
    node = next(
        (c.args["name"] for _, c in runtime if _runtime_kind(c).names_the_node), DEFAULT_NODE
    )
    why = "the node cannot run yet"
    return finish({i: not_checked(c, node, why, blocked) for i, c in runtime})
