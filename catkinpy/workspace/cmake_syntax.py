"""CMake's lexical syntax, enough to read a CMakeLists.txt without CMake.

Command names (returned lower case: CMake's are case-insensitive), quoted
arguments with escapes, `[==[bracket]==]` arguments, unquoted arguments,
nested parentheses, calls spanning lines, `#` line comments (kept, with their
line, so commented calls can be found) and `#[[bracket]]` comments.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_BRACKET_OPEN = re.compile(r"\[(=*)\[")
_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "0": "\0"}


@dataclass(frozen=True)
class CMakeArgument:
    text: str
    quoted: bool
    line: int


@dataclass(frozen=True)
class CMakeCommand:
    name: str  # lower case
    arguments: tuple[CMakeArgument, ...]
    line: int


class CMakeSyntaxError(ValueError):
    """Text that CMake would refuse, with the line where it starts."""

    def __init__(self, line: int, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message


class Scanner:
    """CMake's lexical rules over one text; collects commands and line comments."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.pos = 0
        self.line = 1
        self.commands: list[CMakeCommand] = []
        self.comments: list[tuple[int, str]] = []

    def advance(self, end: int) -> str:
        chunk = self.text[self.pos : end]
        self.line += chunk.count("\n")
        self.pos = end
        return chunk

    def skip_space(self) -> None:
        end = self.pos
        while end < len(self.text) and self.text[end] in " \t\r\n":
            end += 1
        self.advance(end)

    def bracket(self, start_line: int, what: str) -> str:
        """A `[==[ ... ]==]` at pos; returns its content."""
        match = _BRACKET_OPEN.match(self.text, self.pos)
        assert match is not None
        close = f"]{match.group(1)}]"
        end = self.text.find(close, match.end())
        if end < 0:
            raise CMakeSyntaxError(start_line, f"unterminated bracket {what}")
        self.advance(match.end())
        content = self.advance(end)
        self.advance(end + len(close))
        return content[1:] if content.startswith("\n") else content

    def comment(self) -> None:
        self.pos += 1  # the '#'
        if _BRACKET_OPEN.match(self.text, self.pos):
            self.bracket(self.line, "comment")
            return
        end = self.text.find("\n", self.pos)
        end = len(self.text) if end < 0 else end
        line = self.line
        self.comments.append((line, self.advance(end)))

    def quoted(self) -> str:
        start_line = self.line
        out: list[str] = []
        index = self.pos + 1
        while index < len(self.text):
            char = self.text[index]
            if char == '"':
                self.advance(index + 1)
                return "".join(out)
            if char == "\\" and index + 1 < len(self.text):
                following = self.text[index + 1]
                if following != "\n":  # a backslash-newline continues the line
                    out.append(_ESCAPES.get(following, following))
                index += 2
                continue
            out.append(char)
            index += 1
        raise CMakeSyntaxError(start_line, "unterminated quoted argument")

    def unquoted(self) -> str:
        out: list[str] = []
        index = self.pos
        while index < len(self.text) and self.text[index] not in ' \t\r\n()"#':
            char = self.text[index]
            if char == "\\" and index + 1 < len(self.text):
                following = self.text[index + 1]
                out.append(_ESCAPES.get(following, "\\;" if following == ";" else following))
                index += 2
                continue
            out.append(char)
            index += 1
        self.advance(index)
        return "".join(out)

    def arguments(self, name: str, open_line: int) -> list[CMakeArgument]:
        arguments: list[CMakeArgument] = []
        depth = 1
        while True:
            self.skip_space()
            if self.pos >= len(self.text):
                raise CMakeSyntaxError(
                    open_line, f"unbalanced parentheses: '{name}(' is never closed"
                )
            char, line = self.text[self.pos], self.line
            if char == ")":
                self.pos += 1
                depth -= 1
                if depth == 0:
                    return arguments
            elif char == "(":
                self.pos += 1
                depth += 1
            elif char == "#":
                self.comment()
            elif char == '"':
                arguments.append(CMakeArgument(self.quoted(), True, line))
            elif _BRACKET_OPEN.match(self.text, self.pos):
                arguments.append(CMakeArgument(self.bracket(line, "argument"), True, line))
            else:
                arguments.append(CMakeArgument(self.unquoted(), False, line))

    def scan(self) -> Scanner:
        while True:
            self.skip_space()
            if self.pos >= len(self.text):
                return self
            char, line = self.text[self.pos], self.line
            if char == "#":
                self.comment()
                continue
            match = _IDENTIFIER.match(self.text, self.pos)
            if match is None:
                if char == ")":
                    raise CMakeSyntaxError(line, "unbalanced parentheses: ')' without '('")
                raise CMakeSyntaxError(line, f"expected a command, found {char!r}")
            name = self.advance(match.end())
            self.skip_space()
            if not self.text.startswith("(", self.pos):
                raise CMakeSyntaxError(line, f"expected '(' after {name}")
            self.pos += 1
            arguments = self.arguments(name, line)
            self.commands.append(CMakeCommand(name.lower(), tuple(arguments), line))


def scan_cmake(text: str) -> Scanner:
    """The commands and line comments of `text`; raises CMakeSyntaxError."""
    return Scanner(text).scan()
