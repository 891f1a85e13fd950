"""What a tutorial check kind is: the unit `tutorial_steps/*/step.yaml` names
under `checks:`, one module each in catkinpy/tutorial/kinds/ (the registry
there finds them).

A kind holds everything about itself: the arguments it takes, the line that
documents it (tutorial_steps/README.md is generated from these), what it
expects as a sentence (the line shown when it could not run), the files it
judges (the progress fingerprint), and its evaluation, either in this
process (StaticKind) or with the learner's node running against the
simulated camera on a private ROS domain (RuntimeKind, which also says
whether it needs image_saver or the simulated ROSbot, and which probe
requests it makes).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from catkinpy.tutorial.result import CheckResult

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check
    from catkinpy.tutorial.session import Session, Started
    from catkinpy.tutorial.steps import Step

# Keys every kind that runs the learner's node takes (schema.py).
RUNTIME_KEYS = ("run", "args")
DEFAULT_RUN = ("tutorial_pkg", "tutorial_pkg_node")


def no_extra_validation(args: Mapping[str, Any], where: str) -> None:
    """The default of CheckKind.validate: the generic checks suffice."""


def package_files(package: str) -> tuple[str, ...]:
    """The globs (under src/) of what makes a package: its manifest, its
    CMakeLists.txt, its node sources and its launch files."""
    return (f"{package}/package.xml", f"{package}/CMakeLists.txt", f"{package}/src/**",
            f"{package}/scripts/**")  # fmt: skip


@dataclass(frozen=True, kw_only=True)
class CheckKind:
    name: str
    doc: str  # its entry in tutorial_steps/README.md: arguments, then what it checks
    # What it expects as a sentence, given the node the step looks at:
    # "/example_node should subscribe to ..." (the line when it could not run).
    expects: Callable[[Check, str], str]
    reads: Callable[[Check], tuple[str, ...]]  # globs under src/ of the files it judges
    required: tuple[str, ...] = ()
    optional: tuple[str, ...] = ()
    shorthand: str | None = None  # the key a scalar value stands for
    validate: Callable[[Mapping[str, Any], str], None] = no_extra_validation  # ValueError

    @property
    def runtime(self) -> bool:
        return False

    @property
    def allowed(self) -> frozenset[str]:
        extra = RUNTIME_KEYS if self.runtime else ()
        return frozenset((*self.required, *self.optional, *extra, "hint"))


@dataclass(frozen=True)
class StaticContext:
    """What a check that runs in this process looks at."""

    workspace: Path
    step: Step
    # Whether the learner's node ran in this check (a node_in_graph check
    # passed); None when the step runs no node. Kinds with after_node_run see it.
    node_ran: bool | None = None
    node_blocked: bool = False  # it could not be run: a check it needs failed


@dataclass(frozen=True, kw_only=True)
class StaticKind(CheckKind):
    evaluate: Callable[[Check, StaticContext], CheckResult]
    blocks_runtime: bool = False  # when it fails, the learner's node cannot be run
    after_node_run: bool = False  # evaluated once the runtime checks ran (StaticContext.node_ran)


@dataclass
class RunContext:
    """One run of the learner's node, shared by the checks of that run (in
    the order of step.yaml)."""

    session: Session
    node: Started
    node_name: str  # the graph name, e.g. /example_node
    in_graph: bool
    nodes_seen: list[str]
    source: Path | None = None  # the learner's node file, when it is known
    appeared: float = 0.0  # time.monotonic() when the node was seen in the graph
    # What an earlier check found out, for the later ones (of this run and
    # the next, Session.findings): e.g. "stuck" (the node stopped answering),
    # so that they need not wait to find it again.
    findings: dict[str, str] = field(default_factory=dict)
    # A run kept from an earlier step's check that passed (checker.py): it
    # appeared then, and its saves are the lines of image_saver's saves log
    # from this one on. None: a run of this step.
    saves_logged_from: int | None = None
    # The run's own name in the graph when it is not node_name (a hidden run,
    # checker.py, whose output is what counts): where a ping reaches it.
    graph_name: str | None = None

    def ask(self, op: str, **request: Any) -> dict[str, Any]:
        """A probe request about this run: its waiting ends with the node's process."""
        return self.session.ask(op, pid=self.node.popen.pid, **request)


@dataclass(frozen=True, kw_only=True)
class RuntimeKind(CheckKind):
    evaluate: Callable[[Check, RunContext], CheckResult]
    probe_ops: tuple[str, ...]  # the requests it sends the probe (catkinpy/ros/tutorial_probe.py)
    needs_image_saver: bool = False
    # The simulated ROSbot (its camera on the same topic) runs instead of the camera.
    needs_robot: bool = False
    # Its `name` is the node the other checks of the run look at, and it is
    # judged even when that node did not appear (the others are not run then).
    names_the_node: bool = False
    # It judges only what the node prints: a run of such checks alone starts
    # at once, beside the others, under a hidden node name.
    output_only: bool = False

    @property
    def runtime(self) -> bool:
        return True
