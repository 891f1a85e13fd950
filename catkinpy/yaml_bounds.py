"""YAML from the command line or a file, read within bounds.

PyYAML composes nested collections recursively: `'[' * 5000 + ']' * 5000`
ends in a RecursionError, and a number of more than 4300 digits in
Python's ValueError of `int()`. Both say nothing to the user, and values
nested a few hundred levels deep parse but break whatever walks them next
(message filling, parameter flattening). No message or parameter nests
anywhere near MAX_DEPTH levels, so deeper input is refused with its depth.
"""

from __future__ import annotations

import sys
from typing import Any

MAX_DEPTH = 64


class YamlRefused(ValueError):
    """YAML that is well-formed as text but too deep or too large a number:
    str() says which."""


def nesting_depth(value: Any) -> int:
    """How many lists/mappings deep `value` goes (a scalar: 0), walked
    without recursion and giving up past MAX_DEPTH."""
    deepest = 0
    pending: list[tuple[Any, int]] = [(value, 0)]
    while pending:
        item, depth = pending.pop()
        if isinstance(item, dict):
            children: list[Any] = [*item.keys(), *item.values()]
        elif isinstance(item, list):
            children = item
        else:
            continue
        deepest = max(deepest, depth + 1)
        if deepest > MAX_DEPTH:
            return deepest
        pending.extend((child, depth + 1) for child in children)
    return deepest


def load_yaml(text: str) -> Any:
    """`yaml.safe_load(text)`; YamlRefused for nesting deeper than
    MAX_DEPTH or a number Python will not read; yaml.YAMLError as PyYAML."""
    import yaml

    return _bounded(lambda: yaml.safe_load(text))


def load_yaml_documents(text: str) -> list[Any]:
    """`yaml.safe_load_all(text)` as a list (documents separated by `---`),
    within the same bounds as load_yaml."""
    import yaml

    return list(_bounded(lambda: list(yaml.safe_load_all(text))))


def _bounded(load: Any) -> Any:
    try:
        value = load()
    except RecursionError:
        raise YamlRefused(f"it nests deeper than {MAX_DEPTH} levels") from None
    except ValueError as error:  # int()'s digit limit, a date like 2001-13-45
        if "digits" in str(error):
            limit = sys.get_int_max_str_digits()
            raise YamlRefused(f"a number in it has more than {limit} digits") from None
        raise YamlRefused(f"a value in it cannot be read: {error}") from None
    if nesting_depth(value) > MAX_DEPTH:
        raise YamlRefused(f"it nests deeper than {MAX_DEPTH} levels")
    return value
