"""`catkinpy --help`: must stay under 3x `python -c pass` (no heavy imports)."""

from __future__ import annotations

from benchmarks.results import Result, best_seconds, catkinpy_argv, repeat_count, run_command


def run() -> list[Result]:
    repeat = repeat_count(15)
    seconds = best_seconds(run_command([*catkinpy_argv(), "--help"]), repeat)
    make_help = best_seconds(run_command([*catkinpy_argv(), "make", "--help"]), repeat)
    return [
        Result("catkinpy --help", seconds, ratio_limit=3.0),
        Result("catkinpy make --help", make_help, ratio_limit=3.0),
    ]
