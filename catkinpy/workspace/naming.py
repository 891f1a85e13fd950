"""Names and versions of packages and nodes: REP 144 package names (with a
suggested fix for a bad one), node names, X.Y.Z versions, emails. One rule
each, shared by create_pkg (what it writes) and make (what it accepts)."""

from __future__ import annotations

import re

from catkinpy.errors import PackageError

# REP 144: lower case letters, digits and underscores, starting with a letter.
PACKAGE_NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
PACKAGE_NAME_RULE = (
    "REP 144 names are lower case letters, digits and underscores, starting with a letter"
)


def rep144_problem(name: str) -> str | None:
    """What is wrong with package name `name` under REP 144, or None."""
    if PACKAGE_NAME_RE.match(name):
        return None
    return (
        f"package name '{name}' does not follow REP 144 (lowercase letters, digits and '_', "
        "starting with a letter)"
    )


NODE_NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
VERSION_RE = re.compile(r"^(0|[1-9][0-9]*)\.(0|[1-9][0-9]*)\.(0|[1-9][0-9]*)$")
# catkin_pkg's email rule: what create_pkg writes, make must accept.
EMAIL_RE = re.compile(
    r"^[-a-zA-Z0-9_%+]+(\.[-a-zA-Z0-9_%+]+)*@[-a-zA-Z0-9%]+(\.[-a-zA-Z0-9%]+)*\.[a-zA-Z]{2,}$"
)


def suggest_package_name(name: str) -> str:
    """A REP 144 name close to `name`: `Tutorial-Pkg` and `TutorialPkg` give
    `tutorial_pkg`."""
    snake = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name.strip()).lower()
    snake = re.sub(r"[^a-z0-9]+", "_", snake).strip("_")
    snake = re.sub(r"^[0-9_]+", "", snake)
    return snake or "my_package"


def _broken_rep144_rule(name: str) -> str | None:
    """Which of REP 144's mandatory rules `name` breaks (None: none). Beyond
    the characters (PACKAGE_NAME_RE, all that make insists on, as catkin_pkg
    only warns about the rest): `_` separates words, so never two in a row
    (generated symbols use `__` between a package and its names) nor at the
    end, and a name has at least two characters."""
    if not PACKAGE_NAME_RE.match(name):
        return PACKAGE_NAME_RULE
    if "__" in name:
        return "REP 144 names never hold two '_' in a row (generated code uses '__' as a separator)"
    if name.endswith("_"):
        return "in REP 144 names '_' separates words, so a name does not end with it"
    if len(name) < 2:
        return "REP 144 names are at least two characters long"
    return None


def check_package_name(name: str, what: str = "package name") -> None:
    """A new package's name (create_pkg): every mandatory rule of REP 144."""
    problem = _broken_rep144_rule(name)
    if problem is not None:
        suggested = suggest_package_name(name)
        if len(suggested) < 2:  # a letter: fine as a dependency's spelling, short as a new name
            suggested += "_pkg"
        raise PackageError(
            f'"{name}" is not a valid {what}: {problem}',
            hint=f'use "{suggested}" instead',
        )


def check_version(version: str) -> None:
    if not VERSION_RE.match(version):
        raise PackageError(
            f'version "{version}" is not of the form X.Y.Z (three whole numbers, '
            "no leading zeros)",
            hint="e.g. -V 0.1.0",
        )
