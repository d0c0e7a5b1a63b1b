"""The one schema: every record that any stage of cua-bench reads or writes.

Each record is a pydantic model whose fields carry their documentation; the Arrow
schema of each record is derived from the model through ``datasets.Features`` (the
ecosystem's route, so screenshots are the ``Image`` feature and the Hub viewer renders
them). Every file written by cua-bench carries ``schema_version`` in its Arrow metadata:
readers upgrade older files and refuse files from a newer version.

Records:

- :class:`Task`: one natural-language task on one OS.
- :class:`Action`: one structured GUI action.
- :class:`Step`, :class:`Episode`: trajectory logs written by rollouts and the trainer.
- :class:`Verdict`, :class:`Label`, :class:`Reward`: what is learned about an episode
  later, each in its own append-only table keyed by episode id and who produced it.
- :class:`CalibrationRow`: one labelled, judged episode as calibration reads it.
- :class:`SplitAssignment`: the split metadata table written beside a task dataset.
- :class:`TaskJudgeability`: whether a task's success shows on its final frame.
"""

from __future__ import annotations

import hashlib
import json
import types
import typing
from collections.abc import Callable, Iterable
from datetime import datetime, timezone
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, ClassVar, Literal, Union

import pyarrow as pa
from pydantic import BaseModel, ConfigDict, Field

from cua_bench.errors import SchemaError
from cua_bench.vocabulary import (  # noqa: F401 (re-exported: readers of records use them)
    ACTION_KINDS,
    EPISODE_OUTCOMES,
    GENERATED_OSES,
    GROUND_TRUTH_JUDGE,
    LABEL_BASES,
    NORM_MODES,
    OS_NAMES,
    RATES_AT,
    REWARD_MODES,
    RL_SPLITS,
    SPLIT_NAMES,
    VERDICTS,
)

if TYPE_CHECKING:  # `datasets` costs a second to import: only when a schema is built
    import datasets

SCHEMA_VERSION = 3
"""Version of the record layouts below. Bump it, and register an upgrade in
``UPGRADES``, whenever a change would make an old file read differently.

History: 1, the first layout; 2, ``Episode.success_visible``, ``checks_passed`` and
``checks_total`` (null in older files) and ``TaskJudgeability.near_misses`` /
``near_misses_dropped`` (empty in older files); 3, ``Label.done`` nullable (can't tell)
and ``Label.basis`` (null in older files), ``Reward.mode`` / ``rates_at`` / ``reward``
/ ``run_id`` / ``m0`` / ``m1`` (older rows were corrected rewards at the estimate:
``corrected_reward`` becomes ``reward``), ``CalibrationRow`` gains ``judge_id``,
``category``, ``logical_task_id``, ``truth`` and ``success_visible``."""

VERSION_KEY = b"cua_bench.schema_version"
RECORD_KEY = b"cua_bench.record"


# the Literal types of the record fields, from the one list of each in vocabulary.py
OsName = Literal[OS_NAMES]
SplitName = Literal[SPLIT_NAMES]
ActionKind = Literal[ACTION_KINDS]


class _ImageColumn:
    """Marks a field stored as the ``datasets.Image`` feature (struct<bytes, path>)."""


class _JsonColumn:
    """Marks a field stored as canonical JSON text in a string column."""


ImageBytes = Annotated[bytes | None, _ImageColumn()]
"""Encoded image bytes, lossless (a log frame is in its run's ``screenshot_format``: QOI,
TGA, WebP or PNG; :mod:`cua_bench.screenshots`); ``None`` when there is no image."""

JsonValue = Annotated[Any, _JsonColumn()]
"""Any JSON value; stored with sorted keys so equal values give equal bytes."""


class Record(BaseModel):
    """Base of every record: strict about unknown fields, knows its Arrow layout."""

    model_config = ConfigDict(extra="forbid", frozen=False, validate_assignment=False)

    record_name: ClassVar[str] = "record"

    @classmethod
    def features(cls) -> datasets.Features:
        """The ``datasets.Features`` of this record (the source of its Arrow schema)."""
        return _features_cache(cls)

    @classmethod
    def arrow_schema(cls) -> pa.Schema:
        """Arrow schema of this record with the cua-bench version metadata."""
        key = (cls, SCHEMA_VERSION)
        if key not in _SCHEMAS:
            schema = cls.features().arrow_schema
            meta = dict(schema.metadata or {})
            meta[VERSION_KEY] = str(SCHEMA_VERSION).encode()
            meta[RECORD_KEY] = cls.record_name.encode()
            _SCHEMAS[key] = schema.with_metadata(meta)
        return _SCHEMAS[key]

    def to_row(self) -> dict[str, Any]:
        """This record as one Arrow row (JSON fields serialized, images as structs)."""
        return _to_row(self)

    @classmethod
    def from_row(cls, row: dict[str, Any]) -> Record:
        """Rebuild a record from a row read back from Arrow."""
        return cls.model_validate(_from_row(cls, row))


def doc(description: str, **kwargs: Any) -> Any:
    """A field with its documentation (shown in data cards and ``--help`` texts)."""
    return Field(description=description, **kwargs)


# --------------------------------------------------------------------------- records


class Action(Record):
    """One GUI action in screen pixels of the environment's screenshot."""

    record_name: ClassVar[str] = "action"

    kind: ActionKind = doc(
        "What the action does: click, double_click, triple_click, right_click, middle_click, "
        "drag, move, mouse_down, mouse_up, type, hotkey, key_down, key_up, scroll, wait, "
        "finished (the agent says the task is done), fail (the agent gives up), noop "
        "(nothing happened, e.g. unparseable model output)."
    )
    x: float | None = doc(
        "Pointer x in screenshot pixels, origin top-left (start for drag).", default=None
    )
    y: float | None = doc(
        "Pointer y in screenshot pixels, origin top-left (start for drag).", default=None
    )
    end_x: float | None = doc("Drag end x in screenshot pixels.", default=None)
    end_y: float | None = doc("Drag end y in screenshot pixels.", default=None)
    text: str | None = doc(
        "Text typed (type) or the agent's final message (finished, fail).", default=None
    )
    keys: list[str] = doc(
        "Keys of a hotkey / key_down / key_up, lower-case names ('ctrl', 'cmd', 'alt', "
        "'shift', 'enter', 'c').",
        default_factory=list,
    )
    direction: Literal["up", "down", "left", "right"] | None = doc(
        "Scroll direction.", default=None
    )
    amount: int | None = doc("Scroll amount in wheel clicks.", default=None)
    button: Literal["left", "right", "middle"] | None = doc(
        "Mouse button of mouse_down / mouse_up / drag.", default=None
    )
    duration_s: float | None = doc("Seconds to wait (wait).", default=None)


class Task(Record):
    """One natural-language task on one OS."""

    record_name: ClassVar[str] = "task"

    task_id: str = doc(
        "Stable id. Generated: '<os>.<app>.<template>.<hash>'; imported: '<source>.<source_id>'."
    )
    logical_task_id: str = doc(
        "Id shared by a task's OS siblings (one template, one set of values); splits are "
        "assigned per logical task so siblings always share a split."
    )
    os: OsName = doc("macos, windows, linux; imported tasks may be web, android, ios or unknown.")
    app: str = doc("Canonical app id (e.g. 'text_editor'); imported apps keep their own id.")
    app_name: str = doc("The app's name as a user sees it on this OS (e.g. 'TextEdit').")
    category: str = doc("App category (files, web, office, system, ...).")
    instruction: str = doc("The task as a person would ask it.")
    source: str = doc("Where the task comes from: cua-bench, omniact, gui_world, guide, ...")
    source_id: str = doc("Id of the task in its source (generated: the logical task id).")
    template_id: str | None = doc(
        "Template that produced the task (generated tasks).", default=None
    )
    phrasing: int | None = doc(
        "Index of the template's phrasing used for the instruction.", default=None
    )
    params: JsonValue = doc(
        "Slot values the template was filled with (JSON object).", default_factory=dict
    )
    checker: JsonValue = doc(
        "Declarative success spec an environment evaluates against its state "
        "(see cua_bench.checkers), or null when success is not checkable from state.",
        default=None,
    )
    setup: JsonValue = doc(
        "Declarative initial state the environment creates first (files, app state; see "
        "cua_bench.checkers.setup), or null when the task presupposes nothing.",
        default=None,
    )
    split: SplitName | None = doc(
        "rl_train, rl_test or calibration; null before splitting.", default=None
    )
    generator_version: str = doc("Version of the generator or importer that made this row.")
    license: str = doc("SPDX licence of the task text, or 'unknown' when the source states none.")
    reference_actions: list[Action] = doc(
        "Reference solution from the source (e.g. OmniAct's parsed script); empty if none.",
        default_factory=list,
    )
    source_meta: JsonValue = doc(
        "Source-specific metadata (e.g. the source's own split) as a JSON object.",
        default_factory=dict,
    )


class Step(Record):
    """One environment step of an episode: what the agent saw and what it did."""

    record_name: ClassVar[str] = "step"

    episode_id: str = doc("Episode this step belongs to.")
    index: int = doc("0-based position of the step in its episode.")
    screenshot: ImageBytes = doc(
        "Observation the action was chosen from (before the action).", default=None
    )
    action: Action = doc("The action taken, as a structured record.")
    raw_output: str | None = doc("The policy's raw text output, if it produces text.", default=None)
    thought: str | None = doc(
        "The reasoning part of the output ('Thought: ...'), if any.", default=None
    )
    parse_error: str | None = doc(
        "Why the raw output could not be parsed (action is then noop).", default=None
    )
    logprob: float | None = doc(
        "Sum over the action's tokens of the behaviour policy's log-probabilities.", default=None
    )
    token_logprobs: list[float] = doc(
        "Per-token log-probabilities of the generated action text (PPO ratios are per token).",
        default_factory=list,
    )
    value: float | None = doc("Critic's state value, read at the last prompt token.", default=None)
    elapsed_s: float | None = doc("Wall-clock seconds the step took.", default=None)


class Episode(Record):
    """One episode's summary: the task, how it ran, the final frame and the ground truth."""

    record_name: ClassVar[str] = "episode"

    episode_id: str = doc("Unique episode id.")
    run_id: str | None = doc("Rollout or training run that produced the episode.", default=None)
    task: Task = doc("The task attempted (all task fields).")
    env_id: str = doc("Environment id with version, e.g. 'cua-bench/sim-v0'.")
    env_config: JsonValue = doc(
        "Environment configuration (screen size, look, ...).", default_factory=dict
    )
    policy_id: str = doc("Policy that acted, e.g. 'oracle', 'random', a model id.")
    policy_config: JsonValue = doc(
        "Policy configuration (epsilon, temperature, ...).", default_factory=dict
    )
    seed: int = doc("Seed of the environment reset.")
    max_steps: int | None = doc("Step budget of the episode.", default=None)
    num_steps: int = doc("Number of steps taken.")
    final_screenshot: ImageBytes = doc(
        "Observation after the last action: the frame judges look at.", default=None
    )
    outcome: Literal["finished", "truncated", "error"] = doc(
        "finished (the agent said done or the env terminated), truncated (step budget "
        "reached), error (the environment failed; such episodes are never scored)."
    )
    error: str | None = doc("Error message when outcome is error.", default=None)
    success: bool | None = doc(
        "Ground truth from the environment's checker; null when the task has none.", default=None
    )
    success_detail: str | None = doc("The checker's explanation of its result.", default=None)
    success_visible: bool | None = doc(
        "Whether the task's success shows on the final frame at all: computed per task and "
        "look by the environment (see TaskJudgeability and `cua-bench tasks judgeability`), "
        "never from this episode; null when the environment cannot tell (an environment "
        "without judgeability, a task its oracle could not solve, an error episode) and in "
        "logs written before schema version 2.",
        default=None,
    )
    checks_passed: int | None = doc(
        "How many of the checker's top-level checks pass on the final state: for a checker "
        "of kind `all`, its checks that pass; for any other checker, 1 or 0. With "
        "checks_total it tells a near miss (one check short) from a far miss; null when the "
        "environment does not count checks, on error episodes, and in logs written before "
        "schema version 2.",
        default=None,
    )
    checks_total: int | None = doc(
        "How many top-level checks the checker has: the number of checks of an `all`, 1 "
        "for any other checker; null when checks_passed is.",
        default=None,
    )
    started_at: str | None = doc("ISO 8601 UTC time the episode started.", default=None)
    ended_at: str | None = doc("ISO 8601 UTC time the episode ended.", default=None)


def utc_now() -> str:
    """The ``created_at`` of a record made now: ISO 8601 UTC, milliseconds."""
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


class JudgeIdentity(Record):
    """Everything that changes a judge's verdict; its hash keys the verdict table."""

    record_name: ClassVar[str] = "judge_identity"

    model: str = doc("Judge model id or path (e.g. 'Qwen/Qwen2-VL-7B-Instruct', 'simulated').")
    prompt_version: str = doc("Name and version of the prompt, e.g. 'paper-v1'.")
    decoding: JsonValue = doc(
        "Decoding parameters (temperature, max_new_tokens, ...).", default_factory=dict
    )
    min_image_pixels: int | None = doc(
        "Lower image size limit given to the processor.", default=None
    )
    max_image_pixels: int | None = doc(
        "Upper image size limit given to the processor.", default=None
    )
    abstain_as: Literal["no", "yes", "drop"] = doc(
        "How an abstention (unparseable or unsure output) counts.", default="no"
    )
    extra: JsonValue = doc("Other judge settings that change verdicts.", default_factory=dict)

    def judge_id(self) -> str:
        """Short stable id: model basename plus a hash of the whole identity."""
        blob = json.dumps(self.model_dump(mode="json"), sort_keys=True, separators=(",", ":"))
        digest = hashlib.sha256(blob.encode()).hexdigest()[:12]
        return f"{self.model.rstrip('/').rsplit('/', 1)[-1]}@{digest}"


class Verdict(Record):
    """A judge's verdict on one episode (append-only; one row per episode and judge)."""

    record_name: ClassVar[str] = "verdict"

    episode_id: str = doc("Episode judged.")
    judge_id: str = doc("JudgeIdentity.judge_id() of the judge.")
    judge: JudgeIdentity = doc("The judge's full identity.")
    verdict: Literal["yes", "no", "abstain"] = doc("Done (yes), not done (no), or abstain.")
    probability: float | None = doc(
        "Judge's probability that the task is done, if it gives one.", default=None
    )
    raw_output: str | None = doc("The judge's raw output.", default=None)
    judged_frame: str = doc(
        "Which frame was judged: 'final_observation' (after the last action) or "
        "'step:<i>' for a step's screenshot.",
        default="final_observation",
    )
    created_at: str | None = doc("ISO 8601 UTC time of the verdict.", default=None)


class Label(Record):
    """A human done / not-done label for one episode (append-only)."""

    record_name: ClassVar[str] = "label"

    episode_id: str = doc("Episode labelled.")
    labeller: str = doc("Who labelled it.")
    done: bool | None = doc(
        "True when the labeller says the task was completed, False when not, null when "
        "the labeller can't tell."
    )
    basis: Literal["trajectory", "final_only"] | None = doc(
        "What the labeller looked at: the whole trajectory, or the final frame only (what "
        "a judge sees); null in labels written before schema version 3.",
        default=None,
    )
    note: str | None = doc("Free-text note.", default=None)
    created_at: str | None = doc("ISO 8601 UTC time of the label.", default=None)


class Reward(Record):
    """The reward an episode receives under one judge, one calibration and one mode."""

    record_name: ClassVar[str] = "reward"

    episode_id: str = doc("Episode rewarded.")
    judge_id: str = doc(
        "Judge whose verdict the reward comes from ('ground-truth' for rewards from the "
        "environment's checker)."
    )
    calibration_hash: str = doc(
        "calibration_hash of the calibration.json used (empty for raw and ground-truth rows)."
    )
    mode: Literal["raw", "raw-scaled", "corrected", "soft-corrected", "ground-truth"] = doc(
        "How the reward was made: raw (r~), raw-scaled (r~ / D), corrected "
        "((r~ - e-) / D), soft-corrected ((p - m0) / (m1 - m0)) or ground-truth (r*)."
    )
    rates_at: Literal["estimate", "lower", "upper"] | None = doc(
        "Which end of the rates' intervals was used: the estimate, or D's lower or upper "
        "95% bound (a sensitivity run); null for raw and ground-truth rows.",
        default=None,
    )
    reward: float = doc("The value trained on.")
    run_id: str | None = doc("Training run that computed the reward.", default=None)
    stratum: str | None = doc(
        "Stratum whose rates were used (e.g. 'linux', 'linux/notes').", default=None
    )
    raw_reward: float | None = doc(
        "The judge's verdict as a reward (r~ in {0,1}, or p for soft verdicts).", default=None
    )
    e_plus: float | None = doc("False-negative rate used: P(judged 0 | truly 1).", default=None)
    e_minus: float | None = doc("False-positive rate used: P(judged 1 | truly 0).", default=None)
    m0: float | None = doc("E[p | truly 0] used by soft correction.", default=None)
    m1: float | None = doc("E[p | truly 1] used by soft correction.", default=None)
    created_at: str | None = doc("ISO 8601 UTC time the reward was computed.", default=None)


class CalibrationRow(Record):
    """One labelled and judged episode, as judge calibration reads it."""

    record_name: ClassVar[str] = "calibration_row"

    episode_id: str = doc("Episode.")
    task_id: str = doc("Task of the episode (episodes of one task form a bootstrap cluster).")
    os: OsName = doc("OS of the task.")
    app: str = doc("App id of the task.")
    template_id: str | None = doc("Template (task family) of the task.", default=None)
    logical_task_id: str | None = doc(
        "Logical task (OS siblings share it); null in rows written before schema 3.",
        default=None,
    )
    category: str | None = doc("App category of the task.", default=None)
    judge_id: str | None = doc(
        "Judge of the verdict; null in rows written before schema 3.", default=None
    )
    done: bool = doc("True outcome r* (human label, or ground truth where the label is the env's).")
    truth: Literal["checker", "labels"] | None = doc(
        "Where done comes from: the environment's checker or the majority of human labels.",
        default=None,
    )
    success_visible: bool | None = doc(
        "Whether the task's success shows on the final frame (Episode.success_visible).",
        default=None,
    )
    verdict: Literal["yes", "no", "abstain"] = doc("Judge verdict r~.")
    probability: float | None = doc("Judge probability of yes, if given.", default=None)


class SplitAssignment(Record):
    """One row of the split metadata table written beside a task dataset."""

    record_name: ClassVar[str] = "split_assignment"

    task_id: str = doc("Task id.")
    logical_task_id: str = doc("Sibling group of the task.")
    os: OsName = doc("OS of the task.")
    app: str = doc("App id.")
    template_id: str | None = doc("Template of the task.", default=None)
    source: str = doc("Source of the task.")
    split: SplitName = doc("Split the task is in.")


class TaskJudgeability(Record):
    """Whether a task's success shows on its final frame: what a judge that sees only
    the last screenshot can possibly tell (computed by an environment, never hand-set)."""

    record_name: ClassVar[str] = "task_judgeability"

    task_id: str = doc("Task id.")
    app: str = doc("App id.")
    template_id: str | None = doc("Template of the task.", default=None)
    os: OsName = doc("OS of the task.")
    look: str = doc("Look the environment drew (the task's OS for the simulated desktop).")
    env: str = doc("Environment id that computed it, e.g. 'cua-bench/sim-v0'.")
    seed: int = doc("Episode seed of the two runs compared.")
    success_visible: bool | None = doc(
        "True when the oracle's final frame differs (clock and notifications masked) from "
        "the final frame of the same run with its committing action left out; null when "
        "the oracle did not solve the task.",
        default=None,
    )
    committing_step: int | None = doc(
        "0-based index of the committing action: the last one after which the checker turned true.",
        default=None,
    )
    steps: int = doc("Actions the oracle took, its final finished() included.", default=0)
    detail: str | None = doc("Why success_visible is null, when it is.", default=None)
    near_misses: list[str] = doc(
        "Near-miss modes that are honest for this task at this seed: they fail the checker "
        "and end neither on the oracle's success frame nor on the start frame (see "
        "cua_bench/envs/sim/near_miss.py). Empty: the task has no near miss.",
        default_factory=list,
    )
    near_misses_dropped: JsonValue = doc(
        "Near-miss modes dropped for this task, mode -> why (succeeds, "
        "identical_to_success, start_frame, gave_up).",
        default_factory=dict,
    )


RECORD_TYPES: dict[str, type[Record]] = {
    cls.record_name: cls
    for cls in (
        Task,
        Action,
        Step,
        Episode,
        JudgeIdentity,
        Verdict,
        Label,
        Reward,
        CalibrationRow,
        SplitAssignment,
        TaskJudgeability,
    )
}


# ------------------------------------------------------------- features derivation


def _unwrap_optional(tp: Any) -> Any:
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return args[0]
    return tp


def _marker(field: Any) -> str | None:
    """'image' or 'json' when a pydantic field carries one of our column markers."""
    for mark in field.metadata:
        if isinstance(mark, _ImageColumn):
            return "image"
        if isinstance(mark, _JsonColumn):
            return "json"
    return None


def _feature_of_field(field: Any) -> Any:
    import datasets

    mark = _marker(field)
    if mark == "image":
        return datasets.Image()
    if mark == "json":
        # Plain JSON text rather than datasets.Json: Arrow's JSON extension type cannot
        # be nested in structs by from_pylist and older `datasets` cannot read it.
        return datasets.Value("string")
    return _feature_of(field.annotation)


def _feature_of(tp: Any) -> Any:
    import datasets

    tp = _unwrap_optional(tp)
    origin = typing.get_origin(tp)
    if origin is Literal:
        values = typing.get_args(tp)
        if all(isinstance(v, str) for v in values):
            return datasets.Value("string")
        raise TypeError(f"unsupported Literal {tp}")
    if origin is list:
        (item,) = typing.get_args(tp)
        return datasets.List(_feature_of(item))
    if isinstance(tp, type) and issubclass(tp, Record):
        return {name: _feature_of_field(f) for name, f in tp.model_fields.items()}
    simple = {str: "string", int: "int64", float: "float64", bool: "bool", bytes: "binary"}
    if tp in simple:
        return datasets.Value(simple[tp])
    raise TypeError(f"no Arrow type for {tp!r}")


_FEATURES: dict[type, datasets.Features] = {}
_SCHEMAS: dict[tuple[type, int], pa.Schema] = {}


def _features_cache(cls: type[Record]) -> datasets.Features:
    if cls not in _FEATURES:
        import datasets

        _FEATURES[cls] = datasets.Features(
            {name: _feature_of_field(f) for name, f in cls.model_fields.items()}
        )
    return _FEATURES[cls]


def field_docs(cls: type[Record], prefix: str = "") -> list[tuple[str, str]]:
    """(field path, description) for every field of a record, nested ones dotted."""
    out: list[tuple[str, str]] = []
    for name, f in cls.model_fields.items():
        out.append((prefix + name, f.description or ""))
        inner = _unwrap_optional(f.annotation)
        if typing.get_origin(inner) is list:
            inner = typing.get_args(inner)[0]
        if isinstance(inner, type) and issubclass(inner, Record) and inner is not Task:
            out.extend(field_docs(inner, prefix + name + "."))
    return out


# ------------------------------------------------------------- row conversion


def canonical_json(value: Any) -> str:
    """JSON with sorted keys and no spaces: equal values give equal bytes."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def _kind_of(field: Any) -> str:
    """'image', 'json', 'record', 'records' or 'plain' for a pydantic field."""
    mark = _marker(field)
    if mark:
        return mark
    inner = _unwrap_optional(field.annotation)
    if isinstance(inner, type) and issubclass(inner, Record):
        return "record"
    if typing.get_origin(inner) is list:
        (item,) = typing.get_args(inner)
        if isinstance(item, type) and issubclass(item, Record):
            return "records"
    return "plain"


_KINDS: dict[type, dict[str, str]] = {}


def _field_kinds(cls: type[Record]) -> dict[str, str]:
    if cls not in _KINDS:
        _KINDS[cls] = {n: _kind_of(f) for n, f in cls.model_fields.items()}
    return _KINDS[cls]


def _to_row(rec: Record) -> dict[str, Any]:
    row: dict[str, Any] = {}
    for name, kind in _field_kinds(type(rec)).items():
        value = getattr(rec, name)
        if kind == "image":
            row[name] = None if value is None else {"bytes": value, "path": None}
        elif kind == "json":
            row[name] = None if value is None else canonical_json(value)
        elif kind == "record":
            row[name] = None if value is None else _to_row(value)
        elif kind == "records":
            row[name] = [_to_row(v) for v in value]
        else:
            row[name] = value
    return row


def _inner_record(cls: type[Record], name: str) -> type[Record]:
    inner = _unwrap_optional(cls.model_fields[name].annotation)
    if typing.get_origin(inner) is list:
        inner = typing.get_args(inner)[0]
    return inner


def _from_row(cls: type[Record], row: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, kind in _field_kinds(cls).items():
        if name not in row:
            continue
        value = row[name]
        if value is None:
            out[name] = None if kind not in ("records",) else []
            factory = cls.model_fields[name].default_factory
            if factory in (dict, list):  # a null in an older file: the field's empty value
                out[name] = factory()
            continue
        if kind == "image":
            out[name] = value.get("bytes") if isinstance(value, dict) else value
        elif kind == "json":
            out[name] = json.loads(value) if isinstance(value, str) else value
        elif kind == "record":
            out[name] = _from_row(_inner_record(cls, name), value)
        elif kind == "records":
            out[name] = [_from_row(_inner_record(cls, name), v) for v in value]
        else:
            out[name] = value
    return out


def to_table(records: Iterable[Record], cls: type[Record]) -> pa.Table:
    """Records of one type as an Arrow table with the versioned schema."""
    rows = [r.to_row() for r in records]
    return pa.Table.from_pylist(rows, schema=cls.arrow_schema())


def from_table(table: pa.Table, cls: type[Record]) -> list[Record]:
    """Rebuild records from a table already checked by :func:`upgrade_table`."""
    return [cls.from_row(row) for row in table.to_pylist()]


# ------------------------------------------------------------- versions and upgrades

Upgrade = Callable[[pa.Table], pa.Table]


def _add_null_column(name: str, type_: pa.DataType) -> Upgrade:
    """An upgrade step that adds column ``name`` as nulls (when the file lacks it)."""

    def step(table: pa.Table) -> pa.Table:
        if name in table.column_names:
            return table
        return table.append_column(pa.field(name, type_), pa.nulls(table.num_rows, type_))

    step.__doc__ = f"Add {name} ({type_}) as nulls."
    return step


def _chain(*steps: Upgrade) -> Upgrade:
    """One upgrade step made of several, run in order."""

    def step(table: pa.Table) -> pa.Table:
        for one in steps:
            table = one(table)
        return table

    step.__doc__ = " ".join(s.__doc__ or "" for s in steps)
    return step


def _rewards_were_corrected(table: pa.Table) -> pa.Table:
    """Rename corrected_reward to reward; mode 'corrected' and rates_at 'estimate'."""
    if "corrected_reward" not in table.column_names:
        return table
    n = table.num_rows
    reward = table.column("corrected_reward")
    table = table.drop_columns(["corrected_reward"])
    table = table.append_column("reward", reward)
    table = table.append_column("mode", pa.array(["corrected"] * n, pa.string()))
    return table.append_column("rates_at", pa.array(["estimate"] * n, pa.string()))


UPGRADES: dict[tuple[str, int], Upgrade] = {
    # 1 -> 2: episodes record success_visible and their check counts; older logs cannot
    # tell, so null
    ("episode", 1): _chain(
        _add_null_column("success_visible", pa.bool_()),
        _add_null_column("checks_passed", pa.int64()),
        _add_null_column("checks_total", pa.int64()),
    ),
    # 2 -> 3: rewards before modes were corrected rewards at the rates' estimates
    ("reward", 2): _rewards_were_corrected,
}
"""(record name, version v) -> function taking a table at version v to version v + 1.

A record with no entry for a version needs no step: its files read as they are, and
fields added with a default are filled by :func:`conform` (nulls, read back as the
field's empty value). An explicit step documents a change and runs on the columns read
(``("episode", 1)`` adds ``success_visible``, ``checks_passed`` and ``checks_total`` as
nulls). Register one for renames, splits
and value changes."""


def file_version(schema: pa.Schema, *, file: str | Path | None = None) -> tuple[str | None, int]:
    """(record name, schema version) stored in an Arrow schema's metadata."""
    meta = schema.metadata or {}
    if VERSION_KEY not in meta:
        raise SchemaError(
            "not a cua-bench file: its Arrow metadata has no cua_bench.schema_version", file=file
        )
    raw = meta[VERSION_KEY].decode(errors="replace")
    try:
        version = int(raw)
    except ValueError:
        raise SchemaError(f"schema_version {raw!r} is not an integer", file=file) from None
    record = meta.get(RECORD_KEY, b"").decode(errors="replace") or None
    return record, version


def upgrade_table(
    table: pa.Table, cls: type[Record], *, file: str | Path | None = None
) -> pa.Table:
    """Check a table's version and bring it to the current schema of ``cls``.

    Older versions are upgraded step by step; newer ones are refused with a message that
    says which version wrote the file and which this cua-bench reads.
    """
    record, version = file_version(table.schema, file=file)
    if record is not None and record != cls.record_name:
        raise SchemaError(f"holds {record} records, expected {cls.record_name}", file=file)
    if version > SCHEMA_VERSION:
        raise SchemaError(
            f"written with schema_version {version}, newer than the {SCHEMA_VERSION} this "
            "cua-bench reads; upgrade cua-bench to read it",
            file=file,
        )
    if version < 1:
        raise SchemaError(f"schema_version {version} is not a valid version", file=file)
    while version < SCHEMA_VERSION:
        step = UPGRADES.get((cls.record_name, version))
        if step is not None:
            table = step(table)
        version += 1
    return conform(table, cls, file=file)


def conform(table: pa.Table, cls: type[Record], *, file: str | Path | None = None) -> pa.Table:
    """Reorder columns to the current schema, add missing nullable ones, refuse extras."""
    target = cls.arrow_schema()
    if table.schema.equals(target, check_metadata=False):
        return table.replace_schema_metadata(target.metadata)  # the common case: nothing to do
    extra = set(table.column_names) - set(target.names)
    if extra:
        raise SchemaError(f"unknown columns {sorted(extra)} for {cls.record_name}", file=file)
    columns = []
    for fld in target:
        if fld.name in table.column_names:
            col = table.column(fld.name)
            if col.type != fld.type:
                try:
                    col = col.cast(fld.type)
                except (pa.ArrowInvalid, pa.ArrowNotImplementedError) as err:
                    raise SchemaError(
                        f"column {fld.name!r} has type {col.type}, expected {fld.type}: {err}",
                        file=file,
                    ) from None
            columns.append(col)
        else:
            columns.append(pa.nulls(table.num_rows, fld.type))
    return pa.Table.from_arrays(columns, schema=target)
