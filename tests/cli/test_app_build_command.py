"""cli/app.py builds only the command being run (typer builds every
command's parameters up front), and registers the command modules once."""

from __future__ import annotations

import pytest

from catkinpy.cli import app


def test_only_the_invoked_command_is_built() -> None:
    app.register_all()
    assert set(app._build_command(["make", "-j", "2"]).commands) == {"make"}
    assert set(app._build_command(["--debug", "shell-init"]).commands) == {"shell-init"}


@pytest.mark.parametrize("argv", [[], ["--help"], ["no_such_command"]])
def test_help_and_unknown_commands_get_every_command(argv: list[str]) -> None:
    app.register_all()
    names = set(app._build_command(argv).commands)
    assert {"make", "shell-init", "init_workspace", "create_pkg"} <= names


def test_registering_twice_adds_nothing(capsys: pytest.CaptureFixture[str]) -> None:
    app.run(["shell-init"])
    count = len(app.app.registered_commands), len(app.app.registered_groups)
    app.run(["shell-init"])
    capsys.readouterr()
    assert (len(app.app.registered_commands), len(app.app.registered_groups)) == count
