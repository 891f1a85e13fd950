"""A safe `$(eval EXPR)`: Python expression syntax, evaluated by walking the
`ast` tree over a whitelist of node types. User text never reaches eval().

Allowed: literals (str, int, float, bool, None, lists and tuples of them),
names (`true`/`false`/`True`/`False`, `pi`, `e`, and launch arg names, typed
like `<param>` values as roslaunch does), `and`/`or`/`not`, arithmetic,
comparisons (including `in`), `x if c else y`, and calls of arg(), find(),
env(), optenv(), anon(), dirname() and a few conversions and math functions.
Sizes are bounded so that `10**10**10` or `'a' * 10**12` fail fast, and
every value as a whole (value_weight.py: `[[[1]*1000]*1000]*1000` is
1000 references to one list, a billion items once written out as text).
"""

from __future__ import annotations

import ast
import math
import operator
from collections.abc import Callable, Mapping
from typing import Any

from catkinpy.value_weight import LimitError, WeightMemo, value_weight

MAX_TEXT = 4000
MAX_INT_BITS = 1024
MAX_STR = 100_000
MAX_ITEMS = 10_000
MAX_WEIGHT = 1_000_000  # items and characters of one value, nested lists unrolled

Function = Callable[..., Any]


class EvalError(ValueError):
    """An expression that is not allowed or cannot be evaluated."""


_BINARY: dict[type[ast.operator], Callable[[Any, Any], Any]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.FloorDiv: operator.floordiv,
    ast.Mod: operator.mod,
    ast.Pow: operator.pow,
}
_COMPARE: dict[type[ast.cmpop], Callable[[Any, Any], Any]] = {
    ast.Eq: operator.eq,
    ast.NotEq: operator.ne,
    ast.Lt: operator.lt,
    ast.LtE: operator.le,
    ast.Gt: operator.gt,
    ast.GtE: operator.ge,
    ast.In: lambda a, b: a in b,
    ast.NotIn: lambda a, b: a not in b,
}
CONSTANTS: dict[str, Any] = {
    "true": True,
    "false": False,
    "True": True,
    "False": False,
    "None": None,
    "pi": math.pi,
    "e": math.e,
}
BUILTINS: dict[str, Function] = {
    "int": int,
    "float": float,
    "str": str,
    "bool": bool,
    "abs": abs,
    "min": min,
    "max": max,
    "round": round,
    "sqrt": math.sqrt,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "atan2": math.atan2,
    "radians": math.radians,
    "degrees": math.degrees,
    "floor": math.floor,
    "ceil": math.ceil,
}


def evaluate(
    text: str,
    names: Callable[[str], Any],
    functions: Mapping[str, Function],
    passthrough: tuple[type[Exception], ...] = (),
) -> str:
    """The value of expression `text` as a string (as roslaunch's str(eval())).
    `names` gives the value of a bare name (a launch arg) or raises
    EvalError; `functions` are the substitution functions (arg, find, ...).
    Exceptions of the `passthrough` types (e.g. a missing arg) propagate."""
    if len(text) > MAX_TEXT:
        raise EvalError(f"expression longer than {MAX_TEXT} characters")
    if "__" in text:
        raise EvalError("$(eval ...) may not contain double underscore expressions")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as error:
        raise EvalError(f"invalid expression '{text}': {getattr(error, 'msg', error)}") from None
    walker = Walker(names, {**BUILTINS, **functions})
    try:
        text_value = str(walker.visit(tree.body))
    except EvalError:
        raise
    except RecursionError:
        raise EvalError("expression nested too deeply") from None
    except (ArithmeticError, TypeError, ValueError) as error:
        if isinstance(error, passthrough):
            raise
        raise EvalError(f"cannot evaluate '{text}': {error}") from None
    if len(text_value) > MAX_STR:
        raise EvalError("value too long in $(eval ...)")
    return text_value


class Walker:
    """Evaluates a parsed expression over the whitelist (public: `topic echo
    --filter` extends it with message fields, ros/topics/message_filter.py)."""

    def __init__(self, names: Callable[[str], Any], functions: Mapping[str, Function]) -> None:
        self.names = names
        self.functions = functions
        self.weights = WeightMemo()

    def visit(self, node: ast.AST) -> Any:
        method = getattr(self, f"_{type(node).__name__}", None)
        if method is None:
            raise EvalError(f"'{type(node).__name__}' is not allowed in $(eval ...)")
        return self.bounded(method(node))

    def bounded(self, value: Any) -> Any:
        value = _bounded(value)
        if isinstance(value, list | tuple):
            # Weighed with what was weighed before: a list repeated is walked once.
            try:
                value_weight(value, MAX_WEIGHT, self.weights)
            except LimitError:
                raise EvalError(
                    "list too large in $(eval ...) once its nested lists are unrolled "
                    f"(more than {MAX_WEIGHT:,} items and characters)"
                ) from None
        return value

    def _Constant(self, node: ast.Constant) -> Any:
        if node.value is None or isinstance(node.value, bool | int | float | str):
            return node.value
        raise EvalError(f"constant {node.value!r} is not allowed in $(eval ...)")

    def _Name(self, node: ast.Name) -> Any:
        if node.id in CONSTANTS:
            return CONSTANTS[node.id]
        return self.names(node.id)

    def _List(self, node: ast.List) -> Any:
        return [self.visit(item) for item in node.elts]

    def _Tuple(self, node: ast.Tuple) -> Any:
        return tuple(self.visit(item) for item in node.elts)

    def _BoolOp(self, node: ast.BoolOp) -> Any:
        value: Any = None
        for item in node.values:
            value = self.visit(item)
            if isinstance(node.op, ast.And) and not value:
                return value
            if isinstance(node.op, ast.Or) and value:
                return value
        return value

    def _UnaryOp(self, node: ast.UnaryOp) -> Any:
        value = self.visit(node.operand)
        if isinstance(node.op, ast.Not):
            return not value
        if isinstance(node.op, ast.USub):
            return -value
        if isinstance(node.op, ast.UAdd):
            return +value
        raise EvalError("'~' is not allowed in $(eval ...)")

    def _BinOp(self, node: ast.BinOp) -> Any:
        left, right = self.visit(node.left), self.visit(node.right)
        op = _BINARY.get(type(node.op))
        if op is None:
            raise EvalError(f"operator {type(node.op).__name__} is not allowed in $(eval ...)")
        if isinstance(node.op, ast.Pow):
            _check_power(left, right)
        if isinstance(node.op, ast.Mult):
            _check_repeat(left, right)
        if isinstance(node.op, ast.Mod) and isinstance(left, str):
            raise EvalError("string formatting with % is not allowed in $(eval ...)")
        return op(left, right)

    def _Compare(self, node: ast.Compare) -> Any:
        left = self.visit(node.left)
        for op_node, right_node in zip(node.ops, node.comparators, strict=True):
            right = self.visit(right_node)
            if not _COMPARE[type(op_node)](left, right):
                return False
            left = right
        return True

    def _IfExp(self, node: ast.IfExp) -> Any:
        return self.visit(node.body) if self.visit(node.test) else self.visit(node.orelse)

    def _Call(self, node: ast.Call) -> Any:
        if not isinstance(node.func, ast.Name) or node.func.id not in self.functions:
            allowed = ", ".join(sorted(self.functions))
            raise EvalError(f"only these functions may be called in $(eval ...): {allowed}")
        if node.keywords:
            raise EvalError("keyword arguments are not allowed in $(eval ...)")
        args = [self.visit(arg) for arg in node.args]
        return self.functions[node.func.id](*args)


def _check_power(base: Any, exponent: Any) -> None:
    if isinstance(base, int) and isinstance(exponent, int) and exponent > 0:
        if max(base.bit_length(), 1) * exponent > MAX_INT_BITS:
            raise EvalError("number too large in $(eval ...)")


def _check_repeat(left: Any, right: Any) -> None:
    for seq, count in ((left, right), (right, left)):
        if isinstance(seq, str | list | tuple) and isinstance(count, int):
            if len(seq) * count > MAX_STR:
                raise EvalError("string or list too long in $(eval ...)")


def _bounded(value: Any) -> Any:
    if isinstance(value, int) and not isinstance(value, bool):
        if value.bit_length() > MAX_INT_BITS:
            raise EvalError("number too large in $(eval ...)")
    elif isinstance(value, str) and len(value) > MAX_STR:
        raise EvalError("string too long in $(eval ...)")
    elif isinstance(value, list | tuple) and len(value) > MAX_ITEMS:
        raise EvalError("list too long in $(eval ...)")
    return value
