"""The graph daemon's protocol pieces without a graph: bounded frames, the
job channel (chunks, interrupt, departure, heartbeat), errors rebuilt as
they were, the private folder and the lock, the installed-types rule."""

from __future__ import annotations

import json
import os
import socket
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from catkinpy import errors
from catkinpy.ros.daemon import session
from catkinpy.ros.daemon.address import DaemonGone, DaemonHung, DaemonSquatted, check_folder
from catkinpy.ros.daemon.client import FrameReader
from catkinpy.ros.daemon.job_client import rebuilt_error
from catkinpy.ros.daemon.server import _take_lock
from catkinpy.ros.messages import catalog


@pytest.fixture
def pair() -> Iterator[tuple[socket.socket, socket.socket]]:
    left, right = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
    with left, right:
        yield left, right


def test_frames_are_lines_bounded_in_size(pair: tuple[socket.socket, socket.socket]) -> None:
    left, right = pair
    right.sendall(b'{"a": 1}\n{"b": 2}\n' + b"x" * 5000)
    reader = FrameReader(left, limit=4096)
    deadline = time.monotonic() + 2
    assert reader.next(deadline) == {"a": 1}
    assert reader.next(deadline) == {"b": 2}
    with pytest.raises(DaemonGone, match="longer than 4,096 bytes"):
        reader.next(deadline)


def test_a_trickled_frame_misses_its_deadline(pair: tuple[socket.socket, socket.socket]) -> None:
    left, right = pair
    stop = threading.Event()

    def trickle() -> None:
        for byte in b'{"graph": {}}\n':
            if stop.wait(0.2):
                return
            right.sendall(bytes([byte]))

    thread = threading.Thread(target=trickle)
    thread.start()
    started = time.monotonic()
    try:
        with pytest.raises(DaemonHung):
            FrameReader(left, 1 << 20).next(started + 1.0)
    finally:
        stop.set()
        thread.join()
    assert time.monotonic() - started < 1.5  # the deadline is the whole frame's, not a read's


def test_an_ended_or_garbled_reply_is_no_daemon(pair: tuple[socket.socket, socket.socket]) -> None:
    left, right = pair
    right.sendall(b"[1, 2]\nnot json\n")
    reader = FrameReader(left, 1 << 20)
    with pytest.raises(DaemonGone, match="not an object"):
        reader.next(time.monotonic() + 1)
    with pytest.raises(DaemonGone, match="no JSON"):
        reader.next(time.monotonic() + 1)
    right.close()
    with pytest.raises(DaemonGone, match="closed"):
        reader.next(time.monotonic() + 1)


def _frames(sock: socket.socket) -> list[dict[str, object]]:
    sock.settimeout(1.0)
    data = b""
    while True:
        try:
            chunk = sock.recv(1 << 20)
        except TimeoutError:
            break
        if not chunk:
            break
        data += chunk
        if data.endswith(b"\n") and len(chunk) < 1 << 16:
            break
    return [json.loads(line) for line in data.splitlines()]


def test_the_channel_sends_long_text_in_chunks(pair: tuple[socket.socket, socket.socket]) -> None:
    left, right = pair
    channel = session.Channel(left)
    text = "é" * (session.CHUNK + 10)
    sender = threading.Thread(target=channel.out, args=(text,))
    sender.start()
    frames: list[dict[str, object]] = []
    while sum(len(str(f.get("out", ""))) for f in frames) < len(text):
        frames += _frames(right)
    sender.join()
    assert [len(str(f["out"])) for f in frames] == [session.CHUNK, 10]
    assert all(len(json.dumps(f)) < 1 << 20 for f in frames)


def test_the_channel_hears_an_interrupt_once_and_a_departure(
    pair: tuple[socket.socket, socket.socket],
) -> None:
    left, right = pair
    channel = session.Channel(left)
    channel.check()  # nothing yet
    right.sendall(b'{"op": "interrupt"}\n')
    time.sleep(0.05)
    with pytest.raises(KeyboardInterrupt):
        channel.check()
    channel.check()  # once per interrupt
    right.close()
    with pytest.raises(session.ClientGone):
        channel.check()


def test_the_channel_beats_when_quiet(
    pair: tuple[socket.socket, socket.socket], monkeypatch: pytest.MonkeyPatch
) -> None:
    left, right = pair
    channel = session.Channel(left)
    channel.last_sent -= session.HEARTBEAT
    channel.check()
    assert _frames(right) == [{"beat": 1}]
    channel.check()  # just sent: no second beat
    right.settimeout(0.1)
    with pytest.raises(TimeoutError):
        right.recv(10)


def test_errors_come_back_as_they_were() -> None:
    usage = rebuilt_error(session.error_frame(errors.UsageError("bad", hint="do x"))["error"])
    assert type(usage) is errors.UsageError and usage.exit_code == 2 and usage.hint == "do x"
    ros = rebuilt_error(session.error_frame(errors.RosError("gone", details=["a:1"]))["error"])
    assert type(ros) is errors.RosError and ros.details == ["a:1"] and ros.hint is None
    unknown = rebuilt_error({"kind": "Nonsense", "message": "m", "exit_code": 3})
    assert type(unknown) is errors.CatkinpyError and unknown.exit_code == 3
    internal = rebuilt_error({"kind": "internal", "message": "KeyError: 'x'"})
    assert internal.message == "internal error (in the graph daemon): KeyError: 'x'"


def test_the_folder_is_made_private_and_checked(tmp_path: Path) -> None:
    folder = tmp_path / "catkinpy"
    assert check_folder(folder) is False
    assert check_folder(folder, create=True) is True
    assert folder.stat().st_mode & 0o777 == 0o700
    folder.chmod(0o755)
    assert check_folder(folder) is True
    assert folder.stat().st_mode & 0o777 == 0o700  # ours: closed again
    link = tmp_path / "link"
    link.symlink_to(folder)
    with pytest.raises(DaemonSquatted, match="is a symlink"):
        check_folder(link, create=True)
    plain = tmp_path / "file"
    plain.write_text("")
    with pytest.raises(DaemonSquatted, match="not a folder"):
        check_folder(plain)
    if os.geteuid() == 0:
        os.chown(folder, 65534, 65534)
        with pytest.raises(DaemonSquatted, match=r"belongs to user \w+ \(uid 65534\)"):
            check_folder(folder)


def test_one_daemon_holds_the_lock(tmp_path: Path) -> None:
    path = str(tmp_path / "graph-1-abc.lock")
    held = _take_lock(path)
    assert held is not None
    assert _take_lock(path) is None
    os.close(held)
    again = _take_lock(path)
    assert again is not None
    os.close(again)


def test_a_daemon_job_loads_only_installed_types(tmp_path: Path) -> None:
    package = tmp_path / "ckpy_custom_msgs"
    (package / "msg").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "msg" / "__init__.py").write_text("class Thing:\n    pass\n")
    sys.path.insert(0, str(tmp_path))
    try:
        with catalog.installed_types_only():
            assert catalog.message_class("std_msgs/UInt8").__name__ == "UInt8"
            with pytest.raises(catalog.TypeNotInstalled):
                catalog.message_class("ckpy_custom_msgs/Thing")
            with pytest.raises(catalog.TypeNotInstalled):
                catalog.message_class("no_such_pkg_msgs/Thing")
        # Outside a daemon's job the lookup is the CLI's usual one.
        with pytest.raises(errors.RosError, match="unknown msg type"):
            catalog.message_class("ckpy_custom_msgs/Thing")
    finally:
        sys.path.remove(str(tmp_path))
