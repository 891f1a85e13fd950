"""Check results remembered per step, keyed by a fingerprint of the
workspace's sources: `tutorial list` shows them without re-running every
check (each runtime check takes seconds). Stored in
`<ws>/build/.catkinpy_tutorial.json`; any edit under src/ (or a new
catkinpy, or a changed step definition) makes a result stale."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from catkinpy import __version__
from catkinpy.fsutil import atomic_write
from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.steps import Step

CACHE_NAME = ".catkinpy_tutorial.json"
SKIPPED_PARTS = {"__pycache__", ".git"}


def _source_files(src: Path) -> list[Path]:
    if not src.is_dir():
        return []
    return sorted(
        path
        for path in src.rglob("*")
        if path.is_file() and not SKIPPED_PARTS.intersection(path.relative_to(src).parts)
    )


def fingerprint(workspace: Path, step: Step) -> str:
    """A hash of every file under src/ (names and contents) and of the step."""
    digest = hashlib.sha256(__version__.encode())
    digest.update((step.folder / "step.yaml").read_bytes())
    src = workspace / "src"
    for path in _source_files(src):
        digest.update(str(path.relative_to(src)).encode() + b"\0")
        try:
            digest.update(path.read_bytes())
        except OSError:
            digest.update(b"(unreadable)")
        digest.update(b"\0")
    return digest.hexdigest()


def _cache_path(workspace: Path) -> Path:
    return workspace / "build" / CACHE_NAME


def _load(workspace: Path) -> dict[str, object]:
    try:
        data = json.loads(_cache_path(workspace).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def cached_results(workspace: Path, step: Step) -> list[CheckResult] | None:
    """The remembered results of `step` if the workspace has not changed since."""
    entry = _load(workspace).get(step.id)
    if not isinstance(entry, dict) or entry.get("fingerprint") != fingerprint(workspace, step):
        return None
    results = entry.get("results")
    if not isinstance(results, list):
        return None
    try:
        return [CheckResult.from_json(item) for item in results]
    except (KeyError, TypeError):
        return None


def store_results(workspace: Path, step: Step, results: list[CheckResult]) -> None:
    """Remember `results` (only in a workspace: never create one to cache)."""
    if not (workspace / "src").is_dir():
        return
    data = _load(workspace)
    data[step.id] = {
        "fingerprint": fingerprint(workspace, step),
        "results": [result.to_json() for result in results],
    }
    try:
        atomic_write(_cache_path(workspace), json.dumps(data, indent=1) + "\n")
    except OSError:
        pass  # a cache that cannot be written only costs time
