"""Installed message and service types: lookup by name and `rosmsg show` text.

Names are accepted in ROS 1 form (`sensor_msgs/Image`) and ROS 2 form
(`sensor_msgs/msg/Image`); output uses the ROS 1 form, as the tutorial does.
The installed types are listed by the ament index that the wheels install
under `<sys.prefix>/share` (and any AMENT_PREFIX_PATH entry). Custom types
built by `catkinpy make` come from the devel spaces of the workspace holding
the current folder and of the sourced setup files (interfaces/devels.py):
this running process cannot put their libraries on its LD_LIBRARY_PATH any
more, so it loads them first (workspace_types.py).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import re
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache
from pathlib import Path
from typing import Any

from catkinpy.errors import RosError
from catkinpy.interfaces.bundled_cache import BUNDLED_INTERFACES, build_command
from catkinpy.ros.messages.convert import fields_of, nested_class, type_text
from catkinpy.ros.messages.workspace_types import use_workspace_types, workspace_devels
from catkinpy.suggest import suggestion

_TYPE_NAME = re.compile(r"[A-Z][A-Za-z0-9]*")  # rosidl's rule for a type's own name
_CONSTANT = re.compile(r"^\s*(\w+(?:/\w+)?)\s+([A-Za-z_]\w*)\s*=\s*(.*?)\s*$")


def interface_prefixes() -> list[Path]:
    """The install prefixes whose `share/` holds interface definitions: every
    AMENT_PREFIX_PATH entry (a sourced devel space) and this Python's own."""
    prefixes = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    for devel in workspace_devels():
        if devel not in prefixes:
            prefixes.insert(0, devel)
    own = Path(sys.prefix)
    if own not in prefixes:
        prefixes.append(own)
    return prefixes


@cache
def installed_interfaces() -> dict[str, list[str]]:
    """`{'msg': ['std_msgs/UInt8', ...], 'srv': [...]}` from the ament index."""
    found: dict[str, set[str]] = {"msg": set(), "srv": set()}
    for prefix in interface_prefixes():
        index = prefix / "share" / "ament_index" / "resource_index" / "rosidl_interfaces"
        if not index.is_dir():
            continue
        for entry in index.iterdir():
            for line in entry.read_text(encoding="utf-8").splitlines():
                kind, _, rest = line.partition("/")
                name = rest.rsplit(".", 1)[0]
                if kind in found and name:
                    found[kind].add(f"{entry.name}/{name}")
    return {kind: sorted(names) for kind, names in found.items()}


def indexed_interface_packages() -> set[str]:
    """The packages the ament index lists as holding interfaces: the only
    ones whose `<package>.msg` / `.srv` module a type name may import
    (`this/X` must not import Python's `this`, nor `../x` anything)."""
    found: set[str] = set()
    for prefix in interface_prefixes():
        index = prefix / "share" / "ament_index" / "resource_index" / "rosidl_interfaces"
        if index.is_dir():
            found.update(entry.name for entry in index.iterdir())
    return found


def split_type_name(name: str, kind: str) -> tuple[str, str]:
    """(`sensor_msgs`, `Image`) from `sensor_msgs/Image` or `sensor_msgs/msg/Image`."""
    parts = [p for p in name.strip().split("/") if p]
    if len(parts) == 3 and parts[1] == kind:
        return parts[0], parts[2]
    if len(parts) == 2:
        return parts[0], parts[1]
    raise RosError(
        f"'{name}' is not a {kind} type name",
        hint=f"write it as package/Name, e.g. {_example(kind)}",
    )


def _example(kind: str) -> str:
    return "std_msgs/UInt8" if kind == "msg" else "std_srvs/Trigger"


def ros1_type_name(ros2_type: str) -> str:
    """`sensor_msgs/Image` for `sensor_msgs/msg/Image` (graph type names)."""
    parts = ros2_type.split("/")
    if len(parts) == 3 and parts[1] in ("msg", "srv", "action"):
        return f"{parts[0]}/{parts[2]}"
    return ros2_type


class TypeNotInstalled(Exception):
    """A type the graph daemon leaves to its client: not from the packages
    installed with catkinpy (a workspace's own type, which the client may
    see and the daemon not, or see rebuilt since the daemon loaded it)."""


_daemon_thread = threading.local()


@contextmanager
def installed_types_only() -> Iterator[None]:
    """While inside, this thread's lookups raise TypeNotInstalled for any
    type not installed in this Python's own prefix (daemon/session.py)."""
    _daemon_thread.restricted = True
    try:
        yield
    finally:
        _daemon_thread.restricted = False


_installed: set[str] = set()


def _require_installed(package: str) -> None:
    if not getattr(_daemon_thread, "restricted", False) or package in _installed:
        return
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        spec = None
    places = [spec.origin] if spec is not None and spec.origin else []
    if spec is not None:
        places += list(spec.submodule_search_locations or [])
    prefix = Path(sys.prefix).resolve()
    if not places or not all(Path(p).resolve().is_relative_to(prefix) for p in places):
        raise TypeNotInstalled(f"{package} is not a package installed with catkinpy")
    _installed.add(package)


def _load(name: str, kind: str) -> Any:
    package, short = split_type_name(name, kind)
    _require_installed(package)
    use_workspace_types(package)
    try:
        if package not in indexed_interface_packages() or not _TYPE_NAME.fullmatch(short):
            raise ImportError(f"{package} is no interface package")
        module = importlib.import_module(f"{package}.{kind}")
        cls = getattr(module, short)
    except (ImportError, AttributeError):
        known = installed_interfaces()[kind]
        close = suggestion(f"{package}/{short}", known, paths=True)
        if close:
            hint = close
        elif package in BUNDLED_INTERFACES:
            hint = (f"catkinpy builds {package} the first time the simulated ROSbot starts: "
                    f"run `{build_command()}` once")  # fmt: skip
        elif not any(other.startswith(f"{package}/") for other in known):
            hint = (
                f"no package {package} with {kind} types is installed or built here: build "
                "it with `catkinpy make` in its workspace, then run this command inside "
                f"that workspace or after `source WS/devel/setup.sh` (`catkinpy {kind} list` "
                "shows the types known here)"
            )
        else:
            hint = f"list the installed types with `catkinpy {kind} list`"
        raise RosError(f"unknown {kind} type '{name}'", hint=hint) from None
    return cls


def message_class(name: str) -> Any:
    """The Python class of a message type (`std_msgs/UInt8` or `std_msgs/msg/UInt8`)."""
    cls = _load(name, "msg")
    if not hasattr(cls, "get_fields_and_field_types"):
        raise RosError(f"'{name}' is not a message type")
    return cls


def service_class(name: str) -> Any:
    """The Python class of a service type (with `.Request` and `.Response`)."""
    cls = _load(name, "srv")
    if not hasattr(cls, "Request"):
        raise RosError(f"'{name}' is not a service type")
    return cls


def _definition_file(cls: Any) -> Path | None:
    package: str = cls.__module__.split(".")[0]
    name: str = cls.__name__
    for kind, suffix in (("msg", ""), ("srv", "_Request"), ("srv", "_Response")):
        if suffix and name.endswith(suffix):
            stem = name[: -len(suffix)]
        elif not suffix:
            stem = name
        else:
            continue
        for prefix in interface_prefixes():
            path = prefix / "share" / package / kind / f"{stem}.{kind}"
            if path.is_file():
                return path
    return None


def constant_lines(cls: Any) -> list[str]:
    """`uint8 X=1` lines for the constants of a message class, as its .msg
    file declares them (types come from the file; values are the class's)."""
    constants: dict[str, Any] = {}
    for klass in type(cls).__mro__:
        for key, value in vars(klass).items():
            if key.endswith("__constants") and isinstance(value, dict):
                constants.update(value)
    if not constants:
        return []
    types: dict[str, str] = {}
    path = _definition_file(cls)
    if path is not None:
        text = path.read_text(encoding="utf-8")
        sections = text.split("\n---")
        section = sections[-1] if cls.__name__.endswith("_Response") else sections[0]
        for line in section.splitlines():
            match = _CONSTANT.match(line.split("#", 1)[0] if "string" not in line else line)
            if match:
                types[match.group(2)] = match.group(1)
    lines = []
    for key, value in constants.items():
        shown = value if not isinstance(value, bool) else str(value).lower()
        lines.append(f"{types.get(key, type(value).__name__)} {key}={shown}")
    return lines


def definition_text(cls: Any, indent: str = "") -> str:
    """The fields of a message class as `rosmsg show` prints them: constants,
    then `type name` lines, nested messages expanded two spaces deeper."""
    lines = [indent + line for line in constant_lines(cls)]
    for name, slot in fields_of(cls):
        lines.append(f"{indent}{type_text(slot)} {name}")
        inner = getattr(slot, "value_type", slot)
        if type(inner).__name__ == "NamespacedType":
            nested = definition_text(nested_class(inner), indent + "  ")
            if nested:
                lines.append(nested)
    return "\n".join(lines)


def show_message(name: str) -> str:
    return definition_text(message_class(name))


def raw_definition(name: str, kind: str) -> str:
    """The installed `.msg`/`.srv` file of a type, comments and blank lines
    included (`rosmsg show -r`)."""
    cls = message_class(name) if kind == "msg" else service_class(name).Request
    path = _definition_file(cls)
    if path is None:
        raise RosError(f"no .{kind} file of {name} is installed (it is defined in .idl only)",
                       hint=f"its fields: catkinpy {kind} show {name}")  # fmt: skip
    return path.read_text(encoding="utf-8")


def show_service(name: str) -> str:
    cls = service_class(name)
    request = definition_text(cls.Request)
    response = definition_text(cls.Response)
    return "\n".join(part for part in (request, "---", response) if part)


def package_interfaces(package: str, kind: str) -> list[str]:
    """`rosmsg package PKG`: the types of `kind` package `package` defines."""
    found = [name for name in installed_interfaces()[kind] if name.split("/")[0] == package]
    if not found:
        packages = interface_packages(kind)
        hint = suggestion(package, packages) or (
            f"list the packages with {kind} types: catkinpy {kind} packages"
        )
        raise RosError(f"package {package} has no {kind} types (or is not installed)", hint=hint)
    return found


def interface_packages(kind: str) -> list[str]:
    """`rosmsg packages`: the packages that define types of `kind`."""
    return sorted({name.split("/")[0] for name in installed_interfaces()[kind]})


def type_hash(name: str, kind: str) -> str:
    """The ROS 2 type hash (`RIHS01_...`) of a type: what ROS 2 compares
    where ROS 1 compared md5sums. Read from the type description rosidl
    installs next to the definition (share/PKG/KIND/Name.json)."""
    import json

    package, short = split_type_name(name, kind)
    full = f"{package}/{kind}/{short}"
    for prefix in interface_prefixes():
        path = prefix / "share" / package / kind / f"{short}.json"
        try:
            hashes = json.loads(path.read_text(encoding="utf-8"))["type_hashes"]
        except (OSError, ValueError, KeyError, TypeError):
            continue
        for entry in hashes if isinstance(hashes, list) else []:
            if isinstance(entry, dict) and entry.get("type_name") == full:
                return str(entry["hash_string"])
    _load(name, kind)  # an unknown type: its error, with a suggestion
    raise RosError(
        f"no type description installed for {package}/{short}",
        hint=f"the package's share/{package}/{kind}/{short}.json is missing: reinstall it",
    )
