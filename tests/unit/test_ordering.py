"""Topological order (alphabetical among equals), cycles, package selection."""

from __future__ import annotations

from pathlib import Path

import pytest

from catkinpy.errors import BuildError
from catkinpy.workspace.discovery import discover_packages
from catkinpy.workspace.model import Dependency, Package, PackageManifest, Person
from catkinpy.workspace.ordering import select_packages, topological_order
from tests.support.trees import make_tree, package_files


def package(name: str, *deps: str, tag: str = "depend") -> Package:
    manifest = PackageManifest(
        path=Path(f"src/{name}/package.xml"),
        format=2,
        name=name,
        version="0.1.0",
        description=name,
        maintainers=(Person("Me", "me@example.com"),),
        licenses=("BSD",),
        dependencies=tuple(Dependency(dep, tag, 10 + index) for index, dep in enumerate(deps)),
    )
    return Package(manifest=manifest, path=Path(f"src/{name}"))


def order(*packages: Package) -> list[str]:
    return [pkg.name for pkg in topological_order(packages)]


def test_independent_packages_are_alphabetical() -> None:
    assert order(package("c"), package("a"), package("b")) == ["a", "b", "c"]


def test_dependencies_come_first_and_ready_ones_alphabetically() -> None:
    # b and z are ready at once; a waits for z, c for a.
    packages = (package("a", "z"), package("b"), package("z", "rclpy"), package("c", "a"))
    assert order(*packages) == ["b", "z", "a", "c"]


def test_one_alphabetical_pick_at_each_step_like_catkin() -> None:
    # After b, both a (was waiting for b) and c are ready: a goes first.
    # catkin_pkg.topological_order gives the same for this workspace.
    packages = (package("a", "b"), package("b"), package("c"), package("d", "c", "a"))
    assert order(*packages) == ["b", "a", "c", "d"]


def test_outside_and_doc_dependencies_do_not_order() -> None:
    packages = (package("a", "b", tag="doc_depend"), package("b", "a", "std_msgs"))
    assert order(*packages) == ["a", "b"]


def test_cycle_is_named_with_the_lines_of_its_tags() -> None:
    packages = (package("c", "a"), package("a", "b"), package("b", "c"), package("d", "a"))
    with pytest.raises(BuildError) as info:
        topological_order(packages)
    assert info.value.message == "dependency cycle: a -> b -> c -> a"
    assert info.value.details == [
        "src/a/package.xml:10: a depends on b (<depend>)",
        "src/b/package.xml:10: b depends on c (<depend>)",
        "src/c/package.xml:10: c depends on a (<depend>)",
    ]
    assert info.value.hint is not None and "remove one" in info.value.hint


def test_cycle_of_two_next_to_good_packages() -> None:
    packages = (package("ok"), package("y", "ok", "x"), package("x", "y"))
    with pytest.raises(BuildError, match=r"^dependency cycle: x -> y -> x$"):
        topological_order(packages)


def test_order_of_discovered_packages(tmp_path: Path) -> None:
    src = make_tree(
        tmp_path / "src",
        {
            **package_files("tutorial_pkg", depends=["rclpy", "helpers"]),
            **package_files("helpers", depends=["std_msgs"]),
            **package_files("another"),
        },
    )
    assert [pkg.name for pkg in topological_order(discover_packages(src))] == [
        "another",
        "helpers",
        "tutorial_pkg",
    ]


WORKSPACE = (
    package("app", "lib", "rclpy"),
    package("lib", "base"),
    package("base"),
    package("other"),
)


def test_select_only_the_named_packages() -> None:
    assert [pkg.name for pkg in select_packages(WORKSPACE, ["app"], False)] == ["app"]


def test_select_with_dependencies_keeps_the_given_order() -> None:
    ordered = topological_order(WORKSPACE)
    chosen = select_packages(ordered, ["app"], True)
    assert [pkg.name for pkg in chosen] == ["base", "lib", "app"]
    assert [pkg.name for pkg in select_packages(ordered, ["lib", "other"], True)] == [
        "base",
        "lib",
        "other",
    ]


def test_unknown_name_suggests_close_matches() -> None:
    with pytest.raises(BuildError) as info:
        select_packages(WORKSPACE, ["ap", "app"], False)
    assert info.value.message == "no package named 'ap' in the workspace"
    assert info.value.hint == (
        "did you mean app? the workspace's packages are: app, base, lib, other"
    )


def test_several_unknown_names_are_all_named() -> None:
    with pytest.raises(BuildError) as info:
        select_packages(WORKSPACE, ["nope", "zzz"], True)
    assert info.value.message == "no packages named 'nope', 'zzz' in the workspace"
    assert info.value.hint == "the workspace's packages are: app, base, lib, other"
