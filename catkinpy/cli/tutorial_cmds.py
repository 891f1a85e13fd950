"""`catkinpy tutorial list / show / apply / check / watch / next`: the
"Creating nodes" tutorial step by step, with a self-check for every step."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import typer

if TYPE_CHECKING:
    from catkinpy.tutorial.apply import FileChange
    from catkinpy.tutorial.checker import Checker
    from catkinpy.tutorial.progress import StepProgress
    from catkinpy.tutorial.result import CheckResult
    from catkinpy.tutorial.steps import Step

app = typer.Typer(
    name="tutorial",
    help=(
        "Follow the \"Creating nodes\" tutorial step by step: read a step, let catkinpy "
        "write its files, and check what you wrote against the simulated camera.\n\n"
        "Example: catkinpy tutorial show 3"
    ),
    no_args_is_help=True,
    add_completion=False,
    rich_markup_mode=None,
)

STEP_HELP = "A step: its number (3, 03) or name (03_first_node, first_node)."
SEPARATOR = "-" * 60


def _steps() -> list[Step]:
    from catkinpy.tutorial.steps import load_steps

    return load_steps()


def _step(query: str) -> tuple[Step, list[Step]]:
    from catkinpy.tutorial.steps import find_step

    steps = _steps()
    return find_step(query, steps), steps


def _workspace() -> Path:
    from catkinpy.tutorial.apply import workspace_for

    return workspace_for(Path.cwd(), os.environ)


def _check(
    step: Step, workspace: Path, show: bool = False, checker: Checker | None = None
) -> list[CheckResult]:
    """Run the step's checks and remember their results; with `show`,
    print them as soon as they are known (before the check's processes stop);
    with `checker`, in the processes it keeps for several steps."""
    from catkinpy.tutorial.checks import run_checks
    from catkinpy.tutorial.progress import store_results

    def shown(results: list[CheckResult]) -> None:
        _print_results(step, results)
        sys.stdout.flush()

    results = run_checks(step, workspace, on_results=shown if show else None, checker=checker)
    store_results(workspace, step, results)
    return results


def _passed(results: list[CheckResult]) -> bool:
    return all(result.ok for result in results)


def _print_results(step: Step, results: list[CheckResult]) -> None:
    for result in results:
        if result.ok:
            typer.echo(f"✓ {result.label}")
            if result.tip:
                typer.echo(f"  tip: {result.tip}")
        else:
            typer.echo(f"✗ {result.label}")
            if result.hint:
                typer.echo(f"  hint: {result.hint}")
    failed = sum(1 for result in results if not result.ok)
    if failed:
        typer.echo(f"{failed} of {len(results)} checks of step {step.id} do not pass yet.")
    else:
        typer.echo(f"Step {step.id} done: all {len(results)} checks pass.")


def _listed(step: Step, workspace: Path, check: bool, checker: Checker) -> StepProgress:
    """What `tutorial list` shows of the step (checked first with `check`
    when it is not checked since the last change)."""
    from catkinpy.tutorial.progress import step_progress

    progress = step_progress(workspace, step)
    if not progress.fresh and check:
        _check(step, workspace, checker=checker)
        progress = step_progress(workspace, step)
    return progress


def _how_to_start(step: Step) -> str:
    return (
        f"  read it:         catkinpy tutorial show {step.number}\n"
        f"  or let catkinpy write its files: catkinpy tutorial apply {step.number}\n"
        f"  then check it:   catkinpy tutorial check {step.number}"
    )


@app.command("list")
def tutorial_list(
    check: bool = typer.Option(False, "--check", help="Run the checks of unchecked steps."),
) -> None:
    """List the steps: ✓ passes, ✗ does not pass yet, · not checked since the last change.

    Example: catkinpy tutorial list --check
    """
    from catkinpy.tutorial.checker import Checker
    from catkinpy.tutorial.progress import changed_note, current_step, step_progress

    workspace = _workspace()
    steps = _steps()
    typer.echo(f"Tutorial steps (workspace {workspace}):")
    unchecked = 0
    current = current_step(workspace, steps)
    stale = [step for step in steps if check and not step_progress(workspace, step).fresh]
    with Checker(workspace, steps=stale) as checker:  # the steps checked share its processes
        for step in steps:
            progress = _listed(step, workspace, check, checker)
            if progress.results is None:
                mark, note = "·", "  (not checked yet)"
                unchecked += 1
            elif not progress.fresh:
                mark, note = "·", "  " + changed_note(progress)
                unchecked += 1
            else:
                mark, note = ("✓", "") if progress.passed else ("✗", "")
            typer.echo(f"{mark} {step.id:<20} {step.title}{note}")
    if not (current is steps[-1] and step_progress(workspace, current).passed):
        typer.echo(
            f"Current step: {current.id} (`catkinpy tutorial check` checks it, "
            "`catkinpy tutorial watch` on every save)"
        )
    if unchecked:
        typer.echo(f"{unchecked} step(s) not checked: catkinpy tutorial list --check runs them.")


@app.command("show")
def tutorial_show(step: str = typer.Argument(..., metavar="STEP", help=STEP_HELP)) -> None:
    """Show the text of a step, with its node source and launch files.

    Example: catkinpy tutorial show 03_first_node
    """
    from catkinpy.tutorial.steps import render_text

    chosen, steps = _step(step)
    typer.echo(render_text(chosen, steps).rstrip("\n"))


def _decide(change: FileChange, answer: bool | None) -> bool:
    typer.echo(f"You changed {change.path}; the step's version differs:")
    typer.echo(change.diff.rstrip("\n"))
    if answer is not None:
        typer.echo("Replacing it (--yes)." if answer else "Keeping yours (--no).")
        return answer
    if not sys.stdin.isatty():
        typer.echo("Keeping yours (no terminal to ask; use --yes to replace it).")
        return False
    return typer.confirm(f"Replace {change.path} with the step's version?", default=False)


@app.command("apply")
def tutorial_apply(
    step: str = typer.Argument(..., metavar="STEP", help=STEP_HELP),
    yes: bool = typer.Option(False, "--yes", "-y", help="Replace files you changed."),
    no: bool = typer.Option(False, "--no", "-n", help="Keep files you changed."),
) -> None:
    """Write a step's files into your workspace (asks before replacing a file you changed).

    Example: catkinpy tutorial apply 4 --yes
    """
    from catkinpy.errors import UsageError
    from catkinpy.tutorial.apply import apply_step

    if yes and no:
        raise UsageError("give --yes or --no, not both")
    chosen, steps = _step(step)
    answer = True if yes else False if no else None
    result = apply_step(chosen, steps, _workspace(), lambda change: _decide(change, answer))
    for created in result.created:
        typer.echo(f"Created {created}")
    for path in result.written:
        typer.echo(f"Wrote {path}")
    for path in result.kept:
        typer.echo(f"Kept your {path}")
    for path, line in result.dependencies:
        typer.echo(f"Added {line} to {path}")
    if result.uncommented is not None:
        typer.echo(f"Uncommented add_executable in {result.uncommented}")
    if result.kept:
        typer.echo(
            f"Kept your version of {len(result.kept)} file(s); "
            f"`catkinpy tutorial apply {chosen.number} --yes` replaces them."
        )
    elif not (result.created or result.written or result.uncommented or result.dependencies):
        typer.echo(f"Nothing to change: your workspace already has step {chosen.id}'s files.")
    typer.echo(f"Next: catkinpy tutorial check {chosen.number}")


def _chosen_or_current(step: str | None, workspace: Path) -> Step:
    """The step named, else the current one (the one after the furthest passed)."""
    from catkinpy.tutorial.progress import current_step

    return _step(step)[0] if step is not None else current_step(workspace, _steps())


CURRENT_HELP = STEP_HELP + " Default: the current step (after the last one that passed)."


@app.command("check")
def tutorial_check(
    step: str | None = typer.Argument(None, metavar="[STEP]", help=CURRENT_HELP),
) -> None:
    """Build and run what you wrote for a step and say what works (exit 1 if something does not).

    Example: catkinpy tutorial check 5
    """
    workspace = _workspace()
    chosen = _chosen_or_current(step, workspace)
    typer.echo(f"Checking step {chosen.id}: {chosen.title} (workspace {workspace})")
    if any(check.runtime for check in chosen.spec.checks):
        typer.echo("(building, then running your node with the simulated camera: a few seconds)")
    if not _passed(_check(chosen, workspace, show=True)):
        raise typer.Exit(1)


def _first_open_step(workspace: Path) -> Step | None:
    """The first step whose check does not pass (remembered results first;
    steps not checked since the last change are checked), or None when all pass."""
    from catkinpy.tutorial.checker import Checker
    from catkinpy.tutorial.progress import step_progress

    steps = _steps()
    stale = [step for step in steps if not step_progress(workspace, step).fresh]
    with Checker(workspace, steps=stale) as checker:  # the steps checked share its processes
        for step in steps:
            progress = step_progress(workspace, step)
            results = progress.results if progress.fresh else None
            if results is None:
                typer.echo(f"Checking {step.id} ...", nl=False)
                results = _check(step, workspace, checker=checker)
                typer.echo(" ✓" if all(result.ok for result in results) else " ✗")
            if not all(result.ok for result in results):
                return step
    return None


@app.command("watch")
def tutorial_watch(
    step: str | None = typer.Argument(None, metavar="[STEP]", help=CURRENT_HELP),
) -> None:
    """Check a step again every time you save a file under src/, until Ctrl-C.
    Without a step it follows the current one: once it passes, the next.

    Example: catkinpy tutorial watch 4
    """
    from catkinpy.tutorial.watch import snapshot, wait_for_change

    workspace = _workspace()
    chosen = _chosen_or_current(step, workspace)
    following = "" if step is not None else ", then the steps after it"
    typer.echo(f"Watching {workspace / 'src'} for step {chosen.id}{following} (Ctrl-C to stop)")
    try:
        state = snapshot(workspace / "src")
        while True:
            chosen = _chosen_or_current(step, workspace)
            typer.echo(SEPARATOR)
            _check(chosen, workspace, show=True)
            typer.echo("Waiting for a change...")
            state = wait_for_change(workspace / "src", state)
    except KeyboardInterrupt:
        typer.echo("Stopped watching.")


@app.command("next")
def tutorial_next() -> None:
    """Show the first step that does not pass yet, and how to start it.

    Example: catkinpy tutorial next
    """
    workspace = _workspace()
    step = _first_open_step(workspace)
    if step is None:
        typer.echo("Every step passes: you have finished the tutorial.")
        return
    typer.echo(f"Next step: {step.id}: {step.title}")
    typer.echo(_how_to_start(step))


def register(root: typer.Typer) -> None:
    root.add_typer(app, name="tutorial")
