"""The launch corpus: for each case, catkinpy's `--dump-params` and `--nodes`
output equals what real roslaunch printed for it (recorded by
tests/launch_corpus/roslaunch_reference.py), and each file under errors/
fails with its expected `file:line` message and a hint."""

from __future__ import annotations

from pathlib import Path

import pytest

from catkinpy.errors import LaunchError
from catkinpy.launch import dump
from catkinpy.launch.loader import load_launch
from catkinpy.launch.plan import LaunchPlan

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


@pytest.mark.parametrize("name", CASES)
def test_args_of_every_node_match_roslaunch(name: str) -> None:
    """`--args NODE`: environment, launch-prefix, args, remaps, __name, as
    roslaunch printed them (its executable path recorded as PROGRAM)."""
    plan = load("cases", name)
    lines = expected(f"{name}.args").splitlines(keepends=True)
    assert len(lines) == len(plan.nodes)
    for line in lines:
        node, want = line.split("\t", 1)
        assert dump.node_args(plan, node, lambda n: ["PROGRAM"], ENVIRON) == want
