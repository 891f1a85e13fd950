"""REP 149 `condition` attributes: `$ROS_VERSION == 2 and $ROS_PYTHON_VERSION == 3`.

catkinpy runs every node on ROS 2 Jazzy with Python 3, so conditions are
evaluated with exactly that context (not with the caller's environment, so a
package means the same thing on every machine): a learner's ROS 1 package that
declares `<depend condition="$ROS_VERSION == 1">roscpp</depend>` drops that
dependency, as a ROS 2 tool would.

Grammar (as catkin_pkg's condition.py): `or` of `and` of comparisons
`operand (==|!=|<|<=|>|>=) operand`, with parentheses; an operand is `$VAR`
(unknown variables are the empty string), a bare word or a quoted string.
Values compare as strings.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

ROS_CONTEXT: Mapping[str, str] = {
    "ROS_VERSION": "2",
    "ROS_PYTHON_VERSION": "3",
    "ROS_DISTRO": "jazzy",
}

_TOKEN = re.compile(
    r"""\s*(?:
        (?P<op>==|!=|<=|>=|<|>)
      | (?P<paren>[()])
      | (?P<quoted>"[^"]*"|'[^']*')
      | (?P<word>\$?[A-Za-z0-9_.\-]+)
    )""",
    re.VERBOSE,
)


_MAX_DEPTH = 32  # far beyond any real condition; keeps the recursion bounded


class ConditionSyntaxError(ValueError):
    """A condition that does not follow the grammar above."""


def _tokenize(text: str) -> list[tuple[str, str]]:
    tokens: list[tuple[str, str]] = []
    pos = 0
    text = text.rstrip()
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None or match.end() == pos:
            raise ConditionSyntaxError(f"unexpected {text[pos:].strip()[:20]!r}")
        kind = match.lastgroup or ""
        tokens.append((kind, match.group(kind)))
        pos = match.end()
    return tokens


class _Parser:
    def __init__(self, tokens: list[tuple[str, str]], context: Mapping[str, str]) -> None:
        self.tokens = tokens
        self.pos = 0
        self.depth = 0
        self.context = context

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def take(self) -> tuple[str, str]:
        token = self.peek()
        if token is None:
            raise ConditionSyntaxError("unexpected end")
        self.pos += 1
        return token

    def expression(self) -> bool:
        value = self.conjunction()
        while self.peek() == ("word", "or"):
            self.take()
            right = self.conjunction()
            value = value or right
        return value

    def conjunction(self) -> bool:
        value = self.atom()
        while self.peek() == ("word", "and"):
            self.take()
            right = self.atom()
            value = value and right
        return value

    def atom(self) -> bool:
        if self.peek() == ("paren", "("):
            self.take()
            self.depth += 1
            if self.depth > _MAX_DEPTH:
                raise ConditionSyntaxError("parentheses nested too deeply")
            value = self.expression()
            if self.take() != ("paren", ")"):
                raise ConditionSyntaxError("expected ')'")
            self.depth -= 1
            return value
        left = self.operand()
        kind, op = self.take()
        if kind != "op":
            raise ConditionSyntaxError(f"expected a comparison, got {op!r}")
        right = self.operand()
        return {
            "==": left == right,
            "!=": left != right,
            "<": left < right,
            "<=": left <= right,
            ">": left > right,
            ">=": left >= right,
        }[op]

    def operand(self) -> str:
        kind, text = self.take()
        if kind == "quoted":
            return text[1:-1]
        if kind != "word" or text in ("and", "or"):
            raise ConditionSyntaxError(f"expected a value, got {text!r}")
        if text.startswith("$"):
            return self.context.get(text[1:], "")
        return text


def evaluate_condition(text: str, context: Mapping[str, str] = ROS_CONTEXT) -> bool:
    """Whether `text` holds in `context`. An empty condition holds.
    Raises ConditionSyntaxError for a malformed one."""
    tokens = _tokenize(text)
    if not tokens:
        return True
    parser = _Parser(tokens, context)
    value = parser.expression()
    rest = parser.peek()
    if rest is not None:
        raise ConditionSyntaxError(f"unexpected {rest[1]!r}")
    return value
