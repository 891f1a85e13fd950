"""package.xml parsing: formats 1-3, every problem at once, safe XML."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from catkinpy.errors import PackageError
from catkinpy.workspace.model import Dependency, Person
from catkinpy.workspace.package_xml import parse_package_bytes, parse_package_xml
from tests.support.trees import package_xml

HEAD = '<?xml version="1.0"?>\n'
REQUIRED = (
    "  <name>foo</name>\n"
    "  <version>0.1.0</version>\n"
    "  <description>Foo</description>\n"
    '  <maintainer email="me@example.com">Me</maintainer>\n'
    "  <license>BSD</license>\n"
)


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "src" / "foo" / "package.xml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def problems(tmp_path: Path, text: str) -> list[str]:
    """The detail lines of the error, with the path stripped."""
    path = write(tmp_path, text)
    with pytest.raises(PackageError) as info:
        parse_package_xml(path)
    prefix = f"{path}:"
    assert all(line.startswith(prefix) for line in info.value.details), info.value.details
    return [line[len(prefix) :] for line in info.value.details]


def test_format_2_manifest(tmp_path: Path) -> None:
    text = HEAD + '<package format="2">\n' + REQUIRED + (
        "  <author>Someone</author>\n"  # line 8
        "  <buildtool_depend>catkin</buildtool_depend>\n"
        "  <depend>rclpy</depend>\n"
        "  <exec_depend>std_msgs</exec_depend>\n"
        "</package>\n"
    )
    manifest = parse_package_xml(write(tmp_path, text))
    assert manifest.format == 2
    assert (manifest.name, manifest.version, manifest.description) == ("foo", "0.1.0", "Foo")
    assert manifest.maintainers == (Person("Me", "me@example.com"),)
    assert manifest.authors == (Person("Someone", None),)
    assert manifest.licenses == ("BSD",)
    assert manifest.name_line == 3
    assert manifest.build_type == "catkin"
    assert manifest.dependencies == (
        Dependency("catkin", "buildtool_depend", 9),
        Dependency("rclpy", "depend", 10),
        Dependency("std_msgs", "exec_depend", 11),
    )
    assert manifest.depend_names() == ["catkin", "rclpy", "std_msgs"]


def test_format_1_is_the_default_and_has_run_depend(tmp_path: Path) -> None:
    text = HEAD + "<package>\n" + REQUIRED + "  <run_depend>rospy</run_depend>\n</package>\n"
    manifest = parse_package_xml(write(tmp_path, text))
    assert manifest.format == 1
    assert manifest.dependencies == (Dependency("rospy", "run_depend", 8),)


def test_format_1_rejects_format_2_tags_with_advice(tmp_path: Path) -> None:
    text = HEAD + "<package>\n" + REQUIRED + "  <exec_depend>rospy</exec_depend>\n</package>\n"
    assert problems(tmp_path, text) == [
        '8: unknown tag <exec_depend> for format 1 (<exec_depend> needs <package format="2">, '
        "or use <run_depend>)"
    ]


def test_format_3_conditions_are_evaluated_for_ros_2(tmp_path: Path) -> None:
    text = HEAD + '<package format="3">\n' + REQUIRED + (
        '  <depend condition="$ROS_VERSION == 1">roscpp</depend>\n'
        '  <depend condition="$ROS_VERSION == 2">rclpy</depend>\n'
        '  <exec_depend condition="$ROS_PYTHON_VERSION == 2">python-yaml</exec_depend>\n'
        "  <exec_depend condition=\"$ROS_DISTRO == 'jazzy' and ($ROS_VERSION != 1)\">"
        "std_msgs</exec_depend>\n"
        "  <export>\n"
        '    <build_type condition="$ROS_VERSION == 1">catkin</build_type>\n'
        '    <build_type condition="$ROS_VERSION == 2">ament_python</build_type>\n'
        "  </export>\n"
        "</package>\n"
    )
    manifest = parse_package_xml(write(tmp_path, text))
    assert [dep.name for dep in manifest.dependencies] == ["rclpy", "std_msgs"]
    assert manifest.dependencies[0].condition == "$ROS_VERSION == 2"
    assert manifest.build_type == "ament_python"


def test_three_problems_are_all_reported(tmp_path: Path) -> None:
    text = HEAD + (
        '<package format="2">\n'
        "  <name>foo</name>\n"
        "  <version>1.0</version>\n"
        "  <description>Foo</description>\n"
        "  <maintainer>Me</maintainer>\n"
        "</package>\n"
    )
    path = write(tmp_path, text)
    with pytest.raises(PackageError) as info:
        parse_package_xml(path)
    assert info.value.message == f"{path} has 3 problems"
    assert info.value.details == [
        f"{path}:2: no <license> (e.g. <license>BSD</license>)",
        f"{path}:4: version '1.0' is not X.Y.Z (e.g. 0.1.0)",
        f"{path}:6: <maintainer> 'Me' has no email attribute",
    ]
    assert info.value.hint is not None and "REP 140" in info.value.hint


def test_path_is_shown_relative_to_the_current_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = write(tmp_path, HEAD + '<package format="2">\n</package>\n')
    monkeypatch.chdir(tmp_path)
    with pytest.raises(PackageError) as info:
        parse_package_xml(path)
    assert info.value.message == "src/foo/package.xml has 5 problems"
    assert info.value.details[0] == "src/foo/package.xml:2: missing <name>"


def test_missing_and_empty_required_tags(tmp_path: Path) -> None:
    text = HEAD + (
        '<package format="2">\n'
        "  <name> </name>\n"
        "  <version>0.1.0</version>\n"
        "  <description/>\n"
        "  <license></license>\n"
        "</package>\n"
    )
    assert problems(tmp_path, text) == [
        '2: no <maintainer> (add <maintainer email="you@example.com">You</maintainer>)',
        "3: <name> is empty",
        "5: <description> is empty",
        "6: <license> is empty",
    ]


def test_each_problem_of_a_messy_file(tmp_path: Path) -> None:
    text = HEAD + (
        '<package format="2" color="red">\n'
        "  <name>foo bar</name>\n"
        "  <name>again</name>\n"
        "  <version>0.1.0</version>\n"
        "  <description>Foo</description>\n"
        '  <maintainer email="not-an-email">Me</maintainer>\n'
        "  <license>BSD</license>\n"
        "  <run_depend>rospy</run_depend>\n"
        "  <exec_depend version_gte='1' flavour='x'>a</exec_depend>\n"
        "  <exec_depend><b>bold</b>c</exec_depend>\n"
        "  <build_depend></build_depend>\n"
        "  <depend>foo bar</depend>\n"
        "  <depend>a</depend>\n"
        "  <frobnicate/>\n"
        "</package>\n"
    )
    assert problems(tmp_path, text) == [
        "2: <package> does not take attribute 'color'",
        "3: package name 'foo bar' may only hold letters, digits, '_' and '-'",
        "4: more than one <name>",
        "7: <maintainer> 'Me' has an invalid email 'not-an-email'",
        "9: unknown tag <run_depend> for format 2 (use <exec_depend> instead of <run_depend> "
        "from format 2 on)",
        "10: <exec_depend> does not take attribute 'flavour'",
        "11: <exec_depend> must not contain elements (<b>)",
        "12: empty <build_depend>",
        "13: 'foo bar' must not depend on itself (<depend>)",
        "14: <depend>a</depend> repeats <exec_depend> of line 10",
        "15: unknown tag <frobnicate> for format 2",
    ]


def test_a_default_namespace_is_ignored_as_catkin_pkg_does(tmp_path: Path) -> None:
    text = HEAD + '<package format="2" xmlns="http://example.com/ns">\n' + REQUIRED + "</package>\n"
    assert parse_package_xml(write(tmp_path, text)).name == "foo"


def test_unknown_format(tmp_path: Path) -> None:
    text = HEAD + '<package format="4">\n' + REQUIRED + "</package>\n"
    assert problems(tmp_path, text) == ["2: format '4' is not one of 1, 2, 3"]


def test_malformed_xml_names_the_line(tmp_path: Path) -> None:
    text = HEAD + '<package format="2">\n' + REQUIRED + "  <depend>rclpy</dep>\n</package>\n"
    [problem] = problems(tmp_path, text)
    assert problem.startswith("8: malformed XML: Opening and ending tag mismatch: depend")


def test_wrong_root(tmp_path: Path) -> None:
    assert problems(tmp_path, HEAD + "\n<manifest>\n</manifest>\n") == [
        "3: the root element is <manifest>, expected <package>"
    ]


def test_billion_laughs_is_not_expanded(tmp_path: Path) -> None:
    levels = ['<!ENTITY lol0 "lol">'] + [
        f'<!ENTITY lol{n} "{f"&lol{n - 1};" * 10}">' for n in range(1, 10)
    ]
    text = HEAD + (
        "<!DOCTYPE package [\n" + "\n".join(levels) + "\n]>\n"
        '<package format="2">\n'
        "  <name>&lol9;</name>\n"  # line 14
        "  <version>0.1.0</version>\n"
        "  <description>Foo</description>\n"
        '  <maintainer email="me@example.com">Me</maintainer>\n'
        "  <license>BSD</license>\n"
        "</package>\n"
    )
    started = time.process_time()  # this process's CPU: neighbours do not count
    found = problems(tmp_path, text)
    assert time.process_time() - started < 1.0
    # libxml2 refuses the nesting itself (the wording is libxml2's).
    [problem] = found
    assert problem.startswith("2: package.xml must not use entities and catkinpy never expands")


def test_libxml2_limits_are_said_without_its_parser_flag(tmp_path: Path) -> None:
    # libxml2 says "try XML_PARSE_HUGE", advice for whoever calls the parser (issue 19 item 19).
    huge = REQUIRED.replace(">Foo<", f">{'x' * 10_000_001}<")
    [text_problem] = problems(tmp_path, HEAD + '<package format="2">\n' + huge + "</package>\n")
    assert text_problem == (
        "5: a text longer than the XML parser's limit of 10,000,000 characters "
        "(a package.xml holds short texts: a description of a few lines)"
    )
    deep = "  <export>" + "<a>" * 300 + "</a>" * 300 + "</export>\n"
    text = HEAD + '<package format="2">\n' + REQUIRED + deep + "</package>\n"
    [depth_problem] = problems(tmp_path, text)
    assert depth_problem == "8: elements nested deeper than the XML parser's limit of 256 levels"


def test_small_entities_are_reported_not_expanded(tmp_path: Path) -> None:
    text = HEAD + (
        '<!DOCTYPE package [<!ENTITY me "foo">]>\n'
        '<package format="2">\n' + REQUIRED.replace(">foo<", ">&me;<") + "</package>\n"
    )
    assert problems(tmp_path, text) == [
        "2: the DOCTYPE declares entities (me); package.xml must not use entities and catkinpy "
        "never expands them",
        "4: entity &me; is not expanded; write the text",
        "4: <name> is empty",
    ]


def test_external_entity_is_not_read(tmp_path: Path) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET", encoding="utf-8")
    text = HEAD + (
        f'<!DOCTYPE package [<!ENTITY x SYSTEM "file://{secret}">]>\n'
        '<package format="2">\n' + REQUIRED.replace(">Foo<", ">&x;<") + "</package>\n"
    )
    found = problems(tmp_path, text)
    assert not any("TOP-SECRET" in line for line in found)
    assert "6: entity &x; is not expanded; write the text" in found


def test_invalid_condition_is_a_problem(tmp_path: Path) -> None:
    text = HEAD + '<package format="3">\n' + REQUIRED + (
        '  <depend condition="$ROS_VERSION ==">rclpy</depend>\n</package>\n'
    )
    [problem] = problems(tmp_path, text)
    assert problem.startswith("8: invalid condition '$ROS_VERSION ==':")


def test_condition_needs_format_3(tmp_path: Path) -> None:
    text = HEAD + '<package format="2">\n' + REQUIRED + (
        '  <depend condition="$ROS_VERSION == 2">rclpy</depend>\n</package>\n'
    )
    assert problems(tmp_path, text) == ["8: <depend> does not take attribute 'condition'"]


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(PackageError, match="cannot read .*package.xml"):
        parse_package_xml(tmp_path / "package.xml")


def test_helper_manifest_is_valid(tmp_path: Path) -> None:
    manifest = parse_package_xml(write(tmp_path, package_xml("foo", ["rclpy"])))
    assert manifest.depend_names() == ["catkin", "rclpy"]


TAGS = ["name", "version", "description", "maintainer", "license", "depend", "exec_depend",
        "run_depend", "export", "build_type", "author", "url", "unknown"]
ATTRS = ["", ' email="a@b.cd"', ' condition="$ROS_VERSION == 2"', ' condition="("', ' x="1"']
element = st.builds(
    lambda tag, attr, text: f"<{tag}{attr}>{text}</{tag}>",
    st.sampled_from(TAGS),
    st.sampled_from(ATTRS),
    st.sampled_from(["", "foo", "0.1.0", "1.0", "&amp;", "<b>x</b>", "&lol;", " "]),
)
document = st.builds(
    lambda fmt, body, doctype: f"{doctype}<package{fmt}>{''.join(body)}</package>",
    st.sampled_from(["", ' format="1"', ' format="2"', ' format="3"', ' format="x"']),
    st.lists(element, max_size=12),
    st.sampled_from(["", '<!DOCTYPE package [<!ENTITY lol "x">]>', "<!DOCTYPE package>"]),
)


def check_only_package_errors(data: bytes) -> None:
    try:
        manifest = parse_package_bytes(data, Path("src/x/package.xml"))
    except PackageError as error:
        assert error.details
        assert all(line.startswith("src/x/package.xml:") for line in error.details)
    else:
        assert manifest.name


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=300))
def test_random_bytes_only_raise_package_error(data: bytes) -> None:
    check_only_package_errors(data)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=300))
def test_random_text_only_raises_package_error(text: str) -> None:
    check_only_package_errors(text.encode("utf-8", errors="surrogatepass"))


@settings(max_examples=400, deadline=None)
@given(document)
def test_random_manifests_only_raise_package_error(text: str) -> None:
    check_only_package_errors(text.encode("utf-8"))
