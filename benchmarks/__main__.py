"""Run the benchmarks: every `benchmarks/bench_*.py` module's `run()`.

    python -m benchmarks              # all of them
    python -m benchmarks make help    # bench_make.py and bench_help.py only
    python -m benchmarks --list

Each figure is printed with its ratio to the baseline (`python -c pass` in
this venv, measured in the same run, so a busy machine shifts both) and its
target. Exit status 1 when a target is missed. A module whose `run()`
returns something other than a list of Result prints its own figures.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
from collections.abc import Sequence
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE.parent) not in sys.path:
    sys.path.insert(0, str(HERE.parent))

from benchmarks.results import Result, Timing, baseline  # noqa: E402


def module_names() -> list[str]:
    return sorted(path.stem.removeprefix("bench_") for path in HERE.glob("bench_*.py"))


def _target(result: Result, baseline: float) -> str:
    parts = []
    if result.limit is not None:
        parts.append(f"<= {result.limit:.3f} s")
    if result.ratio_limit is not None:
        parts.append(f"<= {result.ratio_limit:g}x base ({result.ratio_limit * baseline:.3f} s)")
    return ", ".join(parts) or "-"


def report(results: Sequence[Result], base: Timing) -> bool:
    """Print the results; return whether every target is met."""
    ok = True
    for result in results:
        meets = result.meets(base.wall)
        verdict = {None: "", True: "ok", False: "MISSED"}[meets]
        ok = ok and meets is not False
        cpu = (
            f"cpu {result.cpu * 1000:6.1f} ms {result.cpu / base.cpu:5.2f}x"
            if result.cpu is not None and base.cpu > 0
            else " " * 23
        )
        note = f"  ({result.note})" if result.note else ""
        print(
            f"  {result.name:34} {result.seconds * 1000:7.1f} ms {result.seconds / base.wall:5.2f}x"
            f"  {cpu}  target {_target(result, base.wall):30} {verdict}{note}",
            flush=True,
        )
    return ok


def main(argv: Sequence[str]) -> int:
    # Started as a background job of a shell without job control (`nohup make
    # bench &`), this process ignores SIGINT and so would every process it
    # starts: the benchmarks stop nodes and `topic hz` with SIGINT, as Ctrl-C
    # does, and waited for them in vain (seen: bench_inspect's `topic hz`).
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    parser.add_argument("names", nargs="*", help="modules to run (bench_NAME.py); default all")
    parser.add_argument("--list", action="store_true", help="list the modules and exit")
    options = parser.parse_args(argv)
    available = module_names()
    if options.list:
        print("\n".join(available))
        return 0
    unknown = [name for name in options.names if name not in available]
    if unknown:
        parser.error(f"unknown benchmark(s) {', '.join(unknown)}; have {', '.join(available)}")
    base = baseline()
    print(
        f"baseline: python -c pass {base.wall * 1000:.1f} ms, cpu {base.cpu * 1000:.1f} ms "
        f"({sys.executable}); figures are the best of several runs",
        flush=True,
    )
    ok = True
    for name in options.names or available:
        print(f"bench_{name}:", flush=True)
        module = importlib.import_module(f"benchmarks.bench_{name}")
        results = module.run()
        if isinstance(results, list) and all(isinstance(r, Result) for r in results):
            ok = report(results, base) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
