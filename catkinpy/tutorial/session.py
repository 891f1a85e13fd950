"""The processes one tutorial check runs: the simulated camera (pattern
noise: a known average brightness that no single byte has), the image saver
when a check needs it (saving only on request, into a temporary folder),
the learner's node through its devel relay, and the rclpy probe
(catkinpy/ros/tutorial_probe.py) that looks at the graph.

Everything runs on a private ROS_DOMAIN_ID with localhost discovery, each
process in its own session (started as the launch supervisor starts its
nodes: SIGKILLed by the kernel if catkinpy dies first), and is killed on
exit (SIGKILL to its whole process group, see Session.close), whatever
happened: SIGINT, SIGTERM and SIGHUP (the terminal closed) to catkinpy are a
KeyboardInterrupt while the session is open, so its exit still runs.
"""

from __future__ import annotations

import contextlib
import json
import math
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import IO, Any

from catkinpy.errors import TutorialError
from catkinpy.tutorial.check_support import CAMERA_RATE

DOMAIN_VAR = "CATKINPY_TUTORIAL_DOMAIN_ID"
CAMERA_SIZE = ("128", "96")  # small frames: the brightness is the same, the CPU cost is not
CAMERA_TOPIC = "/camera/rgb/image_raw"
SAVE_SERVICE = "/image_saver/save"  # image_saver's, as the tutorial's node calls it
SAVE_TYPE = "std_srvs/srv/Empty"
NODE_LABEL = "node_"  # the labels of the learner's node runs: node_3
STOP_TIMEOUT = 3.0  # seconds after SIGINT, then as long again after SIGTERM


def free_domain_id(env: Mapping[str, str]) -> int:
    """$CATKINPY_TUTORIAL_DOMAIN_ID, else a random id in 1..100 that no local
    participant uses (the learner's own nodes stay out of the check)."""
    if env.get(DOMAIN_VAR, "").strip().isdigit():
        return int(env[DOMAIN_VAR])
    from catkinpy.ros.dds.participants import local_participants

    candidates = list(range(1, 101))
    random.shuffle(candidates)
    for domain in candidates:
        if not local_participants(domain):
            return domain
    return candidates[0]


def random_brightness() -> int:
    return random.randint(40, 210)


def random_robot_yaw() -> float:
    """A start heading of the simulated ROSbot between south and east (rad):
    away from the default world's bright window (north), so that a node must
    turn, by an amount it cannot know in advance, to face it."""
    return round(random.uniform(-math.pi / 2, 0.0), 3)


@dataclass
class Started:
    label: str
    popen: subprocess.Popen[bytes]
    log: Path

    def output(self) -> str:
        try:
            return self.log.read_text(encoding="utf-8", errors="replace")
        except FileNotFoundError:
            return ""

    def exited(self) -> int | None:
        from catkinpy.process_groups import poll_group

        return poll_group(self.popen)

    def last_lines(self, count: int = 3) -> str:
        """What the process said last: for a Python traceback, the place in
        the learner's file and the error (`file.py:52: NameError: ...`)."""
        lines = [line for line in self.output().splitlines() if line.strip()]
        if not lines:
            return ""
        places = re.findall(r'^\s*File "([^"]+)", line (\d+)', self.output(), re.MULTILINE)
        learner = [(f, n) for f, n in places if "site-packages" not in f and "/catkinpy/" not in f]
        if "Traceback (most recent call last):" in self.output() and (learner or places):
            file, line = (learner or places)[-1]
            return f"{file}:{line}: {lines[-1].strip()}"
        return " | ".join(line.strip() for line in lines[-count:])


@dataclass
class Session:
    workspace: Path
    base_env: Mapping[str, str]
    # Random, so that a node printing a constant cannot pass; 40-210 keeps
    # the noise pattern's bytes 40+ away from the average.
    brightness: int = field(default_factory=lambda: random_brightness())
    robot_yaw: float = field(default_factory=lambda: random_robot_yaw())
    started: list[Started] = field(default_factory=list)
    probe: subprocess.Popen[bytes] | None = None
    # Probes that ended and were replaced (checker.py): their pipes close with the session.
    ended_probes: list[subprocess.Popen[bytes]] = field(default_factory=list)
    # What a check found out about the learner's node, for the checks after
    # it in any run (kind.RunContext.findings).
    findings: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        from catkinpy.ros.dds.shm import remove_ownerless
        from catkinpy.ros.nodes.environment import workspace_node_environment

        remove_ownerless()  # what an earlier check killed with -9 left in /dev/shm

        self._closing = False  # stop signals no longer interrupt
        self._starting = False  # a process is being started: a stop signal waits
        self._stop_pending = False
        self._probe_ready = False
        self._signals: AbstractContextManager[None] | None = None
        self._tmp = tempfile.TemporaryDirectory(prefix="catkinpy-tutorial-")
        self.folder = Path(self._tmp.name)
        self.images = self.folder / "images"
        self.images.mkdir()
        self.saves_log = self.folder / "saves.log"
        env = dict(self.base_env)
        env["ROS_DOMAIN_ID"] = str(free_domain_id(env))
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        env["ROS_HOME"] = str(self.folder / "ros_home")
        # With the messages the workspace built (tutorial_msgs), for the
        # learner's node that imports them and for the probe that reads them:
        # the check runs after make (make_passes), so devel/ holds them by now.
        self.env = workspace_node_environment(env, cwd=self.workspace)

    # -- processes -----------------------------------------------------------
    def _start(
        self, label: str, argv: Sequence[str], env: Mapping[str, str] | None = None
    ) -> Started:
        from catkinpy.process_groups import start_in_session

        log = self.folder / f"{label}.log"
        with self._recording(), log.open("wb") as handle:
            popen = start_in_session(argv, self.workspace, env or self.env, handle,
                                     subprocess.STDOUT)  # fmt: skip
            started = Started(label, popen, log)
            self.started.append(started)
        return started

    def _bundled(self, package: str, node: str, args: Sequence[str]) -> list[str]:
        from catkinpy.resources import bundled_dir
        from catkinpy.ros.nodes.environment import node_command

        return node_command(bundled_dir() / package / "nodes" / f"{node}.py", args)

    def start_camera(self) -> Started:
        width, height = CAMERA_SIZE
        args = [
            "_pattern:=noise", f"_brightness:={self.brightness}", f"_width:={width}",
            f"_height:={height}", f"_rate:={CAMERA_RATE}",
        ]  # fmt: skip
        return self._start("camera", self._bundled("astra_launch", "camera", args))

    def start_robot(self) -> Started:
        """The simulated ROSbot in its default world instead of the camera: its
        camera publishes on the same topic, rendered from the robot's pose."""
        width, height = CAMERA_SIZE
        args = [
            f"_yaw:={self.robot_yaw}", f"_camera_width:={width}", f"_camera_height:={height}",
            "_camera_rate:=30.0",
        ]  # fmt: skip
        return self._start("rosbot_sim", self._bundled("rosbot_description", "rosbot_sim", args))

    def start_image_saver(self) -> Started:
        args = [
            "_save_all_image:=false", f"_filename_format:={self.images}/image%04d.%s",
            "image:=/camera/rgb/image_raw",
        ]  # fmt: skip
        # Each save's frame stamp: the probe counts the frames between saves by
        # it; and ~save offered once frames come (see image_saver.py).
        env = {**self.env, "CATKINPY_SAVES_LOG": str(self.saves_log),
               "CATKINPY_SAVE_WITH_FRAMES": "1"}  # fmt: skip
        return self._start("image_saver", self._bundled("image_view", "image_saver", args), env)

    def start_node(self, package: str, executable: str, args: Sequence[str]) -> Started:
        relay = self.workspace / "devel" / "lib" / package / executable
        if not relay.is_file():
            raise TutorialError(f"{relay} does not exist", hint="run catkinpy make")
        return self._start(f"{NODE_LABEL}{len(self.started)}", [str(relay), *args])

    def stop(self, started: Started) -> None:
        """Stop the process and whatever it left in its group."""
        from catkinpy.process_groups import stop_group

        stop_group(started.popen, STOP_TIMEOUT, STOP_TIMEOUT)

    def wait_node(self, name: str, started: Started, timeout: float) -> dict[str, Any]:
        """The probe's answer to wait_node, which ends early when the node's
        process does."""
        return self.ask("wait_node", name=name, timeout=timeout, pid=started.popen.pid)

    # -- probe ---------------------------------------------------------------
    def start_probe(self) -> None:
        """Start the probe now (it answers once rclpy is loaded: started
        first, that happens while the other processes start)."""
        from catkinpy.process_groups import start_in_session

        if self.probe is None:
            with self._recording():
                self.probe = start_in_session(
                    [sys.executable, "-m", "catkinpy.ros.tutorial_probe"], self.workspace,
                    self.env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                    stderr=subprocess.DEVNULL,
                )  # fmt: skip
            self._probe_ready = False

    def _probe(self) -> subprocess.Popen[bytes]:
        self.start_probe()
        assert self.probe is not None
        if not self._probe_ready:
            self._read(self.probe, 30.0)
            self._probe_ready = True
        return self.probe

    def _read(self, probe: subprocess.Popen[bytes], timeout: float) -> dict[str, Any]:
        assert probe.stdout is not None
        import selectors

        with selectors.DefaultSelector() as selector:
            selector.register(probe.stdout, selectors.EVENT_READ)
            if not selector.select(timeout):
                raise TutorialError("the graph probe did not answer", hint="run the check again")
        line = probe.stdout.readline()
        if not line:
            raise TutorialError("the graph probe ended", hint="run the check again")
        answer = json.loads(line)
        assert isinstance(answer, dict)
        return answer

    def ask(self, op: str, **request: Any) -> dict[str, Any]:
        """One probe request (see tutorial_probe.py); its JSON answer."""
        probe = self._probe()
        stdin: IO[bytes] | None = probe.stdin
        assert stdin is not None
        stdin.write((json.dumps({"op": op, **request}) + "\n").encode())
        stdin.flush()
        return self._read(probe, float(request.get("timeout", 5.0)) * 2 + 10.0)

    def wait_output(self, started: Started, pattern: str, timeout: float) -> re.Match[str] | None:
        regex = re.compile(pattern, re.MULTILINE)
        deadline = time.monotonic() + timeout
        while True:
            match = regex.search(started.output())
            if match or started.exited() is not None or time.monotonic() >= deadline:
                return match or regex.search(started.output())
            time.sleep(0.1)

    def saves_logged(self) -> int:
        """The saves image_saver has logged so far (complete lines of its log)."""
        try:
            return self.saves_log.read_bytes().count(b"\n")
        except FileNotFoundError:
            return 0

    def image_files(self) -> list[Path]:
        return sorted(p for p in self.images.iterdir() if not p.name.startswith("."))

    # -- lifetime ------------------------------------------------------------
    def close(self) -> None:
        """Stop every process at once, with SIGKILL to each one's group: the
        check is over and nothing in its private domain needs a goodbye
        (SIGINT cost each process a few tenths of a second of rclpy
        shutdown and interpreter exit, which the learner waited for); what
        the killed participants leave in /dev/shm is removed below."""
        from catkinpy.process_groups import KILL_WAIT, poll_group, signal_group

        self._closing = True
        running = [started.popen for started in self.started]
        if self.probe is not None:
            running.append(self.probe)
        for popen in running:
            signal_group(popen, signal.SIGKILL)
        deadline = time.monotonic() + KILL_WAIT
        while running and time.monotonic() < deadline:
            running = [popen for popen in running if poll_group(popen) is None]
            if running:
                time.sleep(0.01)
        for probe in [*self.ended_probes, *([self.probe] if self.probe else [])]:
            for pipe in (probe.stdin, probe.stdout):
                if pipe is not None:
                    with contextlib.suppress(OSError):
                        pipe.close()
        from catkinpy.ros.dds.shm import remove_ownerless

        remove_ownerless()  # the killed nodes' segments and ports
        self._tmp.cleanup()

    def _stop_signal(self) -> None:
        # Raised where the main thread is, so that __exit__ stops everything;
        # once closing, another signal must not cut the cleanup short; while
        # a process starts, not before it is recorded (see _recording).
        if self._closing:
            return
        if self._starting:
            self._stop_pending = True
            return
        self._closing = True
        raise KeyboardInterrupt

    @contextmanager
    def _recording(self) -> Iterator[None]:
        """Start a process and record it, with a stop signal held until it
        is recorded: raised inside Popen, the child would run unknown to
        close() (and write into the folder close() removes)."""
        self._starting = True
        try:
            yield
        finally:
            self._starting = False
        if self._stop_pending and not self._closing:
            self._closing = True
            raise KeyboardInterrupt

    def __enter__(self) -> Session:
        from catkinpy.launch.stop_signals import stop_signals

        self._signals = stop_signals(self._stop_signal)
        self._signals.__enter__()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        try:
            self.close()
        finally:
            if self._signals is not None:
                self._signals.__exit__(None, None, None)
                self._signals = None
