"""Split pins: a changed task takes the split of the task it replaces.

A template whose text, setup or checker changes is bumped to a new ``revision``, and its
tasks get new logical ids (see :func:`cua_bench.tasks.generate.logical_task_id`). The
committed pin table ``tasks/split_pins.yaml`` maps each such new id to the id of the
task it replaces: the task of the previous generator version (its committed snapshot
under ``tasks/history/``) at the same app, template and draw position.
:func:`~cua_bench.splits.assign.assign_splits` puts every pinned id in its predecessor's
place before the seeded shuffle, so the assignment runs on exactly the ids it ran on
before: every unchanged task keeps its split, and every changed one gets its
predecessor's.

Where an app's tasks move between templates (a template's capacity fell, say), a new
task finds no predecessor at its own template and position; it is then paired with a
replaced task of the same app that nobody took (same template first), so the app's ids
still match the previous version's one for one and no other task moves. Each pin's
value is the key its predecessor was shuffled under (the predecessor's own id, or what
it was itself pinned to), so pins carry over from one version to the next.
"""

from __future__ import annotations

import hashlib
import re
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from cua_bench.errors import CuaBenchError, SchemaError
from cua_bench.io import atomic_write_text
from cua_bench.splits.history import HistoryRecord, Snapshot

PINS_FILE = "split_pins.yaml"
PINS_FORMAT_VERSION = 1
_LOGICAL_ID = re.compile(r"^([a-z][a-z0-9_]*)\.([a-z][a-z0-9_]*)\.([0-9a-f]{10})$")
_HEADER_KEYS = ("format_version", "generator_version", "base", "base_generator_version", "pins")
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_COMMENT = """\
# Split pins: each task id on the left takes the split of the task on the right, the
# one it replaces (same app, template and draw position in the base snapshot; see
# cua_bench/splits/pins.py). Written by `cua-bench tasks pin-splits`; do not edit by hand.
"""


@dataclass(frozen=True)
class SplitPins:
    """A pin table: new logical id -> the key (predecessor id) whose split it takes."""

    pins: dict[str, str]
    generator_version: str
    base: str
    base_generator_version: str
    path: Path | None = None
    sha256: str | None = None

    def applied(self, logical_ids: Iterable[str]) -> dict[str, str]:
        """The pins whose new id is among ``logical_ids`` (the others are ignored)."""
        return {lid: self.pins[lid] for lid in set(logical_ids) if lid in self.pins}


def _problem(path: Path, problem: str, record: str | None = None) -> SchemaError:
    return SchemaError(
        f"{problem} (regenerate the table with cua-bench tasks pin-splits)",
        file=path,
        record=record,
    )


def check_pins(pins: Mapping[Any, Any], path: Path) -> dict[str, str]:
    """Check a pins mapping: ids on both sides, one app, no chains, one new id per target."""
    out: dict[str, str] = {}
    taken: dict[str, str] = {}
    for new, old in pins.items():
        where = f"pin {new!r}"
        for side, value in (("new id", new), ("replaced id", old)):
            if not isinstance(value, str) or not _LOGICAL_ID.match(value):
                raise _problem(
                    path,
                    f"{side} {value!r} is not a logical task id <app>.<template>.<hash>",
                    where,
                )
        if new.split(".")[0] != old.split(".")[0]:
            raise _problem(path, f"{new} and {old} belong to different apps", where)
        if new == old:
            raise _problem(path, f"{new} is pinned to itself", where)
        if old in taken:
            raise _problem(path, f"{old} is the target of both {taken[old]} and {new}", where)
        taken[old] = new
        out[new] = old
    for new, old in out.items():
        if old in out:
            raise _problem(
                path,
                f"{new} is pinned to {old}, which is itself pinned to {out[old]} "
                "(a pin names the key its predecessor was assigned under, never a chain)",
                f"pin {new!r}",
            )
    return out


def read_pins(path: str | Path) -> SplitPins:
    """Read and check a pin table; problems name the file, the pin and what is wrong."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise CuaBenchError(
            f"{path}: no split pin table there (write one with cua-bench tasks pin-splits, "
            "or build with --no-pins)"
        ) from None
    try:
        data = yaml.load(raw.decode("utf-8"), Loader=_SAFE_LOADER)
    except UnicodeDecodeError as err:
        raise _problem(path, f"not UTF-8 text: {err}") from None
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise _problem(path, f"invalid YAML: {where}{err.problem}") from None
    except yaml.YAMLError as err:
        raise _problem(path, f"invalid YAML: {err}") from None
    if not isinstance(data, dict):
        raise _problem(
            path, f"not a split pin table: expected a mapping with {', '.join(_HEADER_KEYS)}"
        )
    missing = [k for k in _HEADER_KEYS if k not in data]
    unknown = sorted(str(k) for k in set(data) - set(_HEADER_KEYS))
    if missing or unknown:
        what = [f"missing {', '.join(missing)}"] if missing else []
        what += [f"unknown key(s) {', '.join(unknown)}"] if unknown else []
        raise _problem(path, f"not a split pin table: {'; '.join(what)}")
    version = data["format_version"]
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise _problem(path, f"format_version must be a positive integer, not {version!r}")
    if version > PINS_FORMAT_VERSION:
        raise SchemaError(
            f"format_version {version} was written by a newer cua-bench (this one reads up "
            f"to {PINS_FORMAT_VERSION}); upgrade cua-bench",
            file=path,
        )
    for key in ("generator_version", "base", "base_generator_version"):
        if not isinstance(data[key], str) or not data[key]:
            raise _problem(path, f"{key} must be a non-empty string, not {data[key]!r}")
    pins = data["pins"] if data["pins"] is not None else {}
    if not isinstance(pins, dict):
        raise _problem(
            path, f"pins must be a mapping of new id: replaced id, not {type(pins).__name__}"
        )
    return SplitPins(
        pins=check_pins(pins, path),
        generator_version=data["generator_version"],
        base=data["base"],
        base_generator_version=data["base_generator_version"],
        path=path,
        sha256=hashlib.sha256(raw).hexdigest(),
    )


def pins_text(pins: SplitPins) -> str:
    """The YAML text of a pin table (sorted, so the same pins give the same bytes)."""
    body = {
        "format_version": PINS_FORMAT_VERSION,
        "generator_version": pins.generator_version,
        "base": pins.base,
        "base_generator_version": pins.base_generator_version,
    }
    text = yaml.safe_dump(body, sort_keys=False, default_flow_style=False)
    entries = yaml.safe_dump(
        dict(sorted(pins.pins.items())), sort_keys=False, default_flow_style=False, width=200
    )
    text += (
        "pins: {}\n"
        if not pins.pins
        else "pins:\n" + "".join(f"  {line}\n" for line in entries.splitlines())
    )
    return _COMMENT + text


def write_pins(path: str | Path, pins: SplitPins) -> None:
    """Write a pin table atomically."""
    atomic_write_text(path, pins_text(pins))


def relative_name(path: Path, root: Path) -> str:
    """``path`` relative to ``root`` when it is inside it, else its file name.

    Builds record this, never an absolute path, so they stay byte-identical across
    checkouts."""
    path, root = Path(path).resolve(), Path(root).resolve()
    return path.relative_to(root).as_posix() if path.is_relative_to(root) else path.name


@dataclass
class PinPlan:
    """What :func:`plan_pins` found, in logical tasks."""

    pins: dict[str, str]
    unchanged: list[str] = field(default_factory=list)
    carried: list[str] = field(default_factory=list)
    by_position: list[str] = field(default_factory=list)
    by_app: list[str] = field(default_factory=list)
    new: list[str] = field(default_factory=list)
    gone: list[str] = field(default_factory=list)
    changed_content: list[tuple[str, str, str]] = field(default_factory=list)
    """(task id, app, template) of tasks that kept their id but not their content."""

    def per_template(self) -> Counter[tuple[str, str]]:
        """Pinned (changed) tasks per (app, template)."""
        pinned = self.by_position + self.by_app
        return Counter(tuple(lid.split(".")[:2]) for lid in pinned)  # type: ignore[misc]


def plan_pins(
    base: Snapshot,
    positions: Mapping[str, tuple[str, str, int]],
    digests: Mapping[str, str],
) -> PinPlan:
    """Pin every current logical task that is not in ``base`` to the one it replaces.

    ``positions`` maps each current logical id to (app, template, draw position);
    ``digests`` maps each current task id to its content digest.
    """
    base_logical = base.by_logical
    plan = PinPlan(pins={})
    for lid in sorted(positions):
        if lid in base_logical:
            plan.unchanged.append(lid)
            key = base_logical[lid].split_key
            if key != lid:
                plan.pins[lid] = key
                plan.carried.append(lid)
    for rec in base.records:
        got = digests.get(rec.task_id)
        if got is not None and got != rec.digest:
            plan.changed_content.append((rec.task_id, rec.app, rec.template_id))
    vacant: dict[tuple[str, str, int], HistoryRecord] = {
        (r.app, r.template_id, r.position): r
        for lid, r in base_logical.items()
        if lid not in positions
    }
    new = sorted((pos, lid) for lid, pos in positions.items() if lid not in base_logical)
    left: dict[str, list[str]] = defaultdict(list)
    for pos, lid in new:
        rec = vacant.pop(pos, None)
        if rec is None:
            left[pos[0]].append(lid)
        else:
            plan.pins[lid] = rec.split_key
            plan.by_position.append(lid)
    free: dict[str, list[HistoryRecord]] = defaultdict(list)
    for rec in sorted(vacant.values(), key=lambda r: (r.app, r.template_id, r.position)):
        free[rec.app].append(rec)
    for app, lids in left.items():
        for lid in lids:
            template = positions[lid][1]
            pool = free.get(app, [])
            pick = next((r for r in pool if r.template_id == template), pool[0] if pool else None)
            if pick is None:
                plan.new.append(lid)
                continue
            pool.remove(pick)
            plan.pins[lid] = pick.split_key
            plan.by_app.append(lid)
    plan.gone = sorted(r.logical_task_id for rs in free.values() for r in rs)
    return plan
