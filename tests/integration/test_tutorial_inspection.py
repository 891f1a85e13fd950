"""The tutorial's own inspection commands, typed verbatim in a real bash after
`source devel/setup.sh`, against its final system (tutorial_2.launch: the
camera, the learner's final node, image_saver): rosnode list/info, rostopic
list/echo, rosservice call, rqt_graph to a file, rosparam get, and Ctrl-C."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from lxml import etree

pytestmark = [pytest.mark.ros, pytest.mark.timeout(180)]

SCRIPT = r"""
set -e
set -m  # job control: the launch gets its own process group, as in a terminal
mkdir -p ~/ros_workspace/src
cd ~/ros_workspace/src
catkinpy init_workspace > /dev/null
catkinpy create_pkg tutorial_pkg roscpp > /dev/null
cd ~/ros_workspace
catkinpy tutorial apply 7 --yes > /dev/null
catkinpy tutorial apply 8 --yes > /dev/null
catkinpy make > /dev/null
source devel/setup.sh
roslaunch tutorial_pkg tutorial_2.launch > launch.log 2>&1 &
launch=$!
for i in $(seq 300); do  # up to 30 s for the first saved image
  if ls image*.jpg > /dev/null 2>&1; then break; fi
  sleep 0.1
done
echo "== rosnode list"
rosnode list
echo "== rosnode info"
rosnode info /tutorial_pkg_node
echo "== rostopic list"
rostopic list
echo "== rostopic echo"
rostopic echo /tutorial_pkg_node/brightness | head -n 4
echo "== rosservice call"
rosservice call /tutorial_pkg_node/saved_images
echo "== rqt_graph"
rqt_graph -o graph.svg
echo "== rosparam get"
rosparam get /tutorial_pkg_node/print_brightness
echo "== Ctrl-C"
kill -INT -$launch
status=0
wait $launch || status=$?
echo "launch exit $status"
"""


def _sections(out: str) -> dict[str, str]:
    parts = re.split(r"^== (.+)\n", out, flags=re.MULTILINE)
    return {parts[i]: parts[i + 1] for i in range(1, len(parts) - 1, 2)}


def test_tutorial_inspection_commands_verbatim(home: Path, ros_env: dict[str, str]) -> None:
    env = {**ros_env,
           "PATH": os.path.dirname(sys.executable) + os.pathsep + ros_env.get("PATH", "")}
    done = subprocess.run(["bash", "-c", SCRIPT], cwd=home, env=env, capture_output=True,
                          text=True, timeout=170, stdin=subprocess.DEVNULL)
    workspace = home / "ros_workspace"
    launch_log = (workspace / "launch.log").read_text(errors="replace")
    shown = f"--- stdout\n{done.stdout}\n--- stderr\n{done.stderr}\n--- launch\n{launch_log}"
    assert done.returncode == 0, shown
    found = _sections(done.stdout)

    assert found["rosnode list"].split() == ["/camera", "/image_saver", "/tutorial_pkg_node"]
    info = found["rosnode info"]
    assert info.startswith("-" * 80 + "\nNode [/tutorial_pkg_node]\nPublications: \n"), shown
    assert " * /tutorial_pkg_node/brightness [std_msgs/UInt8]\n" in info
    assert "\nSubscriptions: \n * /camera/rgb/image_raw [sensor_msgs/Image]\n" in info
    assert " * /tutorial_pkg_node/saved_images\n" in info
    assert re.search(r"^Pid: \d+$", info, re.MULTILINE), info
    assert (" * topic: /camera/rgb/image_raw\n    * to: /camera\n"
            "    * direction: inbound\n") in info

    topics = found["rostopic list"].split()
    assert {"/camera/rgb/image_raw", "/tutorial_pkg_node/brightness"} <= set(topics)

    documents = [d for d in yaml.safe_load_all(found["rostopic echo"]) if d is not None]
    assert len(documents) == 2, found["rostopic echo"]
    assert all(0 <= d["data"] <= 255 for d in documents)

    call = found["rosservice call"]
    assert call.startswith("success: True\n"), call
    saved = re.search(r'^message: "Saved images: (\d+)"$', call, re.MULTILINE)
    assert saved and int(saved.group(1)) >= 1, call

    assert found["rqt_graph"].startswith("Wrote graph.svg (3 nodes, 2 topics"), shown
    svg = etree.parse(str(workspace / "graph.svg"))
    texts = svg.xpath("//*[local-name()='text']/text()")
    assert isinstance(texts, list)
    text = " ".join(str(t).strip() for t in texts)
    for name in ("/camera", "/tutorial_pkg_node", "/image_saver", "/camera/rgb/image_raw",
                 "/tutorial_pkg_node/brightness"):
        assert name in text, text

    assert found["rosparam get"].strip() == "true"
    assert found["Ctrl-C"].strip() == "launch exit 0", shown
    assert "Traceback" not in launch_log
