"""docs/commands.md is what the CLI's own --help texts say, command by command."""

from __future__ import annotations

import subprocess
import sys

from catkinpy.cli.reference import reference
from tests.conftest import REPO


def test_command_reference_is_current() -> None:
    page = (REPO / "docs" / "commands.md").read_text(encoding="utf-8")
    assert page == reference(), "run: python -m catkinpy.cli.reference > docs/commands.md"


def test_every_command_is_in_the_reference_with_an_example() -> None:
    page = reference()
    for command in ("init_workspace", "create_pkg", "make", "run", "launch", "node list",
                    "topic echo", "service call", "param set", "msg show", "graph",
                    "tutorial check", "shell-init", "find", "list"):
        assert f"\n## catkinpy {command}\n" in page, command
    for section in page.split("\n## ")[1:]:
        title = section.splitlines()[0]
        if "COMMAND [ARGS]" not in section:  # groups list their commands instead
            assert "Example" in section, f"catkinpy {title} --help shows no example"


def test_reference_matches_real_help_output() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "catkinpy", "topic", "echo", "--help"],
        capture_output=True, text=True, env={"COLUMNS": "80", "PATH": "/usr/bin:/bin"},
    )  # fmt: skip
    assert done.returncode == 0
    assert done.stdout.strip() in reference()
