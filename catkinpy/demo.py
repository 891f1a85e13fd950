"""`make demo` (`python -m catkinpy.demo`): the whole tutorial end to end in
a temporary workspace, printed as a learner would see it. Exit status 0 when
every step's check passed and the launch, service call and Ctrl-C behaved.
The logic is catkinpy/tutorial/demo_run.py; this script only prints."""

from __future__ import annotations

import sys


def main() -> int:
    from catkinpy.tutorial.demo_run import run_demo

    def emit(line: str) -> None:
        print(line, flush=True)

    try:
        result = run_demo(emit)
    except KeyboardInterrupt:  # Ctrl-C, SIGTERM or SIGHUP: everything is stopped by now
        print("Demo stopped.", file=sys.stderr)
        return 130
    print()
    if result.ok:
        print(f"Demo passed: every step behaved ({result.seconds:.0f} s).")
        return 0
    print(f"Demo FAILED ({result.seconds:.0f} s):", file=sys.stderr)
    for failure in result.failures:
        print(f"  {failure}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
