"""`python -m catkinpy.tutorial.render_docs [DOCS_DIR]`: write
`docs/steps/NN_name.md`, each step's text as `tutorial show` renders it
(node sources and launch files inserted). tests/docs checks that the
committed files are identical to what this renders."""

from __future__ import annotations

import sys
from pathlib import Path

from catkinpy.fsutil import write_if_changed
from catkinpy.resources import PACKAGE_DIR
from catkinpy.tutorial.steps import load_steps, render_text

HEADER = (
    "<!-- generated from tutorial_steps/{id}/step.md by "
    "`python -m catkinpy.tutorial.render_docs`; edit that file, not this one -->\n\n"
)


def rendered_docs() -> dict[str, str]:
    """File name (`03_first_node.md`) -> its text."""
    steps = load_steps()
    return {
        f"{step.id}.md": HEADER.format(id=step.id) + render_text(step, steps) for step in steps
    }


def write_docs(docs: Path) -> list[Path]:
    """Write docs/steps/*.md; the files that changed."""
    folder = docs / "steps"
    return [
        folder / name for name, text in rendered_docs().items()
        if write_if_changed(folder / name, text)
    ]  # fmt: skip


USAGE = "usage: python -m catkinpy.tutorial.render_docs [DOCS_DIR]  (default: the repo's docs/)"


def main(argv: list[str]) -> int:
    if len(argv) > 1 or (argv and argv[0].startswith("-")):
        print(USAGE, file=sys.stderr)
        return 0 if argv[0] in ("-h", "--help") else 2
    docs = Path(argv[0]) if argv else PACKAGE_DIR.parent / "docs"
    for path in write_docs(docs):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
