"""Issue 13's tutorial row: `catkinpy tutorial check N` passing (< 3 s),
failing (< 6 s) and `catkinpy tutorial next` (< 3 s), each a fresh
`catkinpy` process as the learner runs it, BENCH_REPEAT times (default 5):
median and max, next to the target.

The workspace is the tutorial's own (`tutorial apply` of steps 1-8 in a
temporary HOME, built once). Passing: the reference node of each step
checked against that step. Failing: learner mistakes of the corpus
(tests/tutorial_corpus/wrong/), each in the step that catches it. `next`,
as a learner meets it: nothing changed (the results are remembered), and
after the node file changed (every step from 3 on is stale: step 7's
results with step 8's node, so `next` checks 3 to 8 and stops at 9).

`phases(STEP)` prints where one check's time goes (the in-process timeline
of its session: processes started, probe requests, each check kind's
evaluation, results, stop): `python -m benchmarks.bench_tutorial --phases 7`.

Run: `.venv/bin/python -m benchmarks tutorial`.
"""

from __future__ import annotations

import functools
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.results import Result, catkinpy_argv, repeat_count, user_environment  # noqa: E402

NODE = Path("src/tutorial_pkg/src/tutorial_pkg_node.py")
PROGRESS = Path("build/.catkinpy_tutorial.json")
CORPUS = REPO / "tests" / "tutorial_corpus" / "wrong"
PASSING = (3, 4, 5, 6, 7, 8)
# (step, corpus file): fails on the node's endpoints (4, 6), on its output
# (4), on a deadlock found by a ping after the first save (7).
FAILING = ((4, "subscriber_wrong_topic"), (4, "constant_brightness"),
           (6, "topic_not_private"), (7, "blocking_call_in_callback"))  # fmt: skip
PASSING_LIMIT, FAILING_LIMIT, NEXT_LIMIT = 3.0, 6.0, 3.0


def catkinpy(cwd: Path, env: dict[str, str], *args: str, ok: int | None = 0) -> float:
    """Seconds `catkinpy ARGS` took; its exit status must be `ok` (None: any)."""
    started = time.perf_counter()
    done = subprocess.run([*catkinpy_argv(), *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=120)  # fmt: skip
    took = time.perf_counter() - started
    if ok is not None and done.returncode != ok:
        raise RuntimeError(f"catkinpy {' '.join(args)}: exit {done.returncode}\n{done.stdout}")
    return took


def tutorial_env(home: Path, base: dict[str, str] | None = None) -> dict[str, str]:
    env = dict(user_environment() if base is None else base)
    env.update({"HOME": str(home), "ROS_HOME": str(home / ".ros")})
    for key in ("ROS_PACKAGE_PATH", "CATKINPY_WORKSPACES", "CATKINPY_TUTORIAL_DOMAIN_ID"):
        env.pop(key, None)
    return env


def workspace(home: Path, env: dict[str, str], last_step: int = 8) -> Path:
    """The tutorial's workspace in `home` with the files of steps 1..last_step."""
    home.mkdir(parents=True, exist_ok=True)
    for step in range(1, last_step + 1):
        catkinpy(home, env, "tutorial", "apply", str(step), "--yes")
    ws = home / "ros_workspace"
    catkinpy(ws, env, "make")
    return ws


class Scenes:
    """The workspaces of every scenario, made once; each timing a fresh CLI."""

    def __init__(self, root: Path, env: dict[str, str]) -> None:
        self.env = env
        self.right = workspace(root / "right", tutorial_env(root / "right", env))
        self.wrong = workspace(root / "wrong", tutorial_env(root / "wrong", env))
        self.stale = workspace(root / "stale", tutorial_env(root / "stale", env), 7)
        stale_env = self.env_of(self.stale)
        for step in range(1, 8):  # step 7's node passes steps 1-7; step 8's is then applied
            catkinpy(self.stale, stale_env, "tutorial", "check", str(step))
        self.stale_progress = (self.stale / PROGRESS).read_bytes()
        catkinpy(self.stale.parent, stale_env, "tutorial", "apply", "8", "--yes")
        self.fresh_progress: bytes | None = None

    def env_of(self, ws: Path) -> dict[str, str]:
        return tutorial_env(ws.parent, self.env)

    def passing(self, step: int) -> float:
        return catkinpy(self.right, self.env_of(self.right), "tutorial", "check", str(step))

    def failing(self, step: int, mistake: str) -> float:
        shutil.copyfile(CORPUS / f"{mistake}.py", self.wrong / NODE)
        return catkinpy(self.wrong, self.env_of(self.wrong), "tutorial", "check", str(step), ok=1)

    def next_after_a_change(self) -> float:
        (self.stale / PROGRESS).write_bytes(self.stale_progress)
        took = catkinpy(self.stale, self.env_of(self.stale), "tutorial", "next")
        self.fresh_progress = (self.stale / PROGRESS).read_bytes()
        return took

    def next_unchanged(self) -> float:
        if self.fresh_progress is None:
            self.next_after_a_change()
        assert self.fresh_progress is not None
        (self.stale / PROGRESS).write_bytes(self.fresh_progress)
        return catkinpy(self.stale, self.env_of(self.stale), "tutorial", "next")


def scenarios(scenes: Scenes) -> list[tuple[str, Callable[[], float], float]]:
    """(row name, one timed try, target in seconds) for every row."""
    rows: list[tuple[str, Callable[[], float], float]] = [
        (f"check {step} passing", functools.partial(scenes.passing, step), PASSING_LIMIT)
        for step in PASSING
    ]
    rows += [(f"check {step} failing: {mistake}",
              functools.partial(scenes.failing, step, mistake), FAILING_LIMIT)
             for step, mistake in FAILING]  # fmt: skip
    rows.append(("next, nothing changed", scenes.next_unchanged, NEXT_LIMIT))
    rows.append(("next after a node change (3-8 again)", scenes.next_after_a_change, NEXT_LIMIT))
    return rows


def row(name: str, times: Sequence[float], limit: float) -> Result:
    median, worst = statistics.median(times), max(times)
    return Result(f"{name} (median)", median, limit=limit,
                  note=f"max {worst:.2f} s over {len(times)}; target {limit:g} s")  # fmt: skip


def run() -> list[Result]:
    # 20 tries a row, as issue 13 asks of every wait (about 8 minutes in all).
    repeat = repeat_count(20)
    with tempfile.TemporaryDirectory(prefix="bench_tutorial_") as tmp:
        scenes = Scenes(Path(tmp), user_environment())
        rows = scenarios(scenes)
        times: dict[str, list[float]] = {name: [] for name, _, _ in rows}
        for _ in range(repeat):  # round-robin: a busy spell spreads over every row
            for name, action, _ in rows:
                times[name].append(action())
        return [row(name, times[name], limit) for name, _, limit in rows]


def phases(step: str, ws: Path) -> list[tuple[float, str]]:
    """The timeline of one check of `step` on `ws`, in this process: seconds
    since the check began, and what began (>) or ended (<)."""
    from catkinpy.tutorial import checks, session
    from catkinpy.tutorial.kinds import all_kinds
    from catkinpy.tutorial.steps import find_step, load_steps

    began = time.monotonic()
    events: list[tuple[float, str]] = []

    def timed(label: Callable[..., str | None], call: Callable[..., Any]) -> Callable[..., Any]:
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            what = label(*args, **kwargs)  # None: not worth a line
            if what is None:
                return call(*args, **kwargs)
            events.append((time.monotonic() - began, f"> {what}"))
            try:
                return call(*args, **kwargs)
            finally:
                events.append((time.monotonic() - began, f"< {what}"))

        return wrapper

    labels: dict[str, Callable[..., str | None]] = {
        "ask": lambda self, op, **_: f"probe {op}",
        # the wait for the probe's first answer: its import of rclpy, its participant
        "_probe": lambda self: None if self._probe_ready else "probe ready",
        "start_probe": lambda self: None if self.probe is not None else "start_probe",
    }
    methods = ("__post_init__", "start_probe", "_probe", "start_camera", "start_robot",
               "start_image_saver", "start_node", "ask", "stop", "close")
    saved = {method: getattr(session.Session, method) for method in methods}
    for method, original in saved.items():
        label = labels.get(method, lambda *_, _m=method, **__: _m)
        setattr(session.Session, method, timed(label, original))
    kinds: list[Any] = list(all_kinds().values())  # each a StaticKind or a RuntimeKind
    evaluations = [kind.evaluate for kind in kinds]
    for kind in kinds:  # frozen dataclasses: set around their __setattr__
        object.__setattr__(kind, "evaluate", timed(lambda *_, _n=kind.name: _n, kind.evaluate))
    try:
        chosen = find_step(step, load_steps())
        checks.run_checks(chosen, ws, on_results=lambda _: events.append(
            (time.monotonic() - began, "results known")))  # fmt: skip
    finally:
        for method, original in saved.items():
            setattr(session.Session, method, original)
        for kind, evaluation in zip(kinds, evaluations, strict=True):
            object.__setattr__(kind, "evaluate", evaluation)
    events.append((time.monotonic() - began, "end"))
    return events


def main(argv: Sequence[str]) -> int:
    if len(argv) >= 2 and argv[0] == "--phases":
        with tempfile.TemporaryDirectory(prefix="bench_tutorial_") as tmp:
            home = Path(tmp)
            ws = workspace(home, tutorial_env(home))
            for seconds, what in phases(argv[1], ws):
                print(f"{seconds:7.3f} s  {what}")
        return 0
    from benchmarks.__main__ import main as bench_main

    return bench_main(["tutorial"])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
