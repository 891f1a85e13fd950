"""Where catkinpy's own built interfaces (tf2_msgs) are looked for, and when
they count: after the workspaces' devel spaces, only when built and when no
workspace built a package of the same name. No compiling here (the one
build is test_rosbot_tf's)."""

from __future__ import annotations

import os
from pathlib import Path

from catkinpy.interfaces.bundled_cache import (
    BUNDLED_INTERFACES,
    CACHE_VAR,
    built_devel,
    bundled_devel,
    cache_home,
    cache_key,
    cached_devels,
    definition_folder,
)
from catkinpy.interfaces.finding import interface_files
from catkinpy.ros.nodes.environment import node_environment, workspace_node_environment
from tests.support.cli import catkinpy


def _fake_built(devel: Path, packages: tuple[str, ...] = ("tf2_msgs",)) -> Path:
    index = devel / "share" / "ament_index" / "resource_index" / "rosidl_interfaces"
    index.mkdir(parents=True)
    for name in packages:
        (index / name).write_text("msg/TFMessage.idl\n")
    return devel


def test_the_cache_folder_follows_the_variables(tmp_path: Path) -> None:
    assert cache_home({CACHE_VAR: str(tmp_path / "own"), "XDG_CACHE_HOME": "/x"}) == (
        tmp_path / "own"
    )
    assert cache_home({"XDG_CACHE_HOME": str(tmp_path)}) == tmp_path / "catkinpy"
    assert cache_home({"XDG_CACHE_HOME": "relative", "HOME": str(tmp_path)}) == (
        tmp_path / ".cache" / "catkinpy"
    )
    env = {CACHE_VAR: str(tmp_path)}
    assert bundled_devel(env) == tmp_path / "interfaces" / cache_key()
    assert cache_key().startswith("0.") and "-py3" in cache_key()


def test_the_bundled_definition_is_tf2_msgs_tfmessage() -> None:
    assert BUNDLED_INTERFACES == ("tf2_msgs",)
    files = interface_files(definition_folder("tf2_msgs"), "tf2_msgs")
    assert files.names("msg") == {"TFMessage"}
    text = (definition_folder("tf2_msgs") / "msg" / "TFMessage.msg").read_text(encoding="utf-8")
    assert text == "geometry_msgs/TransformStamped[] transforms\n"


def test_only_a_complete_build_counts(tmp_path: Path) -> None:
    env = {CACHE_VAR: str(tmp_path)}
    assert built_devel(env) is None and cached_devels([], env) == []
    devel = bundled_devel(env)
    # A killed build's leftover, beside the folder: never taken.
    _fake_built(devel.parent / f".{devel.name}.build-123" / "devel")
    assert built_devel(env) is None
    _fake_built(devel)
    assert built_devel(env) == devel
    assert cached_devels([], env) == [devel]


def test_a_workspace_tf2_msgs_wins(tmp_path: Path) -> None:
    env = {CACHE_VAR: str(tmp_path / "cache")}
    cached = _fake_built(bundled_devel(env))
    other = _fake_built(tmp_path / "ws" / "devel", ("demo_msgs",))
    assert cached_devels([other], env) == [cached]
    own = _fake_built(tmp_path / "ws2" / "devel", ("tf2_msgs",))
    assert cached_devels([other, own], env) == []


def test_nodes_get_the_cache_last(tmp_path: Path) -> None:
    env = {CACHE_VAR: str(tmp_path / "cache"), "PATH": "/usr/bin"}
    assert "AMENT_PREFIX_PATH" not in workspace_node_environment(env, cwd=tmp_path)
    cached = _fake_built(bundled_devel(env))
    started = workspace_node_environment(env, cwd=tmp_path)
    assert started["AMENT_PREFIX_PATH"] == str(cached)
    assert started["PYTHONPATH"].split(os.pathsep) == [str(cached / "lib/python3/dist-packages")]
    assert started["LD_LIBRARY_PATH"].split(os.pathsep)[0] == str(cached / "lib")


def test_an_unbuilt_tf2_msgs_says_what_builds_it(tmp_path: Path) -> None:
    env = node_environment({**os.environ, CACHE_VAR: str(tmp_path / "empty")})
    shown = catkinpy(env, "msg", "show", "tf2_msgs/TFMessage", cwd=tmp_path)
    assert shown.code == 1
    assert "error: unknown msg type 'tf2_msgs/TFMessage'" in shown.err
    assert "`catkinpy launch rosbot_description rosbot.launch` once" in shown.err
