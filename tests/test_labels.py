"""Human labels: CSV import (all or nothing) and export through the real CLI, and ground
truth rules, label-checker agreement and inter-labeller kappa on hand-built tables."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from click.testing import CliRunner

from cua_bench.cli.main import main
from cua_bench.errors import CuaBenchError
from cua_bench.labels import (
    TRUTH_RULES,
    cohen_kappa,
    parse_labels_csv,
    resolve_truth,
)
from cua_bench.logs import LogReader

from logfixtures import write

REPO = Path(__file__).resolve().parent.parent
HEADER = "episode_id,done,labeller,basis,note\n"


@pytest.fixture
def logs(tmp_path: Path) -> Path:
    root = tmp_path / "logs"
    write(root, 6)  # episodes ep-00000 .. ep-00005
    return root


def cli(*args: str | Path):
    return CliRunner().invoke(main, [str(a) for a in args])


def shards(logs: Path) -> list[str]:
    """Every file in the labels table, partial ones too."""
    d = logs / "labels"
    return sorted(p.name for p in d.iterdir()) if d.exists() else []


def latest(logs: Path) -> dict[tuple[str, str], tuple]:
    rows = LogReader(logs).labels_table().to_pylist()
    return {(r["episode_id"], r["labeller"]): (r["done"], r["basis"], r["note"]) for r in rows}


def put(path: Path, text: str | bytes) -> Path:
    if isinstance(text, str):
        path.write_text(text, encoding="utf-8")
    else:
        path.write_bytes(text)
    return path


# ------------------------------------------------------------------ import / export


def test_import_then_export_round_trips(logs: Path, tmp_path: Path) -> None:
    src = put(
        tmp_path / "in.csv",
        "\ufeff"  # a byte-order mark, as spreadsheets write it
        + HEADER
        + "ep-00000,1,alice,trajectory,\n"
        + 'ep-00001,0,alice,final_only,"stuck, on ""Save"" dialog"\n'
        + "ep-00001,,bob,trajectory,can't tell\n"
        + 'ep-00002,1,bob,final_only,"two\nlines"\n',
    )
    res = cli("label", "import", "--logs", logs, "--csv", src)
    assert res.exit_code == 0, res.output
    assert "imported 4 label(s) by 2 labeller(s)" in res.output
    assert len(shards(logs)) == 1
    assert latest(logs) == {
        ("ep-00000", "alice"): (True, "trajectory", None),
        ("ep-00001", "alice"): (False, "final_only", 'stuck, on "Save" dialog'),
        ("ep-00001", "bob"): (None, "trajectory", "can't tell"),
        ("ep-00002", "bob"): (True, "final_only", "two\nlines"),
    }

    out = tmp_path / "out" / "labels.csv"
    res = cli("label", "export", "--logs", logs, "--out", out)
    assert res.exit_code == 0, res.output
    assert "exported 4 latest label(s) by 2 labeller(s)" in res.output
    text = out.read_text(encoding="utf-8")
    assert text.splitlines()[0] == HEADER.strip()
    assert [line.split(",")[0] for line in text.splitlines()[1:] if line.startswith("ep-")] == [
        "ep-00000",
        "ep-00001",
        "ep-00001",
        "ep-00002",
    ]
    assert list(out.parent.iterdir()) == [out]  # the temporary file was renamed

    # into a fresh log: the same labels, and the same file out again
    other = tmp_path / "other"
    write(other, 6)
    assert cli("label", "import", "--logs", other, "--csv", out).exit_code == 0
    assert latest(other) == latest(logs)
    again = tmp_path / "again.csv"
    assert cli("label", "export", "--logs", other, "--out", again).exit_code == 0
    assert again.read_bytes() == out.read_bytes()


def test_labeller_option_fills_absent_or_empty_column(logs: Path, tmp_path: Path) -> None:
    no_column = put(tmp_path / "a.csv", "episode_id,done,basis\nep-00000,1,trajectory\n")
    res = cli("label", "import", "--logs", logs, "--csv", no_column, "--labeller", "carol")
    assert res.exit_code == 0, res.output
    empty_cell = put(
        tmp_path / "b.csv", HEADER + "ep-00001,0,,trajectory,\nep-00002,1,dave,trajectory,\n"
    )
    res = cli("label", "import", "--logs", logs, "--csv", empty_cell, "--labeller", "carol")
    assert res.exit_code == 0, res.output
    assert set(latest(logs)) == {
        ("ep-00000", "carol"),
        ("ep-00001", "carol"),
        ("ep-00002", "dave"),
    }


def test_exact_duplicate_rows_are_one_label(logs: Path, tmp_path: Path) -> None:
    src = put(tmp_path / "d.csv", HEADER + "ep-00000,1,alice,trajectory,ok\n" * 3)
    res = cli("label", "import", "--logs", logs, "--csv", src)
    assert res.exit_code == 0, res.output
    assert "imported 1 label(s)" in res.output and "2 duplicate row(s)" in res.output
    assert len(LogReader(logs).table("labels")) == 1


def test_relabel_by_a_later_import_wins(logs: Path, tmp_path: Path) -> None:
    first = put(tmp_path / "1.csv", HEADER + "ep-00000,1,alice,trajectory,\n")
    second = put(tmp_path / "2.csv", HEADER + "ep-00000,0,alice,final_only,second look\n")
    assert cli("label", "import", "--logs", logs, "--csv", first).exit_code == 0
    assert cli("label", "import", "--logs", logs, "--csv", second).exit_code == 0
    assert len(shards(logs)) == 2
    assert latest(logs) == {("ep-00000", "alice"): (False, "final_only", "second look")}
    summary = LogReader(logs).summaries(with_screenshot=False).to_pylist()
    by_id = {r["episode_id"]: r["labels"] for r in summary}
    assert by_id["ep-00000"] == [{"labeller": "alice", "done": False, "basis": "final_only"}]

    out = tmp_path / "latest.csv"
    assert cli("label", "export", "--logs", logs, "--out", out).exit_code == 0
    assert out.read_text().splitlines()[1:] == ["ep-00000,0,alice,final_only,second look"]
    history = tmp_path / "all.csv"
    res = cli("label", "export", "--logs", logs, "--out", history, "--all")
    assert res.exit_code == 0, res.output
    assert history.read_text().splitlines()[1:] == [
        "ep-00000,1,alice,trajectory,",
        "ep-00000,0,alice,final_only,second look",
    ]


def test_import_is_one_append(logs: Path, tmp_path: Path, monkeypatch) -> None:
    import cua_bench.logs as logs_mod

    calls: list[int] = []
    real = logs_mod.append_labels
    monkeypatch.setattr(
        logs_mod,
        "append_labels",
        lambda root, labels: (calls.append(len(labels)), real(root, labels)),
    )
    rows = "".join(f"ep-0000{i},{i % 2},alice,trajectory,\n" for i in range(6))
    src = put(tmp_path / "many.csv", HEADER + rows + rows.replace("alice", "bob"))
    assert cli("label", "import", "--logs", logs, "--csv", src).exit_code == 0
    assert calls == [12]
    assert len(shards(logs)) == 1


REFUSALS = {
    "unknown id": (
        HEADER + "ep-00000,1,alice,trajectory,\nep-99999,1,alice,trajectory,\n",
        3,
        "'ep-99999' is not in the log",
    ),
    "bad done": (
        HEADER + "ep-00000,1,alice,trajectory,\n\nep-00001,yes,alice,trajectory,\n",
        4,  # the blank line still counts
        "done is 'yes'",
    ),
    "bad basis": (HEADER + "ep-00000,1,alice,screenshot,\n", 2, "basis is 'screenshot'"),
    "empty basis": (HEADER + "ep-00000,1,alice,,\n", 2, "basis is ''"),
    "missing column": ("episode_id,labeller,basis\nep-00000,alice,trajectory\n", 1, "done"),
    "missing labeller": ("episode_id,done,basis\nep-00000,1,trajectory\n", 1, "--labeller"),
    "unknown column": ("episode_id,done,labeller,basis,notes\n", 1, "'notes'"),
    "conflicting rows": (
        HEADER
        + "ep-00000,1,alice,trajectory,\n"
        + "ep-00000,1,bob,trajectory,\n"
        + "ep-00000,0,alice,trajectory,\n",
        4,
        "line 2",
    ),
    "ragged row": (HEADER + "ep-00000,1,alice\n", 2, "3 field(s)"),
    "empty file": ("", 1, "empty file"),
    "non-UTF-8": (
        (HEADER + "ep-00000,1,alice,trajectory,ok\nep-00001,0,j").encode()
        + "\u00f6rg,trajectory,\n".encode("latin-1"),
        3,
        "not UTF-8",
    ),
}


@pytest.mark.parametrize("case", sorted(REFUSALS))
def test_refusals_name_the_line_and_write_nothing(logs: Path, tmp_path: Path, case: str) -> None:
    text, line, fragment = REFUSALS[case]
    src = put(tmp_path / "bad.csv", text)
    res = cli("label", "import", "--logs", logs, "--csv", src)
    assert res.exit_code == 2, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"error: {src}, line {line}: ")
    assert fragment in lines[0]
    assert shards(logs) == []


def test_refusal_keeps_earlier_imports(logs: Path, tmp_path: Path) -> None:
    good = put(tmp_path / "good.csv", HEADER + "ep-00000,1,alice,trajectory,\n")
    bad = put(
        tmp_path / "bad.csv", HEADER + "ep-00000,0,alice,trajectory,\nep-77777,1,a,trajectory,\n"
    )
    assert cli("label", "import", "--logs", logs, "--csv", good).exit_code == 0
    before = shards(logs)
    assert cli("label", "import", "--logs", logs, "--csv", bad).exit_code == 2
    assert shards(logs) == before
    assert latest(logs) == {("ep-00000", "alice"): (True, "trajectory", None)}


def test_missing_inputs_are_one_line_errors(logs: Path, tmp_path: Path) -> None:
    res = cli("label", "import", "--logs", tmp_path / "nope", "--csv", tmp_path / "x.csv")
    assert res.exit_code == 2 and "no such log directory" in res.stderr
    res = cli("label", "import", "--logs", logs, "--csv", tmp_path / "x.csv")
    assert res.exit_code == 2 and "no such label file" in res.stderr


def _subprocess(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "cua_bench.cli", *map(str, args)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_real_subprocess_import_export_and_refusal(logs: Path, tmp_path: Path) -> None:
    src = put(tmp_path / "in.csv", HEADER + "ep-00003,0,erin,trajectory,\n")
    proc = _subprocess("label", "import", "--logs", logs, "--csv", src)
    assert proc.returncode == 0, proc.stderr
    assert "imported 1 label(s) by 1 labeller(s)" in proc.stdout
    out = tmp_path / "out.csv"
    proc = _subprocess("label", "export", "--logs", logs, "--out", out)
    assert proc.returncode == 0, proc.stderr
    assert out.read_text() == HEADER + "ep-00003,0,erin,trajectory,\n"

    bad = put(tmp_path / "bad.csv", HEADER + "ep-00003,2,erin,trajectory,\n")
    proc = _subprocess("label", "import", "--logs", logs, "--csv", bad)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        f"error: {bad}, line 2: done is '2'; use 1 (done), 0 (not done) or empty (can't tell)"
    )
    assert len(shards(logs)) == 1


def test_parse_without_a_log(tmp_path: Path) -> None:
    src = put(tmp_path / "p.csv", " Episode_ID , done ,basis\r\nx,0,final_only\r\n")
    parsed = parse_labels_csv(src, labeller="zed", created_at="2024-01-01T00:00:00Z")
    assert [
        (lab.episode_id, lab.labeller, lab.done, lab.basis, lab.created_at) for lab in parsed.labels
    ] == [("x", "zed", False, "final_only", "2024-01-01T00:00:00Z")]


# ------------------------------------------------------------------ ground truth

LABEL_TYPE = pa.list_(
    pa.struct([("labeller", pa.string()), ("done", pa.bool_()), ("basis", pa.string())])
)


def summaries(rows: list[tuple[str, bool | None, list[tuple[str, bool | None]]]]) -> pa.Table:
    """A summaries-shaped table from (episode_id, success, [(labeller, done), ...])."""
    return pa.table(
        {
            "episode_id": pa.array([r[0] for r in rows], pa.string()),
            "success": pa.array([r[1] for r in rows], pa.bool_()),
            "labels": pa.array(
                [
                    [{"labeller": w, "done": d, "basis": "trajectory"} for w, d in r[2]]
                    for r in rows
                ],
                LABEL_TYPE,
            ),
        }
    )


# A and B label e0..e3 (A: 1 1 0 0, B: 1 0 0 0); C only says "can't tell".
HAND = summaries(
    [
        ("e0", True, [("A", True), ("B", True)]),  # majority yes, agrees with the checker
        ("e1", False, [("A", True), ("B", False)]),  # a tie
        ("e2", None, [("A", False), ("B", False)]),  # majority no, no checker
        ("e3", True, [("A", False), ("B", False), ("C", None)]),  # majority no, disagrees
        ("e4", None, [("C", None)]),  # can't tell only
        ("e5", False, []),
        ("e6", None, []),
        ("e7", None, [("A", True)]),
    ]
)

EXPECTED = {
    "checker": (
        [True, False, None, True, None, False, None, None],
        ["checker", "checker", None, "checker", None, "checker", None, None],
    ),
    "labels": (
        [True, None, False, False, None, None, None, True],
        ["labels", None, "labels", "labels", None, None, None, "labels"],
    ),
    "checker-else-labels": (
        [True, False, False, True, None, False, None, True],
        ["checker", "checker", "labels", "checker", None, "checker", None, "labels"],
    ),
    "labels-else-checker": (
        [True, False, False, False, None, False, None, True],
        ["labels", "checker", "labels", "labels", None, "checker", None, "labels"],
    ),
}


@pytest.mark.parametrize("rule", TRUTH_RULES)
def test_truth_rules_and_fallbacks(rule: str) -> None:
    truth = resolve_truth(HAND, rule)
    done, source = EXPECTED[rule]
    assert truth.rule == rule
    assert truth.episode_ids == [f"e{i}" for i in range(8)]
    assert truth.done == done
    assert truth.source == source
    c = truth.counts
    assert c["from_checker"] == source.count("checker")
    assert c["from_labels"] == source.count("labels")
    assert c["no_truth"] == source.count(None)
    # what the labels say does not depend on the rule
    assert (c["label_ties"], c["label_cant_tell"], c["labelled"], c["checker_null"]) == (1, 1, 6, 4)
    assert truth.agreement == {"n": 2, "agree": 1, "rate": 0.5}
    assert set(truth.to_json()) == {"rule", "counts", "agreement", "kappa"}


def test_default_rule_is_checker_else_labels() -> None:
    assert resolve_truth(HAND).done == EXPECTED["checker-else-labels"][0]


def test_majority_of_three_and_cant_tell_left_out() -> None:
    table = summaries(
        [
            ("a", None, [("A", True), ("B", True), ("C", False)]),
            ("b", None, [("A", False), ("B", None), ("C", None)]),
            ("c", None, [("A", True), ("B", False), ("C", None)]),
        ]
    )
    truth = resolve_truth(table, "labels")
    assert truth.done == [True, False, None]
    assert truth.counts["label_ties"] == 1 and truth.counts["label_cant_tell"] == 0


def test_cohen_kappa_two_labellers() -> None:
    # po = 3/4; pA = 1/2, pB = 1/4; pe = 1/8 + 3/8 = 1/2; kappa = (3/4 - 1/2) / (1/2)
    kappa = resolve_truth(HAND).kappa
    assert kappa["method"] == "cohen"
    assert kappa["labellers"] == 2  # C never said yes or no
    assert kappa["n_pairs_items"] == 4
    assert kappa["kappa"] == pytest.approx(0.5)


def test_mean_pairwise_kappa_over_pairs_that_share_episodes() -> None:
    table = summaries(
        [
            ("e0", None, [("A", True), ("B", True), ("C", True)]),
            ("e1", None, [("A", True), ("B", False), ("C", True)]),
            ("e2", None, [("A", False), ("B", False), ("C", False)]),
            ("e3", None, [("A", False), ("B", False)]),
            ("e4", None, [("D", True)]),  # D shares no episode: its pairs are left out
        ]
    )
    kappa = resolve_truth(table).kappa
    # A-B 0.5 (as above); A-C agree on 3: po 1, pe 5/9, kappa 1;
    # B-C: po 2/3, pB 1/3, pC 2/3, pe 4/9, kappa (2/9) / (5/9) = 0.4
    assert kappa["method"] == "mean_pairwise_cohen"
    assert kappa["labellers"] == 4
    assert kappa["pairs"] == 3
    assert kappa["n_pairs_items"] == 4 + 3 + 3
    assert kappa["kappa"] == pytest.approx((0.5 + 1.0 + 0.4) / 3)


def test_kappa_undefined_cases() -> None:
    assert cohen_kappa(np.array([True, True]), np.array([True, True])) is None
    assert cohen_kappa(np.array([], bool), np.array([], bool)) is None
    assert cohen_kappa(np.array([True, False]), np.array([False, True])) == pytest.approx(-1.0)
    one = resolve_truth(summaries([("a", True, [("A", True)])])).kappa
    assert one == {"labellers": 1, "n_pairs_items": 0, "pairs": 0, "kappa": None, "method": None}
    apart = resolve_truth(summaries([("a", None, [("A", True)]), ("b", None, [("B", False)])]))
    assert apart.kappa["method"] == "cohen" and apart.kappa["kappa"] is None
    same = summaries(
        [("a", None, [("A", True), ("B", True)]), ("b", None, [("A", True), ("B", True)])]
    )
    assert resolve_truth(same).kappa["kappa"] is None  # chance agreement is 1


def test_no_labels_at_all() -> None:
    truth = resolve_truth(summaries([("a", True, []), ("b", None, [])]), "labels")
    assert truth.done == [None, None] and truth.counts["no_truth"] == 2
    assert truth.agreement == {"n": 0, "agree": 0, "rate": None}
    assert truth.kappa["kappa"] is None


def test_unknown_rule_and_missing_columns() -> None:
    with pytest.raises(CuaBenchError, match="choose from checker, labels, checker-else-labels"):
        resolve_truth(HAND, "majority")
    with pytest.raises(CuaBenchError, match="labels"):
        resolve_truth(HAND.drop(["labels"]))


def test_truth_on_real_log_summaries(logs: Path, tmp_path: Path) -> None:
    src = put(tmp_path / "l.csv", HEADER + "ep-00001,1,alice,trajectory,\n")
    assert cli("label", "import", "--logs", logs, "--csv", src).exit_code == 0
    table = LogReader(logs).summaries(with_screenshot=False)
    truth = resolve_truth(table, "labels-else-checker")
    # fixture episodes succeed on even indices; alice's label overrides ep-00001
    assert truth.done == [True, True, True, False, True, False]
    assert truth.source[1] == "labels"
    assert truth.agreement == {"n": 1, "agree": 0, "rate": 0.0}


def test_checker_path_is_vectorized_for_100k_episodes() -> None:
    n = 100_000
    rng = np.random.default_rng(0)
    success = pa.array(rng.random(n) < 0.5, mask=rng.random(n) < 0.05)
    empty = pa.StructArray.from_arrays(
        [pa.array([], pa.string()), pa.array([], pa.bool_()), pa.array([], pa.string())],
        fields=list(LABEL_TYPE.value_type),
    )
    labels = pa.ListArray.from_arrays(pa.array(np.zeros(n + 1, np.int32)), empty, type=LABEL_TYPE)
    table = pa.table(
        {
            "episode_id": pa.array([f"ep-{i:06d}" for i in range(n)]),
            "success": success,
            "labels": labels,
        }
    )
    best = float("inf")
    for _ in range(3):  # best of three: the machine is shared
        start = time.perf_counter()
        truth = resolve_truth(table, "checker-else-labels")
        best = min(best, time.perf_counter() - start)
    assert truth.counts["from_checker"] == n - success.null_count
    assert truth.counts["no_truth"] == success.null_count
    assert best < 0.3, f"{best:.3f} s"
