"""The safe $(eval): roslaunch's expressions work, nothing else does, and
no input takes long or escapes the whitelist."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from catkinpy.launch.substitutions import (
    ArgMissing,
    SubstitutionContext,
    SubstitutionError,
    resolve,
)
from catkinpy.safe_eval import EvalError, evaluate

ARGS = {"x": "4", "name": "cam", "flag": "true", "ratio": "0.5"}


def ctx() -> SubstitutionContext:
    return SubstitutionContext(
        ARGS, Path("/ws/src/pkg/launch/a.launch"), lambda p: Path(f"/pkgs/{p}"), {"HOME": "/h"}
    )


@pytest.mark.parametrize(
    ("expression", "value"),
    [
        ("x * 2 + 1", "9"),
        ("x / 8", "0.5"),
        ("x // 3", "1"),
        ("x % 3", "1"),
        ("2 ** 10", "1024"),
        ("-x", "-4"),
        ("arg('name') + '_1'", "cam_1"),
        ("flag and x > 3", "True"),
        ("not flag", "False"),
        ("true or false", "True"),
        ("'big' if x > 10 else 'small'", "small"),
        ("name in ['cam', 'lidar']", "True"),
        ("name not in ('a', 'b')", "True"),
        ("1 < x <= 4", "True"),
        ("ratio * 2", "1.0"),
        ("find('demo') + '/x'", "/pkgs/demo/x"),
        ("env('HOME')", "/h"),
        ("optenv('NOPE', 'd')", "d"),
        ("optenv('NOPE')", ""),
        ("dirname()", "/ws/src/pkg/launch"),
        ("int('3') + float(x)", "7.0"),
        ("radians(180) == pi", "True"),
        ("min(1, x)", "1"),
        ("None", "None"),
    ],
)
def test_roslaunch_expressions(expression: str, value: str) -> None:
    assert resolve(f"$(eval {expression})", ctx()) == value


@pytest.mark.parametrize(
    "expression",
    [
        "__import__('os')",
        "open('/etc/passwd')",
        "().__class__",
        "x.real",
        "[1, 2][0]",
        "[i for i in 'ab']",
        "lambda: 1",
        "eval('1')",
        "getattr(x, 'y')",
        "print(1)",
        "b'bytes'",
        "x if",
        "1 << 2",
        "~1",
        "'%s' % x",
        "int(x=1)",
        "10 ** 10 ** 10",
        "'a' * 10 ** 9",
        "[0] * 10 ** 9",
        "9 ** 9999",
        "(2 ** 1000) * (2 ** 1000)",
        "1 / 0",
        "'a' < 1",
        "sqrt(-1)",
        "floor(1e400)",
        "(" * 1000 + "1" + ")" * 1000,
        "-" * 3000 + "1",
    ],
)
def test_refused_or_failed_expressions_are_substitution_errors(expression: str) -> None:
    started = time.process_time()  # this process's CPU: neighbours do not count
    with pytest.raises(SubstitutionError):
        resolve(f"$(eval {expression})", ctx())
    assert time.process_time() - started < 1.0


def test_missing_arg_in_eval_is_arg_missing() -> None:
    with pytest.raises(ArgMissing) as caught:
        resolve("$(eval nope + 1)", ctx())
    assert caught.value.name == "nope"
    with pytest.raises(ArgMissing):
        resolve("$(eval arg('nope'))", ctx())


def test_eval_only_as_whole_attribute() -> None:
    with pytest.raises(SubstitutionError, match="whole attribute"):
        resolve("a $(eval 1)", ctx())


def test_substitution_scanner_rules() -> None:
    c = ctx()
    assert resolve("$(arg name)/$(arg x)", c) == "cam/4"
    assert resolve("costs $5 and $()", c) == "costs $5 and $()"
    assert resolve("$$(arg x)", c) == "$4"
    assert resolve("$(optenv NOPE a b  c)", c) == "a b c"
    assert resolve("$(arg", c) == "$(arg"
    for bad in ("$(arg $(arg x))", "$(arg (x))", "$( )", "$(arg)", "$(arg a b)", "$(nope)"):
        with pytest.raises(SubstitutionError):
            resolve(bad, c)


def names(name: str) -> Any:
    raise EvalError(f"no {name}")


@settings(max_examples=300, deadline=1000)
@given(st.text(max_size=80))
def test_any_text_gives_a_string_or_eval_error(text: str) -> None:
    try:
        assert isinstance(evaluate(text, names, {}), str)
    except EvalError:
        pass


ATOMS = st.sampled_from(["1", "2", "10", "x", "'a'", "true", "1.5", "[1]", "arg('x')", "-3"])
OPS = st.sampled_from([" + ", " * ", " ** ", " - ", " / ", " % ", " and ", " or ", " < ", " in "])


@settings(max_examples=300, deadline=1000)
@given(st.lists(st.tuples(ATOMS, OPS), min_size=1, max_size=12), ATOMS)
def test_expression_soup_is_bounded(pairs: list[tuple[str, str]], last: str) -> None:
    text = "".join(a + o for a, o in pairs) + last
    started = time.process_time()
    try:
        resolve(f"$(eval {text})", ctx())
    except SubstitutionError:
        pass
    assert time.process_time() - started < 1.0
