"""The one schema: derived Arrow types, version metadata, round trips, upgrades."""

from __future__ import annotations

import datasets
import pyarrow as pa
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cua_bench import schema
from cua_bench.errors import SchemaError
from cua_bench.schema import (
    ACTION_KINDS,
    SCHEMA_VERSION,
    Action,
    Episode,
    JudgeIdentity,
    Step,
    Task,
    Verdict,
    from_table,
    to_table,
    upgrade_table,
)


def make_task(**kw):
    base = dict(
        task_id="linux.notes.x.1",
        logical_task_id="notes.x.1",
        os="linux",
        app="notes",
        app_name="Gnote",
        category="productivity",
        instruction="Make a note",
        source="cua-bench",
        source_id="notes.x.1",
        generator_version="1.0",
        license="MIT",
    )
    return Task(**{**base, **kw})


def test_screenshots_are_image_features_and_json_is_text():
    f = Step.features()
    assert isinstance(f["screenshot"], datasets.Image)
    assert isinstance(Episode.features()["final_screenshot"], datasets.Image)
    assert Task.features()["params"] == datasets.Value("string")
    assert Step.arrow_schema().field("action").type.get_field_index("keys") >= 0


def test_every_field_is_documented():
    for cls in schema.RECORD_TYPES.values():
        for name, text in schema.field_docs(cls):
            assert text.strip(), f"{cls.__name__}.{name} has no description"


def test_arrow_metadata_carries_version_and_record():
    s = Episode.arrow_schema()
    assert s.metadata[schema.VERSION_KEY] == str(SCHEMA_VERSION).encode()
    assert s.metadata[schema.RECORD_KEY] == b"episode"
    assert b"huggingface" in s.metadata


actions = st.builds(
    Action,
    kind=st.sampled_from(ACTION_KINDS),
    x=st.none() | st.floats(0, 4000, allow_nan=False),
    y=st.none() | st.floats(0, 4000, allow_nan=False),
    text=st.none() | st.text(max_size=20),
    keys=st.lists(st.sampled_from(["ctrl", "cmd", "c", "enter"]), max_size=3),
    direction=st.none() | st.sampled_from(["up", "down", "left", "right"]),
    amount=st.none() | st.integers(-20, 20),
)


@given(
    st.lists(actions, max_size=4),
    st.dictionaries(st.text(max_size=5), st.integers() | st.text(max_size=5), max_size=4),
)
def test_task_round_trips_through_arrow(refs, params):
    task = make_task(
        reference_actions=refs, params=params, checker={"kind": "file_exists", "path": "~/a"}
    )
    back = from_table(upgrade_table(to_table([task], Task), Task), Task)[0]
    assert back == task


def test_episode_and_verdict_round_trip():
    ep = Episode(
        episode_id="e1",
        task=make_task(),
        env_id="cua-bench/sim-v0",
        policy_id="oracle",
        seed=3,
        num_steps=0,
        outcome="truncated",
        final_screenshot=b"\x89PNG",
    )
    v = Verdict(
        episode_id="e1",
        judge_id="j",
        judge=JudgeIdentity(model="m", prompt_version="paper-v1", decoding={"temperature": 0}),
        verdict="abstain",
    )
    assert from_table(to_table([ep], Episode), Episode)[0] == ep
    assert from_table(to_table([v], Verdict), Verdict)[0] == v


def test_judge_id_changes_with_anything_that_changes_verdicts():
    a = JudgeIdentity(model="Qwen/Qwen2-VL-7B-Instruct", prompt_version="paper-v1")
    assert a.judge_id().startswith("Qwen2-VL-7B-Instruct@")
    assert (
        a.judge_id()
        == JudgeIdentity(model="Qwen/Qwen2-VL-7B-Instruct", prompt_version="paper-v1").judge_id()
    )
    for change in (
        {"prompt_version": "paper-v2"},
        {"decoding": {"temperature": 0.7}},
        {"max_image_pixels": 1000},
        {"abstain_as": "drop"},
    ):
        assert a.model_copy(update=change).judge_id() != a.judge_id()


def test_newer_version_is_refused_with_a_clear_message():
    table = to_table([make_task()], Task)
    meta = dict(table.schema.metadata)
    meta[schema.VERSION_KEY] = str(SCHEMA_VERSION + 1).encode()
    with pytest.raises(
        SchemaError,
        match=rf"f\.arrow: written with schema_version {SCHEMA_VERSION + 1}, newer than the "
        rf"{SCHEMA_VERSION} this cua-bench reads",
    ):
        upgrade_table(table.replace_schema_metadata(meta), Task, file="f.arrow")


def test_file_without_version_or_of_another_record_is_refused():
    with pytest.raises(SchemaError, match="no cua_bench.schema_version"):
        upgrade_table(pa.table({"a": [1]}), Task)
    with pytest.raises(SchemaError, match="holds task records, expected episode"):
        upgrade_table(to_table([make_task()], Task), Episode)


def test_older_version_is_upgraded_on_read(monkeypatch):
    """A vN file read by a vN+1 reader: registered steps run, new fields are filled."""
    old = to_table([make_task(instruction="Old wording")], Task)
    n = SCHEMA_VERSION

    def rename(table: pa.Table) -> pa.Table:  # vN -> vN+1 upgrade: instruction text changes
        col = pa.array([t.upper() for t in table.column("instruction").to_pylist()])
        return table.set_column(table.schema.get_field_index("instruction"), "instruction", col)

    monkeypatch.setattr(schema, "SCHEMA_VERSION", n + 1)
    monkeypatch.setitem(schema.UPGRADES, ("task", n), rename)
    upgraded = upgrade_table(old.drop_columns(["source_meta"]), Task)
    assert upgraded.schema.metadata[schema.VERSION_KEY] == str(n + 1).encode()
    task = from_table(upgraded, Task)[0]
    assert task.instruction == "OLD WORDING"
    assert task.source_meta == {}  # a column missing in the old file is filled


def test_unknown_columns_are_refused():
    table = to_table([make_task()], Task).append_column("surprise", pa.array([1]))
    with pytest.raises(SchemaError, match="unknown columns"):
        upgrade_table(table, Task)


def test_records_reject_unknown_fields_and_bad_values():
    with pytest.raises(ValueError):
        make_task(os="beos")
    with pytest.raises(ValueError):
        Action(kind="teleport")
    with pytest.raises(ValueError):
        make_task(colour="red")
