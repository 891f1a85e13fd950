"""`--filter EXPR` of `topic echo` and `topic hz`: rostopic's Python
expression over `m` (the message) and `topic` (its name), e.g.
`m.data > 100` or `m.header.frame_id == 'camera'`.

rostopic hands the text to eval(); here it goes through launch's safe
evaluator (catkinpy/safe_eval.py: a whitelist of expression nodes, bounded
sizes), with two more nodes a filter needs: attribute access on a message
(its fields only) and indexing or slicing of a field (`m.data[0]`,
`m.ranges[0:3]`), plus len(). Parsed once, before subscribing.
"""

from __future__ import annotations

import ast
from typing import Any

from catkinpy.errors import UsageError
from catkinpy.safe_eval import BUILTINS, MAX_TEXT, EvalError, Function, Walker

FUNCTIONS: dict[str, Function] = {**BUILTINS, "len": len, "any": any, "all": all, "sum": sum}
HINT = "e.g. --filter 'm.data > 100' (m: the message, topic: its name)"


def _said(error: Exception) -> str:
    # The evaluator's messages name $(eval ...), the place it was written for.
    return str(error).replace("$(eval ...)", "--filter")


class MessageFilter:
    """A --filter expression, checked once; `passes(msg)` per message."""

    def __init__(self, text: str, topic: str) -> None:
        self.text = text
        self.topic = topic
        if len(text) > MAX_TEXT:
            raise UsageError(f"--filter longer than {MAX_TEXT} characters", hint=HINT)
        if "__" in text:
            raise UsageError("--filter may not contain double underscore names", hint=HINT)
        try:
            self.tree = ast.parse(text.strip(), mode="eval")
        except (SyntaxError, ValueError, RecursionError, MemoryError) as error:
            detail = getattr(error, "msg", error)
            raise UsageError(f"invalid --filter expression {text!r}: {detail}", hint=HINT) from None
        refused = _refused(self.tree)
        if refused:
            raise UsageError(f"invalid --filter expression {text!r}: {refused}", hint=HINT)

    def passes(self, msg: Any) -> bool:
        """Whether `msg` is kept; UsageError for an expression that cannot be
        evaluated on it (a field the type lacks, a function not allowed)."""
        names = {"m": msg, "topic": self.topic}

        def name(key: str) -> Any:
            if key in names:
                return names[key]
            raise EvalError(f"unknown name '{key}' (only m and topic are known)")

        try:
            return bool(FilterWalker(name).visit(self.tree.body))
        except RecursionError:
            raise UsageError("--filter expression nested too deeply", hint=HINT) from None
        except (EvalError, ArithmeticError, TypeError, ValueError, IndexError, KeyError) as error:
            raise UsageError(
                f"cannot evaluate --filter {self.text!r}: {_said(error)}", hint=HINT
            ) from None


def _refused(tree: ast.AST) -> str | None:
    """What the walker would refuse whatever the message: an expression
    kind it has no rule for, a call of another function; said before
    subscribing rather than at the first message."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
                return f"only these functions may be called in --filter: {', '.join(FUNCTIONS)}"
            if node.keywords:
                return "keyword arguments are not allowed in --filter"
        elif isinstance(node, ast.expr) and not isinstance(node, ast.Slice):
            if not hasattr(FilterWalker, f"_{type(node).__name__}"):
                return f"'{type(node).__name__}' is not allowed in --filter"
    return None


class FilterWalker(Walker):
    def __init__(self, names: Any) -> None:
        super().__init__(names, FUNCTIONS)

    def _Attribute(self, node: ast.Attribute) -> Any:
        owner = self.visit(node.value)
        fields = getattr(type(owner), "get_fields_and_field_types", None)
        if fields is None:
            raise EvalError(f"'.{node.attr}' is allowed on messages only")
        known = fields()
        if node.attr not in known:
            raise EvalError(
                f"{type(owner).__name__} has no field '{node.attr}' (fields: {', '.join(known)})"
            )
        return getattr(owner, node.attr)

    def _Subscript(self, node: ast.Subscript) -> Any:
        owner = self.visit(node.value)
        if isinstance(node.slice, ast.Slice):
            parts = (node.slice.lower, node.slice.upper, node.slice.step)
            key: Any = slice(*(None if p is None else self.visit(p) for p in parts))
        else:
            key = self.visit(node.slice)
        if isinstance(owner, dict) or hasattr(type(owner), "get_fields_and_field_types"):
            raise EvalError("[...] is allowed on arrays and strings only")
        return owner[key]

    def bounded(self, value: Any) -> Any:
        # A message or a field's array (numpy, array.array: not lists) passes
        # as it is; plain values keep the evaluator's bounds.
        if hasattr(type(value), "get_fields_and_field_types") or hasattr(value, "tolist"):
            return value
        return super().bounded(value)
