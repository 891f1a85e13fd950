"""Fuzzing the loader: random launch XML (known and unknown tags,
attributes, substitution-looking values, raw bytes) either loads into a
plan or fails with LaunchError, never anything else. (`command=` is left
out: it runs a program, which random text must not choose.)"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from catkinpy.errors import LaunchError
from catkinpy.launch.loader import load_launch
from catkinpy.launch.plan import LaunchPlan

TAGS = ["node", "param", "rosparam", "arg", "include", "group", "remap", "env", "machine",
        "test", "launch", "master", "weird"]
ATTRS = ["name", "pkg", "type", "value", "default", "if", "unless", "ns", "file", "from", "to",
         "args", "output", "respawn", "required", "respawn_delay", "clear_params",
         "param", "subst_value", "textfile", "pass_all_args", "cwd", "launch-prefix", "address",
         "doc", "junk"]
VALUES = st.one_of(
    st.sampled_from(["", "true", "false", "1", "0", "x", "/a/b", "~p", "screen", "log",
                     "$(arg a)", "$(arg", "$(eval 1+1)", "$(eval a)", "$(find demo_pkg)",
                     "$(env HOME)", "$(optenv Z d)", "$(anon n)", "$(dirname)/t.launch",
                     "$(dirname)", "$()", "$(foo)", "1.5", "{a: 1}", "[1, 2]", "localhost",
                     "$(eval __x)", "$(eval 10**10**10)", "load", "dump", "a:=b"]),
    st.text(max_size=12),
)


def find(package: str) -> Path:
    if package != "demo_pkg":
        raise LookupError(package)
    return Path("/nonexistent/demo_pkg")


ATTRIBUTES = st.dictionaries(st.sampled_from(ATTRS), VALUES, max_size=5)
BODIES = st.sampled_from(["", "a: 1", "[1]", "{", "$(arg a)"])


def render(tag: str, attrs: dict[str, str], children: list[str], body: str) -> str:
    text = "".join(f" {k}={quoteattr(v)}" for k, v in attrs.items())
    return f"<{tag}{text}>{''.join(children)}{body}</{tag}>"


ELEMENTS = st.recursive(
    st.builds(render, st.sampled_from(TAGS), ATTRIBUTES, st.just([]), BODIES),
    lambda children: st.builds(
        render, st.sampled_from(TAGS), ATTRIBUTES, st.lists(children, max_size=3), BODIES
    ),
    max_leaves=12,
)


def load(tmp_path: Path, data: bytes, args: list[str]) -> LaunchPlan | None:
    path = tmp_path / "t.launch"
    path.write_bytes(data)
    try:
        return load_launch(path, args, find, environ={"HOME": "/h"})
    except LaunchError as error:
        assert error.message
        return None


@settings(max_examples=400, deadline=2000, suppress_health_check=[HealthCheck.too_slow,
          HealthCheck.function_scoped_fixture])
@given(st.lists(ELEMENTS, max_size=6), st.lists(st.sampled_from(["a:=1", "b:=x", "a:="])))
def test_random_launch_xml_only_raises_launch_error(
    tmp_path: Path, children: list[str], args: list[str]
) -> None:
    plan = load(tmp_path, ("<launch>" + "".join(children) + "</launch>").encode(), args)
    if plan is not None:
        assert all(node.full_name.startswith("/") for node in plan.nodes)


@settings(max_examples=80, deadline=2000,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.binary(max_size=200))
def test_random_bytes_only_raise_launch_error(tmp_path: Path, data: bytes) -> None:
    load(tmp_path, data, [])
