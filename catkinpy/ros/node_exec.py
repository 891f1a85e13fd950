"""`python -m catkinpy.ros.node_exec SOURCE [ARGS...]`: start a node.

The devel space's relays (`devel/lib/PKG/EXE`) and `catkinpy run` end here:
translate the ROS 1 argument forms (names.py), set the node environment
(process.py) and replace this process with the interpreter running SOURCE,
so that signals reach the node and its exit status is the caller's.
Kept tiny on purpose: no rclpy, no typer, nothing slow before the exec.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence

from catkinpy.ros.names import translate_ros1_args_with_notes
from catkinpy.ros.process import node_environment, python_executable

USAGE = "usage: python -m catkinpy.ros.node_exec SOURCE.py [ARGS ...]"


def exec_node(source: str, args: Sequence[str]) -> None:
    """Replace this process with the node `source` (never returns)."""
    translation = translate_ros1_args_with_notes(args)
    for note in translation.notes:
        print(f"catkinpy: note: {note}", file=sys.stderr)
    python = python_executable()
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(python, [python, source, *translation.args], node_environment())


def main(argv: Sequence[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE, file=sys.stderr)
        return 2
    source = argv[0]
    if not os.path.isfile(source):
        print(f"catkinpy: error: node source {source} does not exist", file=sys.stderr)
        print("hint: run `catkinpy make` again to refresh the devel space", file=sys.stderr)
        return 1
    exec_node(source, argv[1:])
    return 1  # not reached: execve replaced this process


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
