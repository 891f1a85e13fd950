"""`images_saved: {min, period, timeout}`: image_saver (started by the check,
saving only on request) saves images because the node calls
/image_saver/save: MIN of them, each more than PERIOD camera frames after
the one before (the tutorial's "more than 100 frames").

The probe counts the camera's frames while it watches the image folder.
A node that saved once and then stopped answering requests (even its own
parameter services) is stuck: the classic rclpy deadlock of a blocking
client.call() on the thread that should deliver its reply."""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.tutorial.check_support import (
    CAMERA_RATE,
    IMAGES_TIMEOUT,
    PERIOD_SLACK,
    endpoints,
    explain_name,
    failed_or_stopped,
    passed,
    plural,
    stuck_hint,
)
from catkinpy.tutorial.kind import RunContext, RuntimeKind, package_files
from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.session import CAMERA_TOPIC, SAVE_SERVICE, SAVE_TYPE

if TYPE_CHECKING:
    from catkinpy.tutorial.schema import Check

# No new save for this many periods after one: the saves stopped (a node
# stuck after it is found by a ping at once; this is for one that runs on
# but calls no more, and must not catch a slow one: a node handling frames
# in a spin_once loop may see a quarter of them, its period 400+ frames).
# 10 s of the check's camera, in periods of 100 frames.
STALL_PERIODS = round(10 * CAMERA_RATE / 100)


def _period(check: Check) -> int:
    return int(check.args.get("period", 0))


def _expects(check: Check, node: str) -> str:
    minimum, period = int(check.args["min"]), _period(check)
    label = f"image_saver should save {plural(minimum, 'image')} at your node's request"
    return label + (f", more than {period} camera frames apart" if period else "")


def evaluate(check: Check, ctx: RunContext) -> CheckResult:
    minimum, period = int(check.args["min"]), _period(check)
    timeout = float(check.args.get("timeout", IMAGES_TIMEOUT))
    create = f'self.create_client(Empty, "{SAVE_SERVICE}") (from std_srvs.srv import Empty)'
    clients = endpoints(ctx, "clients", lambda found: SAVE_SERVICE in found)
    if SAVE_SERVICE not in clients:
        named = explain_name(SAVE_SERVICE, list(clients), ctx.node_name, "has a client of")
        if named is not None:
            return failed_or_stopped(check, ctx, named[0], f"{named[1]}: {create}")
        return failed_or_stopped(
            check, ctx, f"your node has no client of {SAVE_SERVICE}", f"create it: {create}"
        )
    if SAVE_TYPE not in clients[SAVE_SERVICE]:
        kinds = ", ".join(clients[SAVE_SERVICE])
        seen = f"your node's client of {SAVE_SERVICE} is a {kinds} client"
        hint = (
            f"image_saver's save is a {SAVE_TYPE}: a client of another type never reaches it; "
            f"{create}"
        )
        return failed_or_stopped(check, ctx, seen, hint)
    stall = int(max(period, 100) * STALL_PERIODS)
    watch = _Watch(ctx, stall, timeout)
    saves, stuck = watch.saves(minimum)
    gaps = [later - earlier for earlier, later in zip(saves, saves[1:], strict=False)]
    short = [gap for gap in gaps if gap < period - PERIOD_SLACK]
    if short:
        seen = f"the saves came {', '.join(map(str, gaps))} camera frames apart"
        hint = (
            f"count the frames and call save only once more than {period} have passed, then "
            "start counting again: if self.frames_passed > 100: self.frames_passed = 0; "
            "self.client.call_async(Empty.Request())"
        )
        return failed_or_stopped(check, ctx, seen, hint)
    if stuck is not None:
        first = "its first save" if saves or watch.earlier else "it started"
        seen = f"after {first} your node stopped answering any request (it is stuck)"
        return failed_or_stopped(check, ctx, seen, stuck)
    if len(saves) >= minimum:
        apart = f", {', '.join(map(str, gaps))} camera frames apart" if gaps else ""
        saved = plural(len(saves), "image")
        return passed(f"image_saver saved {saved} at your node's request{apart}")
    if saves or watch.earlier:
        seen = f"it saved {len(saves) + watch.earlier}, then none for {stall} camera frames"
        hint = "reset the frame counter after each call, so that every 100+ frames call again"
        return failed_or_stopped(check, ctx, seen, hint)
    seen = f"it saved none within {timeout:.0f} s"
    hint = (
        "count the frames in the image callback and call "
        "self.client.call_async(Empty.Request()) once more than 100 have passed"
    )
    return failed_or_stopped(check, ctx, seen, hint)


class _Watch:
    """The saves image_saver makes, one probe request each, the node pinged
    after every one: a node stuck in a blocking call is found at once, not
    after a stall of many frames. For a node run kept from an earlier
    step's check the saves it made before count too: they are the lines of
    image_saver's saves log since it started (RunContext.saves_logged_from)."""

    def __init__(self, ctx: RunContext, stall: int, timeout: float) -> None:
        self.ctx, self.stall = ctx, stall
        self.deadline = time.monotonic() + timeout
        self.earlier = -1  # files saved before the first request, once known

    def saves(self, wanted: int) -> tuple[list[int], str | None]:
        """The probe's camera frame count at each of up to `wanted` saves,
        and the stuck hint if the node got stuck."""
        saves: list[int] = []
        kept_from = self.ctx.saves_logged_from
        while len(saves) < wanted:
            left = self.deadline - time.monotonic()
            if left <= 0:
                break
            answer = self.ctx.ask(
                "watch_saves", folder=str(self.ctx.session.images), camera=CAMERA_TOPIC,
                saves_log=str(self.ctx.session.saves_log),
                count=1, last_save=saves[-1] if saves else None, stall_frames=self.stall,
                timeout=left,
                logged_from=None if kept_from is None else kept_from + max(self.earlier, 0)
                + len(saves),
            )  # fmt: skip
            before = int(answer.get("before", 0))
            if kept_from is not None:  # saves of frames the probe did not count, left out
                self.earlier = max(self.earlier, 0) + before
            elif self.earlier < 0:  # files there before the first request
                self.earlier = before
            if not answer.get("saves"):
                break
            saves.append(int(answer["saves"][0]))
            stuck = stuck_hint(self.ctx)
            if stuck is not None:
                return saves, stuck
        return saves, stuck_hint(self.ctx) if len(saves) < wanted else None


def validate(args: Mapping[str, Any], where: str) -> None:
    for key in ("min", "period"):
        if key in args and not (isinstance(args[key], int) and args[key] >= 0):
            raise ValueError(f"{where}: {key} must be a whole number >= 0")


KIND = RuntimeKind(
    name="images_saved",
    doc="`images_saved: {min, period, timeout}`: image_saver (run by the check, saving on "
    "request only) saves MIN images within TIMEOUT s (20) because the node asks it to, "
    "each more than PERIOD camera frames after the one before",
    required=("min",),
    optional=("period", "timeout"),
    validate=validate,
    expects=_expects,
    reads=lambda check: package_files(check.run[0]),
    evaluate=evaluate,
    probe_ops=("node_endpoints", "watch_saves", "ping"),
    needs_image_saver=True,
)
