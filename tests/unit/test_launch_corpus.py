"""The launch corpus: for each case, catkinpy's `--dump-params` and `--nodes`
output equals what real roslaunch printed for it (recorded by
tests/launch_corpus/roslaunch_reference.py), and each file under errors/
fails with its expected `file:line` message and a hint."""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest

from catkinpy.errors import LaunchError
from catkinpy.launch import dump
from catkinpy.launch.loader import load_launch
from catkinpy.launch.plan import LaunchPlan, Node

CORPUS = Path(__file__).resolve().parent.parent / "launch_corpus"
ENVIRON = {"HOME": "/home/learner", "PATH": "/usr/bin:/bin"}
CASES = sorted(p.stem for p in (CORPUS / "cases").glob("*.launch"))
ERRORS = sorted(p.stem for p in (CORPUS / "errors").glob("*.launch"))


def find(package: str) -> Path:
    path = CORPUS / "pkgs" / package
    if not path.is_dir():
        raise LookupError(f"package {package} not found")
    return path


def load(folder: str, name: str) -> LaunchPlan:
    path = CORPUS / folder / f"{name}.launch"
    argv_file = path.with_suffix(".argv")
    args = argv_file.read_text().split() if argv_file.exists() else []
    return load_launch(path, args, find, environ=ENVIRON)


def expected(name: str) -> str:
    return (CORPUS / "expected" / name).read_text().replace("{corpus}", str(CORPUS))


def test_corpus_has_cases_and_errors() -> None:
    assert len(CASES) >= 14 and len(ERRORS) >= 25


@pytest.mark.parametrize("name", CASES)
def test_dump_params_matches_roslaunch(name: str) -> None:
    assert dump.dump_params(load("cases", name)) == expected(f"{name}.params")


@pytest.mark.parametrize("name", CASES)
def test_nodes_match_roslaunch(name: str) -> None:
    assert dump.node_list(load("cases", name)) == expected(f"{name}.nodes")


@pytest.mark.parametrize("name", ERRORS)
def test_error_message_names_file_and_line(name: str) -> None:
    with pytest.raises(LaunchError) as caught:
        load("errors", name)
    want = (CORPUS / "errors" / f"{name}.error").read_text().strip()
    assert caught.value.message == want.replace("{corpus}", str(CORPUS))
    assert caught.value.hint


def test_warnings_name_file_line_and_what() -> None:
    plan = load("cases", "warnings")
    where = CORPUS / "cases" / "warnings.launch"
    assert plan.warnings == [
        f"{where}:2: unknown <node> attribute 'colour', ignored",
        f"{where}:3: unrecognized <unknown_child> tag in <node>, ignored",
        f"{where}:5: unrecognized tag <mystery>, ignored",
        f"{where}:6: unknown <param> attribute 'typo', ignored",
    ]


def test_tutorial_gazebo_branch_includes_rosbot_not_astra() -> None:
    plan = load("cases", "tutorial_2_gazebo")
    files = [p.name for p in plan.files]
    assert "rosbot.launch" in files and "astra.launch" not in files
    default = load("cases", "tutorial_2")
    assert "astra.launch" in [p.name for p in default.files]


def ros1_command_line(plan: LaunchPlan, node: Node) -> str:
    """The line roslaunch's `--args NODE` prints for `node`, from the plan's
    fields: its env (ROS_NAMESPACE first), launch-prefix, PROGRAM, args,
    remaps and `__name:=` (catkinpy's --args prints its own command instead)."""
    env = {"ROS_NAMESPACE": node.namespace.rstrip("/")} if node.namespace != "/" else {}
    env.update(node.env)
    words = [f'{k}="{v}"' for k, v in env.items() if ENVIRON.get(k) != v]
    words += shlex.split(node.launch_prefix or "")
    words += ["PROGRAM", *shlex.split(node.args)]
    words += [f"{source}:={target}" for source, target in node.remaps]
    return " ".join([*words, f"__name:={node.name}"]) + "\n"


@pytest.mark.parametrize("name", CASES)
def test_node_fields_match_roslaunch_args(name: str) -> None:
    """What roslaunch's `--args NODE` printed (environment, launch-prefix,
    args, remaps, name; the executable recorded as PROGRAM) is what the plan
    holds for each node."""
    plan = load("cases", name)
    lines = expected(f"{name}.args").splitlines(keepends=True)
    assert len(lines) == len(plan.nodes)
    for line in lines:
        node, want = line.split("\t", 1)
        assert ros1_command_line(plan, plan.find_node(node)) == want
