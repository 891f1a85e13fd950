"""A value's size as it would be written out (YAML aliases and shared lists
counted each time they are used), found in time proportional to its
distinct parts, so that a bomb (`b: &b [*a, *a, ...]`, `[[[1]*1000]*1000]`)
is refused before anything unrolls it. Used by the launch's load bounds
(launch/limits.py) and by the safe expression evaluator (safe_eval.py).
Imports nothing of catkinpy.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


class LimitError(ValueError):
    """A bound of LoadBudget or value_weight passed."""


@dataclass
class WeightMemo:
    """The weights of lists and mappings already weighed, by id: a shared
    part is walked once. Holds them, so that an id stays theirs."""

    weights: dict[int, tuple[Any, int]] = field(default_factory=dict)


def value_weight(value: Any, limit: int, memo: WeightMemo | None = None) -> int:
    """1 per number, bool, null, list item and mapping entry, plus the length
    of each string, bytes and key; LimitError as soon as it passes `limit`.
    `memo`: weights known from earlier calls (never mutate what it holds)."""
    weights = (memo or WeightMemo()).weights

    def weigh(item: Any) -> int:
        if isinstance(item, str | bytes):
            return 1 + len(item)
        if not isinstance(item, list | tuple | dict):
            return 1
        known = weights.get(id(item))
        if known is not None:
            return known[1]
        total = 1
        if isinstance(item, dict):
            for key, entry in item.items():
                total += weigh(key) + weigh(entry)
                if total > limit:
                    raise LimitError(_too_large(limit))
        else:
            for entry in item:
                total += weigh(entry)
                if total > limit:
                    raise LimitError(_too_large(limit))
        weights[id(item)] = (item, total)
        return total

    try:
        weight = weigh(value)
    except RecursionError:
        raise LimitError("value nested too deeply") from None
    if weight > limit:
        raise LimitError(_too_large(limit))
    return weight


def _too_large(limit: int) -> str:
    return (
        f"value larger than {limit:,} items and characters once unrolled "
        "(YAML aliases and repeated lists counted each time they are used)"
    )
