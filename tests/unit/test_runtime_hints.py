"""The runtime hints' pieces (catkinpy/ros/nodes/runtime_hints.py) and the
hook that brings them into a node's process (site/sitecustomize.py): the
process stays the node's own (argv, pid, exit status, `ps` line,
environment), the interpreter's own sitecustomize still runs."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

from catkinpy.ros.nodes.environment import node_environment, with_runtime_hints
from catkinpy.ros.nodes.runtime_hints import (
    _bad_fields,
    _param_default,
    _undeclared_names,
    logged_hints,
)
from catkinpy.ros.nodes.unstarted import main_calls

HOOK_FOLDER = str(Path(with_runtime_hints({})["PYTHONPATH"]))


def write(path: Path, text: str) -> str:
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return str(path)


def test_how_a_file_calls_main(tmp_path: Path) -> None:
    never = write(tmp_path / "a.py", "def main():\n    pass\n")
    assert main_calls(never) == "never"
    inside_only = write(tmp_path / "b.py", "def main():\n    pass\ndef run():\n    main()\n")
    assert main_calls(inside_only) == "never"
    wrong = write(tmp_path / "c.py", "def main():\n    pass\nif __name__ == 'main':\n    main()\n")
    assert main_calls(wrong) == "wrong test"
    right = write(tmp_path / "d.py", "def main():\n    pass\nif __name__ == '__main__':\n"
                  "    main()\n")  # fmt: skip
    assert main_calls(right) == "called"
    assert main_calls(write(tmp_path / "e.py", "def main(:\n")) == "called"  # unreadable: no hint


def test_the_default_offered_for_an_undeclared_parameter() -> None:
    argv = ["node.py", "--ros-args", "-p", "rate:=2.5", "-p", "count:=3", "-p", "name:=x",
            "-p", "print_brightness:=true"]  # fmt: skip
    assert _param_default("rate", argv) == "0.0"
    assert _param_default("count", argv) == "0"
    assert _param_default("name", argv) == '""'
    assert _param_default("print_brightness", argv) == "False"
    assert _param_default("use_camera", []) == "False"
    assert _param_default("threshold", []) == "DEFAULT_VALUE"
    text = "Invalid access to undeclared parameter(s): "
    assert _undeclared_names(Exception(text + "print_brightness")) == ["print_brightness"]
    assert _undeclared_names(Exception(text + "['a', 'b']")) == ["a", "b"]


class FakeMessage:
    """Stands for a generated message class: fields and their ROS types."""

    def __init__(self, fields: dict[str, str], **values: Any) -> None:
        self._fields = fields
        for name, value in values.items():
            setattr(self, name, value)

    def get_fields_and_field_types(self) -> dict[str, str]:
        return self._fields


def test_the_wrong_fields_of_a_message() -> None:
    assert list(_bad_fields(FakeMessage({"data": "uint8"}, data=85.5))) == [
        ("data", "uint8", 85.5, "needs an int 0-255 (integer division: // instead of /, "
         "or int(...))"),
    ]  # fmt: skip
    assert list(_bad_fields(FakeMessage({"data": "uint8"}, data=300)))[0][3] == (
        "needs an int 0-255"
    )
    assert list(_bad_fields(FakeMessage({"data": "uint8"}, data=7))) == []
    header = FakeMessage({"frame_id": "string"}, frame_id=3)
    nested = FakeMessage({"header": "std_msgs/Header", "x": "double"}, header=header, x=1)
    assert [found[:2] for found in _bad_fields(nested)] == [("header.frame_id", "string")]
    assert list(_bad_fields(FakeMessage({"ok": "boolean"}, ok=1)))[0][3] == (
        "needs a bool (True/False)"
    )


def test_the_hint_a_node_left_in_its_log(tmp_path: Path) -> None:
    log = tmp_path / "node-1-stderr.log"
    log.write_text("Traceback...\nValueError: x\ncatkinpy: error: it broke\nhint: mend it\n")
    assert logged_hints(log) == ["catkinpy: error: it broke", "hint: mend it"]
    log.write_text("Traceback...\nValueError: x\n")
    assert logged_hints(log) == []
    assert logged_hints(tmp_path / "missing.log") == []


PROBE = """
import os, sys
print(repr(sys.argv))
print(os.getpid())
print(os.environ.get("PYTHONPATH", "<unset>"))
print(any("nodes/site" in entry for entry in sys.path))
print(sys.modules.get("sitecustomize").__name__ if "sitecustomize" in sys.modules else None)
print(repr(open("/proc/self/cmdline", "rb").read().split(b"\\0")[:-1]))
sys.exit(int(sys.argv[1]))
"""


def test_the_hooked_process_is_the_node_itself(tmp_path: Path) -> None:
    script = write(tmp_path / "node.py", PROBE)
    # The interpreter's own sitecustomize (here: one on the user's PYTHONPATH) still runs.
    own = tmp_path / "own"
    own.mkdir()
    write(own / "sitecustomize.py", "import builtins\nbuiltins.OWN_SITE_RAN = True\n")
    env = with_runtime_hints(node_environment({"PATH": "/usr/bin:/bin", "PYTHONPATH": str(own)}))
    assert env["PYTHONPATH"].split(":") == [HOOK_FOLDER, str(own)]
    child = subprocess.Popen([sys.executable, script, "3", "_x:=1"], env=env,
                             stdout=subprocess.PIPE, text=True)  # fmt: skip
    out, _ = child.communicate(timeout=30)
    assert child.returncode == 3
    argv, pid, pythonpath, hook_on_path, site_module, cmdline = out.splitlines()
    assert argv == repr([script, "3", "_x:=1"])
    assert int(pid) == child.pid
    # What `ps` shows: `python node.py ARGS`, as without the hook.
    assert cmdline == repr([sys.executable.encode(), script.encode(), b"3", b"_x:=1"])
    assert pythonpath == str(own)  # the node (and its children) see the user's own
    assert hook_on_path == "False"
    assert site_module == "sitecustomize"
    ran = subprocess.run([sys.executable, "-c", "import builtins; print(builtins.OWN_SITE_RAN)"],
                         env=env, capture_output=True, text=True, timeout=30)  # fmt: skip
    assert ran.stdout == "True\n", ran.stderr


def test_other_errors_and_ctrl_c_get_the_traceback_alone(tmp_path: Path) -> None:
    env = with_runtime_hints(node_environment({"PATH": "/usr/bin:/bin"}))
    for text, last in (("raise ValueError('mine')", "ValueError: mine"),
                       ("raise KeyboardInterrupt", "KeyboardInterrupt")):  # fmt: skip
        script = write(tmp_path / "node.py", "import rclpy\n" + text + "\n")
        done = subprocess.run([sys.executable, script], env=env, capture_output=True, text=True,
                              timeout=30)  # fmt: skip
        assert done.stderr.splitlines()[-1] == last
        assert "catkinpy:" not in done.stderr


def test_a_node_stopped_mid_print_leaves_no_cut_line(tmp_path: Path) -> None:
    # PYTHONUNBUFFERED (set for nodes) wrote "Brightness:", " ", "7" and "\n"
    # with a write() each: a node killed between them showed "Brightness:".
    env = with_runtime_hints(node_environment({"PATH": "/usr/bin:/bin"}))
    assert env["PYTHONUNBUFFERED"] == "1"
    script = write(tmp_path / "node.py", """
        import os, signal, sys
        print(sys.stdout.line_buffering, sys.stdout.write_through)
        print("Brightness:", 7)
        sys.stdout.write("Brightness:")  # a line not finished when the node is killed
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    done = subprocess.run([sys.executable, script], env=env, capture_output=True, text=True,
                          timeout=30)  # fmt: skip
    assert done.stdout == "True False\nBrightness: 7\n"


TYPE_SUPPORT_PROBE = """
import sys
from rclpy.type_support import check_for_type_support
from std_msgs.msg import String
check_for_type_support(String)  # what a publisher's creation does first
print("rosidl_parser.parser" in sys.modules)
import rosidl_generator_py
from rosidl_generator_py import generate_py
print(callable(generate_py) and rosidl_generator_py.import_type_support.__name__)
print("rosidl_parser.parser" in sys.modules)
try:
    rosidl_generator_py.no_such_name
except AttributeError as error:
    print(error)
"""


def test_a_node_loads_type_support_without_the_code_generator(tmp_path: Path) -> None:
    """rosidl_generator_py's generator (rosidl_parser, lark) loads only when
    asked for, not with every message type (40-60 ms of a node's start)."""
    script = write(tmp_path / "node.py", TYPE_SUPPORT_PROBE)
    env = with_runtime_hints(node_environment())
    ran = subprocess.run([sys.executable, script], env=env, capture_output=True, text=True,
                         timeout=60)  # fmt: skip
    assert ran.returncode == 0, ran.stderr
    assert ran.stdout.splitlines() == [
        "False",
        "import_type_support",
        "True",
        "module 'rosidl_generator_py' has no attribute 'no_such_name'",
    ]
    plain = subprocess.run([sys.executable, script], env=node_environment(),
                           capture_output=True, text=True, timeout=60)  # fmt: skip
    assert plain.stdout.splitlines()[0] == "True"  # what the hook saves
