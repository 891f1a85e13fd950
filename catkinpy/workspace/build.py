"""`catkinpy make`: check a workspace's packages and write its devel space.

The steps mirror catkin_make: discover the packages under src/, order them
topologically, check each (names, dependencies, node sources compile), then
write devel/ (see devel_space.py). Everything is checked before anything is
written, so a failing make leaves devel/ as it was. One make at a time holds
the workspace lock (build_lock.py); build/catkinpy_state.json makes an
unchanged package a no-op (build_state.py).

This module never prints: progress goes to a MakeReporter.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from catkinpy.errors import BuildError, WorkspaceError
from catkinpy.workspace.build_lock import build_lock
from catkinpy.workspace.build_state import (
    BuildState,
    environment_fingerprint,
    load_state,
    package_fingerprint,
    save_state,
)
from catkinpy.workspace.devel_space import RELAY_TEMPLATE, SETUP_TEMPLATES, DevelSettings
from catkinpy.workspace.model import TOPLEVEL_MARKER, Package, Workspace


@dataclass(frozen=True)
class MakeOptions:
    jobs: int | None = None  # None: one per CPU, like catkin_make's -jN
    pkgs: tuple[str, ...] = ()  # --pkg: only these
    only_pkg_with_deps: tuple[str, ...] = ()  # these and what they depend on
    force: bool = False  # check and write every package again


@dataclass(frozen=True)
class PackageResult:
    package: Package
    unchanged: bool
    relays: tuple[Path, ...]


@dataclass(frozen=True)
class MakeResult:
    workspace: Workspace
    packages: tuple[PackageResult, ...]
    seconds: float
    initialised: bool  # src/ got its toplevel marker during this make

    @property
    def unchanged(self) -> int:
        return sum(1 for result in self.packages if result.unchanged)


class MakeReporter(Protocol):
    """What `make` tells its caller while it runs (the CLI prints it)."""

    def waiting(self) -> None:
        """Another make holds the workspace lock; this one waits."""

    def order(self, packages: Sequence[Package]) -> None:
        """The packages about to be processed, in topological order."""

    def checked(self, package: Package, step: int, steps: int) -> None: ...

    def built(self, package: Package, step: int, steps: int, unchanged: bool) -> None: ...

    def note(self, text: str) -> None:
        """Something worth knowing that does not stop the build."""


class SilentReporter:
    def waiting(self) -> None:
        pass

    def order(self, packages: Sequence[Package]) -> None:
        pass

    def checked(self, package: Package, step: int, steps: int) -> None:
        pass

    def built(self, package: Package, step: int, steps: int, unchanged: bool) -> None:
        pass

    def note(self, text: str) -> None:
        pass


def _check_layout(workspace: Workspace) -> None:
    if not workspace.src.is_dir():
        raise WorkspaceError(
            f"{workspace.root} has no src/ folder",
            hint=f"create it with `mkdir -p {workspace.src}`, then create packages in it",
        )
    for folder in (workspace.build, workspace.devel):
        if folder.exists() and not folder.is_dir():
            raise BuildError(
                f"{folder} is a file, but make needs a folder there",
                hint=f"move or remove {folder}, then run make again",
            )


def _ensure_initialised(src: Path) -> bool:
    """Write src/CMakeLists.txt like catkin_make does for a fresh src/."""
    if (src / TOPLEVEL_MARKER).exists():
        return False
    from catkinpy.workspace.init import init_workspace

    return init_workspace(src).created


def _templates() -> list[Path]:
    from catkinpy.resources import templates_dir

    folder = templates_dir()
    return [folder / name for name in (*SETUP_TEMPLATES.values(), RELAY_TEMPLATE)]


def _select(ordered: list[Package], options: MakeOptions) -> list[Package]:
    if not options.pkgs and not options.only_pkg_with_deps:
        return ordered
    from catkinpy.workspace.ordering import select_packages

    chosen: dict[str, Package] = {}
    if options.only_pkg_with_deps:
        for pkg in select_packages(ordered, list(options.only_pkg_with_deps), True):
            chosen[pkg.name] = pkg
    if options.pkgs:
        for pkg in select_packages(ordered, list(options.pkgs), False):
            chosen[pkg.name] = pkg
    return [pkg for pkg in ordered if pkg.name in chosen]


def _known_names(packages: Sequence[Package]) -> set[str]:
    """Names a dependency may point at: the workspace, the bundled underlay
    and the ROS packages importable in this Python."""
    from catkinpy.workspace.validate import known_ros_packages

    known = set(known_ros_packages())
    known.update(pkg.name for pkg in packages)
    return known


def _check_sources(packages: Sequence[Package], jobs: int) -> list[str]:
    """Compile the node sources of `packages`, `jobs` at a time."""
    from catkinpy.workspace.validate import check_sources

    if jobs <= 1 or len(packages) <= 1:
        results = [check_sources(pkg) for pkg in packages]
    else:
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(max_workers=min(jobs, len(packages))) as pool:
            results = list(pool.map(check_sources, packages))
    return [problem for problems in results for problem in problems]


def _commented_notes(package: Package) -> list[str]:
    declared = {exe.name for exe in package.executables}
    return [
        f"{package.name}: add_executable({exe.name} ...) at "
        f"{package.path / 'CMakeLists.txt'}:{exe.line} is commented out; "
        f"uncomment it to get the node {exe.name}"
        for exe in package.commented_executables
        if exe.name not in declared
    ]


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
    _check_layout(workspace)
    with build_lock(workspace.build, on_wait=reporter.waiting):
        initialised = _ensure_initialised(workspace.src)
        if initialised:
            reporter.note(f"Initialised the workspace: wrote {workspace.src / TOPLEVEL_MARKER}")
        results = _make_locked(workspace, options, reporter, settings)
    return MakeResult(workspace, results, time.perf_counter() - started, initialised)


def _make_locked(
    workspace: Workspace, options: MakeOptions, reporter: MakeReporter, settings: DevelSettings
) -> tuple[PackageResult, ...]:
    from catkinpy.workspace.discovery import discover_packages
    from catkinpy.workspace.ordering import topological_order

    everything = topological_order(discover_packages(workspace.src))
    selected = _select(everything, options)
    reporter.order(selected)

    state = load_state(workspace.build)
    environment = environment_fingerprint(
        workspace.root,
        (settings.python, settings.catkinpy, settings.bin_dir),
        _templates(),
        (f"{pkg.name}={pkg.path}" for pkg in everything),
    )
    fingerprints = {pkg.name: package_fingerprint(pkg.path) for pkg in selected}
    share = workspace.devel / "share"
    changed = [
        pkg
        for pkg in selected
        if options.force
        or not state.is_unchanged(environment, pkg.name, fingerprints[pkg.name])
        or not (share / pkg.name / "package.xml").is_file()
    ]

    if changed:
        from catkinpy.workspace.validate import validate_packages

        validate_packages(changed, _known_names(everything))
        jobs = options.jobs if options.jobs is not None else (os.cpu_count() or 1)
        problems = _check_sources(changed, jobs)
        if problems:
            raise BuildError(
                f"{len(problems)} node source(s) do not compile",
                hint="fix the lines above, then run make again",
                details=problems,
            )
    steps = 2 * len(selected)
    for index, pkg in enumerate(selected, start=1):
        reporter.checked(pkg, index, steps)
        for text in _commented_notes(pkg):
            reporter.note(text)

    try:
        known = {pkg.name for pkg in everything}
        results = _write_devel(workspace, selected, changed, known, state, environment, settings)
    except OSError as error:
        where = error.filename or workspace.devel
        raise BuildError(
            f"cannot write the devel space: {where}: {error.strerror or error}",
            hint=f"check that you may write to {workspace.devel} (or remove it), "
            "then run make again",
        ) from error
    for index, result in enumerate(results, start=len(selected) + 1):
        reporter.built(result.package, index, steps, result.unchanged)

    new_state = BuildState(environment, {})
    if state.environment == environment:
        names = {pkg.name for pkg in everything}
        new_state.packages = {k: v for k, v in state.packages.items() if k in names}
    new_state.packages.update(fingerprints)
    save_state(workspace.build, new_state)
    return results


def _write_devel(
    workspace: Workspace,
    selected: list[Package],
    changed: list[Package],
    known: set[str],
    state: BuildState,
    environment: str,
    settings: DevelSettings,
) -> tuple[PackageResult, ...]:
    from catkinpy.workspace import devel_space

    setup_missing = any(not (workspace.devel / name).is_file() for name in SETUP_TEMPLATES)
    if state.environment != environment or setup_missing or changed:
        devel_space.write_setup_files(workspace, settings)
    # Marks the build space as catkin does, so nothing treats it as packages.
    ignore = workspace.build / "CATKIN_IGNORE"
    if not ignore.exists():
        ignore.touch()
    changed_names = {pkg.name for pkg in changed}
    results: list[PackageResult] = []
    for pkg in selected:
        lib = workspace.devel / "lib" / pkg.name
        if pkg.name in changed_names:
            relays = tuple(devel_space.write_package(workspace, pkg, settings))
            results.append(PackageResult(pkg, False, relays))
        else:
            relays = tuple(lib / exe.name for exe in pkg.executables)
            results.append(PackageResult(pkg, True, relays))
    share = workspace.devel / "share"
    present = {entry.name for entry in share.iterdir()} if share.is_dir() else set()
    devel_space.remove_packages(workspace, sorted((set(state.packages) | present) - known))
    return tuple(results)
