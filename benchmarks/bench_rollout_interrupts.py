"""Benchmark: what a rollout does when users interrupt it, side by side for two checkouts.

Each scenario starts `cua-bench rollout --workers 2` on a small text-editor calibration
run, waits for the first logged episode, then does what users do: Ctrl-C (SIGINT to the
process group), Ctrl-C twice, `kill -9` of one worker, `kill -9` of the parent, a disk
that fills (a small tmpfs, root only). It reports the exit code, the seconds from the
signal to the exit (or `hung` after --patience), worker processes left alive, and whether
`--resume` then completes the log (every planned episode once, all its steps, no
duplicated step rows).

    python benchmarks/bench_rollout_interrupts.py [--repeat 3] [--compare-with OLD_CHECKOUT]

`--compare-with` runs the same scenarios with another checkout's `cua_bench` on
PYTHONPATH (e.g. a `git worktree` of an older commit), in the same run.
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

from rich.console import Console
from rich.table import Table

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
import rolloutproc as rp  # noqa: E402

N = 8


def run_cli(args: list[str], env: dict[str, str]) -> subprocess.Popen[str]:
    # cwd outside any checkout: `python -m` puts cwd first on sys.path, before PYTHONPATH
    return subprocess.Popen(
        [sys.executable, "-m", "cua_bench.cli", *args],
        cwd=tempfile.gettempdir(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        env=env,
    )


def check_log(out: Path, env: dict[str, str]) -> str:
    code = (
        "import sys; from cua_bench.logs import LogReader as R; r = R(sys.argv[1]); "
        "e = r.table('episodes', ['episode_id', 'num_steps']); "
        "s = r.table('steps', ['episode_id', 'index']).to_pylist(); "
        "ids = set(e.column('episode_id').to_pylist()); "
        "keys = [(x['episode_id'], x['index']) for x in s if x['episode_id'] in ids]; "
        "print(len(ids), len(keys) - len(set(keys)))"
    )
    res = subprocess.run(
        [sys.executable, "-W", "ignore", "-c", code, str(out)],
        capture_output=True,
        text=True,
        env=env,
        cwd=tempfile.gettempdir(),
    )
    if res.returncode != 0:
        return "unreadable"
    episodes, dupes = map(int, res.stdout.split())
    if episodes != N:
        return f"{episodes}/{N} episodes"
    return "complete" if dupes == 0 else f"{dupes} duplicated step rows"


def scenario(name: str, tasks: Path, scratch: Path, env: dict[str, str], patience: float):
    out = scratch / "logs"
    mount = None
    if name == "disk full":
        mount = scratch / "disk"
        mount.mkdir()
        ok = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=400k", "tmpfs", str(mount)])
        if ok.returncode != 0:
            return None
        out = mount / "logs"
    base = ["rollout", "--tasks", str(tasks), "--split", "calibration", "--apps", "text_editor"]
    base += ["--os", "linux", "--limit", str(N), *rp.SMALL, "--out", str(out)]
    proc = run_cli([*base, "--workers", "2"], env)
    try:
        workers = rp.worker_pids(proc.pid, 2, timeout=60)
        if name != "disk full":
            rp.wait_for_episodes(proc, out, 1, timeout=120)
        t0 = time.monotonic()
        if name == "Ctrl-C":
            os.killpg(proc.pid, signal.SIGINT)
        elif name == "Ctrl-C twice":
            os.killpg(proc.pid, signal.SIGINT)
            time.sleep(0.05)
            os.killpg(proc.pid, signal.SIGINT)
        elif name == "kill -9 worker":
            os.kill(workers[0], signal.SIGKILL)
        elif name == "kill -9 parent":
            os.kill(proc.pid, signal.SIGKILL)
        try:
            proc.wait(timeout=patience)
            code, seconds = str(proc.returncode), f"{time.monotonic() - t0:.1f}"
        except subprocess.TimeoutExpired:
            code, seconds = "-", "hung"
        if name == "kill -9 parent":
            rp.wait_gone(workers, timeout=patience)
        left = sum(rp.alive(p) for p in workers)
        rp.kill_all(proc.pid)
        for p in workers:
            if rp.alive(p):
                os.kill(p, signal.SIGKILL)
        stderr = proc.stderr.read() if proc.stderr else ""
        lines = [ln for ln in stderr.splitlines() if ln.strip()]
        if mount is not None:
            subprocess.run(["mount", "-o", "remount,size=64m", str(mount)], check=True)
        resumed = run_cli([*base, "--resume"], env)
        try:
            resumed.wait(timeout=300)
            after = (
                check_log(out, env)
                if resumed.returncode == 0
                else f"resume exit {resumed.returncode}"
            )
        except subprocess.TimeoutExpired:
            rp.kill_all(resumed.pid)
            after = "resume hung"
        tail = lines[-1][:70] if lines else ""
        return code, seconds, left, len(lines), after, tail
    finally:
        rp.kill_all(proc.pid)
        if mount is not None:
            subprocess.run(["umount", "-l", str(mount)], check=False)


def main() -> None:
    warnings.simplefilter("ignore")  # this process only watches logs of older checkouts
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--patience", type=float, default=30.0, help="seconds before 'hung'")
    parser.add_argument("--compare-with", type=Path, default=None)
    args = parser.parse_args()
    scratch_root = Path(tempfile.mkdtemp(prefix="cua-bench-interrupts-"))
    checkouts = [("this checkout", Path(__file__).resolve().parent.parent)]
    if args.compare_with:
        checkouts.append((f"{args.compare_with}", args.compare_with.resolve()))
    table = Table(title=f"rollout --workers 2, {N} episodes, interrupted after the first")
    for col in ("code", "scenario", "exit", "s to exit", "workers left", "stderr lines"):
        table.add_column(col)
    table.add_column("--resume then")
    table.add_column("last stderr line")
    try:
        tasks = scratch_root / "tasks"
        env = {**os.environ, "PYTHONPATH": str(checkouts[0][1])}
        subprocess.run(
            [sys.executable, "-m", "cua_bench.cli", "build-splits", "--out", str(tasks)]
            + ["--apps", "text_editor", "--os", "linux"],
            check=True,
            capture_output=True,
            env=env,
            cwd=tempfile.gettempdir(),
        )
        for label, root in checkouts:
            env = {**os.environ, "PYTHONPATH": str(root)}
            for name in ("Ctrl-C", "Ctrl-C twice", "kill -9 worker", "kill -9 parent", "disk full"):
                for k in range(args.repeat):
                    scratch = scratch_root / f"{label.replace('/', '_')}-{name}-{k}"
                    scratch.mkdir()
                    row = scenario(name, tasks, scratch, env, args.patience)
                    if row is None:
                        continue
                    code, seconds, left, nlines, after, tail = row
                    table.add_row(label, name, code, seconds, str(left), str(nlines), after, tail)
        Console(width=200).print(table)
    finally:
        shutil.rmtree(scratch_root, ignore_errors=True)


if __name__ == "__main__":
    main()
