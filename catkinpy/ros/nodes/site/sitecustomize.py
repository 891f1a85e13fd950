"""catkinpy's hook in a node's own process: the cause and the fix of a
learner's classic mistakes, printed after Python's traceback.

`catkinpy run` and `launch` start a Python node as `python NODE.py ARGS`
(exec'd or spawned: its argv, pid, exit status, signals and `ps` line are
the node's own) with this folder first on PYTHONPATH, so Python's `site`
imports this module at start-up, before the node's file runs. It then:
- takes this folder off sys.path and PYTHONPATH again (the node's imports
  and its children see the environment they were given),
- writes the node's output line by line (see _whole_lines),
- wraps sys.excepthook: after the usual traceback, an exception that ended
  the node is explained (nodes/runtime_hints.py, imported only then),
- at a clean exit, says so when the file defines main() but never ran it
  (nodes/unstarted.py),
- lets rclpy load rosidl_generator_py without its code generator (see
  _TypeSupportOnly),
- imports the interpreter's own sitecustomize, if it has one.
It imports nothing but the standard library's os, sys and atexit (already
loaded by `site`): a node starts as fast as without it.
"""

from __future__ import annotations

import atexit
import os
import sys
from types import ModuleType, TracebackType
from typing import Any

_HERE = os.path.dirname(os.path.abspath(__file__))
_previous_hook = sys.excepthook
_ended_by_exception = False


def _forget_this_folder() -> None:
    sys.path[:] = [entry for entry in sys.path if os.path.abspath(entry or ".") != _HERE]
    kept = [
        entry
        for entry in os.environ.get("PYTHONPATH", "").split(os.pathsep)
        if entry and os.path.abspath(entry) != _HERE
    ]
    if kept:
        os.environ["PYTHONPATH"] = os.pathsep.join(kept)
    else:
        os.environ.pop("PYTHONPATH", None)


def _print(lines: list[str]) -> None:
    try:
        for line in lines:
            print(line, file=sys.stderr)
        sys.stderr.flush()
    except (OSError, ValueError):  # stderr closed: nothing to tell
        pass


def _explain_exception(
    kind: type[BaseException], error: BaseException, trace: TracebackType | None
) -> None:
    global _ended_by_exception
    _ended_by_exception = True
    _previous_hook(kind, error, trace)
    if isinstance(error, KeyboardInterrupt):
        return
    try:
        from catkinpy.ros.nodes.runtime_hints import lines_for_exception

        lines = lines_for_exception(error, sys.argv)
    except Exception:  # a hint must never hide the node's own error
        return
    _print(lines)


def _explain_clean_exit() -> None:
    main = sys.modules.get("__main__")
    # The cheap tests first: most nodes end here.
    if _ended_by_exception or "rclpy" not in sys.modules or not callable(getattr(main, "main", 0)):
        return
    try:
        from catkinpy.ros.nodes.unstarted import lines_for_clean_exit

        lines = lines_for_clean_exit(main)
    except Exception:
        return
    _print(lines)


def _whole_lines() -> None:
    """PYTHONUNBUFFERED (nodes' output must show as it is printed) makes
    print() write its text, each separator and the newline with a write()
    each: a node stopped between two of them (the launch's Ctrl-C) left a
    cut line ("Brightness:" without its value). Line buffering shows each
    line as soon as it is complete, in one write()."""
    for stream in (sys.stdout, sys.stderr):
        if getattr(stream, "write_through", False):
            try:
                stream.reconfigure(line_buffering=True, write_through=False)  # type: ignore[union-attr]
            except (AttributeError, ValueError, OSError):
                pass


class _TypeSupportOnly:
    """A finder for rosidl_generator_py alone. rclpy imports that package at
    a message class's first use, for its import_type_support(); the
    package's __init__ also imports its code generator, generate_py
    (rosidl_parser and lark: 40-60 ms of every node's start alone, 0.1-0.2
    s when a launch starts three nodes on two cores), which a running node
    never calls. The package is loaded without it; `generate_py` is
    imported when something asks for it."""

    def find_spec(self, name: str, path: Any = None, target: Any = None) -> Any:
        if name != "rosidl_generator_py":
            return None
        for finder in sys.meta_path:
            if finder is self or not hasattr(finder, "find_spec"):
                continue
            spec = finder.find_spec(name, path, target)
            if spec is not None:
                if spec.loader is not None and spec.submodule_search_locations:
                    spec.loader = _WithoutGenerator()  # type: ignore[assignment]
                return spec
        return None


class _WithoutGenerator:
    def create_module(self, spec: Any) -> None:
        return None  # the usual module object

    def exec_module(self, module: ModuleType) -> None:
        # The module is in sys.modules with its __path__: submodules load.
        from rosidl_generator_py.import_type_support_impl import import_type_support

        module.__dict__.update(
            import_type_support=import_type_support,
            __all__=["import_type_support", "generate_py"],
            __getattr__=_generator_on_demand,
        )


def _generator_on_demand(name: str) -> Any:
    if name == "generate_py":
        from rosidl_generator_py.generate_py_impl import generate_py

        return generate_py
    raise AttributeError(f"module 'rosidl_generator_py' has no attribute {name!r}")


_forget_this_folder()
_whole_lines()
sys.excepthook = _explain_exception
atexit.register(_explain_clean_exit)
if "rosidl_generator_py" not in sys.modules:
    sys.meta_path.insert(0, _TypeSupportOnly())


def _run_the_interpreters_own() -> None:
    """This module took the name `sitecustomize`: run the one the interpreter
    would have imported, if there is one (this folder is off sys.path now)."""
    from importlib.machinery import PathFinder

    spec = PathFinder.find_spec("sitecustomize", sys.path)
    if spec is not None and spec.loader is not None:
        from importlib.util import module_from_spec

        spec.loader.exec_module(module_from_spec(spec))


_run_the_interpreters_own()
