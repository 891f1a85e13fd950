"""The SUMMARY block roslaunch prints before starting anything
(roslaunch/config.py `summary(local=True)`): cleared namespaces, every
parameter with its value cut to 20 characters, and the nodes by namespace.
"""

from __future__ import annotations

from typing import Any

from catkinpy.launch.plan import LaunchPlan, Node

MAX_VALUE = 20


def short_value(value: Any) -> str:
    """A parameter value as roslaunch shows it: str(), at most 20 characters,
    `<...>` when it holds unprintable characters."""
    if isinstance(value, bytes):
        text = str(value)
    else:
        text = _python_str(value)
    if len(text) > MAX_VALUE:
        text = text[: MAX_VALUE - 3] + "..."
    for index, char in enumerate(text):
        if not 32 <= ord(char) <= 126:
            stripped = text.rstrip()
            if index >= len(stripped):
                return stripped
            return "<...>"
    return text


def _python_str(value: Any) -> str:
    # roslaunch prints the Python value: True, 1.0, [1, 2], {'a': 1}.
    return str(value)


def _node_label(node: Node) -> str:
    return f"{node.name} ({node.package}/{node.executable})"


def summary_text(plan: LaunchPlan) -> str:
    """The block, from its leading empty line to the last node line."""
    text = "\nSUMMARY\n========"
    if plan.clear_params:
        text += "\n\nCLEAR PARAMETERS\n" + "\n".join(sorted(f" * {p}" for p in plan.clear_params))
    if plan.params:
        lines = sorted(f" * {name}: {short_value(p.value)}" for name, p in plan.params.items())
        text += "\n\nPARAMETERS\n" + "\n".join(lines)
    text += "\n\nNODES\n"
    by_namespace: dict[str, list[Node]] = {}
    for node in plan.nodes:
        by_namespace.setdefault(node.namespace, []).append(node)
    for namespace in sorted(by_namespace):
        labels = sorted(f"    {_node_label(n)}" for n in by_namespace[namespace])
        text += f"  {namespace}\n" + "\n".join(labels) + "\n"
    return text
