"""Building workspace trees for tests: files from a dict, and minimal
package.xml / CMakeLists.txt texts."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path


def make_tree(root: Path, files: Mapping[str, str | bytes]) -> Path:
    """Write every `relative/path: content` of `files` under `root`; a
    content of "" for a path ending in "/" makes an empty folder."""
    for relative, content in files.items():
        path = root / relative
        if relative.endswith("/"):
            path.mkdir(parents=True, exist_ok=True)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
    return root


def package_xml(
    name: str,
    depends: Iterable[str] = (),
    *,
    package_format: int = 2,
    tag: str = "depend",
    version: str = "0.1.0",
) -> str:
    """A valid package.xml; every dependency on its own line, after line 8."""
    deps = "".join(f"  <{tag}>{dep}</{tag}>\n" for dep in depends)
    return (
        '<?xml version="1.0"?>\n'
        f'<package format="{package_format}">\n'
        f"  <name>{name}</name>\n"
        f"  <version>{version}</version>\n"
        f"  <description>The {name} package</description>\n"
        '  <maintainer email="learner@example.com">Learner</maintainer>\n'
        "  <license>BSD</license>\n"
        "  <buildtool_depend>catkin</buildtool_depend>\n"
        f"{deps}"
        "</package>\n"
    )


def cmake_lists(project: str, executables: Mapping[str, str] = {}) -> str:  # noqa: B006
    """A CMakeLists.txt with `add_executable(NAME SOURCE)` per entry (line 3 on)."""
    lines = ["cmake_minimum_required(VERSION 3.0.2)", f"project({project})"]
    lines += [f"add_executable({name} {source})" for name, source in executables.items()]
    return "\n".join(lines) + "\n"


def node_source(message: str = "hello") -> str:
    return f"print({message!r})\n"


def package_files(
    folder: str,
    name: str | None = None,
    depends: Iterable[str] = (),
    executables: Mapping[str, str] = {},  # noqa: B006
) -> dict[str, str]:
    """package.xml, CMakeLists.txt and a source per executable, under `folder`."""
    name = name or folder.rstrip("/").rsplit("/", 1)[-1]
    files = {
        f"{folder}/package.xml": package_xml(name, depends),
        f"{folder}/CMakeLists.txt": cmake_lists(name, executables),
    }
    for source in executables.values():
        files[f"{folder}/{source}"] = node_source()
    return files
