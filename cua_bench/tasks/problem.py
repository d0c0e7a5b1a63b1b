"""A rule a generated catalog breaks: what every task lint reports."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One rule a generated catalog breaks."""

    rule: str
    app: str
    message: str
    os: str | None = None
    template: str | None = None
    task_id: str | None = None

    def __str__(self) -> str:
        where = [f"app {self.app!r}"]
        if self.template:
            where.append(f"template {self.template!r}")
        if self.os:
            where.append(self.os)
        if self.task_id:
            where.append(self.task_id)
        return f"[{self.rule}] {', '.join(where)}: {self.message}"
