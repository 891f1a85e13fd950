"""The registry of jobs: each verb's `prepare(args, output) -> plan` (checks
the arguments, before anything joins the graph) and `run(graph, plan,
output)`, found in the module that holds it, imported only when used."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from catkinpy.ros.verbs.output import Output

if TYPE_CHECKING:
    from catkinpy.ros.graph.live import Graph

Prepare = Callable[[Mapping[str, Any], Output], Any]
Run = Callable[["Graph", Any, Output], None]

# verb -> the module of catkinpy.ros.verbs whose JOBS dict defines it.
JOB_MODULES: dict[str, str] = {
    "topic_echo": "topic_jobs",
    "topic_hz": "topic_jobs",
    "topic_bw": "topic_jobs",
    "topic_pub": "topic_jobs",
    "service_call": "service_jobs",
    "node_ping": "service_jobs",
    "param_list": "param_jobs",
    "param_get": "param_jobs",
    "param_set": "param_jobs",
    "param_dump": "param_jobs",
    "param_load": "param_jobs",
    "param_delete": "param_jobs",
}


# What a prepare step returns when there is nothing to do (an empty parameter
# file): the graph is not joined at all.
NOTHING = object()


class UnknownJob(Exception):
    """A verb no job serves (a client of another catkinpy version)."""


def job(verb: str) -> tuple[Prepare, Run]:
    module_name = JOB_MODULES.get(verb)
    if module_name is None:
        raise UnknownJob(verb)
    module = importlib.import_module(f"catkinpy.ros.verbs.{module_name}")
    found: tuple[Prepare, Run] = module.JOBS[verb]
    return found


def run_in_process(verb: str, args: Mapping[str, Any], output: Output) -> None:
    """Run a job the way a CLI without the daemon does: check the
    arguments, join the graph, run, leave."""
    prepare, run = job(verb)
    plan = prepare(args, output)
    if plan is NOTHING:
        return
    from catkinpy.ros.graph.live import Graph

    with Graph(verb) as graph:
        run(graph, plan, output)
