"""What went wrong in the learner's node, from what it printed and from its
source: the classic mistakes of the tutorial named with their cause and the
line that fixes them, instead of a raw traceback. Pure text work, no rclpy.

- `stopped(...)`: why a node exited (a known traceback, or a file that
  defines main() but never calls it), as one sentence and a fix.
- `blocking_calls(source)`: the lines calling a service client's blocking
  `call()`, the rclpy deadlock of a single-threaded node.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from pathlib import Path

TRACEBACK = "Traceback (most recent call last):"
PLACE_RE = re.compile(r'^\s*File "([^"]+)", line (\d+)', re.MULTILINE)
# rclpy: "ParameterNotDeclaredException: Invalid access to undeclared parameter(s): x"
UNDECLARED_RE = re.compile(r"ParameterNotDeclaredException: .*?parameter\(s\): \[?'?([\w.]+)")
RECEIVER_RE = re.compile(r"([A-Za-z_][\w.]*)\.get_parameter\(")


@dataclass(frozen=True)
class Diagnosis:
    seen: str  # what happened, to follow "but ...": "your node stopped at x.py:12: ..."
    fix: str  # what to change


def _learner_place(output: str, source: Path | None) -> tuple[str, int] | None:
    """The last traceback line in the learner's own file (else in any file
    outside the libraries)."""
    places = [(f, int(n)) for f, n in PLACE_RE.findall(output)]
    if source is not None:
        own = [(f, n) for f, n in places if Path(f).name == source.name]
        if own:
            return own[-1]
    outside = [(f, n) for f, n in places if "site-packages" not in f and "/catkinpy/" not in f]
    chosen = outside or places
    return chosen[-1] if chosen else None


def _source_line(file: str, line: int) -> str:
    try:
        return Path(file).read_text(encoding="utf-8").splitlines()[line - 1].strip()
    except (OSError, IndexError, UnicodeDecodeError):
        return ""


def _last_error(output: str) -> str:
    lines = [line.strip() for line in output.splitlines() if line.strip()]
    return lines[-1] if lines else ""


def _without_runtime_hints(output: str) -> str:
    """`output` without the `catkinpy: error:` / `hint:` lines that catkinpy
    prints after a node's traceback (catkinpy/ros/nodes/runtime_hints.py):
    the check words its own diagnosis from what the node itself printed."""
    kept: list[str] = []
    after_error = False
    for line in output.splitlines():
        if line.startswith("catkinpy: error: "):
            after_error = True
            continue
        if after_error and line.startswith(("hint: ", "  ")):
            continue
        after_error = False
        kept.append(line)
    return "\n".join(kept)


def stopped(status: int, output: str, source: Path | None) -> Diagnosis:
    """Why the node exited with `status` after printing `output`."""
    output = _without_runtime_hints(output)
    if TRACEBACK in output:
        place = _learner_place(output, source)
        where = f" at {place[0]}:{place[1]}" if place else ""
        known = _known_error(output, place)
        if known is not None:
            return Diagnosis(f"your node stopped{where}: {known.seen}", known.fix)
        return Diagnosis(
            f"your node stopped{where} with {_last_error(output)}",
            "fix that line (`catkinpy run tutorial_pkg tutorial_pkg_node` shows the whole "
            "error), then check again",
        )
    if status == 0 and source is not None:
        never = _main_never_called(source)
        if never is not None:
            return never
    tail = " | ".join(line.strip() for line in output.splitlines()[-3:] if line.strip())
    seen = f"your node stopped (exit status {status})" + (f": {tail}" if tail else "")
    return Diagnosis(seen, "run it with `catkinpy run tutorial_pkg tutorial_pkg_node` to see why")


def _known_error(output: str, place: tuple[str, int] | None) -> Diagnosis | None:
    line = _source_line(*place) if place else ""
    undeclared = UNDECLARED_RE.search(output)
    if undeclared:
        name = undeclared.group(1)
        receiver = RECEIVER_RE.search(line)
        owner = receiver.group(1) if receiver else "self"
        return Diagnosis(
            f"it reads the parameter {name} without declaring it first "
            "(ParameterNotDeclaredException)",
            f"declare it once, where the node is set up, before it is read: "
            f'{owner}.declare_parameter("{name}", False)',
        )
    # pybind11's "<built-in method publish of ...> returned a result with an exception set"
    if re.search(r"method publish of .* returned a result with an exception set", output):
        cause = re.search(r"^(TypeError|OverflowError|ValueError): (.*)$", output, re.MULTILINE)
        why = f"{cause.group(1)}: {cause.group(2)}" if cause else _last_error(output)
        return Diagnosis(
            f"publish() could not convert the message ({why})",
            "every field must hold its own type: std_msgs/UInt8's data is an int 0-255, and "
            "`/` makes a float: compute the average with // (or int(...))",
        )
    if re.search(r"in send_response\n.*\n\s*raise TypeError", output) or (
        "send_response" in output and _last_error(output).startswith("TypeError")
    ):
        return Diagnosis(
            "a service callback returned something that is not its response "
            "(TypeError in rclpy's send_response)",
            "fill the response and return it: response.success = True; response.message = "
            '...; return response (a C++ callback returns true; an rclpy one returns the '
            "response object)",
        )
    return None


def _main_never_called(source: Path) -> Diagnosis | None:
    """A file that defines main() and never calls it ends at once, silently."""
    try:
        tree = ast.parse(source.read_text(encoding="utf-8"))
    except (OSError, SyntaxError, UnicodeDecodeError):
        return None
    defines = any(isinstance(n, ast.FunctionDef) and n.name == "main" for n in tree.body)
    if not defines:
        return None
    for statement in tree.body:
        if isinstance(statement, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            continue
        calls = [
            n for n in ast.walk(statement)
            if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id == "main"
        ]  # fmt: skip
        if not calls:
            continue
        if isinstance(statement, ast.If) and _never_main_test(statement.test):
            return Diagnosis(
                f"your node ended at once: {source}:{statement.lineno} compares "
                f"__name__ with {ast.unparse(statement.test.comparators[0])}, which is never "  # type: ignore[attr-defined]
                "true, so main() never runs",
                'compare with "__main__": if __name__ == "__main__":',
            )
        return None
    return Diagnosis(
        f"your node ended at once (exit status 0): {source} defines main() but never calls it",
        'end the file with:  if __name__ == "__main__":  main()',
    )


def _never_main_test(test: ast.expr) -> bool:
    """`__name__ == "main"` and the like: a test that is never true when run."""
    if not (isinstance(test, ast.Compare) and isinstance(test.left, ast.Name)):
        return False
    if test.left.id != "__name__" or len(test.comparators) != 1:
        return False
    other = test.comparators[0]
    return isinstance(other, ast.Constant) and other.value != "__main__"


def _method_calls(source: Path | None, method: str) -> list[int] | None:
    """The lines of `source` that call `<something>.<method>(...)`; None
    when it cannot be read or parsed."""
    if source is None:
        return None
    try:
        tree = ast.parse(source.read_text(encoding="utf-8"))
    except (OSError, SyntaxError, UnicodeDecodeError):
        return None
    return sorted(
        node.lineno for node in ast.walk(tree)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
        and node.func.attr == method
    )  # fmt: skip


def blocking_calls(source: Path | None) -> list[int]:
    """The lines of `source` that call `<client>.call(...)` (not call_async)."""
    return _method_calls(source, "call") or []


def may_call_services(source: Path | None) -> bool:
    """Whether the node in `source` creates a service client (`create_client`),
    or its file cannot be read: only then can it block when it saves."""
    return _method_calls(source, "create_client") != []
