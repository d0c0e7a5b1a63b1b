"""Split pins: unchanged tasks keep id and split, a changed task takes its predecessor's.

The before/after tests compare the current generation with the committed snapshot of
generator 1.0 (tasks/history/) through the committed pin table (tasks/split_pins.yaml).
"""

from __future__ import annotations

import gzip
import json
from collections import Counter, defaultdict

import pyarrow.parquet as pq
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from cua_bench.errors import CuaBenchError, SchemaError
from cua_bench.schema import SPLIT_NAMES, Task
from cua_bench.splits import assign_splits
from cua_bench.splits.history import (
    HistoryRecord,
    Snapshot,
    content_digest,
    draw_positions,
    read_snapshot,
    snapshot_bytes,
)
from cua_bench.splits.pins import PINS_FILE, plan_pins, read_pins
from cua_bench.tasks import load_catalog

from conftest import SHIPPED, copy_shipped, run_cli

BASE = SHIPPED / "history" / "generator-1.0.jsonl.gz"
REGENERATE = "regenerate it with: cua-bench tasks pin-splits"


@pytest.fixture(scope="module")
def base():
    return read_snapshot(BASE)


@pytest.fixture(scope="module")
def pins():
    return read_pins(SHIPPED / PINS_FILE)


@pytest.fixture(scope="module")
def current(generated):
    return [g.task for g in generated]


@pytest.fixture(scope="module")
def positions(catalog):
    return draw_positions(catalog, seed=0)


# -- before / after ---------------------------------------------------------------------


def test_the_base_is_generator_1_0_with_every_task(base):
    assert base.generator_version == "1.0"
    assert base.header["task_seed"] == 0 and base.header["split_seed"] == 0
    assert base.header["holdout"] == "tasks"
    assert len(base.records) == 42 * 60 * 3
    assert set(Counter((r.app, r.split) for r in base.records).values()) == {60}


def test_a_task_that_keeps_its_id_keeps_its_text_setup_and_checker(base, current, catalog):
    """An unchanged id must mean unchanged content: a template edited without a revision
    bump keeps its tasks' ids (and splits) although they now ask something else."""
    by_id = base.by_task_id
    stale: dict[tuple[str, str], list[str]] = defaultdict(list)
    for t in current:
        rec = by_id.get(t.task_id)
        if rec is not None and rec.digest != content_digest(t):
            stale[t.app, t.template_id].append(t.task_id)
    problems = [
        f"{app}/{template}: {len(ids)} task(s) kept their id but their instruction, setup or "
        f"checker changed since generator 1.0 (e.g. {ids[0]}): bump revision of template "
        f"{template!r} in {catalog.app(app).file}, then run cua-bench tasks pin-splits"
        for (app, template), ids in sorted(stale.items())
    ]
    assert not problems, "\n".join(problems)


def test_unchanged_tasks_keep_their_split_and_changed_ones_take_their_predecessors(
    base, pins, current, positions
):
    assignment = assign_splits(current, seed=0, pins=pins.applied(positions))
    base_logical = base.by_logical
    vacant = {(r.app, r.template_id, r.position) for r in base_logical.values()} - {
        positions[lid] for lid in positions if lid in base_logical
    }
    moved, unpinned, misplaced = [], [], []
    for lid, (app, template, position) in sorted(positions.items()):
        if lid in base_logical:
            if assignment[lid] != base_logical[lid].split:
                moved.append(f"{lid}: {base_logical[lid].split} -> {assignment[lid]}")
            continue
        target = pins.pins.get(lid)
        rec = base_logical.get(target) if target else None
        if rec is None or target in positions:
            unpinned.append(lid)
            continue
        if (app, template, position) in vacant and (rec.template_id, rec.position) != (
            template,
            position,
        ):
            misplaced.append(f"{lid} (draw position {position}) -> {target}")
        elif rec.app != app:
            misplaced.append(f"{lid} -> {target} of another app")
        if assignment[lid] != rec.split:
            moved.append(f"{lid}: pinned to {target} ({rec.split}) but got {assignment[lid]}")
    assert not unpinned, (
        f"{len(unpinned)} changed task(s) have no pin to the generator-1.0 task they replace "
        f"(e.g. {unpinned[0]}); {REGENERATE}"
    )
    assert not misplaced, (
        f"pins not at the same app, template and draw position: {misplaced[:3]}; {REGENERATE}"
    )
    assert not moved, f"{len(moved)} task(s) changed split: {moved[:5]}"


def test_split_sizes_stay_twenty_each_per_app(pins, current, positions):
    assignment = assign_splits(current, seed=0, pins=pins.applied(positions))
    sizes = Counter((lid.split(".")[0], s) for lid, s in assignment.items())
    assert len(sizes) == 42 * 3 and set(sizes.values()) == {20}, sizes


def test_the_committed_pin_table_is_up_to_date(base, pins, current, positions):
    plan = plan_pins(base, positions, {t.task_id: content_digest(t) for t in current})
    assert pins.pins == plan.pins, f"{SHIPPED / PINS_FILE} is out of date; {REGENERATE}"
    assert pins.base == "history/generator-1.0.jsonl.gz" and pins.base_generator_version == "1.0"


def test_the_base_snapshot_is_byte_identical_when_rewritten(base):
    header = {k: v for k, v in base.header.items() if k not in ("format", "format_version")}
    assert snapshot_bytes(base.records, header) == BASE.read_bytes()


# -- the substitution -------------------------------------------------------------------


def toy_task(lid: str, app: str = "toy") -> Task:
    return Task(
        task_id=f"linux.{lid}",
        logical_task_id=lid,
        os="linux",
        app=app,
        app_name=app,
        category="office",
        instruction=lid,
        source="cua-bench",
        source_id=lid,
        template_id=lid.split(".")[1],
        generator_version="1.1",
        license="MIT",
    )


def toy_ids(n: int = 60, app: str = "toy") -> list[str]:
    return [f"{app}.t{i % 15}.{i:010x}" for i in range(n)]


def test_one_changed_id_moves_nothing_else_with_its_pin():
    ids = [f"toy.t.{i:010x}" for i in range(60)]
    before = assign_splits([toy_task(i) for i in ids], seed=0)
    old, new = ids[0], "toy.t.ffffffffff"  # sorts last instead of first
    after_ids = [new if i == old else i for i in ids]
    after = assign_splits([toy_task(i) for i in after_ids], seed=0, pins={new: old})
    assert after[new] == before[old]
    assert {i: after[i] for i in ids if i != old} == {i: before[i] for i in ids if i != old}
    # without the pin every id after it in sorted order shifts in the shuffle: the
    # problem pins solve
    unpinned = assign_splits([toy_task(i) for i in after_ids], seed=0)
    assert sum(unpinned[i] != before[i] for i in ids if i != old) > 10


def test_pins_of_absent_tasks_are_ignored_and_other_apps_untouched():
    ids, other = toy_ids(), toy_ids(app="other")
    tasks = [toy_task(i) for i in ids] + [toy_task(i, "other") for i in other]
    plain = assign_splits(tasks, seed=3)
    assert assign_splits(tasks, seed=3, pins={"toy.t1.aaaaaaaaaa": "toy.t1.bbbbbbbbbb"}) == plain
    new = "toy.t2.ffffffffff"
    swapped = [toy_task(new) if t.logical_task_id == ids[2] else t for t in tasks]
    got = assign_splits(swapped, seed=3, pins={new: ids[2]})
    assert {i: got[i] for i in other} == {i: plain[i] for i in other}


def test_a_pin_onto_a_task_that_still_exists_is_an_error():
    ids = toy_ids()
    tasks = [toy_task(i) for i in ids] + [toy_task("toy.t3.ffffffffff")]
    with pytest.raises(CuaBenchError, match=r"pinned to toy\.t3\.\w+, which is still a task"):
        assign_splits(tasks, seed=0, pins={"toy.t3.ffffffffff": ids[3]})
    both = [toy_task(i) for i in ids[1:]] + [toy_task("toy.t0.eeeeeeeeee")]
    both.append(toy_task("toy.t0.ffffffffff"))
    pins = {"toy.t0.eeeeeeeeee": ids[0], "toy.t0.ffffffffff": ids[0]}
    with pytest.raises(CuaBenchError, match="are both pinned to"):
        assign_splits(both, seed=0, pins=pins)


@settings(max_examples=40, deadline=None)
@given(
    st.sets(st.integers(0, 59), max_size=20),
    st.integers(0, 1000),
    st.sampled_from(["tasks", "templates"]),
)
def test_any_changed_ids_with_pins_keep_every_split(changed, seed, holdout):
    ids = toy_ids()
    before = assign_splits([toy_task(i) for i in ids], seed=seed, holdout=holdout)
    rename = {ids[k]: f"{ids[k][:-10]}{k + 0xF000000000:010x}" for k in changed}
    after = assign_splits(
        [toy_task(rename.get(i, i)) for i in ids],
        seed=seed,
        holdout=holdout,
        pins={new: old for old, new in rename.items()},
    )
    assert {i: after[rename.get(i, i)] for i in ids} == before
    assert Counter(after.values()) == Counter(before.values())


# -- the files --------------------------------------------------------------------------


def _record(i: int, **kw) -> HistoryRecord:
    lid = f"toy.t.{i:010x}"
    row = {
        "task_id": f"linux.{lid}",
        "logical_task_id": lid,
        "app": "toy",
        "template_id": "t",
        "position": i,
        "split": SPLIT_NAMES[i % 3],
        "digest": f"{i:064x}",
        "split_key": lid,
    }
    return HistoryRecord(**{**row, **kw})


def _write_lines(path, lines):
    path.write_bytes(gzip.compress(("\n".join(lines) + "\n").encode(), mtime=0))


def test_snapshot_round_trip_and_errors_name_file_line_and_field(tmp_path):
    header = {"generator_version": "9.9", "task_seed": 0, "split_seed": 0, "holdout": "tasks"}
    records = [_record(i) for i in range(4)] + [_record(4, split_key="toy.t.00000000ff")]
    path = tmp_path / "s.jsonl.gz"
    path.write_bytes(snapshot_bytes(records, header))
    snap = read_snapshot(path)
    assert list(snap.records) == sorted(records, key=lambda r: r.task_id)
    assert snapshot_bytes(records, header) == path.read_bytes()
    lines = gzip.decompress(path.read_bytes()).decode().splitlines()

    def broken(index, **change):
        rows = [json.loads(x) for x in lines]
        rows[index].update(change)
        _write_lines(path, [json.dumps(r) for r in rows])
        return pytest.raises(SchemaError)

    with broken(2, split="train") as err:
        read_snapshot(path)
    assert str(err.value).startswith(f"{path}, record line 3: split 'train' is not one of")
    with broken(3, position="2") as err:
        read_snapshot(path)
    assert "record line 4: position must be an int" in str(err.value)
    with broken(0, format_version=7) as err:
        read_snapshot(path)
    assert "newer cua-bench" in str(err.value)
    _write_lines(path, lines[:-1])
    with pytest.raises(
        SchemaError, match=r"header says 5 tasks but the file has 4 \(truncated\?\)"
    ):
        read_snapshot(path)
    path.write_bytes(snapshot_bytes(records, header)[:-9])
    with pytest.raises(SchemaError, match="not a readable gzip file"):
        read_snapshot(path)


@pytest.mark.parametrize(
    ("pins", "message"),
    [
        ({"toy.t.aaaaaaaaaa": "nope"}, "replaced id 'nope' is not a logical task id"),
        ({"toy.t.aaaaaaaaaa": "other.t.bbbbbbbbbb"}, "belong to different apps"),
        (
            {"toy.t.aaaaaaaaaa": "toy.t.cccccccccc", "toy.t.bbbbbbbbbb": "toy.t.cccccccccc"},
            "is the target of both",
        ),
        (
            {"toy.t.aaaaaaaaaa": "toy.t.bbbbbbbbbb", "toy.t.bbbbbbbbbb": "toy.t.cccccccccc"},
            "which is itself pinned to",
        ),
    ],
)
def test_bad_pins_name_the_pin(tmp_path, pins, message):
    path = tmp_path / PINS_FILE
    table = {
        "format_version": 1,
        "generator_version": "1.1",
        "base": "history/generator-1.0.jsonl.gz",
        "base_generator_version": "1.0",
        "pins": pins,
    }
    path.write_text(yaml.safe_dump(table))
    with pytest.raises(SchemaError, match=message) as err:
        read_pins(path)
    assert str(err.value).startswith(f"{path}, record pin ")
    assert "cua-bench tasks pin-splits" in str(err.value)


# -- the commands, end to end -----------------------------------------------------------


def _edit(cat_dir, app: str, template: str, **fields) -> None:
    path = cat_dir / "templates" / f"{app}.yaml"
    data = yaml.safe_load(path.read_text())
    (entry,) = [t for t in data["templates"] if t["id"] == template]
    entry.update(fields)
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))


def _splits(out):
    table = pq.read_table(out / "metadata" / "split_assignment.parquet").to_pylist()
    return {r["logical_task_id"]: r["split"] for r in table}


def test_pin_splits_after_a_revision_bump_and_a_reallocation_keeps_every_split(tmp_path, base):
    """Template A gets a new revision (all its ids change); template B loses its last
    task (max_tasks), which goes to another template at a draw position 1.0 never had:
    A's tasks are pinned position by position, the extra one to B's vacated task."""
    cat_dir = copy_shipped(tmp_path / "cat")
    app = "calculator"
    cat = load_catalog(cat_dir)
    before = draw_positions(cat, seed=0)
    alloc = Counter(t for a, t, _ in before.values() if a == app)
    a = cat.app(app).templates[0]
    b = next(
        t.id for t in cat.app(app).templates if t.id != a.id and alloc[t.id] == max(alloc.values())
    )
    _edit(cat_dir, app, a.id, revision=a.revision + 1)
    _edit(cat_dir, app, b, max_tasks=alloc[b] - 1)
    # and an edit that forgot its revision bump, in another app
    forgot = next(
        t
        for t in cat.app("notes").templates
        if any(p[:2] == ("notes", t.id) and lid in base.by_logical for lid, p in before.items())
    )
    text = [
        f"{x} Thanks." if isinstance(x, str) else {k: f"{v} Thanks." for k, v in x.items()}
        for x in forgot.text
    ]
    _edit(cat_dir, "notes", forgot.id, text=text)
    stale = run_cli("tasks", "pin-splits", "--catalog", str(cat_dir), "--check")
    assert stale.returncode == 2 and "is out of date" in stale.stderr
    result = run_cli("tasks", "pin-splits", "--catalog", str(cat_dir))
    assert result.returncode == 0, result.stderr
    assert f"{app}/{a.id} (revision {a.revision + 1}): " in result.stdout
    assert "1 elsewhere in their app" in result.stdout, result.stdout
    assert "new without predecessor: 0" in result.stdout and app not in result.stderr
    assert f"of notes/{forgot.id} kept their id but their text, setup or checker changed" in (
        result.stderr
    )
    assert "bump the template's revision in" in result.stderr
    check = run_cli("tasks", "pin-splits", "--catalog", str(cat_dir), "--check")
    assert check.returncode == 0 and "is up to date" in check.stdout, check.stderr

    after = draw_positions(load_catalog(cat_dir), seed=0)
    pins = read_pins(cat_dir / PINS_FILE).pins
    by_slot = {(r.app, r.template_id, r.position): r for r in base.by_logical.values()}
    new_a = [(p, lid) for lid, p in after.items() if p[:2] == (app, a.id)]
    assert new_a and not {lid for _, lid in new_a} & set(before)
    elsewhere = []
    for pos, lid in sorted((p, lid) for lid, p in after.items() if p[0] == app):
        if lid in base.by_logical:
            assert lid not in pins  # unchanged: assigned under its own id
        elif pos in by_slot and by_slot[pos].logical_task_id not in after:
            assert pins[lid] == by_slot[pos].logical_task_id, (lid, pos)
        else:
            elsewhere.append(lid)
    assert (
        len(elsewhere) == 1 and pins[elsewhere[0]] == by_slot[app, b, alloc[b] - 1].logical_task_id
    )

    out = tmp_path / "built"
    build = run_cli(
        "build-splits", "--catalog", str(cat_dir), "--apps", app, "--os", "linux", "--out", str(out)
    )
    assert build.returncode == 0, build.stderr
    got = _splits(out)
    want = {lid: base.by_logical[pins.get(lid, lid)].split for lid in got}
    assert got == want
    assert Counter(got.values()) == dict.fromkeys(SPLIT_NAMES, 20)
    card = (out / "README.md").read_text()
    assert f"| `{app}` | `{a.id}` | {a.revision + 1} | {len(new_a)} |" in card
    info = json.loads((out / "build_info.json").read_text())
    assert info["split_pins"]["file"] == PINS_FILE and info["split_pins"]["pinned"] >= len(new_a)
    raw = tmp_path / "raw"
    unpinned = run_cli(
        "build-splits", "--catalog", str(cat_dir), "--apps", app, "--out", str(raw), "--no-pins"
    )
    assert unpinned.returncode == 0, unpinned.stderr
    kept = [lid for lid in got if lid in base.by_logical]
    assert sum(_splits(raw)[lid] != got[lid] for lid in kept) > 0  # unpinned, others move


CORRUPT = [
    ("pins: [1, 2\n", "invalid YAML: line 2"),
    (
        "format_version: 1\ngenerator_version: '1.1'\nbase: b\nbase_generator_version: '1.0'\n"
        "pins: {notes.new_note.0123456789: 42}\n",
        "record pin 'notes.new_note.0123456789': replaced id 42 is not a logical task id",
    ),
]


def test_a_corrupt_pin_file_is_one_clear_line_and_exit_2(tmp_path):
    cat_dir = copy_shipped(tmp_path / "cat")
    args = ["build-splits", "--catalog", str(cat_dir), "--apps", "notes", "--out"]
    for text, message in CORRUPT:
        (cat_dir / PINS_FILE).write_text(text)
        result = run_cli(*args, str(tmp_path / "o"))
        assert result.returncode == 2, result.stdout
        assert result.stderr.startswith(f"error: {cat_dir / PINS_FILE}")
        assert message in result.stderr and "cua-bench tasks pin-splits" in result.stderr
        assert result.stderr.count("\n") == 1 and not (tmp_path / "o").exists()
    assert run_cli(*args, str(tmp_path / "o"), "--no-pins").returncode == 0


def test_pins_options_and_a_colliding_pin(tmp_path):
    cat = load_catalog(SHIPPED)
    lids = sorted(draw_positions(cat, seed=0))
    notes = [lid for lid in lids if lid.startswith("notes.")]
    table = read_pins(SHIPPED / PINS_FILE)
    bad = tmp_path / "bad.yaml"
    collide = {k: v for k, v in table.pins.items() if not k.startswith("notes.")}
    collide[notes[0]] = notes[1]
    bad.write_text(
        yaml.safe_dump(
            {
                "format_version": 1,
                "generator_version": "1.1",
                "base": "history/generator-1.0.jsonl.gz",
                "base_generator_version": "1.0",
                "pins": collide,
            }
        )
    )
    out = str(tmp_path / "o")
    result = run_cli("build-splits", "--apps", "notes", "--out", out, "--pins", str(bad))
    assert result.returncode == 2 and f"{notes[0]} is pinned to {notes[1]}" in result.stderr
    assert "still a task" in result.stderr
    both = run_cli("build-splits", "--out", out, "--pins", str(bad), "--no-pins")
    assert both.returncode == 2 and "not both" in both.stderr
    missing = run_cli("build-splits", "--out", out, "--pins", str(tmp_path / "none.yaml"))
    assert missing.returncode == 2 and "no split pin table there" in missing.stderr


def test_snapshot_command_writes_what_build_splits_assigns(tmp_path, pins, current, positions):
    out = tmp_path / "s.jsonl.gz"
    result = run_cli("tasks", "snapshot", "--out", str(out))
    assert result.returncode == 0, result.stderr
    snap = read_snapshot(out)
    assert snap.generator_version == "1.1" and len(snap.records) == 42 * 60 * 3
    applied = pins.applied(positions)
    assignment = assign_splits(current, seed=0, pins=applied)
    assert {r.logical_task_id: r.split for r in snap.records} == assignment
    keys = {r.logical_task_id: r.split_key for r in snap.records}
    assert {lid: key for lid, key in keys.items() if key != lid} == applied
    assert {r.task_id: r.digest for r in snap.records} == {
        t.task_id: content_digest(t) for t in current
    }


def test_plan_pins_by_position_then_by_app_and_flags_edits_without_a_revision():
    """Template t0 was revised and lost two tasks to t1 (its capacity fell): its two new
    tasks take t0's positions 0 and 1, t1's two extra ones take t0's vacated 2 and 3."""
    base_rows = [("t0", p, f"{p:010x}") for p in range(4)] + [
        ("t1", p, f"1{p:09x}") for p in range(2)
    ]
    base_records = tuple(
        _record(
            0,
            task_id=f"linux.toy.{t}.{h}",
            logical_task_id=f"toy.{t}.{h}",
            template_id=t,
            position=p,
            split=SPLIT_NAMES[i % 3],
            split_key=f"toy.{t}.{h}",
        )
        for i, (t, p, h) in enumerate(base_rows)
    )
    base = Snapshot(path=None, header={"generator_version": "1.0"}, records=base_records)
    positions = {
        "toy.t0.a000000000": ("toy", "t0", 0),
        "toy.t0.a000000001": ("toy", "t0", 1),
        "toy.t1.1000000000": ("toy", "t1", 0),
        "toy.t1.1000000001": ("toy", "t1", 1),
        "toy.t1.a000000002": ("toy", "t1", 2),
        "toy.t1.a000000003": ("toy", "t1", 3),
    }
    digests = {"linux.toy.t1.1000000000": "f" * 64}  # same id, other content
    plan = plan_pins(base, positions, digests)
    assert plan.pins == {
        "toy.t0.a000000000": "toy.t0.0000000000",
        "toy.t0.a000000001": "toy.t0.0000000001",
        "toy.t1.a000000002": "toy.t0.0000000002",
        "toy.t1.a000000003": "toy.t0.0000000003",
    }
    assert len(plan.by_position) == 2 and len(plan.by_app) == 2 and not plan.new and not plan.gone
    assert plan.changed_content == [("linux.toy.t1.1000000000", "toy", "t1")]


@pytest.mark.parametrize("command", [["tasks", "pin-splits"], ["tasks", "snapshot"]])
def test_the_commands_have_help_with_an_example(command):
    result = run_cli(*command, "--help")
    assert result.returncode == 0 and "Example" in result.stdout, result.stderr
