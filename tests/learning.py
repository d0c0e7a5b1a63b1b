"""The must-learn setting shared by ``test_finetune_learns.py`` and
``benchmarks/bench_pixel_learning.py``: the sim's ``calculator/switch_mode`` and
``reminders/complete_reminder`` rl_train tasks (distractors on), an imperfect start
cloned from a few oracle episodes, and the paper's macOS judge rates typed in as a
calibration for every look (Table 1: e+ 0.174, e- 0.125)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

TEMPLATES = ["calculator/switch_mode", "reminders/complete_reminder"]
MACOS_CONFUSION = "all=0.5024,0.1060,0.0488,0.3429"
"""The paper's macOS matrix (Table 1), as the one stratum every episode falls in."""
MACOS_RATES = ("e_plus=0.174", "e_minus=0.125")
SCREEN = {"width": 640, "height": 400}


def build_tasks(root: Path) -> Path:
    from cua_bench.resources import default_catalog_dir
    from cua_bench.splits import build_splits
    from cua_bench.tasks import load_catalog

    out = root / "tasks"
    if not out.exists():
        build_splits(out, load_catalog(default_catalog_dir()), apps=["calculator", "reminders"])
    return out


def weak_start(
    root: Path, tasks_dir: Path, oses: list[str], *, demos_per_task: int, epochs: int, seed: int = 0
) -> Path:
    """A pixel policy cloned from ``demos_per_task`` oracle episodes of each rl_train task
    of the two templates (``cua-bench pretrain``), on a 32 x 20 click grid."""
    from cua_bench.policies.pixel import PixelConfig
    from cua_bench.pretrain import pretrain
    from cua_bench.rollout import RolloutConfig, run_rollout
    from cua_bench.splits import read_tasks

    names = {t.split("/")[1] for t in TEMPLATES}
    tasks = [
        t for t in read_tasks(tasks_dir, "rl_train") if t.os in oses and t.template_id in names
    ]
    demos = root / "demos"
    config = RolloutConfig(
        out=str(demos), env="sim", env_kwargs=dict(SCREEN), policy="oracle", max_steps=8
    )
    run_rollout(tasks, config, episodes_per_task=demos_per_task, seed=seed + 1)
    out = root / "start"
    pretrain(demos, out, epochs=epochs, batch_size=32, seed=seed,
             config=PixelConfig(grid_x=32, grid_y=20))  # fmt: skip
    return out


def typed_calibration(root: Path) -> Path:
    """calibration.json of the paper's macOS confusion matrix (10,000 episodes behind the
    fractions, so its rates are Table 1's to three decimals)."""
    from cua_bench.calibrate import write_report
    from cua_bench.calibrate.run import calibrate_confusion

    out = root / "calibration"
    if not (out / "calibration.json").exists():
        doc, strata = calibrate_confusion((MACOS_CONFUSION,), n=10_000)
        write_report(out, doc, strata)
    return out / "calibration.json"


def config(tasks_dir: Path, start: Path, out: Path, **kw: Any) -> Any:
    from cua_bench.finetune import FinetuneConfig

    base = dict(
        tasks=str(tasks_dir), templates=list(TEMPLATES), policy=f"pixel:{start}", out=str(out),
        max_steps=8, num_envs=16, episodes_per_update=32, lr=5e-4, anneal_lr=False,
        entropy_coef=0.0, checkpoint_every=1000, keep_checkpoints=1, **SCREEN,
    )  # fmt: skip
    base.update(kw)
    return FinetuneConfig(**base)
