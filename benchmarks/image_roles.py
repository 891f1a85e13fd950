"""The child process of image_pipeline.py that receives the frames: the
tutorial's own node (the learner's last template, rendered to a file), run by
its own main() (plain `rclpy.spin(node)`), with its image callback wrapped to
note, for every frame, the times of each stage of its trip. It imports rclpy;
the benchmark process never does.

Run as `python image_roles.py NODE_FILE WARMUP_S WINDOW_S`; prints one JSON
line: per frame [header stamp, Fast DDS source timestamp, Fast DDS reception
timestamp, callback entry, callback exit] in ns of the system clock (the
camera stamps with it too, on the same machine), and the frames lost.
"""

from __future__ import annotations

import importlib.util
import json
import sys
import threading
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.nodes_roles import ROW, frames_skipped  # noqa: E402


def tutorial_node(node_file: Path, warmup_s: float, window_s: float) -> None:
    from rclpy.utilities import try_shutdown

    spec = importlib.util.spec_from_file_location("tutorial_node", node_file)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    original = module.ExampleNode.image_callback
    frames: list[list[int]] = []
    first_rows: list[bytes] = []
    recording_from = time.monotonic() + warmup_s

    # Two parameters after self: rclpy then hands the callback the message
    # info too, whose timestamps split the trip at Fast DDS's two ends.
    def image_callback(self: Any, image: Any, info: dict[str, int]) -> None:
        entry = time.time_ns()
        original(self, image)
        done = time.time_ns()
        if time.monotonic() >= recording_from:
            stamp = image.header.stamp.sec * 1_000_000_000 + image.header.stamp.nanosec
            frames.append(
                [stamp, info["source_timestamp"], info["received_timestamp"], entry, done]
            )
            first_rows.append(bytes(image.data[:ROW]))

    module.ExampleNode.image_callback = image_callback
    threading.Timer(warmup_s + window_s, try_shutdown).start()
    module.main([sys.argv[0]])
    print(json.dumps({"frames": frames, "lost": frames_skipped(first_rows)}), flush=True)


if __name__ == "__main__":
    tutorial_node(Path(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]))
