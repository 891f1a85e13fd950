"""Maintainers and authors for a new package.xml: `Name` or `Name <email>`,
with the name and email from `git config` as the default person (then
$USER and `USER@todo.todo`, as catkin_create_pkg does)."""

from __future__ import annotations

import getpass
import os
import re
import subprocess
from collections.abc import Mapping
from pathlib import Path

from catkinpy.errors import PackageError
from catkinpy.workspace.model import Person
from catkinpy.workspace.naming import EMAIL_RE

_PERSON_RE = re.compile(r"^(?P<name>[^<>&]*?)\s*(?:<(?P<email>[^<>\s]*)>)?$")
_LOCAL_PART_UNSAFE = re.compile(r"[^A-Za-z0-9._-]")


def todo_email(name: str) -> str:
    """catkin_create_pkg's placeholder: the last word of the name @todo.todo."""
    words = name.split()
    local = _LOCAL_PART_UNSAFE.sub("", words[-1]) if words else ""
    return f"{local or 'user'}@todo.todo"


def _git_config(key: str, cwd: Path, env: Mapping[str, str] | None) -> str | None:
    try:
        done = subprocess.run(
            ["git", "config", "--get", key],
            cwd=cwd if cwd.is_dir() else None,
            env=dict(env) if env is not None else None,
            capture_output=True,
            text=True,
            timeout=5,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    value = done.stdout.strip()
    return value if done.returncode == 0 and value else None


def default_person(cwd: Path, env: Mapping[str, str] | None = None) -> Person:
    """The person `git config user.name/user.email` names, else the login
    name with catkin's `NAME@todo.todo` email."""
    values = os.environ if env is None else env
    name = _git_config("user.name", cwd, env)
    if name is None or not _PERSON_RE.match(name):
        name = values.get("USER") or values.get("LOGNAME")
        if not name:
            try:
                name = getpass.getuser()
            except (KeyError, OSError):
                name = "user"
    email = _git_config("user.email", cwd, env)
    if email is None or not EMAIL_RE.match(email):
        email = todo_email(name)
    return Person(name=name, email=email)


def parse_person(text: str, role: str, fallback: Person | None) -> Person:
    """`Name` or `Name <email>` as a Person. Without an email, the email of
    `fallback` is used when the names match; maintainers (who need one) get
    catkin's placeholder otherwise."""
    match = _PERSON_RE.match(text.strip())
    name = match.group("name").strip() if match else ""
    email = match.group("email") if match else None
    if not match or not name or (email is not None and not EMAIL_RE.match(email)):
        raise PackageError(
            f'{role} "{text}" is not a name or "Name <email>"',
            hint=f"e.g. -{role[0]} 'Jane Doe' or -{role[0]} 'Jane Doe <jane.doe@example.com>'",
        )
    if email is None and fallback is not None and fallback.name == name:
        email = fallback.email
    if email is None and role == "maintainer":
        email = todo_email(name)
    return Person(name=name, email=email)
