"""ROS 1 command-line forms (rosrun, roslaunch `args=`) → ROS 2 `--ros-args`.

| ROS 1                  | ROS 2                           |
|------------------------|---------------------------------|
| `_param:=value`        | `-p param:=value`               |
| `_a/b:=value`          | `-p a.b:=value`                 |
| `__name:=n`            | `-r __node:=n`                  |
| `__ns:=/ns` (or `ns`)  | `-r __ns:=/ns`                  |
| `from:=to`, `~x:=to`   | `-r from:=to`, `-r ~/x:=to`     |
| `__log:=`, `__ip:=`, `__hostname:=`, `__master:=` | dropped, with a note |
| other arguments        | program arguments, kept in order |
| `--ros-args ...`       | kept untouched, with all that follows |

The result is the program arguments, then one `--ros-args` block.

Parameter typing (the decision node code relies on): values pass through
verbatim, so rcl types them by YAML rules, which are the rules rospy applies
to `_x:=v`: `true` → bool, `30` → int, `1.5` → float, `[1, 2]` → int array,
else string. catkinpy cannot know what type a node declares, so it does not
coerce; ROS 2 would reject `_rate:=30` against a float default, hence every
node that catkinpy ships (templates and bundled nodes) declares its
parameters with `ParameterDescriptor(dynamic_typing=True)` and converts the
value where it reads it (`float(...)`), as a rospy node gets whatever type
came in. Helpers: catkinpy/ros/params/ros1_types.py. Two values rcl cannot parse
are quoted as strings: the empty value (`_x:=` → `''`) and YAML mappings or
mixed lists (ROS 2 parameters cannot hold them).

No rclpy, no yaml at import: node_exec runs this before every node starts.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

ROS_ARGS = "--ros-args"
# ROS 1 special keys that have no ROS 2 counterpart (the master, logging and
# network settings are the middleware's business in ROS 2).
DROPPED_KEYS = ("__log", "__ip", "__hostname", "__master")


@dataclass
class Translation:
    """Translated arguments and what was dropped on the way (for a note)."""

    args: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def _yaml_quoted(text: str) -> str:
    return "'" + text.replace("'", "''") + "'"


def parameter_value(text: str) -> str:
    """`text` as rcl should receive it in `-p name:=VALUE` so that it keeps
    the YAML type rospy would give it, or becomes a string where ROS 2 has no
    such type."""
    if text == "":
        return "''"
    if text.startswith("{"):
        return _yaml_quoted(text)
    if text.startswith("["):
        import yaml  # only for list values: keeps node start-up light

        from catkinpy.yaml_bounds import YamlRefused, load_yaml

        try:
            value = load_yaml(text)
        except (yaml.YAMLError, YamlRefused):
            return _yaml_quoted(text)
        if not isinstance(value, list) or not _same_scalar_type(value):
            return _yaml_quoted(text)
    return text


def _same_scalar_type(values: list[object]) -> bool:
    kinds = {type(v) for v in values}
    if not kinds <= {bool, int, float, str}:
        return False
    return len(kinds) <= 1 or kinds == {int, float}


def _parameter_name(name: str) -> str:
    # ROS 1 nests parameters with `/`, ROS 2 with `.`.
    return name.strip("/").replace("/", ".")


def _remap_name(name: str) -> str:
    # ROS 1's private `~x` is ROS 2's `~/x`.
    if name.startswith("~") and not name.startswith("~/"):
        return "~/" + name[1:]
    return name


def translate_ros1_args_with_notes(args: Sequence[str]) -> Translation:
    """See the module docstring; `notes` names every argument dropped."""
    result = Translation()
    program: list[str] = []
    ros: list[str] = []
    native: list[str] = []
    for index, arg in enumerate(args):
        if arg == ROS_ARGS:
            native = list(args[index + 1 :])
            break
        if ":=" not in arg:
            program.append(arg)
            continue
        key, value = arg.split(":=", 1)
        if key.startswith("__"):
            if key == "__name":
                ros += ["-r", f"__node:={value}"]
            elif key == "__ns":
                ros += ["-r", f"__ns:=/{value.lstrip('/')}"]
            elif key in DROPPED_KEYS:
                result.notes.append(f"{arg} has no ROS 2 equivalent; ignored")
            else:
                result.notes.append(f"{arg} is not a ROS 1 special key catkinpy knows; ignored")
        elif key.startswith("_"):
            ros += ["-p", f"{_parameter_name(key[1:])}:={parameter_value(value)}"]
        elif key:
            ros += ["-r", f"{_remap_name(key)}:={_remap_name(value)}"]
        else:
            program.append(arg)
    result.args = program
    if ros or native or ROS_ARGS in args:
        result.args = [*program, ROS_ARGS, *ros, *native]
    return result


def translate_ros1_args(args: Sequence[str]) -> list[str]:
    """ROS 1 forms in `args` → program arguments then one `--ros-args` block."""
    return translate_ros1_args_with_notes(args).args
