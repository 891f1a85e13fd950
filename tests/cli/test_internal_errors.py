"""A bug inside catkinpy still follows the error contract (no traceback
unless --debug)."""

from __future__ import annotations

import pytest

from catkinpy.cli import app as cli_app
from catkinpy.workspace import model


def _boom(start: object) -> object:
    raise ZeroDivisionError("division by zero")


def test_unexpected_exception_is_two_lines(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(model, "find_workspace_root", _boom)  # make imports it when it runs
    code = cli_app.run(["make"])
    out, err = capsys.readouterr()
    assert code == 1 and out == ""
    assert err.splitlines() == [
        "catkinpy make: error: internal error: ZeroDivisionError: division by zero",
        "hint: run the command again with --debug (catkinpy --debug ...) and report the "
        "traceback",
    ]
    with pytest.raises(ZeroDivisionError):
        cli_app.run(["--debug", "make"])
