"""Which tags and attributes each package.xml format allows (REP 127, 140,
149), as catkin_pkg's parser checks them: an unknown tag or attribute is a
problem, and only <description> and <export> may hold elements.
"""

from __future__ import annotations

from lxml import etree

Problems = list[tuple[int, str]]  # (line, message)

_VERSION_ATTRS = ("version_lt", "version_lte", "version_eq", "version_gte", "version_gt")

DEPEND_TAGS: dict[int, tuple[str, ...]] = {
    1: ("build_depend", "buildtool_depend", "run_depend", "test_depend"),
    2: (
        "depend",
        "build_depend",
        "build_export_depend",
        "buildtool_depend",
        "buildtool_export_depend",
        "exec_depend",
        "test_depend",
        "doc_depend",
    ),
}
DEPEND_TAGS[3] = DEPEND_TAGS[2]


def known_attributes(package_format: int) -> dict[str, tuple[str, ...]]:
    """Tag -> the attributes it may carry, for one format."""
    depend_attrs = _VERSION_ATTRS + (("condition",) if package_format > 2 else ())
    known: dict[str, tuple[str, ...]] = {
        "name": (),
        "version": ("compatibility",),
        "description": (),
        "maintainer": ("email",),
        "license": ("file",) if package_format > 2 else (),
        "url": ("type",),
        "author": ("email",),
        "conflict": depend_attrs,
        "replace": depend_attrs,
        "export": (),
    }
    for tag in DEPEND_TAGS[package_format]:
        known[tag] = depend_attrs
    if package_format > 2:
        known["group_depend"] = ("condition",)
        known["member_of_group"] = ("condition",)
    return known


def source_line(node: etree._Element, default: int) -> int:
    """The line of `node` in its file (lxml may not know it for some nodes)."""
    line = node.sourceline
    return line if isinstance(line, int) and line > 0 else default


def check_tags(
    root: etree._Element, package_format: int, problems: Problems
) -> list[etree._Element]:
    """The element children of <package>, checking tags, attributes and nesting."""
    known = known_attributes(package_format)
    elements = [child for child in root if isinstance(child.tag, str)]
    for key in map(str, root.attrib):
        if key != "format" and not key.startswith("{"):
            message = f"<package> does not take attribute {key!r}"
            problems.append((source_line(root, 1), message))
    for node in elements:
        line = source_line(node, 1)
        tag = str(node.tag)
        if tag not in known:
            message = f"unknown tag <{tag}> for format {package_format}"
            if tag == "run_depend" and package_format >= 2:
                message += " (use <exec_depend> instead of <run_depend> from format 2 on)"
            elif tag in DEPEND_TAGS[2] and package_format < 2:
                message += f' (<{tag}> needs <package format="2">, or use <run_depend>)'
            problems.append((line, message))
            continue
        for attribute in map(str, node.attrib):
            if attribute not in known[tag] and not attribute.startswith("{"):
                problems.append((line, f"<{tag}> does not take attribute {attribute!r}"))
        children = [str(child.tag) for child in node if isinstance(child.tag, str)]
        if children and tag not in ("description", "export"):
            listed = ", ".join(f"<{child}>" for child in children)
            problems.append((line, f"<{tag}> must not contain elements ({listed})"))
    return elements
