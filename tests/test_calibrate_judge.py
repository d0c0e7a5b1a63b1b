"""`cua-bench calibrate-judge`: per-stratum rates on logs judged at known rates, the
calibration.json API the trainer corrects with, fallbacks, refusals and the report."""

from __future__ import annotations

import json
import shutil

import pytest
from click.testing import CliRunner

from cua_bench.calibrate import Calibration, calibrate_logs
from cua_bench.calibration import CalibrationError
from cua_bench.cli.main import main

from calibfixtures import judge_logs, write_calibration_logs

RATES = ["e_plus.macos=0.10", "e_minus.macos=0.20", "e_plus.windows=0.30", "e_minus.windows=0.05"]
RATES += ["e_plus.linux=0.15", "e_minus.linux=0.15"]
TRUE = {"macos": (0.10, 0.20), "windows": (0.30, 0.05), "linux": (0.15, 0.15)}


def cli(*args: str):
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


@pytest.fixture(scope="module")
def judged(tmp_path_factory):
    logs = tmp_path_factory.mktemp("calib") / "logs"
    write_calibration_logs(logs, tasks_per_app=60, episodes_per_task=3)
    judge_id = judge_logs(logs, RATES)
    shutil.rmtree(logs / "steps", ignore_errors=True)  # calibration never reads a step
    return logs, judge_id


def test_rates_at_known_values_land_in_their_intervals_and_the_report_is_whole(judged, tmp_path):
    logs, judge_id = judged
    out = tmp_path / "report"
    res = cli("calibrate-judge", "--logs", str(logs), "--by", "os,app", "--out", str(out))
    assert res.exit_code == 0, res.output
    assert "simulation" in res.output
    doc = json.loads((out / "calibration.json").read_text())
    assert doc["judge"]["judge_id"] == judge_id and doc["judge"]["simulated"]
    assert doc["top_level"] == ["linux", "macos", "windows"]
    for os_name, (e_plus, e_minus) in TRUE.items():
        s = doc["strata"][os_name]
        assert s["episodes"] == 2 * 60 * 3 and s["max_episodes_per_task"] == 3
        for key, true in (("e_plus", e_plus), ("e_minus", e_minus)):
            lo, hi = s[key]["task_bootstrap"]
            assert lo <= true <= hi, (os_name, key, s[key])
            lo, hi = s[key]["wilson"]
            assert lo <= true <= hi
        lo, hi = s["d"]["task_bootstrap"]
        assert lo <= 1 - e_plus - e_minus <= hi
        assert s["d"]["posterior"][0] < s["d"]["estimate"] < s["d"]["posterior"][1]
        child = doc["strata"][f"{os_name}/notes"]
        assert child["parent"] == os_name and child["shrunk"]["toward"] == os_name
    report = (out / "report.md").read_text()
    assert "Simulation" in report and "`macos/notes`" in report and "confusion.png" in report
    assert (out / "confusion.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in out.iterdir()) == [
        "calibration.json",
        "confusion.png",
        "report.md",
    ]


def test_the_same_seed_gives_the_same_calibration_and_the_api_corrects_with_it(judged, tmp_path):
    logs, _ = judged
    a, _, _ = calibrate_logs(logs, by=("os", "app"), seed=3)
    b, _, _ = calibrate_logs(logs, by=("os", "app"), seed=3)
    assert a == b
    cal = Calibration(a)
    r = cal.correct("yes", os="windows", app="notes")
    s = a["strata"]["windows/notes"]
    e_minus, d = s["shrunk"]["e_minus"], 1 - s["shrunk"]["e_plus"] - s["shrunk"]["e_minus"]
    assert r.stratum == r.corrected_with == "windows/notes"
    assert r.reward == pytest.approx((1 - e_minus) / d)
    assert cal.correct("no", os="windows", app="notes").reward == pytest.approx(-e_minus / d)
    assert cal.correct("yes", os="windows", app="mail").stratum == "windows"  # unseen app
    raw = cal.correct("yes", mode="raw", os="linux", app="notes")
    assert raw.reward == 1.0 and raw.corrected_with is None
    low = cal.correct("yes", rates_at="lower", os="linux", app="notes")
    high = cal.correct("yes", rates_at="upper", os="linux", app="notes")
    ln = a["strata"]["linux/notes"]
    iv = {k: ln[k].get("task_bootstrap") or ln[k]["posterior"] for k in ("e_plus", "e_minus")}
    # both rates at the ends that give D its lower (upper) bound, D from them
    assert (low.e_plus, low.e_minus) == (iv["e_plus"][1], iv["e_minus"][1])
    assert (high.e_plus, high.e_minus) == (iv["e_plus"][0], iv["e_minus"][0])
    assert low.d == pytest.approx(1 - low.e_plus - low.e_minus) and 0 < low.d < high.d
    assert low.reward == pytest.approx((1 - low.e_minus) / low.d)
    with pytest.raises(CalibrationError, match="soft"):
        cal.correct(probability=0.7, mode="soft-corrected", os="linux")


def test_a_calibration_edited_by_hand_is_refused(judged, tmp_path):
    logs, _ = judged
    doc, _, _ = calibrate_logs(logs)
    doc["strata"]["linux"]["e_minus"]["estimate"] = 0.0
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(CalibrationError, match="does not match the content"):
        Calibration.load(path)
    path.write_text(json.dumps({**doc, "version": 99}))
    with pytest.raises(CalibrationError, match="newer"):
        Calibration.load(path)


def test_an_unusable_child_falls_back_to_its_parent_and_an_unusable_top_level_exits_2(tmp_path):
    logs = tmp_path / "logs"
    write_calibration_logs(logs, tasks_per_app=30, episodes_per_task=2, oses=("linux", "macos"))
    judge_logs(logs, ["e_plus.linux=0.45", "e_minus.linux=0.45", "e_plus=0.1", "e_minus=0.1"])
    out = tmp_path / "r"
    res = cli("calibrate-judge", "--logs", str(logs), "--by", "os,app", "--out", str(out))
    assert res.exit_code == 2
    assert "top-level stratum linux unusable" in res.output and "minimum separability" in res.output
    doc = json.loads((out / "calibration.json").read_text())  # written anyway
    assert (
        not doc["strata"]["linux"]["usable"] and doc["strata"]["linux"]["corrected_with"] == "all"
    )
    assert doc["strata"]["macos"]["usable"]
    # a child that cannot separate is corrected with its OS's rates, and says so
    logs = tmp_path / "apps"
    write_calibration_logs(logs, tasks_per_app=40, episodes_per_task=2, oses=("macos",))
    judge_logs(
        logs, ["e_plus=0.05", "e_minus=0.05", "e_plus.app.notes=0.45", "e_minus.app.notes=0.45"]
    )
    res = cli(
        "calibrate-judge", "--logs", str(logs), "--by", "os,app", "--out", str(tmp_path / "r2")
    )
    assert res.exit_code == 0, res.output
    doc = json.loads((tmp_path / "r2" / "calibration.json").read_text())
    notes, calc = doc["strata"]["macos/notes"], doc["strata"]["macos/calculator"]
    assert not notes["usable"] and notes["corrected_with"] == "macos"
    assert calc["usable"] and calc["corrected_with"] == "macos/calculator"
    assert "corrected with `macos`" in (tmp_path / "r2" / "report.md").read_text()
    r = Calibration(doc).correct("yes", os="macos", app="notes")
    assert (r.stratum, r.corrected_with) == ("macos/notes", "macos")


def test_refusals_name_the_problem_and_exit_2(judged, tmp_path):
    logs, _ = judged
    out = str(tmp_path / "r")
    cases = [
        ((), "either --logs or --from-confusion"),
        (("--logs", str(logs), "--from-confusion", "x=1,2,3,4"), "either --logs"),
        (("--logs", str(tmp_path / "nope")), "no such log directory"),
        (("--logs", str(logs), "--by", "os,planet"), "unknown key 'planet'"),
        (("--logs", str(logs), "--judge-id", "other@123"), "no verdicts of judge 'other@123'"),
        (("--logs", str(logs), "--n", "5"), "--n and --per-class-rows go with"),
        (("--from-confusion", "windows=0.6929,0.1226,0.0583,0.2488"), "sum to 1.1226"),
    ]
    for args, message in cases:
        res = cli("calibrate-judge", *args, "--out", out)
        assert res.exit_code == 2 and message in res.output, (args, res.output)
        assert not (tmp_path / "r").exists()


def test_rl_split_episodes_are_refused_unless_allowed(tmp_path):
    logs = tmp_path / "logs"
    write_calibration_logs(logs, tasks_per_app=10, episodes_per_task=1, split="rl_train")
    judge_logs(logs, ["e_plus=0.1", "e_minus=0.1"])
    res = cli("calibrate-judge", "--logs", str(logs), "--out", str(tmp_path / "r"))
    assert res.exit_code == 2 and "leaks" in res.output and "--allow-any-split" in res.output
    res = cli(
        "calibrate-judge", "--logs", str(logs), "--out", str(tmp_path / "r"), "--allow-any-split"
    )
    assert res.exit_code == 0, res.output
    doc = json.loads((tmp_path / "r" / "calibration.json").read_text())
    assert doc["settings"]["allow_any_split"] is True


def test_two_judges_need_a_judge_id(tmp_path):
    logs = tmp_path / "logs"
    write_calibration_logs(logs, tasks_per_app=10, episodes_per_task=1)
    first = judge_logs(logs, ["e_plus=0.1", "e_minus=0.1"])
    judge_logs(logs, ["e_plus=0.2", "e_minus=0.1"])
    res = cli("calibrate-judge", "--logs", str(logs), "--out", str(tmp_path / "r"))
    assert res.exit_code == 2 and "verdicts of 2 judges" in res.output
    res = cli(
        "calibrate-judge", "--logs", str(logs), "--judge-id", first, "--out", str(tmp_path / "r")
    )
    assert res.exit_code == 0, res.output


def test_from_confusion_counts_fractions_and_the_per_class_reading(tmp_path):
    res = cli(
        "calibrate-judge",
        "--from-confusion",
        "windows=0.6929,0.1226,0.0583,0.2488",
        "--per-class-rows",
        "--out",
        str(tmp_path / "w"),
    )
    assert res.exit_code == 0, res.output
    doc = json.loads((tmp_path / "w" / "calibration.json").read_text())
    w = doc["strata"]["windows"]
    assert w["e_plus"]["estimate"] == pytest.approx(0.150, abs=5e-4)
    assert w["e_minus"]["estimate"] == pytest.approx(0.190, abs=5e-4)
    assert "assumption" in w and doc["confusion"][0]["per_class_rows"]
    assert w["e_plus"]["wilson"] is None  # fractions without --n: no interval
    assert Calibration(doc).correct("yes", os="windows").corrected_with == "windows"
    res = cli(
        "calibrate-judge",
        "--from-confusion",
        "macos=350,50,60,540",
        "--from-confusion",
        "linux=0.40,0.10,0.10,0.40",
        "--n",
        "1000",
        "--out",
        str(tmp_path / "c"),
    )
    assert res.exit_code == 0, res.output
    linux = json.loads((tmp_path / "c" / "calibration.json").read_text())["strata"]["linux"]
    assert linux["episodes"] == 1000 and linux["e_plus"]["wilson"] is not None
    res = cli(
        "calibrate-judge",
        "--from-confusion",
        "macos=350,50,60,540",
        "--out",
        str(tmp_path / "m"),
    )
    assert res.exit_code == 0, res.output
    m = json.loads((tmp_path / "m" / "calibration.json").read_text())["strata"]["macos"]
    assert m["e_plus"]["estimate"] == pytest.approx(50 / 400) and m["d"]["posterior"] is not None
    assert "macos: n 1000, e+ 0.125, e- 0.100, D 0.775" in res.output


def test_the_truth_rule_is_recorded_and_labels_can_be_the_truth(tmp_path):
    from cua_bench.logs import LogReader, append_labels
    from cua_bench.schema import Label

    logs = tmp_path / "logs"
    write_calibration_logs(logs, tasks_per_app=20, episodes_per_task=1, oses=("linux",))
    judge_logs(logs, ["e_plus=0.1", "e_minus=0.1"])
    episodes = LogReader(logs).episodes_table(["episode_id", "success"]).to_pylist()
    labels = [
        Label(episode_id=e["episode_id"], labeller="ann", done=e["success"], basis="final_only")
        for e in episodes[:30]
    ]
    append_labels(logs, labels)
    out = tmp_path / "r"
    res = cli("calibrate-judge", "--logs", str(logs), "--truth", "labels", "--out", str(out))
    assert res.exit_code == 0, res.output
    doc = json.loads((out / "calibration.json").read_text())
    assert doc["truth"]["rule"] == "labels" and doc["logs"][0]["rows"] == 30
    assert doc["logs"][0]["left_out"]["no_truth"] == len(episodes) - 30
    assert doc["truth"]["agreement"]["rate"] == 1.0


# ---------------------------------------------------------------- end to end


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog):
    from cua_bench.splits import build_splits

    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=["text_editor", "calculator"])
    return out


def _rollout(task_dir, out, *extra):
    from conftest import run_cli

    res = run_cli(
        "rollout",
        "--tasks",
        str(task_dir),
        "--split",
        "calibration",
        "--max-steps",
        "25",
        "--width",
        "640",
        "--height",
        "400",
        "--out",
        str(out),
        *extra,
    )
    assert res.returncode == 0, res.stderr
    return res


def test_end_to_end_rollout_judge_calibrate_on_the_real_cli(task_dir, tmp_path):
    """Oracle with --epsilon (both classes) then near misses, judged by `cua-bench judge`
    and calibrated by `cua-bench calibrate-judge`, each a real subprocess."""
    from conftest import run_cli

    logs = tmp_path / "eps"
    _rollout(
        task_dir,
        logs,
        "--policy",
        "oracle",
        "--epsilon",
        "0.35",
        "--limit",
        "30",
        "--episodes-per-task",
        "2",
        "--workers",
        "2",
    )
    res = run_cli(
        "judge",
        "--logs",
        str(logs),
        "--judge",
        "simulated",
        "--judge-arg",
        "e_plus=0.1",
        "--judge-arg",
        "e_minus=0.1",
        "--judge-arg",
        "soft=true",
        "--seed",
        "4",
    )
    assert res.returncode == 0, res.stderr
    out = tmp_path / "report"
    res = run_cli(
        "calibrate-judge",
        "--logs",
        str(logs),
        "--by",
        "os,app",
        "--min-separability",
        "0.0",
        "--out",
        str(out),
    )
    assert res.returncode == 0, res.stderr
    doc = json.loads((out / "calibration.json").read_text())
    top = doc["strata"]["all"]
    assert (
        top["counts"]["n11"] + top["counts"]["n10"] > 0
        and top["counts"]["n01"] + top["counts"]["n00"] > 0
    )
    assert top["probability"]["brier"] is not None and (out / "reliability.png").exists()
    assert (
        doc["logs"][0]["rows"]
        + sum(v for k, v in doc["logs"][0]["left_out"].items() if k != "episodes")
        == doc["logs"][0]["left_out"]["episodes"]
    )
    cal = Calibration.load(out / "calibration.json")
    assert cal.correct(probability=0.9, mode="soft-corrected", os="linux", app="calculator")

    # near misses: every episode fails; a judge that is fooled by near misses shows it
    nm = tmp_path / "nm"
    _rollout(task_dir, nm, "--policy", "near-miss", "--limit", "12", "--apps", "text_editor")
    res = run_cli(
        "judge",
        "--logs",
        str(nm),
        "--judge",
        "simulated",
        "--judge-arg",
        "e_minus=0.0",
        "--judge-arg",
        "near_miss_e_minus=0.9",
    )
    assert res.returncode == 0, res.stderr
    res = run_cli("calibrate-judge", "--logs", str(nm), "--out", str(tmp_path / "nmr"))
    assert res.returncode == 2 and "no episode that truly succeeded" in res.stderr
    doc = json.loads((tmp_path / "nmr" / "calibration.json").read_text())
    counts = doc["strata"]["all"]["counts"]
    assert counts["n11"] + counts["n10"] == 0 and counts["n01"] > 0


def test_calibration_rows_are_schema_records(judged):
    from cua_bench.calibrate import load_calibration_data
    from cua_bench.logs import LogReader
    from cua_bench.schema import CalibrationRow, from_table, upgrade_table

    logs, judge_id = judged
    data = load_calibration_data(LogReader(logs))
    rows = from_table(upgrade_table(data.to_table(), CalibrationRow), CalibrationRow)
    assert len(rows) == len(data) == 2 * 3 * 60 * 3
    first = rows[0]
    assert first.judge_id == judge_id and first.truth == "checker" and first.category == "office"
    assert first.logical_task_id and first.success_visible is True


def test_a_last_k_judge_is_calibrated_on_its_last_k_verdicts(tmp_path):
    """calibrate-judge read only final-frame verdicts: a frames=3 judge had no rows."""
    from cua_bench.logs import LogReader, append_verdicts
    from cua_bench.schema import JudgeIdentity, Verdict

    logs = tmp_path / "logs"
    write_calibration_logs(logs, tasks_per_app=10, episodes_per_task=1, oses=("linux",))
    judge = JudgeIdentity(model="m", prompt_version="p", extra={"frames": 3})
    rows = LogReader(logs).episodes_table(["episode_id", "success"]).to_pylist()
    append_verdicts(
        logs,
        [
            Verdict(
                episode_id=r["episode_id"],
                judge_id=judge.judge_id(),
                judge=judge,
                verdict="yes" if r["success"] else "no",
                judged_frame="last:3",
            )
            for r in rows
        ],
    )
    doc, _, _ = calibrate_logs(logs)
    assert doc["judge"]["judged_frame"] == "last:3" and doc["logs"][0]["rows"] == len(rows)
    assert doc["strata"]["all"]["e_plus"]["estimate"] == 0.0
