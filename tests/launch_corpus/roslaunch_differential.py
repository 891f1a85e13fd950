"""Differential fuzzing against real roslaunch (a maintainer tool, not a test).

    python tests/launch_corpus/roslaunch_differential.py [SEED] [COUNT]

Writes COUNT random launch files (params with every typing case, args with
default/value/none, groups, nodes with private params/remaps/env, rosparam,
includes with args and pass_all_args, if/unless), loads each with Debian's
roslaunch (`--dump-params`, `--nodes`) and with catkinpy, and prints every
file where they disagree: one loads and the other refuses, or the outputs
differ. Needs `apt-get install python3-roslaunch`.
"""

from __future__ import annotations

import random
import subprocess
import sys
import tempfile
from pathlib import Path

CORPUS = Path(__file__).resolve().parent
sys.path.insert(0, str(CORPUS.parent.parent))

from catkinpy.errors import LaunchError  # noqa: E402
from catkinpy.launch import dump  # noqa: E402
from catkinpy.launch.loader import load_launch  # noqa: E402

ENV = {
    "PATH": "/usr/bin:/bin",
    "HOME": "/home/learner",
    "ROS_PACKAGE_PATH": str(CORPUS / "pkgs"),
    "ROS_MASTER_URI": "http://localhost:11311/",
    "LANG": "C.UTF-8",
}
ARGS = ["a", "b", "c"]
VALUES = ["1", "1.5", "true", "x", "$(arg a)", "$(arg b)", "", " 2 ", "1_0", "False",
          "$(eval 1+1)", "$(optenv NOPE z)", "~", "[1,2]"]
INCLUDED = {
    "inc1.launch": '<launch><arg name="a" default="ia"/><param name="ip" value="$(arg a)"/>'
                   '<node pkg="demo_pkg" type="talker" name="in1"/></launch>',
    "inc2.launch": '<launch><arg name="b"/><param name="~pp" value="1"/>'
                   '<node pkg="demo_pkg" type="talker" name="in2">'
                   '<param name="b" value="$(arg b)"/></node></launch>',
}


class Generator:
    def __init__(self, seed: int, folder: Path) -> None:
        self.rnd = random.Random(seed)
        self.folder = folder

    def pick(self, items: list[str]) -> str:
        return self.rnd.choice(items)

    def condition(self) -> str:
        if self.rnd.random() < 0.7:
            return ""
        word = self.pick(["if", "unless"])
        return f' {word}="{self.pick(["true", "false", "1", "0", "$(arg c)"])}"'

    def element(self, depth: int, in_node: bool = False) -> str:
        if in_node:
            kind = self.pick(["param", "rosparam", "remap", "env"])
        elif depth < 3:
            kind = self.pick(["param", "param", "rosparam", "arg", "group", "node", "node",
                              "remap", "env", "include"])
        else:
            kind = self.pick(["param", "arg", "node"])
        cond = self.condition()
        if kind == "param":
            typed = self.pick(["", ' type="str"', ' type="int"', ' type="yaml"', ' type="bool"'])
            typed = typed if self.rnd.random() < 0.2 else ""
            name = self.pick(["p", "q", "~r", "/abs", "ns/s", "~t"])
            return f'<param name="{name}" value="{self.pick(VALUES)}"{typed}{cond}/>'
        if kind == "rosparam":
            body = self.pick(["{a: 1, b: {c: 2}}", "[1, 2]", "x: $(arg a)", "", "k: v"])
            attrs = self.pick(["", ' param="rp"', ' ns="rns"'])
            attrs += self.pick(["", ' subst_value="true"'])
            return f"<rosparam{attrs}{cond}>{body}</rosparam>"
        if kind == "arg":
            value = self.pick([f' default="{self.pick(VALUES)}"', f' value="{self.pick(VALUES)}"',
                               ""])
            return f'<arg name="{self.pick(ARGS)}"{value}{cond}/>'
        if kind == "group":
            kids = "".join(self.element(depth + 1) for _ in range(self.rnd.randint(0, 3)))
            ns = self.pick(["", ' ns="g"', ' ns="/h"'])
            return f"<group{ns}{cond}>{kids}</group>"
        if kind == "node":
            kids = "".join(self.element(depth + 1, True) for _ in range(self.rnd.randint(0, 3)))
            name = self.pick(["n1", "n2", "n3", "n4", "n5", "n6"])
            ns = self.pick(["", "", ' ns="sub"'])
            return f'<node pkg="demo_pkg" type="talker" name="{name}"{ns}{cond}>{kids}</node>'
        if kind == "remap":
            return f'<remap from="{self.pick(["x", "/y"])}" to="{self.pick(["z", "/w"])}"{cond}/>'
        if kind == "env":
            return f'<env name="E{self.rnd.randint(1, 2)}" value="{self.pick(["1", "2"])}"{cond}/>'
        passed = "".join(f'<arg name="{self.pick(ARGS)}" value="{self.pick(VALUES)}"/>'
                         for _ in range(self.rnd.randint(0, 2)))
        extra = ' pass_all_args="true"' if self.rnd.random() < 0.3 else ""
        extra += self.pick(["", ' ns="inc"'])
        target = self.folder / f"inc{self.rnd.randint(1, 2)}.launch"
        return f'<include file="{target}"{extra}{cond}>{passed}</include>'

    def launch_file(self) -> str:
        body = "".join(self.element(0) for _ in range(self.rnd.randint(1, 7)))
        return f"<launch>{body}</launch>"


def find(package: str) -> Path:
    path = CORPUS / "pkgs" / package
    if not path.is_dir():
        raise LookupError(package)
    return path


def roslaunch(option: str, path: Path, args: list[str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["/usr/bin/roslaunch", option, str(path), *args], env=ENV,
                          capture_output=True, text=True, timeout=60, check=False)


def main() -> int:
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 0
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    folder = Path(tempfile.mkdtemp(prefix="launch-diff-"))
    for name, text in INCLUDED.items():
        (folder / name).write_text(text)
    gen = Generator(seed, folder)
    loaded = disagree = 0
    for index in range(count):
        path = folder / f"case{index}.launch"
        path.write_text(gen.launch_file())
        args = [f"{n}:={gen.pick(['v', '1'])}" for n in ARGS if gen.rnd.random() < 0.3]
        params, nodes = roslaunch("--dump-params", path, args), roslaunch("--nodes", path, args)
        theirs_ok = bool(params.stdout) and not params.stderr.strip() and nodes.returncode == 0
        try:
            plan = load_launch(path, args, find, environ=ENV)
            ours: tuple[str, str] | str = (dump.dump_params(plan), dump.node_list(plan))
        except LaunchError as error:
            ours = error.message
        ours_ok = isinstance(ours, tuple)
        if theirs_ok != ours_ok or (ours_ok and ours != (params.stdout, nodes.stdout)):
            disagree += 1
            print(f"=== {path} {args}\n{path.read_text()}\nroslaunch: {params.stdout}"
                  f"{params.stderr[-300:]}{nodes.stdout}\ncatkinpy: {ours}")
        loaded += theirs_ok and ours_ok
    print(f"{count} files: {count - disagree} agree ({loaded} loaded by both), "
          f"{disagree} disagree")
    return 1 if disagree else 0


if __name__ == "__main__":
    sys.exit(main())
