"""`tutorial check STEP`: run a step's checks (step.yaml) on the learner's
workspace and say, point by point, what works and what does not yet.

Static checks (workspace, package, CMakeLists.txt, make, launch files) run
in this process. Runtime checks share one Session (session.py): the camera
(and image saver when needed) start once, the learner's node once per
distinct argument list, and the checks of that run are evaluated in the
order of step.yaml. A failed check is a result, not an exception: only a
step that cannot be checked at all raises.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from pathlib import Path

from catkinpy.errors import CatkinpyError
from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.runtime_checks import NODE_TIMEOUT, RUNTIME_CHECKS, RunContext
from catkinpy.tutorial.schema import Check
from catkinpy.tutorial.session import Session
from catkinpy.tutorial.steps import PACKAGE, Step

DEFAULT_NODE = "/example_node"


def _error_text(error: CatkinpyError) -> str:
    parts = [error.message, *error.details]
    if error.hint:
        parts.append(error.hint)
    return "; ".join(parts)


def check_workspace(check: Check, ws: Path, step: Step) -> CheckResult:
    ok = (ws / "src" / "CMakeLists.txt").exists()
    src = ws / "src"
    hint = f"initialise it: cd {src} && catkinpy init_workspace"
    if not src.is_dir():
        hint = f"create it: mkdir -p {src} && cd {src} && catkinpy init_workspace"
    return CheckResult(ok, f"{ws} is an initialised workspace", None if ok else check.hint or hint)


def check_package(check: Check, ws: Path, step: Step) -> CheckResult:
    name = check.args["name"]
    ok = (ws / "src" / name / "package.xml").is_file()
    hint = f"create it: cd {ws / 'src'} && catkinpy create_pkg {name} roscpp"
    return CheckResult(ok, f"package {name} exists in {ws / 'src'}", None if ok else hint)


def check_make(check: Check, ws: Path, step: Step) -> CheckResult:
    from catkinpy.workspace.build import make_workspace

    label = "catkinpy make passes"
    try:
        make_workspace(ws)
    except CatkinpyError as error:
        return CheckResult(False, label, check.hint or _error_text(error))
    return CheckResult(True, label)


def check_executable(check: Check, ws: Path, step: Step) -> CheckResult:
    from catkinpy.workspace.cmake_lists import read_cmake_lists

    package, name = check.args["package"], check.args["name"]
    label = f"CMakeLists.txt of {package} declares the executable {name}"
    cmake = ws / "src" / package / "CMakeLists.txt"
    if not cmake.is_file():
        hint = f"there is no {cmake}: create the package first (catkinpy tutorial show 2)"
        return CheckResult(False, label, hint)
    try:
        info = read_cmake_lists(cmake)
    except CatkinpyError as error:
        return CheckResult(False, label, _error_text(error))
    except OSError as error:
        return CheckResult(False, label, f"cannot read {cmake}: {error.strerror or error}")
    for exe in info.executables:
        if exe.name == name:
            if not exe.source.is_file():
                hint = f"{exe.source} does not exist: create your node's file there"
                return CheckResult(False, label, check.hint or hint)
            return CheckResult(True, label)
    for commented in info.commented_executables:
        if commented.name == name:
            hint = (
                f"the add_executable line at {cmake}:{commented.line} is still commented: "
                "remove the # in front of it"
            )
            return CheckResult(False, label, check.hint or hint)
    hint = f"add the line add_executable(${{PROJECT_NAME}}_node src/{name}.py) to {cmake}"
    return CheckResult(False, label, check.hint or hint)


def check_launch_file(check: Check, ws: Path, step: Step) -> CheckResult:
    from catkinpy.launch.loader import load_launch
    from catkinpy.workspace.index import find_package

    package = check.args.get("package", PACKAGE)
    name = check.args["name"]
    path = ws / "src" / package / "launch" / name
    label = f"{package}/launch/{name} loads"
    expected = list(check.args.get("nodes", []))
    if expected:
        label += f" and starts {', '.join(expected)}"
    if not path.is_file():
        hint = (
            f"save it as {path} (`catkinpy tutorial show {step.number}` has its text, "
            f"`catkinpy tutorial apply {step.number}` writes it)"
        )
        return CheckResult(False, label, check.hint or hint)
    env = dict(os.environ)
    env["ROS_PACKAGE_PATH"] = str(ws / "src")
    try:
        plan = load_launch(path, {}, lambda pkg: find_package(pkg, cwd=ws, env=env).path)
    except CatkinpyError as error:
        return CheckResult(False, label, _error_text(error))
    names = {node.namespace.rstrip("/") + "/" + node.name for node in plan.nodes}
    missing = [node for node in expected if node not in names]
    if missing:
        hint = f"it starts {', '.join(sorted(names)) or 'no node'}; add {', '.join(missing)}"
        return CheckResult(False, label, check.hint or hint)
    for param, value in dict(check.args.get("params", {})).items():
        found = plan.params.get(param)
        if found is None or found.value != value:
            got = "not set" if found is None else f"{found.value!r}"
            hint = f"the parameter {param} is {got}: set it to {value!r} with a <param> tag"
            return CheckResult(False, label, check.hint or hint)
    return CheckResult(True, label)


STATIC_CHECKS: dict[str, Callable[[Check, Path, Step], CheckResult]] = {
    "workspace_initialised": check_workspace,
    "package_exists": check_package,
    "make_passes": check_make,
    "executable": check_executable,
    "launch_file": check_launch_file,
}


def _not_run(check: Check, reason: str) -> CheckResult:
    from catkinpy.tutorial.runtime_checks import readable

    subject = check.args.get("name") or readable(check.args.get("pattern", ""))
    what = f"{check.kind.replace('_', ' ')} {subject}".strip()
    return CheckResult(False, f"{what} (not checked)", reason)


def _runtime_results(
    step: Step, ws: Path, checks: list[tuple[int, Check]], env: Mapping[str, str]
) -> dict[int, CheckResult]:
    results: dict[int, CheckResult] = {}
    node_name = next(
        (c.args["name"] for _, c in checks if c.kind == "node_in_graph"), DEFAULT_NODE
    )
    runs: dict[tuple[tuple[str, ...], tuple[str, ...]], list[tuple[int, Check]]] = {}
    for index, check in checks:
        runs.setdefault((check.run, check.node_args), []).append((index, check))
    with Session(ws, env) as session:
        session.start_camera()
        if any(c.kind in ("images_saved", "service") for _, c in checks):
            session.start_image_saver()
        camera = session.ask(
            "topic", name="/camera/rgb/image_raw", type="sensor_msgs/msg/Image", timeout=15.0
        )
        for (run, args), group in runs.items():
            if not camera.get("ok"):
                for index, check in group:
                    results[index] = _not_run(check, "the simulated camera did not start")
                continue
            node = session.start_node(run[0], run[1], args)
            found = session.ask("wait_node", name=node_name, timeout=NODE_TIMEOUT)
            seen = found.get("nodes", [])
            ctx = RunContext(session, node, node_name, bool(found.get("ok")), seen)
            for index, check in group:
                if check.kind != "node_in_graph" and not ctx.in_graph:
                    results[index] = _not_run(
                        check, f"{node_name} is not running (see the check that starts it)"
                    )
                    continue
                results[index] = RUNTIME_CHECKS[check.kind](check, ctx)
            session.stop(node)
    return results


def run_checks(
    step: Step, workspace: Path, env: Mapping[str, str] | None = None
) -> list[CheckResult]:
    """The results of `step`'s checks on `workspace`, in the order of step.yaml."""
    env = dict(os.environ if env is None else env)
    results: dict[int, CheckResult] = {}
    runtime: list[tuple[int, Check]] = []
    blocked: str | None = None  # why runtime checks cannot run
    for index, check in enumerate(step.spec.checks):
        if check.runtime:
            runtime.append((index, check))
            continue
        result = STATIC_CHECKS[check.kind](check, workspace, step)
        results[index] = result
        if not result.ok and check.kind in ("make_passes", "executable", "package_exists"):
            blocked = blocked or f"fix the failing check '{result.label}' first"
    if runtime:
        if blocked:
            results.update({index: _not_run(check, blocked) for index, check in runtime})
        else:
            results.update(_runtime_results(step, workspace, runtime, env))
    return [results[index] for index in range(len(step.spec.checks))]
