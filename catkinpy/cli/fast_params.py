"""Argument conversion without pydantic for the simple parameter types.

typer 0.29 converts every non-flag parameter through a pydantic TypeAdapter,
and importing typer._adapters (pydantic, pydantic-core) costs ~65 ms: more
than a whole `catkinpy make` no-op is allowed. catkinpy's commands take str,
int, float, bool and Path values and lists of them (`--help` is a bool too);
for those this module converts values itself, with typer's error messages.
Any other annotation (enums, files, custom parsers, path checks) still goes
to typer's own conversion.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, get_args, get_origin

_installed = False

Convert = Callable[[Any], Any]


class _Invalid(ValueError):
    pass


def _to_str(value: Any) -> str:
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if value is None:
        raise _Invalid("None is not a valid string")
    return str(value)


def _number(kind: type[Any], low: float | None, high: float | None) -> Convert:
    noun = "integer" if kind is int else "number"
    article = "an" if kind is int else "a"

    def convert(value: Any) -> Any:
        try:
            number = kind(value)
        except (TypeError, ValueError):
            raise _Invalid(
                f"Input should be a valid {noun}, unable to parse string as {article} {noun}"
            ) from None
        if low is not None and number < low:
            raise _Invalid(f"Input should be greater than or equal to {low:g}")
        if high is not None and number > high:
            raise _Invalid(f"Input should be less than or equal to {high:g}")
        return number

    return convert


_TRUE = {"1", "true", "t", "yes", "y", "on"}
_FALSE = {"0", "false", "f", "no", "n", "off", ""}


def _to_bool(value: Any) -> bool:
    if isinstance(value, bool):
        return value
    text = _to_str(value).strip().lower()
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    raise _Invalid("Input should be a valid boolean, unable to interpret input")


def _to_path(value: Any) -> Path:
    return value if isinstance(value, Path) else Path(_to_str(value))


def _leaf(annotation: Any, info: Any) -> Convert | None:
    if annotation is str:
        return _to_str
    if annotation is bool:
        return _to_bool
    if annotation in (int, float):
        if info.clamp:
            return None
        return _number(annotation, info.min, info.max)
    if annotation is Path:
        plain = (
            not info.exists
            and not info.resolve_path
            and not info.allow_dash
            and info.path_type is None
            and info.file_okay
            and info.dir_okay
            and not info.writable
        )
        return _to_path if plain else None
    return None


def _converter(descriptor: Any) -> tuple[Convert, bool] | None:
    """(convert one value, is a list) for simple annotations, else None."""
    info = descriptor.parameter_info
    if descriptor.file_annotation is not None or info.parser is not None:
        return None
    annotation = descriptor.annotation
    if get_origin(annotation) is list:
        (inner,) = get_args(annotation) or (None,)
        leaf = _leaf(inner, info)
        return (leaf, True) if leaf is not None else None
    leaf = _leaf(annotation, info)
    return (leaf, False) if leaf is not None else None


def install() -> None:
    """Route simple parameters of every typer command through this module."""
    global _installed
    if _installed:
        return
    _installed = True
    try:  # typer internals (pyproject pins typer 0.29): without them, typer's own path
        from typer import core
        from typer._click.exceptions import BadParameter
        from typer._coercion import RuntimeParam

        original = core._TyperParameter.get_runtime_param
    except (ImportError, AttributeError):
        return

    @dataclass(frozen=True)
    class SimpleRuntimeParam(RuntimeParam):
        convert: Convert = _to_str
        is_list: bool = False

        def _coerce_value(self, value: Any, param: Any, ctx: Any) -> Any:
            try:
                if self.is_list:
                    items = value if isinstance(value, (list, tuple)) else [value]
                    return [self.convert(item) for item in items]
                return self.convert(value)
            except _Invalid as error:
                raise BadParameter(str(error), ctx=ctx, param=param) from None

    def get_runtime_param(self: Any) -> Any:
        if self._runtime_param is None:
            found = _converter(self.type_descriptor)
            if found is not None:
                self._runtime_param = SimpleRuntimeParam(
                    parameter_info=self.type_descriptor.parameter_info,
                    annotation=self.type_descriptor.annotation,
                    convert=found[0],
                    is_list=found[1],
                )
        return original(self)

    core._TyperParameter.get_runtime_param = get_runtime_param  # type: ignore[method-assign]
