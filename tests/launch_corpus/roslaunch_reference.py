"""Record real roslaunch's output for the corpus (a maintainer tool, not a test).

    python tests/launch_corpus/roslaunch_reference.py

Needs Debian's ROS 1 roslaunch (`apt-get install python3-roslaunch`). For
every cases/NAME.launch (args from NAME.argv) it runs `roslaunch
--dump-params` and `--nodes` with ROS_PACKAGE_PATH set to pkgs/ and HOME set
to /home/learner, and writes expected/NAME.params and expected/NAME.nodes
with the corpus folder written as {corpus}; then `--args NODE` for every
node into expected/NAME.args (`NODE<TAB>command line`, the executable's
path written as PROGRAM). Cases roslaunch cannot load are
listed; their expected files are left alone.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

CORPUS = Path(__file__).resolve().parent
ENV = {
    "PATH": "/usr/bin:/bin",
    "HOME": "/home/learner",
    "ROS_PACKAGE_PATH": str(CORPUS / "pkgs"),
    "ROS_MASTER_URI": "http://localhost:11311/",
    "LANG": "C.UTF-8",
}


def roslaunch(option: list[str], case: Path) -> subprocess.CompletedProcess[str]:
    argv_file = case.with_suffix(".argv")
    args = argv_file.read_text().split() if argv_file.exists() else []
    return subprocess.run(
        ["/usr/bin/roslaunch", *option, str(case), *args],
        env=ENV, cwd=CORPUS, capture_output=True, text=True, timeout=60, check=False,
    )


def main() -> int:
    expected = CORPUS / "expected"
    expected.mkdir(exist_ok=True)
    failed = []
    for case in sorted((CORPUS / "cases").glob("*.launch")):
        outputs = {}
        for suffix, option in ((".params", ["--dump-params"]), (".nodes", ["--nodes"])):
            done = roslaunch(option, case)
            if done.returncode != 0:
                failed.append(f"{case.name} {option[0]}: {done.stderr.strip()[:300]}")
                break
            outputs[suffix] = done.stdout.replace(str(CORPUS), "{corpus}")
        else:
            for suffix, text in outputs.items():
                (expected / (case.stem + suffix)).write_text(text)
            lines = []
            for node in outputs[".nodes"].split():
                done = roslaunch(["--args", node], case)
                program = CORPUS / "pkgs"
                words = [w if not w.startswith(str(program)) else "PROGRAM"
                         for w in done.stdout.split(" ")]
                lines.append(f"{node}\t{' '.join(words)}")
            (expected / (case.stem + ".args")).write_text("".join(lines))
            print(f"recorded {case.stem}")
    for line in failed:
        print(f"roslaunch failed: {line}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
