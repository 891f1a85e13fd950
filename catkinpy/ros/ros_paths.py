"""Where ROS keeps its files: ROS_HOME and the log folder (rospkg's rules)."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path


def ros_home(env: Mapping[str, str]) -> Path:
    """`$ROS_HOME`, else `~/.ros` (HOME taken from `env`)."""
    if env.get("ROS_HOME"):
        return Path(env["ROS_HOME"])
    home = env.get("HOME") or os.path.expanduser("~")
    return Path(home) / ".ros"


def log_base(env: Mapping[str, str]) -> Path:
    """`$ROS_LOG_DIR`, else `$ROS_HOME/log`."""
    if env.get("ROS_LOG_DIR"):
        return Path(env["ROS_LOG_DIR"])
    return ros_home(env) / "log"
