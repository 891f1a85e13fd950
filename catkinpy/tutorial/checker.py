"""The processes of tutorial checks kept from one step's check to the
next: `tutorial next` and `tutorial list --check` check several steps in a
row, and each step's session (session.py) started the graph probe, the
simulated camera and image_saver again, a second or more each on a busy
machine. A Checker keeps one session open for the steps that run the same
simulation (the camera, or the ROSbot for the driving step): each step gets
it with the learner's node runs of the step before stopped, its findings
forgotten and its saved images removed, so that its checks see what they
would see in a session of their own.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # loaded with the first session: `tutorial next` with nothing to check needs none
    from catkinpy.tutorial.session import Session


class Checker:
    def __init__(
        self, workspace: Path, env: Mapping[str, str] | None = None, brightness: int | None = None
    ) -> None:
        self.workspace = workspace
        self.env = dict(os.environ if env is None else env)
        self.brightness = brightness  # None: a random one for each session
        self._session: Session | None = None
        self._robot = False

    def session(self, robot: bool, image_saver: bool) -> Session:
        """The session for a step's runtime checks, ready for a new step,
        with what they share started (`robot`: the simulated ROSbot instead
        of the camera; `image_saver`)."""
        from catkinpy.tutorial.session import Session, random_brightness

        if self._session is not None and self._robot != robot:
            self.close()
        if self._session is not None:
            _next_step(self._session)
        else:
            chosen = random_brightness() if self.brightness is None else self.brightness
            self._session = Session(self.workspace, self.env, chosen)
            self._session.__enter__()
            self._robot = robot
        _start_shared(self._session, robot, image_saver)
        return self._session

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


def _next_step(session: Session) -> None:
    """Make the session fit for another step's checks: the learner's node
    runs stopped, all at once (a run of the next step takes the node's
    name), nothing found or saved remembered."""
    import signal

    from catkinpy.process_groups import signal_group, wait_group
    from catkinpy.tutorial.session import NODE_LABEL, STOP_TIMEOUT

    nodes = [s for s in session.started if s.label.startswith(NODE_LABEL) and s.exited() is None]
    for started in nodes:
        signal_group(started.popen, signal.SIGINT)
    for started in nodes:
        if wait_group(started.popen, STOP_TIMEOUT) is None:
            session.stop(started)
    session.findings.clear()
    for image in session.image_files():
        image.unlink(missing_ok=True)
