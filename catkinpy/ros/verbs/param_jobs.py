"""`param list / get / set / dump / load / delete` (rosparam) as jobs (see
jobs.py). Files are the CLI's: `load` gets the file's text, `dump` writes
its YAML to the output, which the CLI prints or writes to the file."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.ros.verbs.output import Output

if TYPE_CHECKING:
    from catkinpy.ros.graph.live import Graph
    from catkinpy.ros.params.client import ParamClient


def yaml_text(value: Any) -> str:
    """A value as rosparam prints it: YAML, without the `...` end marker
    PyYAML adds after a lone scalar."""
    import yaml

    text = yaml.safe_dump(value, default_flow_style=False, sort_keys=True)
    if text.endswith("\n...\n"):
        text = text[:-5]
    return text.rstrip("\n")


def pretty_text(value: Any, indent: str = "") -> str:
    """`rosparam get -p`: a mapping as indented `key: value` lines (a
    multi-line text as a `|` block), a text as itself; other values as YAML.
    Like rosparam's, this is for reading, not YAML to load again."""
    import yaml

    if isinstance(value, str) and not indent:
        return value
    if not isinstance(value, dict):
        return yaml_text(value)
    lines: list[str] = []
    for key in sorted(value):
        item = value[key]
        if isinstance(item, dict):
            lines.append(f"{indent}{key}:")
            nested = pretty_text(item, indent + "  ")
            lines += [nested] if nested else []
        elif isinstance(item, str) and "\n" in item:
            lines.append(f"{indent}{key}: |")
            lines += [f"{indent}  {line}" for line in item.split("\n")]
        elif isinstance(item, str):
            lines.append(f"{indent}{key}: {item}")
        else:
            dump = yaml.safe_dump(item, default_flow_style=False)
            dump = dump[:-4] if dump.endswith("\n...\n") else dump
            lines.append(f"{indent}{key}: {dump.rstrip(chr(10))}")
    return "\n".join(lines)


def check_param_name(name: str, root: bool = False) -> None:
    """A RosError for a name no parameter, node or namespace can have
    (`root`: `/`, every parameter, is a name too)."""
    from catkinpy.ros.graph.name_rules import check_name
    from catkinpy.ros.params.names import normalize

    if not (root and name.strip() and normalize(name) == "/"):
        check_name(name, "parameter", extra=".")


def _client(graph: Graph) -> ParamClient:
    from catkinpy.ros.params.client import ParamClient

    return ParamClient(graph)


def _warn_silent(verb: str, client: ParamClient, output: Output) -> None:
    for node in client.silent:
        output.err(f"catkinpy param {verb}: warning: no answer from [{node}]; "
                   "its parameters left out\n")  # fmt: skip


def _passed(args: Mapping[str, Any], _output: Output) -> Mapping[str, Any]:
    return args


def run_list(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    from catkinpy.ros.params.names import normalize

    client = _client(graph)
    names = client.all_names()
    _warn_silent("list", client, output)
    prefix = normalize(str(args.get("namespace") or "/"))
    shown = [n for n in names if prefix == "/" or n == prefix or n.startswith(prefix + "/")]
    output.out("".join(name + "\n" for name in shown))


def run_get(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    client = _client(graph)
    value = client.get(str(args["name"]))
    _warn_silent("get", client, output)
    output.out((pretty_text(value) if args.get("pretty") else yaml_text(value)) + "\n")


def prepare_set(args: Mapping[str, Any], _output: Output) -> dict[str, Any]:
    """{ROS 1 name: value} of `param set NAME VALUE`, VALUE read as YAML
    (or `-t FILE`: the file's text as a string; `-b FILE`: its bytes, sent
    base64-encoded, as a byte array)."""
    from catkinpy.errors import RosError
    from catkinpy.ros.messages.convert import parse_yaml
    from catkinpy.ros.params.names import flatten

    name = str(args["name"])
    parsed: Any
    if "binary" in args:  # `-b FILE`: the file's bytes, read by the CLI
        import base64

        from catkinpy.ros.params.values import byte_array

        parsed = byte_array(base64.b64decode(str(args["binary"])))
    elif "text" in args:  # `-t FILE`: the file's text, read by the CLI
        parsed = str(args["text"])
    else:
        value = str(args["value"])
        # rosparam: an empty argument is the empty string, not YAML's null.
        parsed = "" if value == "" else parse_yaml(value, "parameter value")
    if parsed is None:
        raise RosError(f"cannot set [{name}] to null",
                       hint="give a value; quote an empty string as ''")  # fmt: skip
    try:
        values = flatten(parsed, name)
    except ValueError as error:
        raise RosError(str(error)) from None
    for full in values:
        check_param_name(full)
    return values


def run_set_many(graph: Graph, values: dict[str, Any], _output: Output) -> None:
    _client(graph).set_many(values)


def run_dump(graph: Graph, args: Mapping[str, Any], output: Output) -> None:
    client = _client(graph)
    tree = client.tree(str(args.get("namespace") or "/"))
    _warn_silent("dump", client, output)
    output.out(yaml_text(tree) + "\n")


def prepare_load(args: Mapping[str, Any], _output: Output) -> Any:
    """{ROS 1 name: value} of a parameter file's text (NOTHING: an empty file)."""
    from catkinpy.errors import RosError
    from catkinpy.ros.messages.convert import parse_yaml
    from catkinpy.ros.params.names import flatten

    file, namespace = str(args["file"]), str(args.get("namespace") or "/")
    tree = parse_yaml(str(args["text"]), f"YAML in {file}")
    if tree is None:
        from catkinpy.ros.verbs.jobs import NOTHING

        return NOTHING
    if not isinstance(tree, dict) and namespace == "/":
        raise RosError(f"{file} holds a single value, not a mapping of names", hint="give NODE")
    check_param_name(namespace, root=True)
    try:
        values = flatten(tree, namespace)
    except ValueError as error:
        raise RosError(f"{file}: {error}") from None
    for full in values:
        try:
            check_param_name(full)
        except RosError as error:
            raise RosError(f"{file}: {error.message}", hint="fix the name in the file") from None
    return values


def run_delete(graph: Graph, args: Mapping[str, Any], _output: Output) -> None:
    _client(graph).delete(str(args["name"]))


JOBS = {
    "param_list": (_passed, run_list),
    "param_get": (_passed, run_get),
    "param_set": (prepare_set, run_set_many),
    "param_dump": (_passed, run_dump),
    "param_load": (prepare_load, run_set_many),
    "param_delete": (_passed, run_delete),
}
