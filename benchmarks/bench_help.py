"""`catkinpy --help` (and `make --help`, `shell-init`, which runs on every new
shell): each under 3x `python -c pass` (no heavy imports)."""

from __future__ import annotations

from benchmarks.results import Result, catkinpy_argv, measure, repeat_count, run_command


def run() -> list[Result]:
    repeat = repeat_count(15)
    results = []
    for args in (["--help"], ["make", "--help"], ["shell-init"]):
        timing = measure(run_command([*catkinpy_argv(), *args]), repeat)
        name = " ".join(["catkinpy", *args])
        results.append(Result(name, timing.wall, timing.cpu, ratio_limit=3.0))
    return results
