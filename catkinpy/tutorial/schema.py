"""The schema of `tutorial_steps/NN_name/step.yaml`, checked when a step is
loaded so that a typo in a step's definition is reported with its place
(`step.yaml: checks[3] (prints): ...`) instead of surfacing as a wrong check.

    title: Publish to a topic          # required
    stage: publish                     # the node stage it installs (catkinpy.stages)
    files: [launch/tutorial_2.launch]  # from files/, relative to the package
    uncomment_executable: true         # add_executable must be active
    checks:                            # run in order by `tutorial check`
      - make_passes                    # a kind without arguments
      - package_exists: tutorial_pkg   # a kind with its main argument
      - topic: {name: /example_node/brightness, type: std_msgs/msg/UInt8,
                equals: camera_brightness, hint: "what to change"}

Every check takes an optional `hint` replacing its default learner hint.
Checks that need running nodes take optional `run: [PKG, EXECUTABLE]`
(default: the tutorial's node) and `args: [ROS 1 args]`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from catkinpy.errors import TutorialError
from catkinpy.stages import STAGES

DEFAULT_RUN = ("tutorial_pkg", "tutorial_pkg_node")
RUNTIME_KEYS = frozenset({"run", "args"})


@dataclass(frozen=True)
class CheckKind:
    required: frozenset[str]
    optional: frozenset[str]
    shorthand: str | None = None  # the key a scalar value stands for
    runtime: bool = False  # needs nodes running on the private domain


def _kind(
    required: str = "", optional: str = "", shorthand: str | None = None, runtime: bool = False
) -> CheckKind:
    extra = RUNTIME_KEYS if runtime else frozenset()
    return CheckKind(
        frozenset(required.split()), frozenset(optional.split()) | extra | {"hint"},
        shorthand, runtime,
    )  # fmt: skip


KINDS: dict[str, CheckKind] = {
    "workspace_initialised": _kind(),
    "make_passes": _kind(),
    "package_exists": _kind("name", shorthand="name"),
    "executable": _kind("package name"),
    "launch_file": _kind("name", "package nodes params", shorthand="name"),
    "node_in_graph": _kind("name", runtime=True),
    "subscribes": _kind("name type", runtime=True),
    "prints": _kind("pattern", "equals", runtime=True),
    "silent_by_default": _kind("pattern", "seconds", shorthand="pattern", runtime=True),
    "parameter": _kind("name", "default", shorthand="name", runtime=True),
    "param_changes_output": _kind("name", "value pattern", shorthand="name", runtime=True),
    "topic": _kind("name type", "equals timeout", runtime=True),
    "images_saved": _kind("min", "timeout", runtime=True),
    "service": _kind("name type", "message success", runtime=True),
}
EQUALS_VALUES = ("camera_brightness",)


@dataclass(frozen=True)
class Check:
    kind: str
    args: Mapping[str, Any]
    hint: str | None = None

    @property
    def runtime(self) -> bool:
        return KINDS[self.kind].runtime

    @property
    def run(self) -> tuple[str, ...]:
        return tuple(self.args.get("run", DEFAULT_RUN))

    @property
    def node_args(self) -> tuple[str, ...]:
        return tuple(self.args.get("args", ()))


@dataclass(frozen=True)
class StepSpec:
    title: str
    stage: str | None = None
    files: tuple[str, ...] = ()
    uncomment_executable: bool = False
    checks: tuple[Check, ...] = field(default_factory=tuple)


TOP_KEYS = {"title", "stage", "files", "uncomment_executable", "checks"}


def _strings(value: object, where: str, length: int | None = None) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ValueError(f"{where}: expected a list of strings, got {value!r}")
    if length is not None and len(value) != length:
        raise ValueError(f"{where}: expected {length} strings, got {len(value)}")
    return list(value)


def _check_values(kind: str, args: dict[str, Any], where: str) -> None:
    if "run" in args:
        _strings(args["run"], f"{where}: run", 2)
    if "args" in args:
        _strings(args["args"], f"{where}: args")
    if "nodes" in args:
        _strings(args["nodes"], f"{where}: nodes")
    if "equals" in args and args["equals"] not in EQUALS_VALUES and not isinstance(
        args["equals"], int
    ):
        raise ValueError(f"{where}: equals must be an integer or one of {EQUALS_VALUES}")
    if "min" in args and not (isinstance(args["min"], int) and args["min"] >= 0):
        raise ValueError(f"{where}: min must be a whole number >= 0")
    for key in ("name", "type", "pattern", "package", "message", "hint"):
        if key in args and not isinstance(args[key], str):
            raise ValueError(f"{where}: {key} must be a string, got {args[key]!r}")
    for key in ("pattern", "message"):
        if key in args:
            import re

            try:
                re.compile(args[key])
            except re.error as error:
                raise ValueError(f"{where}: {key} is not a regular expression: {error}") from None


def parse_check(item: object, index: int) -> Check:
    where = f"checks[{index}]"
    if isinstance(item, str):
        kind, value = item, None
    elif isinstance(item, dict) and len(item) == 1:
        kind, value = next(iter(item.items()))
    else:
        raise ValueError(f"{where}: expected a check name or {{name: arguments}}, got {item!r}")
    if kind not in KINDS:
        import difflib

        close = difflib.get_close_matches(str(kind), KINDS, n=1)
        also = f" (did you mean {close[0]}?)" if close else ""
        raise ValueError(f"{where}: unknown check {kind!r}{also}")
    spec = KINDS[kind]
    where = f"{where} ({kind})"
    if value is None:
        args: dict[str, Any] = {}
    elif isinstance(value, dict):
        args = dict(value)
    elif spec.shorthand is not None and isinstance(value, str):
        args = {spec.shorthand: value}
    else:
        raise ValueError(f"{where}: expected a mapping of arguments, got {value!r}")
    unknown = sorted(set(args) - spec.required - spec.optional)
    if unknown:
        allowed = ", ".join(sorted(spec.required | spec.optional))
        raise ValueError(f"{where}: unknown key {', '.join(unknown)}; allowed: {allowed}")
    missing = sorted(spec.required - set(args))
    if missing:
        raise ValueError(f"{where}: missing {', '.join(missing)}")
    _check_values(kind, args, where)
    hint = args.pop("hint", None)
    return Check(kind, args, hint)


def parse_step(data: object, where: str) -> StepSpec:
    """The StepSpec of a step.yaml's content; TutorialError naming `where`
    and every problem found."""
    problems: list[str] = []
    if not isinstance(data, dict):
        raise TutorialError(f"{where}: expected a mapping with title and checks")
    for key in sorted(set(data) - TOP_KEYS):
        problems.append(f"unknown key {key!r}; allowed: {', '.join(sorted(TOP_KEYS))}")
    title = data.get("title")
    if not isinstance(title, str) or not title.strip():
        problems.append("title: required, a non-empty string")
    stage = data.get("stage")
    if stage is not None and stage not in STAGES:
        problems.append(f"stage: {stage!r} is not one of {', '.join(STAGES)}")
    files: list[str] = []
    try:
        files = _strings(data.get("files", []), "files")
    except ValueError as error:
        problems.append(str(error))
    uncomment = data.get("uncomment_executable", False)
    if not isinstance(uncomment, bool):
        problems.append("uncomment_executable: expected true or false")
    checks: list[Check] = []
    raw_checks = data.get("checks")
    if not isinstance(raw_checks, list) or not raw_checks:
        problems.append("checks: required, a non-empty list")
    else:
        for index, item in enumerate(raw_checks):
            try:
                checks.append(parse_check(item, index))
            except ValueError as error:
                problems.append(str(error))
    if problems:
        raise TutorialError(
            f"{where}: {len(problems)} problem(s) in the step definition",
            hint="fix the step definition (see catkinpy/tutorial/schema.py)",
            details=problems,
        )
    assert isinstance(title, str)
    return StepSpec(title.strip(), stage, tuple(files), bool(uncomment), tuple(checks))
