"""Errors that carry where the problem is, so a user can fix their input.

Every error caused by bad input or bad usage is a :class:`CuaBenchError`; the CLI turns
it into a one-line message on stderr and exit code 2. Anything else is a bug.
"""

from __future__ import annotations

from pathlib import Path


class CuaBenchError(Exception):
    """Bad input or bad usage. ``str(err)`` is the one-line message a user sees."""

    exit_code = 2


class CatalogError(CuaBenchError):
    """A task catalog (``tasks/``) is malformed.

    The message names the file, the app and the template where known, then the problem.
    """

    def __init__(
        self,
        problem: str,
        *,
        file: str | Path | None = None,
        app: str | None = None,
        template: str | None = None,
    ) -> None:
        self.problem = problem
        self.file = str(file) if file is not None else None
        self.app = app
        self.template = template
        where = []
        if self.file:
            where.append(self.file)
        if app:
            where.append(f"app {app!r}")
        if template:
            where.append(f"template {template!r}")
        super().__init__(": ".join([", ".join(where), problem]) if where else problem)


class SchemaError(CuaBenchError):
    """A data file does not match the schema, or was written by a newer version."""

    def __init__(self, problem: str, *, file: str | Path | None = None, record: str | None = None):
        self.problem = problem
        self.file = str(file) if file is not None else None
        self.record = record
        where = [p for p in (self.file, f"record {record}" if record else None) if p]
        super().__init__(": ".join([", ".join(where), problem]) if where else problem)


def first_line(err: BaseException) -> str:
    """The first line of an error's message (its type when it has none): what a
    one-line report shows of a library error that carries a whole traceback."""
    text = str(err).strip().splitlines()
    return text[0] if text else type(err).__name__
