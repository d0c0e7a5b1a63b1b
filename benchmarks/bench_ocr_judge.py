"""Benchmark: the offline `ocr` judge's error rates on the simulated desktop.

On the sim calibration split (the apps given) it rolls out the epsilon-oracle (both
classes) and the near-miss policy (honest failures one step short), judges both logs
with `ocr` at frames=1 and frames=3 (one OCR cache for all), and prints side by side:

- e+, e-, D per OS (calibrate-judge on the epsilon log), K = 1 beside K = 3;
- the same by `success_visible` (a final-screenshot judge cannot see what the last
  frame does not show: K = 3 adds the two step screenshots before it);
- the false-positive rate on near misses beside the rate on epsilon-oracle failures.

    python benchmarks/bench_ocr_judge.py [--apps notes,text_editor] [--limit 30 | 0] [--out DIR]
        [--frames 1,3] [--cache-dir DIR]

With --out the K = 1 report (calibration.json, report.md, heatmap) is kept there. OCR
takes about 1.5 s per frame here (the 720 calibration tasks at K = 1 and 3: about 4,300
frames); --cache-dir keeps the OCR results so a rerun over more apps reads only the new
frames.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from cua_bench.calibrate import calibrate_logs, write_report
from cua_bench.logs import LogReader


def cli(*args: str) -> None:
    res = subprocess.run(
        [sys.executable, "-m", "cua_bench.cli", *args], capture_output=True, text=True
    )
    if res.returncode != 0:
        raise SystemExit(f"cua-bench {args[0]} failed: {res.stderr.strip()}")


def judge_ids(logs: Path) -> dict[int, str]:
    """frames K -> judge id of the ocr verdicts in ``logs``."""
    out = {}
    for v in LogReader(logs).verdicts():
        out[int(v.judge.extra.get("frames", 1))] = v.judge_id
    return out


def false_positive_rate(logs: Path, judge_id: str) -> tuple[int, int]:
    """(yes, judged) over failed episodes of ``logs`` for one judge."""
    reader = LogReader(logs)
    failed = {
        r["episode_id"]
        for r in reader.summaries(with_screenshot=False, with_verdicts=False).to_pylist()
        if r["success"] is False
    }
    verdicts = [v for v in reader.verdicts() if v.judge_id == judge_id and v.episode_id in failed]
    return sum(v.verdict == "yes" for v in verdicts), len(verdicts)


def rates_row(doc: dict, name: str) -> str:
    s = doc["strata"].get(name)
    if not s or "e_plus" not in s:
        return "–"
    d = s["d"]
    iv = s.get("d_interval_used") or d.get("posterior")
    return (
        f"{s['e_plus']['estimate']:.3f} / {s['e_minus']['estimate']:.3f} / {d['estimate']:.3f}"
        + (f" [{iv[0]:.2f}, {iv[1]:.2f}]" if iv else "")
        + f" (n {s['episodes']})"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--apps", default="notes,text_editor")
    ap.add_argument("--limit", type=int, default=30, help="tasks per policy (0: all)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--frames", default="1,3", help="the K values to judge at, e.g. 1 or 1,3")
    ap.add_argument(
        "--cache-dir", type=Path, default=None, help="keep the OCR cache here (reused by reruns)"
    )
    args = ap.parse_args()
    ks = sorted({int(k) for k in args.frames.split(",")})
    console = Console(width=150)
    tmp = Path(tempfile.mkdtemp(prefix="bench-ocr-"))
    try:
        start = time.perf_counter()
        cli("build-splits", "--out", str(tmp / "tasks"), "--apps", args.apps)
        common = ["--tasks", str(tmp / "tasks"), "--split", "calibration", "--apps", args.apps]
        common += ["--workers", str(args.workers), "--max-steps", "25"]
        common += ["--limit", str(args.limit)] if args.limit else []
        cli("rollout", *common, "--policy", "oracle", "--epsilon", "0.3", "--out", str(tmp / "eps"))
        cli("rollout", *common, "--policy", "near-miss", "--out", str(tmp / "nm"))
        rolled = time.perf_counter() - start
        cache = args.cache_dir or tmp / "ocr-cache"
        for logs in (tmp / "eps", tmp / "nm"):
            for k in ks:
                cli(
                    "judge",
                    "--logs",
                    str(logs),
                    "--judge",
                    "ocr",
                    "--judge-arg",
                    f"frames={k}",
                    "--judge-arg",
                    f"cache_dir={cache}",
                )
        judged = time.perf_counter() - start - rolled
        ids = judge_ids(tmp / "eps")
        docs = {}
        for k, jid in sorted(ids.items()):
            for by in (("os",), ("visible",)):
                doc, strata, _ = calibrate_logs(
                    tmp / "eps", judge_id=jid, by=by, min_separability=0.0
                )
                docs[(k, by)] = doc
                if args.out and k == 1 and by == ("os",):
                    write_report(args.out, doc, strata, overwrite=True)
        table = Table(
            title=f"ocr judge on sim calibration tasks of {args.apps}: e+ / e- / D [95%] (n)"
        )
        table.add_column("stratum")
        for k in sorted(ids):
            table.add_column(f"frames={k}")
        names = sorted({n for (k, by), d in docs.items() for n in d["strata"]})
        for name in names:
            cells = []
            for k in sorted(ids):
                doc = (
                    docs[(k, ("visible",))]
                    if name in ("visible", "hidden", "unknown")
                    else docs[(k, ("os",))]
                )
                cells.append(rates_row(doc, name))
            table.add_row(name, *cells)
        nm_ids = judge_ids(tmp / "nm")
        for label, logs, id_map in (
            ("near misses", tmp / "nm", nm_ids),
            ("epsilon-oracle failures", tmp / "eps", ids),
        ):
            cells = []
            for k in sorted(ids):
                yes, n = false_positive_rate(logs, id_map[k])
                cells.append(f"{yes / n:.3f} ({yes}/{n})" if n else "–")
            table.add_row(f"false-positive rate: {label}", *cells)
        console.print(table)
        console.print(
            f"rollouts {rolled:.0f} s, OCR judging {judged:.0f} s (one OCR cache for both K)"
        )
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
