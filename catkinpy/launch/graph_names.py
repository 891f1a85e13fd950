"""ROS 1 graph name rules as roslaunch applies them (rosgraph.names)."""

from __future__ import annotations

import os
import random
import re
import socket

SEP = "/"
PRIV = "~"
_LEGAL_NAME = re.compile(r"[~/A-Za-z][\w/]*")
_LEGAL_BASE_NAME = re.compile(r"[A-Za-z]\w*")


def is_global(name: str) -> bool:
    return name.startswith(SEP)


def is_private(name: str) -> bool:
    return name.startswith(PRIV)


def ns_join(ns: str, name: str) -> str:
    """`name` inside namespace `ns`; global and private names stay as they are."""
    if is_private(name) or is_global(name):
        return name
    if ns == PRIV:
        return PRIV + name
    if not ns:
        return name
    return ns + name if ns.endswith(SEP) else ns + SEP + name


def make_global_ns(ns: str) -> str:
    """A namespace in the form roslaunch keeps it: leading and trailing slash."""
    if is_private(ns):
        return ns if ns.endswith(SEP) or ns == PRIV else ns + SEP
    if not ns.startswith(SEP):
        ns = SEP + ns
    return ns if ns.endswith(SEP) else ns + SEP


def canonicalize_name(name: str) -> str:
    """No doubled slashes and no trailing slash: `/a//b/` → `/a/b`."""
    if not name or name == SEP:
        return name
    parts = [part for part in name.split(SEP) if part]
    return (SEP if name.startswith(SEP) else "") + SEP.join(parts)


def is_legal_name(name: str) -> bool:
    if name == "":
        return True
    return _LEGAL_NAME.fullmatch(name) is not None and "//" not in name


def is_legal_base_name(name: str) -> bool:
    return _LEGAL_BASE_NAME.fullmatch(name) is not None


def anonymous_name(base: str) -> str:
    """roslaunch's $(anon base): base_host_pid_random, made ROS-legal."""
    name = f"{base}_{socket.gethostname()}_{os.getpid()}_{random.randint(0, 2**63 - 1)}"
    return name.replace(".", "_").replace("-", "_").replace(":", "_")
