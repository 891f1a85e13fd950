"""roslaunch substitution args: `$(arg)`, `$(find)`, `$(env)`, `$(optenv)`,
`$(anon)`, `$(dirname)` anywhere in an attribute, `$(eval)` as the whole of
one. Resolution follows roslaunch: a first pass over everything but
`$(find)`, then a pass for `$(find)` on the result.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from catkinpy.errors import CatkinpyError
from catkinpy.launch.graph_names import anonymous_name
from catkinpy.launch.params import convert_value
from catkinpy.safe_eval import EvalError, evaluate

COMMANDS = ("find", "env", "optenv", "dirname", "anon", "arg")
PackageFinder = Callable[[str], Path]


class SubstitutionError(ValueError):
    """A substitution that is malformed or cannot be resolved."""


class ArgMissing(SubstitutionError):
    """`$(arg NAME)` of an arg that was declared without a value (or never)."""

    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.name = name


@dataclass
class SubstitutionContext:
    """What substitutions see at one point of a launch file."""

    args: Mapping[str, str]
    filename: Path
    find: PackageFinder
    environ: Mapping[str, str]
    # Shared by the whole load so that the same id gives the same name.
    anons: dict[str, str] = field(default_factory=dict)


def resolve(text: str, ctx: SubstitutionContext) -> str:
    """`text` with every substitution replaced; SubstitutionError otherwise."""
    if "$" not in text:
        return text
    if text.startswith("$(eval ") and text.endswith(")"):
        return _eval(text[7:-1], ctx)
    first: dict[str, Callable[[list[str]], str]] = {
        "env": lambda a: _env(a, ctx),
        "optenv": lambda a: _optenv(a, ctx),
        "dirname": lambda a: str(ctx.filename.resolve().parent),
        "anon": lambda a: _anon(a, ctx),
        "arg": lambda a: _arg(a, ctx),
    }
    resolved = _substitute(text, first)
    return _substitute(resolved, {"find": lambda a: _find(a, ctx)})


def scan(text: str) -> list[tuple[int, int, str]]:
    """(start, end, body) of each `$(body)` in `text`, with roslaunch's rules:
    a `$` or `(` inside a substitution is an error, `$()` is left alone."""
    found: list[tuple[int, int, str]] = []
    out, dollar, lparen, inside = 0, 1, 2, 3
    state, dollar_at, body_at = out, 0, 0
    for index, char in enumerate(text):
        if char == "$":
            if state in (lparen, inside):
                raise SubstitutionError(f"'$' cannot be inside a substitution: [{text}]")
            state, dollar_at = dollar, index
        elif char == "(":
            if state == dollar:
                state = lparen
            elif state != out:
                raise SubstitutionError(f"'(' cannot be inside a substitution: [{text}]")
        elif char == ")":
            if state == inside:
                found.append((dollar_at, index + 1, text[body_at:index]))
            state = out
        elif state == dollar:
            state = out
        elif state == lparen:
            state, body_at = inside, index
    return found


def _substitute(text: str, handlers: Mapping[str, Callable[[list[str]], str]]) -> str:
    pieces: list[str] = []
    last = 0
    for start, end, body in scan(text):
        words = body.split()
        if not words:
            raise SubstitutionError(f"empty substitution $({body}) in [{text}]")
        if words[0] == "eval":
            raise SubstitutionError(
                f"$(eval ...) must be the whole attribute value, not part of [{text}]"
            )
        if words[0] not in COMMANDS:
            raise SubstitutionError(
                f"unknown substitution $({body}); valid ones are {', '.join(COMMANDS)}, eval"
            )
        handler = handlers.get(words[0])
        if handler is not None:
            pieces.append(text[last:start])
            pieces.append(handler(words[1:]))
            last = end
    pieces.append(text[last:])
    return "".join(pieces)


def _one(args: list[str], usage: str) -> str:
    if len(args) != 1:
        raise SubstitutionError(f"{usage} takes exactly one argument")
    return args[0]


def _env(args: list[str], ctx: SubstitutionContext) -> str:
    name = _one(args, "$(env VAR)")
    return _env_value(name, ctx)


def _env_value(name: str, ctx: SubstitutionContext) -> str:
    if name not in ctx.environ:
        raise SubstitutionError(f"environment variable {name} is not set (used by $(env {name}))")
    return ctx.environ[name]


def _optenv(args: list[str], ctx: SubstitutionContext) -> str:
    if not args:
        raise SubstitutionError("$(optenv VAR [default]) needs a variable name")
    return ctx.environ.get(args[0], " ".join(args[1:]))


def _anon(args: list[str], ctx: SubstitutionContext) -> str:
    return _anon_value(_one(args, "$(anon NAME)"), ctx)


def _anon_value(base: str, ctx: SubstitutionContext) -> str:
    if base not in ctx.anons:
        ctx.anons[base] = anonymous_name(base)
    return ctx.anons[base]


def _arg(args: list[str], ctx: SubstitutionContext) -> str:
    name = _one(args, "$(arg NAME)")
    if name not in ctx.args:
        raise ArgMissing(name)
    return ctx.args[name]


def _find(args: list[str], ctx: SubstitutionContext) -> str:
    return _find_value(_one(args, "$(find PKG)"), ctx)


def _find_value(package: str, ctx: SubstitutionContext) -> str:
    try:
        return str(ctx.find(package))
    except CatkinpyError as error:
        raise SubstitutionError(f"$(find {package}): {error.message}") from None
    except (LookupError, OSError) as error:
        raise SubstitutionError(f"$(find {package}): package not found ({error})") from None


def _eval(expression: str, ctx: SubstitutionContext) -> str:
    def arg_value(name: Any) -> Any:
        if not isinstance(name, str) or name not in ctx.args:
            raise ArgMissing(str(name))
        return convert_value(ctx.args[name], "auto")

    functions: dict[str, Callable[..., Any]] = {
        "arg": arg_value,
        "find": lambda pkg: _find_value(str(pkg), ctx),
        "env": lambda name: _env_value(str(name), ctx),
        "optenv": lambda name, default="": ctx.environ.get(str(name), str(default)),
        "anon": lambda base: _anon_value(str(base), ctx),
        "dirname": lambda: str(ctx.filename.resolve().parent),
    }
    try:
        return evaluate(expression, arg_value, functions, passthrough=(SubstitutionError,))
    except EvalError as error:
        raise SubstitutionError(str(error)) from None


def substitution_hint(message: str) -> str:
    """What to do about a substitution error, by its kind."""
    if "environment variable" in message:
        return "set the variable (export NAME=...) or use $(optenv NAME default)"
    if "$(find" in message:
        return "check the package name; `catkinpy list` shows the packages found"
    if "eval" in message:
        return (
            "$(eval) takes a Python-like expression of args, numbers, strings, and/or/not, "
            "comparisons and the calls arg(), find(), env(), optenv(), anon(), dirname()"
        )
    return "substitutions are $(arg NAME), $(find PKG), $(env VAR), $(optenv VAR [default]), "\
        "$(anon NAME), $(dirname) and a whole-attribute $(eval EXPR)"
