"""The outcome of one tutorial check, as `tutorial check` prints it."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class CheckResult:
    ok: bool
    label: str  # what was checked, e.g. "/example_node/brightness publishes std_msgs/msg/UInt8"
    hint: str | None = None  # when not ok: what to change

    def to_json(self) -> dict[str, object]:
        return {"ok": self.ok, "label": self.label, "hint": self.hint}

    @classmethod
    def from_json(cls, data: dict[str, object]) -> CheckResult:
        hint = data.get("hint")
        return cls(bool(data["ok"]), str(data["label"]), hint if isinstance(hint, str) else None)
