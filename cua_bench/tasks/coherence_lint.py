"""The coherence lint: slot values that must tell one story are drawn together.

A mail's subject, body and attachment, a note's title and body, a file's name and its
content, a document and the folder it is filed in: drawn from separate pools they
combine at random ("Password reset instructions" / "Check tire pressure"). Such values
come from one record of a coherent pool (``mails``, ``note_pages``, ``text_docs``,
``filed_documents`` in ``tasks/pools/records.yaml``), and derived slots name its
fields (``subject: {derive: mail.subject}``).

``tasks/coherence_lint.yaml`` lists the pools that must not be combined independently::

    rules:
      - id: mail-subject-body
        message: a mail's subject and its text come from one `mails` record
        groups:
          - [email_subjects]
          - [sentences, short_notes, todo_items]

A template breaks a rule when its sampled slots (visible or hidden) draw from pools of
two or more of the rule's groups. Pools of one group may be drawn together (two
``short_notes`` on one sticky note). On the whole catalog a pool name that no pool has
is reported too, so a renamed pool cannot silently switch a rule off.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from cua_bench.tasks.problem import Problem

LINT_FILE = "coherence_lint.yaml"


class CoherenceRule(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    id: str
    message: str
    groups: list[list[str]] = Field(min_length=2)


class CoherenceFile(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    rules: list[CoherenceRule]


def load_rules(root: str | Path) -> list[CoherenceRule]:
    """The rules of ``<root>/coherence_lint.yaml``; none when the file is absent."""
    path = Path(root) / LINT_FILE
    if not path.exists():
        return []
    from cua_bench.errors import CatalogError

    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        return CoherenceFile.model_validate(data).rules
    except (OSError, yaml.YAMLError) as err:
        raise CatalogError(f"cannot read: {err}", file=path) from None
    except ValidationError as err:
        first = err.errors()[0]
        loc = ".".join(str(p) for p in first["loc"])
        raise CatalogError(f"{loc}: {first['msg']}", file=path) from None


def template_pools(template: Any) -> set[str]:
    """Pools the sampled slots of ``template`` draw from."""
    return {s.pool for s in template.slots.values() if s.sampled and s.pool is not None}


def lint_coherence(
    catalog: Any, rules: list[CoherenceRule] | None = None, *, check_names: bool = True
) -> list[Problem]:
    """Problems: templates that combine pools of two groups of one rule, and (with
    ``check_names``, for a whole catalog: a part of one lacks other apps' local pools)
    rule pools that no pool of the catalog has."""
    rules = load_rules(catalog.root) if rules is None else rules
    problems: list[Problem] = []
    known = set(catalog.shared_pools)
    for app in catalog.app_ids():
        known |= set(catalog.app(app).pools)
    for rule in rules if check_names else []:
        for name in sorted({p for g in rule.groups for p in g} - known):
            problems.append(Problem("coherence", "*", f"rule {rule.id}: no pool is named {name!r}"))
    for app in catalog.app_ids():
        for t in catalog.app(app).templates:
            pools = template_pools(t)
            for rule in rules:
                hit = [sorted(pools & set(g)) for g in rule.groups if pools & set(g)]
                if len(hit) > 1:
                    drawn = " and ".join(", ".join(h) for h in hit)
                    problems.append(
                        Problem(
                            "coherence",
                            app,
                            f"{rule.message} (rule {rule.id}: draws {drawn} independently)",
                            template=t.id,
                        )
                    )
    return problems
