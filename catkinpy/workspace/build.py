"""`catkinpy make`: check a workspace's packages and write its devel space.

The steps mirror catkin_make: discover the packages under src/, order them
topologically, check each (names, dependencies, node sources compile), then
write devel/ (see devel_space.py). Everything is checked before anything is
written, so a failing make leaves devel/ as it was. One make at a time holds
the workspace lock (build_lock.py); build/catkinpy_state.json makes an
unchanged package a no-op (build_state.py).

This module never prints: progress goes to a MakeReporter (build_report.py,
whose names are re-exported here).
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from pathlib import Path

from catkinpy.errors import BuildError
from catkinpy.workspace.build_checks import (
    check_layout,
    check_sources_in_parallel,
    commented_notes,
    devel_complete,
    known_names,
    select,
)
from catkinpy.workspace.build_lock import build_lock
from catkinpy.workspace.build_report import (
    MakeOptions,
    MakeReporter,
    MakeResult,
    PackageResult,
    SilentReporter,
)
from catkinpy.workspace.build_state import (
    BuildState,
    PackageRecord,
    environment_fingerprint,
    load_state,
    package_fingerprint,
    save_state,
)
from catkinpy.workspace.devel_space import RELAY_TEMPLATE, SETUP_TEMPLATES, DevelSettings
from catkinpy.workspace.model import TOPLEVEL_MARKER, Package, Workspace
from catkinpy.workspace.package_folders import find_package_folders

__all__ = [
    "MakeOptions",
    "MakeReporter",
    "MakeResult",
    "PackageResult",
    "SilentReporter",
    "make_workspace",
]


def _ensure_initialised(src: Path) -> bool:
    """Write src/CMakeLists.txt like catkin_make does for a fresh src/."""
    if (src / TOPLEVEL_MARKER).exists():
        return False
    from catkinpy.workspace.init import init_workspace

    return init_workspace(src).created


def _generator_files() -> list[Path]:
    """The files the devel space is generated from: its templates and the
    list of shell functions (an edit to any of them rewrites devel/)."""
    from catkinpy import shell_functions
    from catkinpy.resources import templates_dir

    folder = templates_dir()
    templates = [folder / name for name in (*SETUP_TEMPLATES.values(), RELAY_TEMPLATE)]
    return [*templates, Path(shell_functions.__file__)]


def make_workspace(
    root: Path,
    options: MakeOptions | None = None,
    reporter: MakeReporter | None = None,
    settings: DevelSettings | None = None,
) -> MakeResult:
    """Check the packages of the workspace at `root` and write its devel
    space. Raises a CatkinpyError (and writes nothing to devel/) when a
    package has a problem."""
    options = options or MakeOptions()
    reporter = reporter or SilentReporter()
    settings = settings or DevelSettings.current()
    started = time.perf_counter()
    workspace = Workspace(Path(os.path.abspath(root)))
    check_layout(workspace)
    with build_lock(workspace.build, on_wait=reporter.waiting):
        initialised = _ensure_initialised(workspace.src)
        if initialised:
            reporter.note(f"Initialised the workspace: wrote {workspace.src / TOPLEVEL_MARKER}")
        results = _make_locked(workspace, options, reporter, settings)
    return MakeResult(workspace, results, time.perf_counter() - started, initialised)


def _make_locked(
    workspace: Workspace, options: MakeOptions, reporter: MakeReporter, settings: DevelSettings
) -> tuple[PackageResult, ...]:
    folders = find_package_folders(workspace.src)
    environment = environment_fingerprint(
        workspace.root,
        (settings.python, settings.catkinpy, settings.bin_dir),
        _generator_files(),
        folders,
    )
    state = load_state(workspace.build)
    # Each package's executables as the last make saw them: if its
    # CMakeLists.txt is unchanged, they still are.
    sources = {record.folder: record.sources for record in state.packages.values()}
    fingerprints = {
        str(folder): package_fingerprint(folder, sources.get(str(folder), ()))
        for folder in folders
    }
    if not (options.force or options.pkgs or options.only_pkg_with_deps):
        unchanged = _unchanged_workspace(workspace, state, environment, fingerprints)
        if unchanged is not None:
            reporter.order([result.name for result in unchanged])
            _report_checked(reporter, unchanged, state)
            _report_built(reporter, unchanged)
            return unchanged
    return _make_changed(workspace, options, reporter, settings, state, environment, fingerprints)


def _unchanged_workspace(
    workspace: Workspace, state: BuildState, environment: str, fingerprints: dict[str, str]
) -> tuple[PackageResult, ...] | None:
    """The results of a no-op make, or None when anything differs from the
    last make (without parsing a package: fingerprints and file checks)."""
    if state.environment != environment or len(state.packages) != len(fingerprints):
        return None
    if set(state.order) != set(state.packages):
        return None
    devel = workspace.devel
    if any(not (devel / name).is_file() for name in SETUP_TEMPLATES):
        return None
    results: list[PackageResult] = []
    for name in state.order:
        record = state.packages[name]
        if fingerprints.get(record.folder) != record.fingerprint:
            return None
        relays = tuple(devel / "lib" / name / exe for exe in record.executables)
        if not (devel / "share" / name / "package.xml").is_file():
            return None
        if any(not relay.is_file() for relay in relays):
            return None
        results.append(PackageResult(name, True, record.executables, relays))
    return tuple(results)


def _report_checked(
    reporter: MakeReporter, results: Sequence[PackageResult], state: BuildState
) -> None:
    steps = 2 * len(results)
    for index, result in enumerate(results, start=1):
        reporter.checked(result.name, index, steps)
        record = state.packages.get(result.name)
        for text in record.notes if record is not None else ():
            reporter.note(text)


def _report_built(reporter: MakeReporter, results: Sequence[PackageResult]) -> None:
    steps = 2 * len(results)
    for index, result in enumerate(results, start=len(results) + 1):
        reporter.built(result, index, steps)


def _make_changed(
    workspace: Workspace,
    options: MakeOptions,
    reporter: MakeReporter,
    settings: DevelSettings,
    state: BuildState,
    environment: str,
    fingerprints: dict[str, str],
) -> tuple[PackageResult, ...]:
    from catkinpy.workspace import devel_space
    from catkinpy.workspace.discovery import discover_packages
    from catkinpy.workspace.ordering import topological_order
    from catkinpy.workspace.validate import validate_packages

    everything = topological_order(discover_packages(workspace.src))
    selected = select(everything, options.pkgs, options.only_pkg_with_deps)
    reporter.order([pkg.name for pkg in selected])

    recorded = {record.folder: record.sources for record in state.packages.values()}

    def fingerprint(pkg: Package) -> str:
        sources = _sources(pkg)
        found = fingerprints.get(str(pkg.path))
        if found is not None and recorded.get(str(pkg.path), ()) == sources:
            return found
        return package_fingerprint(pkg.path, sources)

    changed = [
        pkg
        for pkg in selected
        if options.force
        or not state.is_unchanged(environment, pkg.name, fingerprint(pkg))
        or not devel_complete(workspace, pkg)
    ]
    # Names and dependencies of every selected package (cheap: a package may
    # lose a dependency without changing); node sources only where changed.
    validate_packages(selected, known_names(everything, workspace.src), sources=False)
    jobs = options.jobs if options.jobs is not None else (os.cpu_count() or 1)
    check_sources_in_parallel(changed, jobs)

    records = {
        pkg.name: PackageRecord(
            folder=str(pkg.path),
            fingerprint=fingerprint(pkg),
            executables=tuple(exe.name for exe in pkg.executables),
            sources=_sources(pkg),
            notes=tuple(commented_notes(pkg)),
        )
        for pkg in selected
    }
    new_state = BuildState(environment, [pkg.name for pkg in everything], {})
    if state.environment == environment:
        names = set(new_state.order)
        new_state.packages = {k: v for k, v in state.packages.items() if k in names}
    new_state.packages.update(records)

    changed_names = {pkg.name for pkg in changed}
    results = tuple(
        PackageResult(
            pkg.name,
            pkg.name not in changed_names,
            records[pkg.name].executables,
            tuple(workspace.devel / "lib" / pkg.name / exe.name for exe in pkg.executables),
        )
        for pkg in selected
    )
    _report_checked(reporter, results, new_state)
    # The setup files and relays depend on the environment only (and a relay
    # on its executable's source path): an edited package keeps them, so the
    # edit-and-make loop renders no template.
    same_environment = state.environment == environment and not options.force
    current_relays = {
        pkg.name
        for pkg in changed
        if same_environment
        and _same_relays(state.packages.get(pkg.name), records[pkg.name])
        and devel_complete(workspace, pkg)
    }
    try:
        devel_space.write_devel_space(
            workspace,
            changed,
            set(new_state.order),
            set(state.packages),
            not same_environment,
            current_relays,
            settings,
        )
    except OSError as error:
        raise _write_error(error, workspace.devel, "the devel space") from error
    _report_built(reporter, results)
    try:
        save_state(workspace.build, new_state)
    except OSError as error:
        raise _write_error(error, workspace.build, "the build space") from error
    return results


def _sources(pkg: Package) -> tuple[str, ...]:
    return tuple(str(exe.source.resolve()) for exe in pkg.executables)


def _same_relays(before: PackageRecord | None, now: PackageRecord) -> bool:
    return before is not None and (before.executables, before.sources) == (
        now.executables,
        now.sources,
    )


def _write_error(error: OSError, folder: Path, what: str) -> BuildError:
    # os.replace(tmp, target) names the target second.
    where = error.filename2 or error.filename or folder
    return BuildError(
        f"cannot write {what}: {where}: {error.strerror or error}",
        hint=f"check that you may write to {folder} (or remove it), then run make again",
    )
