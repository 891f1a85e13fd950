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

    def session(self, robot: bool) -> Session:
        """The session for a step's runtime checks (`robot`: with the
        simulated ROSbot instead of the camera), ready for a new step."""
        from catkinpy.tutorial.session import Session, random_brightness

        if self._session is not None and self._robot != robot:
            self.close()
        if self._session is not None:
            self._session.next_step()
            return self._session
        chosen = random_brightness() if self.brightness is None else self.brightness
        session = Session(self.workspace, self.env, chosen)
        session.__enter__()
        self._session, self._robot = session, robot
        return session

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
