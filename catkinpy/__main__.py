"""Entry point of the `catkinpy` console script (and `python -m catkinpy`)."""

import os
import sys
from typing import NoReturn


def main() -> NoReturn:
    from catkinpy.cli.output_files import track_stdout
    from catkinpy.cli.run_direct import run_argv

    track_stdout()
    exit_process(run_argv(sys.argv[1:]))  # `run PKG EXE ...`: the node, without typer


def exit_process(code: int) -> NoReturn:
    """End the process once the command has returned, with `code`.

    A command that joined the ROS graph leaves rclpy loaded, and the
    interpreter's normal shutdown then runs Fast DDS's static teardown: ~0.3 s
    after the graph was closed, a third of a `node list`. Such a process ends
    with os._exit once stdout and stderr are flushed. os._exit skips the rest
    of shutdown (atexit handlers, finalizers, joining threads), so it is taken
    only when no non-daemon thread is left, and only here: once run() has
    returned, every command has closed what it opened (with-blocks). Never
    inside run() or a command: run() called in-process (tests, CliRunner,
    another program) returns normally and never reaches this.
    """
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BrokenPipeError:  # `| head` has gone: the rest goes nowhere, quietly
            os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
        except OSError:  # a full disk: run() reported stdout's; nothing more to say
            os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
            code = code or 1
    if "rclpy" in sys.modules:
        import threading  # loaded already, by rclpy

        others = [t for t in threading.enumerate() if t is not threading.main_thread()]
        if all(t.daemon for t in others):
            os._exit(code)
    sys.exit(code)


if __name__ == "__main__":
    main()
