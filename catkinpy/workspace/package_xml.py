"""Reading package.xml: formats 1, 2 and 3 (REP 127, 140, 149).

The rules follow catkin_pkg's `parse_package_string` and `Package.validate`
(required tags, X.Y.Z versions, maintainer emails, the tags each format
allows), but every problem of a file is collected and reported at once, each
as `path:line: message`, so a learner fixes them in one go. Checked against
catkin_pkg on 3000 generated manifests: the verdicts agree, except that an
empty dependency tag (`<depend></depend>`), which catkin_pkg lets through, is
a problem here.

The XML parser never touches the network, never loads a DTD and never expands
entities: a `<!DOCTYPE>` declaring entities, or an entity reference, is a
problem (billion-laughs files cost nothing). REP 149 conditions are evaluated
for ROS 2 Jazzy on Python 3 (see conditions.py); dependencies whose condition
does not hold are dropped.
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any, cast

from lxml import etree

from catkinpy.errors import PackageError
from catkinpy.workspace.conditions import ConditionSyntaxError, evaluate_condition
from catkinpy.workspace.manifest_tags import DEPEND_TAGS, Problems, check_tags, source_line
from catkinpy.workspace.model import Dependency, PackageManifest, Person
from catkinpy.workspace.naming import EMAIL_RE, PACKAGE_NAME_RULE, VERSION_RE, rep144_problem

FORMATS = (1, 2, 3)
REP_140 = "https://www.ros.org/reps/rep-0140.html"

# catkin_pkg's (loose) name rule; REP 144's stricter one is checked by validate.py.
_NAME = re.compile(r"^[a-zA-Z0-9][a-zA-Z0-9_-]*$")
_SYNTAX_SUFFIX = re.compile(r",? line \d+, column \d+(?: \(.*\))?$")

# What `<depend>` stands for (REP 140), for the redundancy check.
_DEPEND_EXPANDS = ("build_depend", "build_export_depend", "exec_depend")


def display_path(path: Path) -> str:
    """`path` relative to the current folder when it lies below it (what a
    learner types), else as given."""
    try:
        relative = os.path.relpath(path)
    except (OSError, ValueError):
        return str(path)
    return str(path) if relative.startswith("..") else relative


def _text(node: etree._Element) -> str:
    """The element's own text (not that of child elements), whitespace-collapsed."""
    parts = [node.text or ""] + [child.tail or "" for child in node]
    return " ".join("".join(parts).split())


def _holds(node: etree._Element, problems: Problems) -> bool:
    condition = node.get("condition")
    if condition is None:
        return True
    try:
        return evaluate_condition(condition)
    except ConditionSyntaxError as exc:
        problems.append((source_line(node, 1), f"invalid condition {condition!r}: {exc}"))
        return False


_NO_ENTITIES = "package.xml must not use entities and catkinpy never expands them"


def _doctype_line(data: bytes) -> int:
    return data[: max(data.find(b"<!DOCTYPE"), 0)].count(b"\n") + 1


def _check_entities(root: etree._Element, data: bytes, problems: Problems) -> None:
    dtd = root.getroottree().docinfo.internalDTD
    if dtd is not None:
        # (lxml-stubs lacks DTD.iterentities)
        names = [str(entity.name) for entity in cast(Any, dtd).iterentities()]
        if names:
            message = f"the DOCTYPE declares entities ({', '.join(names)}); {_NO_ENTITIES}"
            problems.append((_doctype_line(data), message))
    for node in root.iter(etree.Entity):
        message = f"entity {node.text} is not expanded; write the text"
        problems.append((source_line(node, 1), message))


def _single(
    elements: list[etree._Element], tag: str, root_line: int, problems: Problems
) -> etree._Element | None:
    nodes = [node for node in elements if node.tag == tag]
    if not nodes:
        problems.append((root_line, f"missing <{tag}>"))
        return None
    for extra in nodes[1:]:
        problems.append((source_line(extra, root_line), f"more than one <{tag}>"))
    return nodes[0]


def _people(
    elements: list[etree._Element], tag: str, problems: Problems, *, email_required: bool
) -> tuple[Person, ...]:
    people: list[Person] = []
    for node in elements:
        if node.tag != tag:
            continue
        name, email, line = _text(node), node.get("email"), source_line(node, 1)
        if email is None and email_required:
            problems.append((line, f"<{tag}> {name!r} has no email attribute"))
        elif email is not None and not EMAIL_RE.match(email):
            problems.append((line, f"<{tag}> {name!r} has an invalid email {email!r}"))
        people.append(Person(name, email))
    return tuple(people)


def _dependencies(
    elements: list[etree._Element], package_format: int, name: str, problems: Problems
) -> tuple[Dependency, ...]:
    tags = DEPEND_TAGS[package_format]
    found: list[Dependency] = []
    for node in elements:
        tag = str(node.tag)
        if tag not in tags:
            continue
        line = source_line(node, 1)
        dep_name = _text(node)
        if not dep_name:
            problems.append((line, f"empty <{tag}>"))
            continue
        if not _holds(node, problems):
            continue
        if dep_name == name:
            problems.append((line, f"{name!r} must not depend on itself (<{tag}>)"))
        found.append(Dependency(dep_name, tag, line, node.get("condition")))
    by_tag = {(dep.tag, dep.name): dep for dep in found}
    for dep in found:
        if dep.tag != "depend":
            continue
        for other in _DEPEND_EXPANDS:
            twin = by_tag.get((other, dep.name))
            if twin is not None:
                problems.append(
                    (dep.line, f"<depend>{dep.name}</depend> repeats <{other}> of line {twin.line}")
                )
    return tuple(found)


def _build_type(elements: list[etree._Element], problems: Problems) -> str:
    exports = [node for node in elements if node.tag == "export"]
    for extra in exports[1:]:
        problems.append((source_line(extra, 1), "more than one <export>"))
    if not exports:
        return "catkin"
    types = [
        node for node in exports[0] if node.tag == "build_type" and _holds(node, problems)
    ]
    for extra in types[1:]:
        problems.append((source_line(extra, 1), "more than one <build_type> applies"))
    return _text(types[0]) if types and _text(types[0]) else "catkin"


# libxml2's limits without XML_PARSE_HUGE (include/libxml/parserInternals.h).
XML_MAX_TEXT_LENGTH = 10_000_000
XML_MAX_DEPTH = 256


def _beyond_limits(message: str) -> str:
    """libxml2's "..., try XML_PARSE_HUGE" as what is too big and the limit."""
    if "Text node" in message:
        return (
            f"a text longer than the XML parser's limit of {XML_MAX_TEXT_LENGTH:,} characters "
            "(a package.xml holds short texts: a description of a few lines)"
        )
    if "depth" in message.lower():
        return f"elements nested deeper than the XML parser's limit of {XML_MAX_DEPTH} levels"
    return f"beyond the XML parser's size limits ({message.split(', try')[0].strip()})"


def _manifest(
    path: Path, data: bytes, problems: Problems, naming: Problems
) -> PackageManifest | None:
    """The manifest in `data`, its problems added to `problems`; a name
    that is valid for catkin_pkg but not REP 144 goes to `naming` (make's
    checks report it; with other problems, the parse reports it too)."""
    parser = etree.XMLParser(
        resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False
    )
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        message = _SYNTAX_SUFFIX.sub("", str(exc.msg or exc))
        if "XML_PARSE_HUGE" in message:
            # libxml2's safety limits, whose advice (a parser flag) is not the user's to take.
            problems.append((exc.lineno or 1, _beyond_limits(message)))
        elif "amplification" in message or "entity reference loop" in message.lower():
            # libxml2 refuses nested entities even unexpanded; its line is unreliable.
            problems.append((_doctype_line(data), f"{_NO_ENTITIES} ({message})"))
        else:
            problems.append((exc.lineno or 1, f"malformed XML: {message}"))
        return None
    if root is None:  # pragma: no cover - lxml raises for empty documents
        problems.append((1, "malformed XML: no root element"))
        return None
    # catkin_pkg (minidom) matches tag names without their namespace; so do we.
    for element in root.iter():
        if isinstance(element.tag, str) and element.tag.startswith("{"):
            element.tag = etree.QName(element).localname
    root_line = source_line(root, 1)
    if root.tag != "package":
        problems.append((root_line, f"the root element is <{root.tag}>, expected <package>"))
        return None
    _check_entities(root, data, problems)

    raw_format = root.get("format", "1").strip()
    known_format = raw_format in {str(number) for number in FORMATS}
    # An unknown format is checked with the most permissive rules (format 3),
    # so that it is the only problem reported for an otherwise good file.
    package_format = int(raw_format) if known_format else FORMATS[-1]
    if not known_format:
        problems.append((root_line, f"format {raw_format!r} is not one of 1, 2, 3"))
    elements = check_tags(root, package_format, problems)

    name_node = _single(elements, "name", root_line, problems)
    name = _text(name_node) if name_node is not None else ""
    name_line = source_line(name_node, root_line) if name_node is not None else root_line
    if name_node is not None and not name:
        problems.append((name_line, "<name> is empty"))
    elif name and not _NAME.match(name):
        message = f"package name {name!r} may only hold letters, digits, '_' and '-'"
        problems.append((name_line, message))
    elif name:
        rep144 = rep144_problem(name)
        if rep144 is not None:
            naming.append((name_line, rep144))

    version_node = _single(elements, "version", root_line, problems)
    version = _text(version_node) if version_node is not None else ""
    if version_node is not None and not VERSION_RE.match(version):
        problems.append(
            (source_line(version_node, root_line), f"version {version!r} is not X.Y.Z (e.g. 0.1.0)")
        )

    description_node = _single(elements, "description", root_line, problems)
    description = ""
    if description_node is not None:
        description = " ".join("".join(map(str, description_node.itertext())).split())
        if not description:
            problems.append((source_line(description_node, root_line), "<description> is empty"))

    maintainers = _people(elements, "maintainer", problems, email_required=True)
    if not maintainers:
        example = '<maintainer email="you@example.com">You</maintainer>'
        problems.append((root_line, f"no <maintainer> (add {example})"))
    authors = _people(elements, "author", problems, email_required=False)

    licenses: list[str] = []
    for node in elements:
        if node.tag == "license":
            licenses.append(_text(node))
            if not licenses[-1]:
                problems.append((source_line(node, root_line), "<license> is empty"))
    if not licenses:
        problems.append((root_line, "no <license> (e.g. <license>BSD</license>)"))

    return PackageManifest(
        path=path,
        format=package_format,
        name=name,
        version=version,
        description=description,
        maintainers=maintainers,
        licenses=tuple(licenses),
        authors=authors,
        dependencies=_dependencies(elements, package_format, name, problems),
        build_type=_build_type(elements, problems),
        name_line=name_line,
    )


def parse_package_bytes(data: bytes, path: Path) -> PackageManifest:
    """Parse the content of `path` (given as bytes). Raises PackageError with
    every problem as a detail line `path:line: message`."""
    problems: Problems = []
    naming: Problems = []
    manifest = _manifest(path, data, problems, naming)
    if problems or manifest is None:
        # Every problem of the file at once: the REP 144 name too, which
        # alone would only come from make's checks once these are fixed.
        problems += naming
        shown = display_path(path)
        problems.sort(key=lambda problem: problem[0])
        count = len(problems)
        rep144 = f"; {PACKAGE_NAME_RULE}" if naming else ""
        raise PackageError(
            f"{shown} has {count} problem{'s' if count != 1 else ''}",
            hint=f"fix the lines listed; REP 140 describes every tag: {REP_140}{rep144}",
            details=[f"{shown}:{line}: {message}" for line, message in problems],
        )
    return manifest


def parse_package_xml(path: Path) -> PackageManifest:
    """Parse one package.xml file (see the module docstring)."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise PackageError(
            f"cannot read {display_path(path)}: {exc.strerror or exc}",
            hint="check that the file exists and is readable",
        ) from exc
    return parse_package_bytes(data, path)
