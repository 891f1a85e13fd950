"""REP 149 conditions, evaluated for ROS 2 Jazzy on Python 3."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from catkinpy.workspace.conditions import ConditionSyntaxError, evaluate_condition


@pytest.mark.parametrize(
    ("condition", "holds"),
    [
        ("", True),
        ("$ROS_VERSION == 2", True),
        ("$ROS_VERSION == 1", False),
        ("$ROS_VERSION != 1", True),
        ("$ROS_PYTHON_VERSION == 3 and $ROS_DISTRO == jazzy", True),
        ("$ROS_VERSION == 1 or $ROS_DISTRO == 'jazzy'", True),
        ('($ROS_VERSION == 1 or $ROS_VERSION == 2) and $ROS_PYTHON_VERSION == "3"', True),
        ("$ROS_VERSION == 1 and $ROS_VERSION == 2 or $ROS_DISTRO == noetic", False),
        ("$UNKNOWN == ''", True),
        ("$ROS_DISTRO >= iron", True),
        ("$ROS_DISTRO < humble", False),
    ],
)
def test_conditions(condition: str, holds: bool) -> None:
    assert evaluate_condition(condition) is holds


@pytest.mark.parametrize(
    "condition",
    ["$ROS_VERSION ==", "$ROS_VERSION", "(a == b", "a == b)", "a == b c", "a = b", "and",
     "(" * 5000 + "a == a" + ")" * 5000],
)
def test_malformed_conditions(condition: str) -> None:
    with pytest.raises(ConditionSyntaxError):
        evaluate_condition(condition)


def test_custom_context() -> None:
    assert evaluate_condition("$ROS_VERSION == 1", {"ROS_VERSION": "1"})


@given(st.text(max_size=60))
def test_random_text_is_a_value_or_a_syntax_error(text: str) -> None:
    try:
        assert evaluate_condition(text) in (True, False)
    except ConditionSyntaxError:
        pass
