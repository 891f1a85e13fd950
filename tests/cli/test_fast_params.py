"""Argument conversion without pydantic (catkinpy/cli/fast_params.py): the
same values and error messages as typer's own conversion."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import typer

from catkinpy.cli import fast_params

fast_params.install()

seen: dict[str, object] = {}
demo = typer.Typer(add_completion=False)


@demo.command()
def command(
    name: str = typer.Argument(...),
    rest: list[str] = typer.Argument(None),  # noqa: B008
    count: int = typer.Option(3, "-n", min=1, max=9),
    rate: float = typer.Option(1.5, "--rate"),
    where: Path | None = typer.Option(None, "--where"),  # noqa: B008
    tags: list[str] = typer.Option([], "--tag"),  # noqa: B008
    loud: bool = typer.Option(False, "--loud"),
) -> None:
    seen.update(name=name, rest=rest, count=count, rate=rate, where=where, tags=tags, loud=loud)


def _invoke(*args: str) -> tuple[int, str]:
    seen.clear()
    command = typer.main.get_command(demo)
    try:
        command.main(args=list(args), prog_name="demo", standalone_mode=False)
    except typer.Exit as done:
        return done.exit_code, ""
    except Exception as exc:  # click usage errors
        return int(getattr(exc, "exit_code", 1)), str(getattr(exc, "message", exc))
    return 0, ""


_UNPARSABLE = "unable to parse string as"


def test_values_are_converted() -> None:
    assert _invoke("x", "a", "b", "-n", "5", "--rate", "2", "--where", "/tmp/w", "--tag", "t",
                   "--tag", "u", "--loud") == (0, "")
    assert seen == {
        "name": "x", "rest": ["a", "b"], "count": 5, "rate": 2.0, "where": Path("/tmp/w"),
        "tags": ["t", "u"], "loud": True,
    }
    assert type(seen["rate"]) is float


def test_defaults() -> None:
    assert _invoke("x") == (0, "")
    assert seen["count"] == 3 and seen["where"] is None and seen["tags"] == []
    assert seen["rest"] in ([], (), None) and seen["loud"] is False


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["x", "-n", "two"], f"Input should be a valid integer, {_UNPARSABLE} an integer"),
        (["x", "-n", "0"], "Input should be greater than or equal to 1"),
        (["x", "-n", "10"], "Input should be less than or equal to 9"),
        (["x", "--rate", "fast"], f"Input should be a valid number, {_UNPARSABLE} a number"),
    ],
)
def test_bad_values_are_usage_errors(args: list[str], message: str) -> None:
    assert _invoke(*args) == (2, message)


def test_help_needs_no_pydantic() -> None:
    code = (
        "import sys\nfrom catkinpy.cli.app import run\n"
        "run(['make', '--help']); run(['shell-init', '--shell', 'sh'])\n"
        "print('pydantic' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "False"


_PARITY = """
import sys, typer
if sys.argv[1] == "fast":
    from catkinpy.cli import fast_params
    fast_params.install()
app = typer.Typer(add_completion=False)
@app.command()
def c(n: int = typer.Option(3, "-n", min=1), r: float = typer.Option(1.0, "-r")) -> None:
    print(n, r)
app(sys.argv[2:], prog_name="demo")
"""


@pytest.mark.parametrize("args", [["-n", "two"], ["-n", "0"], ["-r", "x"], ["-n", "4", "-r", "2"]])
def test_same_output_as_typer_with_pydantic(args: list[str]) -> None:
    def output(mode: str) -> tuple[int, str, str]:
        done = subprocess.run(
            [sys.executable, "-c", _PARITY, mode, *args], capture_output=True, text=True
        )
        return done.returncode, done.stdout, done.stderr

    assert output("fast") == output("typer")
