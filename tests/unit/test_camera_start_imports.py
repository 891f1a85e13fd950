"""The camera node's module loads neither numpy nor the message packages:
they load once its node (and so its DDS participant) exists, so discovery
runs meanwhile (`catkinpy run astra_launch camera` visible ~50 ms sooner;
benchmarks/bench_waits.py)."""

from __future__ import annotations

import json
import subprocess
import sys

from catkinpy.resources import bundled_dir

PROBE = """
import importlib.util, json, sys
spec = importlib.util.spec_from_file_location("camera_node", sys.argv[1])
module = importlib.util.module_from_spec(spec)
spec.loader.exec_module(module)
print(json.dumps(sorted({name.split(".")[0] for name in sys.modules})))
"""


def test_camera_module_defers_numpy_and_messages() -> None:
    camera = bundled_dir() / "astra_launch" / "nodes" / "camera.py"
    done = subprocess.run(
        [sys.executable, "-c", PROBE, str(camera)],
        capture_output=True, text=True, timeout=60, check=True,
    )  # fmt: skip
    loaded = set(json.loads(done.stdout))
    assert "rclpy" in loaded  # the module itself was loaded
    assert not loaded & {"numpy", "sensor_msgs", "PIL"}
