"""Benchmark: reading episode summaries, our Arrow logs vs the authors' layout.

Writes the same N episodes (S steps each, PNG screenshots) twice:

- cua-bench: `LogWriter` shards (episodes/ and steps/ Arrow IPC streams) plus one
  verdicts and one labels table;
- the authors' layout: a folder per episode with one PNG per step, the final frame as
  a PNG and a JSON session log (task, actions, verdict, label).

Then reads every episode's summary (ids, outcome, ground truth, verdict, label and the
final screenshot's bytes) from each, in one run, and prints time and disk side by side.
Targets: at least 20x faster, no more disk. It also times ``summaries(with_screenshot=
False)``, the path calibration takes: every column it reads is verified against its
checksum (log format 2), and it must stay within 10% of the unverified reader's speed
(34.3 ms for 10,000 episodes on the 2-core development VM before checksums; the
closing note of the reliability issue has the side-by-side figures).

    python benchmarks/bench_log_summaries.py [--episodes 10000] [--steps 5] [--size 160x100]
"""

from __future__ import annotations

import argparse
import io
import json
import os
import random
import shutil
import tempfile
import time
from pathlib import Path

from PIL import Image
from rich.console import Console
from rich.table import Table

from cua_bench.logs import LogReader, LogWriter, append_labels, append_verdicts
from cua_bench.schema import Action, Episode, JudgeIdentity, Label, Step, Task, Verdict

JUDGE = JudgeIdentity(model="Qwen/Qwen2-VL-7B-Instruct", prompt_version="paper-v1")


def png_pool(n: int, size: tuple[int, int], rng: random.Random) -> list[bytes]:
    """Distinct PNG screenshots: a window-like layout with random blocks of colour."""
    out = []
    for _ in range(n):
        img = Image.new("RGB", size, (236, 236, 236))
        for _ in range(12):
            x0, y0 = rng.randrange(size[0]), rng.randrange(size[1])
            x1, y1 = x0 + rng.randrange(8, size[0] // 2), y0 + rng.randrange(4, size[1] // 3)
            img.paste(
                (rng.randrange(256), rng.randrange(256), rng.randrange(256)),
                (x0, y0, min(x1, size[0]), min(y1, size[1])),
            )
        buf = io.BytesIO()
        img.save(buf, "PNG")
        out.append(buf.getvalue())
    return out


def disk_usage(root: Path) -> tuple[int, int, int]:
    """(bytes on disk, apparent bytes, files) under root."""
    used = apparent = files = 0
    for dirpath, _, names in os.walk(root):
        for name in names:
            st = os.stat(os.path.join(dirpath, name))
            used += st.st_blocks * 512
            apparent += st.st_size
            files += 1
    return used, apparent, files


def make_episodes(n: int, steps: int, pool: list[bytes], rng: random.Random):
    for i in range(n):
        eid = f"ep-{i:06d}"
        task = Task(
            task_id=f"linux.notes.add.{i:010x}",
            logical_task_id=f"notes.add.{i:010x}",
            os="linux",
            app="notes",
            app_name="Gnote",
            category="productivity",
            instruction=f"Add a note titled Plan {i}",
            source="cua-bench",
            source_id=f"notes.add.{i:010x}",
            template_id="add",
            generator_version="1.0",
            license="MIT",
        )
        st = [
            Step(
                episode_id=eid,
                index=j,
                screenshot=pool[rng.randrange(len(pool))],
                action=Action(
                    kind="click", x=float(rng.randrange(1280)), y=float(rng.randrange(800))
                ),
                raw_output="Thought: open the note.\nAction: click(point='<point>640 400</point>')",
            )
            for j in range(steps)
        ]
        ep = Episode(
            episode_id=eid,
            task=task,
            env_id="cua-bench/sim-v0",
            policy_id="oracle",
            seed=i,
            num_steps=steps,
            outcome="finished",
            success=rng.random() < 0.5,
            final_screenshot=pool[rng.randrange(len(pool))],
        )
        yield ep, st


def write_ours(root: Path, episodes) -> None:
    verdicts, labels = [], []
    with LogWriter(root) as w:
        for ep, st in episodes:
            w.write_episode(ep, st)
            verdicts.append(
                Verdict(
                    episode_id=ep.episode_id,
                    judge_id=JUDGE.judge_id(),
                    judge=JUDGE,
                    verdict="yes" if ep.success else "no",
                )
            )
            labels.append(Label(episode_id=ep.episode_id, labeller="human", done=bool(ep.success)))
    append_verdicts(root, verdicts)
    append_labels(root, labels)


def write_authors(root: Path, episodes) -> None:
    for ep, st in episodes:
        d = root / ep.episode_id
        d.mkdir(parents=True)
        log = {
            "task_id": ep.task.task_id,
            "instruction": ep.task.instruction,
            "os": ep.task.os,
            "app": ep.task.app,
            "steps": [],
            "outcome": ep.outcome,
            "success": ep.success,
            "evaluation": {"completed": int(bool(ep.success)), "judge": JUDGE.model},
            "human_label": int(bool(ep.success)),
        }
        for s in st:
            name = f"step_{s.index:03d}.png"
            (d / name).write_bytes(s.screenshot)
            log["steps"].append(
                {
                    "index": s.index,
                    "screenshot": name,
                    "action": s.action.model_dump(exclude_none=True),
                    "raw_output": s.raw_output,
                }
            )
        (d / "final.png").write_bytes(ep.final_screenshot)
        log["final_screenshot"] = "final.png"
        (d / "session.json").write_text(json.dumps(log))


def read_ours(root: Path) -> int:
    table = LogReader(root).summaries()
    return sum(len(b) for b in table.column("final_screenshot").to_pylist())


def read_authors(root: Path) -> int:
    total = 0
    for d in sorted(root.iterdir()):
        log = json.loads((d / "session.json").read_text())
        _ = (log["task_id"], log["success"], log["evaluation"]["completed"], log["human_label"])
        total += len((d / log["final_screenshot"]).read_bytes())
    return total


def drop_page_cache() -> bool:
    try:
        os.sync()
        Path("/proc/sys/vm/drop_caches").write_text("3\n")
        return True
    except OSError:
        return False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=10_000)
    parser.add_argument("--steps", type=int, default=5)
    parser.add_argument("--size", default="320x200", help="screenshot WxH")
    parser.add_argument(
        "--dir", type=Path, default=None, help="scratch directory (default: a temp dir)"
    )
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    rng = random.Random(0)
    pool = png_pool(64, size, rng)
    scratch = Path(tempfile.mkdtemp(prefix="cua-bench-logs-", dir=args.dir))
    try:
        ours, theirs = scratch / "ours", scratch / "authors"
        t = time.perf_counter()
        write_ours(ours, make_episodes(args.episodes, args.steps, pool, random.Random(1)))
        w_ours = time.perf_counter() - t
        t = time.perf_counter()
        write_authors(theirs, make_episodes(args.episodes, args.steps, pool, random.Random(1)))
        w_theirs = time.perf_counter() - t

        os.sync()  # let the kernel finish writing both layouts before anything is timed
        time.sleep(1.0)
        results = {}
        for label, cold in (("warm cache", False), ("cold cache", True)):
            row = {}
            for name, fn, root in (
                ("cua-bench", read_ours, ours),
                ("authors", read_authors, theirs),
            ):
                if cold and not drop_page_cache():
                    row = None
                    break
                best, nbytes = float("inf"), 0
                for _ in range(1 if cold else 3):  # warm: best of 3 for both layouts
                    if cold and not drop_page_cache():
                        break
                    t = time.perf_counter()
                    nbytes = fn(root)
                    best = min(best, time.perf_counter() - t)
                row[name] = (best, nbytes)
            results[label] = row
        assert len({v[1] for r in results.values() for v in r.values()}) == 1, (
            "both layouts must read the same bytes"
        )

        best_lean = float("inf")
        for _ in range(5):
            t = time.perf_counter()
            LogReader(ours).summaries(with_screenshot=False)
            best_lean = min(best_lean, time.perf_counter() - t)

        du_ours, du_theirs = disk_usage(ours), disk_usage(theirs)
        table = Table(
            title=f"{args.episodes:,} episodes x {args.steps} steps, {args.size} PNG screenshots"
        )
        table.add_column("")
        table.add_column("cua-bench (Arrow)", justify="right")
        table.add_column("authors (PNG + JSON)", justify="right")
        table.add_column("ratio", justify="right")
        for label, row in results.items():
            a, b = row["cua-bench"][0], row["authors"][0]
            table.add_row(
                f"read summaries, {label}", f"{a:.3f} s", f"{b:.3f} s", f"{b / a:.1f}x faster"
            )
        table.add_row("summaries without screenshots (verified)", f"{best_lean:.3f} s", "", "")
        table.add_row("write", f"{w_ours:.2f} s", f"{w_theirs:.2f} s", f"{w_theirs / w_ours:.1f}x")
        table.add_row(
            "disk used",
            f"{du_ours[0] / 2**20:.1f} MiB",
            f"{du_theirs[0] / 2**20:.1f} MiB",
            f"{du_ours[0] / du_theirs[0]:.2f}x",
        )
        table.add_row(
            "apparent size",
            f"{du_ours[1] / 2**20:.1f} MiB",
            f"{du_theirs[1] / 2**20:.1f} MiB",
            f"{du_ours[1] / du_theirs[1]:.2f}x",
        )
        table.add_row("files", f"{du_ours[2]:,}", f"{du_theirs[2]:,}", "")
        Console().print(table)
        warm = results["warm cache"]
        speedup = warm["authors"][0] / warm["cua-bench"][0]
        print(
            f"summary read speed-up (warm): {speedup:.1f}x (target >= 20x: {'met' if speedup >= 20 else 'MISSED'}); "
            f"disk: {du_ours[0] / du_theirs[0]:.2f}x of the authors' layout (target <= 1: {'met' if du_ours[0] <= du_theirs[0] else 'MISSED'})"
        )
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
