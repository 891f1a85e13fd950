"""A CLI asking the graph daemon to run a job for it (session.py has the
protocol), without rclpy: what the daemon writes is written here, its
errors are raised here as the same CatkinpyError, Ctrl-C is passed on.

Bounds: each frame at most MAX_FRAME bytes and complete within
FRAME_TIMEOUT of the previous one (the daemon beats every second while a
job waits), the acceptance within ACCEPT_TIMEOUT; a daemon that misses
them is hung. Until it has accepted the job nothing was done, and the
caller may run the verb itself (DaemonGone); afterwards a lost daemon is a
RosError (doing it again could do it twice: a second service call).
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping
from typing import Any

from catkinpy import errors
from catkinpy.ros.daemon.address import PROTOCOL, DaemonGone
from catkinpy.ros.daemon.client import REPLY_TIMEOUT, FrameReader, connect
from catkinpy.ros.verbs.output import Output

# A frame carries at most 64 Ki characters (session.CHUNK), 12 bytes each at worst.
MAX_FRAME = 1 << 20
FRAME_TIMEOUT = 10.0
ACCEPT_TIMEOUT = REPLY_TIMEOUT
# After Ctrl-C: how long the job may take to finish (ping's average) before we leave.
INTERRUPT_GRACE = 2.0


class JobFallback(Exception):
    """The daemon leaves this job to the client (the reason is the message)."""


def run_job(address: str, verb: str, args: Mapping[str, Any], output: Output) -> None:
    """Have the daemon at `address` run `verb` with `args`, writing its text
    to `output`. Returns when the job ended well; raises its CatkinpyError,
    KeyboardInterrupt when it ended by Ctrl-C, JobFallback or DaemonGone
    (nothing done: run it here) or RosError (the daemon was lost midway)."""
    sock, _ = connect(address, ACCEPT_TIMEOUT)
    with sock:
        request = {"op": "run", "protocol": PROTOCOL, "verb": verb, "args": dict(args)}
        try:
            sock.sendall(json.dumps(request).encode() + b"\n")
        except OSError as error:
            raise DaemonGone(str(error)) from error
        _follow(sock, FrameReader(sock, MAX_FRAME), output)


def _follow(sock: Any, reader: FrameReader, output: Output) -> None:
    accepted = False
    interrupted = False
    deadline = time.monotonic() + ACCEPT_TIMEOUT
    while True:
        try:
            frame = reader.next(deadline)
            if not interrupted:  # after Ctrl-C the grace is counted from it, frames or not
                deadline = time.monotonic() + FRAME_TIMEOUT
            # Written inside the try: Ctrl-C while printing is passed on too.
            if "out" in frame:
                output.out(str(frame["out"]))
                continue
            if "err" in frame:
                output.err(str(frame["err"]))
                continue
        except KeyboardInterrupt:
            if interrupted or not accepted:
                raise
            interrupted = True
            try:
                sock.sendall(b'{"op": "interrupt"}\n')
            except OSError:
                raise KeyboardInterrupt from None
            deadline = time.monotonic() + INTERRUPT_GRACE
            continue
        except DaemonGone as gone:
            if not accepted:
                raise
            if interrupted:
                raise KeyboardInterrupt from None
            raise errors.RosError(
                f"the graph daemon stopped answering before the command finished ({gone})",
                hint="run it again; --no-daemon (or CATKINPY_NO_DAEMON=1) joins the graph "
                "from the command itself",
            ) from None
        if frame.get("accepted"):
            accepted = True
        elif "end" in frame:
            _end(frame)
            return
        elif not accepted:  # {"ok": false, "error": "unknown request"}: a daemon without jobs
            raise DaemonGone(f"a daemon that runs no jobs: {frame.get('error')!r}")


def _end(frame: Mapping[str, Any]) -> None:
    kind = frame.get("end")
    if kind == "ok":
        return
    if kind == "interrupted":
        raise KeyboardInterrupt
    if kind == "fallback":
        raise JobFallback(str(frame.get("reason") or "not served"))
    details = frame.get("error")
    if kind != "error" or not isinstance(details, dict):
        raise JobFallback(f"an end the client does not know: {kind!r}")
    raise rebuilt_error(details)


def rebuilt_error(details: Mapping[str, Any]) -> errors.CatkinpyError:
    """The CatkinpyError the daemon's job raised, as it was."""
    message = str(details.get("message", ""))
    if details.get("kind") == "internal":
        return errors.CatkinpyError(
            f"internal error (in the graph daemon): {message}",
            hint="run the command again as CATKINPY_NO_DAEMON=1 catkinpy --debug ... and "
            "report the traceback",
        )
    found = getattr(errors, str(details.get("kind")), None)
    cls = found if isinstance(found, type) and issubclass(found, errors.CatkinpyError) else (
        errors.CatkinpyError)  # fmt: skip
    hint = details.get("hint")
    error = cls(message, hint=str(hint) if hint is not None else None,
                details=[str(d) for d in details.get("details") or []])  # fmt: skip
    code = details.get("exit_code")
    if isinstance(code, int) and code != error.exit_code:
        error.exit_code = code
    return error
