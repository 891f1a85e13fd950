"""The processes of tutorial checks kept from one step's check to the
next: `tutorial next` and `tutorial list --check` check several steps in a
row, and each step's session (session.py) started the graph probe, the
simulated camera and image_saver again, a second or more each on a busy
machine. A Checker keeps one session open for the steps that run the same
simulation (the camera, or the ROSbot for the driving step).

After a step that passed, the next step's checks take the learner's node
runs it left running with the same arguments (the node is the same file, and
it has passed every check so far), with the time it appeared: step 5's 200
frames of silence or step 7's two saves have mostly gone by when their turn
comes. After a step that did not pass the runs are stopped, their findings
forgotten and the saved images removed, so that each step's checks see what
they would see in a session of their own; and a step that fails with kept
runs is checked again with new ones (checks.py), so that what it says is
what `tutorial check` of that step alone says. image_saver starts with the
session when a planned step needs it, so that the kept runs have had it from
their start, as a step's own runs do.
"""

from __future__ import annotations

import os
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # loaded with the first session: `tutorial next` with nothing to check needs none
    from catkinpy.tutorial.schema import Check
    from catkinpy.tutorial.session import Session, Started
    from catkinpy.tutorial.steps import Step

Run = tuple[tuple[str, ...], tuple[str, ...]]  # (package, executable), ROS 1 arguments
# A run of the learner's node: (package, executable), its ROS 1 arguments, and
# whether it is hidden (a run whose output is what counts, under a name of its own).
RunKey = tuple[tuple[str, ...], tuple[str, ...], bool]
HIDDEN_RUN = "_catkinpy_check_run_"  # a leading _ keeps a node out of the probe's listings


@dataclass
class NodeRun:
    """A run of the learner's node in a Checker's session: once it was seen,
    the probe's answer (`found`) and when (`appeared`, time.monotonic())."""

    started: Started
    with_image_saver: bool  # image_saver was running before it started
    saves_from: int  # lines in image_saver's saves log before it started
    found: dict[str, Any] | None = None
    appeared: float = 0.0
    kept: bool = False  # it ran for an earlier step's checks
    graph_name: str | None = None  # a hidden run's own name (a ping reaches it there)


def run_groups(checks: Sequence[tuple[int, Check]]) -> list[tuple[Run, list[tuple[int, Check]]]]:
    """A step's runtime checks (with their places in step.yaml) by the run
    they look at, in the order the runs first appear: the node runs once per
    distinct argument list."""
    runs: dict[Run, list[tuple[int, Check]]] = {}
    for index, check in checks:
        runs.setdefault((check.run, check.node_args), []).append((index, check))
    return list(runs.items())


def output_only(group: Sequence[tuple[int, Check]]) -> bool:
    """Whether only the run's output counts (it runs under a name of its own)."""
    return all(getattr(check.spec, "output_only", False) for _, check in group)


def early_runs(checks: Sequence[tuple[int, Check]]) -> dict[int, RunKey]:
    """The runs of a step's runtime checks that start with its session, by
    their place among its runs (the first, and every run that only prints;
    the others start one after the other: they share the node's graph name)."""
    return {
        position: (run, args, position != 0)
        for position, ((run, args), group) in enumerate(run_groups(checks))
        if position == 0 or output_only(group)
    }


def _needs(step: Step, what: str) -> bool:
    return any(getattr(check.spec, what, False) for check in step.spec.checks if check.runtime)


class Checker:
    def __init__(
        self,
        workspace: Path,
        env: Mapping[str, str] | None = None,
        brightness: int | None = None,
        steps: Sequence[Step] = (),
    ) -> None:
        """`steps`: those it is going to check (image_saver starts with the
        first camera session when one of them needs it)."""
        self.workspace = workspace
        self.env = dict(os.environ if env is None else env)
        self.brightness = brightness  # None: a random one for each session
        self._session: Session | None = None
        self._robot = False
        self._image_saver = any(
            _needs(step, "needs_image_saver") and not _needs(step, "needs_robot") for step in steps
        )
        self._runs: dict[RunKey, NodeRun] = {}
        self._passed = False  # the last step's checks all passed: its runs may serve the next
        # The hidden runs of the steps planned start with the first session:
        # the node's start is then over when their step comes.
        self._planned = [
            key for step in steps if not _needs(step, "needs_robot")
            for key in early_runs(
                [(index, check) for index, check in enumerate(step.spec.checks) if check.runtime]
            ).values()
            if key[2]
        ]  # fmt: skip
        self._hidden = 0  # hidden runs started: each has a name of its own

    def session(self, robot: bool, image_saver: bool, runs: Collection[RunKey] = ()) -> Session:
        """The session for a step's runtime checks, ready for a new step,
        with what they share started (`robot`: the simulated ROSbot instead
        of the camera; `image_saver`). Of the node runs the step before left,
        those among `runs` are kept when that step passed (see node_run)."""
        from catkinpy.tutorial.session import Session, random_brightness

        if self._session is not None and self._robot != robot:
            self.close()
        new = self._session is None
        if self._session is None:
            chosen = random_brightness() if self.brightness is None else self.brightness
            self._session = Session(self.workspace, self.env, chosen)
            self._session.__enter__()
            self._robot = robot
        else:
            self._runs = {
                key: run for key, run in self._runs.items()
                if self._passed and key in runs and run.started.exited() is None
                and (run.with_image_saver or not image_saver)
            }  # fmt: skip
            _next_step(
                self._session,
                kept=[run.started for run in self._runs.values()],
                keep_saves=any(not key[2] for key in self._runs),
            )
        _start_shared(self._session, robot, image_saver or (self._image_saver and not robot))
        if new and not robot:
            for planned in dict.fromkeys(self._planned):
                self._start_run(self._session, planned)
        self._passed = False
        return self._session

    def node_run(self, session: Session, key: RunKey) -> NodeRun:
        """The run `key` for the step's checks: the one kept from the step
        before (or started for it with the session), else a new one."""
        run = self._runs.get(key)
        if run is not None:
            run.kept = run.found is not None  # seen by an earlier step's checks
            return run
        return self._start_run(session, key)

    def _start_run(self, session: Session, key: RunKey) -> NodeRun:
        from catkinpy.tutorial.session import SAVE_SERVICE

        (package, executable), args, hidden = key
        # A hidden run saves nowhere: in a step's own session no image_saver
        # runs for it, and the saves counted are the default run's.
        self._hidden += hidden
        name = f"{HIDDEN_RUN}{self._hidden}" if hidden else None
        extra = (f"__name:={name}", f"{SAVE_SERVICE}:=/{HIDDEN_RUN}/save") if name else ()
        running = {started.label for started in session.started if started.exited() is None}
        saves_from = session.saves_logged()
        started = session.start_node(package, executable, (*args, *extra))
        run = NodeRun(
            started, "image_saver" in running, saves_from, graph_name=f"/{name}" if name else None
        )
        self._runs[key] = run
        return run

    def forget(self, run: NodeRun) -> None:
        """The run stops with its step's checks: no later step takes it."""
        self._runs = {key: kept for key, kept in self._runs.items() if kept is not run}

    def step_done(self, passed: bool) -> None:
        """The step's checks are over: `passed`, its runs may serve the next step."""
        self._passed = passed

    @property
    def open_session(self) -> Session | None:
        """The session kept for the next step, if one is open."""
        return self._session

    def close(self) -> None:
        session, self._session = self._session, None
        if session is not None:
            session.__exit__(None, None, None)

    def __enter__(self) -> Checker:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()


def _start_shared(session: Session, robot: bool, image_saver: bool) -> None:
    """Start what every run of a step's checks shares and is not running
    yet: the probe, the camera (or with `robot` the simulated ROSbot),
    image_saver when wanted. All at once: loading rclpy takes each a while."""
    from catkinpy.process_groups import poll_group

    if session.probe is not None and poll_group(session.probe) is not None:
        session.ended_probes.append(session.probe)  # its pipes are closed with the session
        session.probe = None  # it ended in an earlier step: a new one
    session.start_probe()
    running = {started.label for started in session.started if started.exited() is None}
    if robot and "rosbot_sim" not in running:
        session.start_robot()
    if not robot and "camera" not in running:
        session.start_camera()
    if image_saver and "image_saver" not in running:
        session.start_image_saver()


def _next_step(session: Session, kept: list[Started], keep_saves: bool) -> None:
    """Make the session fit for another step's checks: the learner's node
    runs but those `kept` stopped, all at once (a run of the next step takes
    the node's name), nothing found remembered, and unless `keep_saves` (the
    default run is kept: its count of saves is image_saver's) nothing saved.
    A stop is SIGINT, not SIGKILL: a participant killed in the graph held up
    the camera's frames to an image_saver started after it for 1-2 s (its
    first two save requests then made one file)."""
    import signal

    from catkinpy.process_groups import signal_group, wait_group
    from catkinpy.tutorial.session import NODE_LABEL, STOP_TIMEOUT

    nodes = [
        s for s in session.started
        if s.label.startswith(NODE_LABEL) and s.exited() is None and s not in kept
    ]  # fmt: skip
    for started in nodes:
        signal_group(started.popen, signal.SIGINT)
    for started in nodes:
        if wait_group(started.popen, STOP_TIMEOUT) is None:
            session.stop(started)
    session.findings.clear()
    if not keep_saves:
        for image in session.image_files():
            image.unlink(missing_ok=True)
