"""The pixel actor-critic: its factorized distribution is a distribution (probabilities
over every distinct action sum to 1, the entropy is exact), actions round-trip through
head indices, checkpoints round-trip through safetensors, and it plays the sim."""

from __future__ import annotations

import itertools
import json
import math

import numpy as np
import pytest
import torch

from cua_bench.errors import CuaBenchError
from cua_bench.policies.pixel import (
    HEADS,
    PixelActorCritic,
    PixelConfig,
    PixelPolicy,
    encode_batch,
    encode_instruction,
    entropy,
    from_action,
    instruction_of,
    load_checkpoint,
    log_prob,
    save_checkpoint,
    to_action,
)
from cua_bench.policies.pixel.model import POINTER
from cua_bench.schema import Action

TINY = PixelConfig(
    width=64, height=48, grid_x=2, grid_y=2, buckets=64, max_tokens=3, max_span=2,
    text_dim=8, hidden=16, combos=("enter", "ctrl+s"),
)  # fmt: skip


def tiny_inputs(model: PixelActorCritic, text: str = "Type hello world"):
    rng = np.random.default_rng(0)
    shot = rng.integers(0, 255, (24, 32, 3), dtype=np.uint8)
    return encode_batch(model, [shot], [instruction_of(model, text)], [0.5])


def distinct_actions(config: PixelConfig, n_tokens: int):
    """Every distinct action of the tiny config as head indices (unused heads 0)."""
    for k, kind in enumerate(config.kinds):
        base = dict.fromkeys(HEADS, 0) | {"kind": k}
        if kind in POINTER:
            dirs = range(len(config.scrolls)) if kind == "scroll" else [0]
            for x, y, d in itertools.product(range(config.grid_x), range(config.grid_y), dirs):
                yield base | {"x": x, "y": y, "scroll": d}
        elif kind == "type":
            for s, n in itertools.product(range(n_tokens), range(config.max_span)):
                yield base | {"start": s, "length": n}
        elif kind == "hotkey":
            for c in range(len(config.combos)):
                yield base | {"combo": c}
        else:
            yield base


def test_the_factorized_distribution_sums_to_one_and_its_entropy_is_exact():
    torch.manual_seed(0)
    model = PixelActorCritic(TINY)
    with torch.no_grad():  # make the heads far from uniform
        for p in model.heads.parameters():
            p.normal_(0, 1.0)
        logits, _ = model(*tiny_inputs(model))
        acts = list(distinct_actions(TINY, n_tokens=3))
        batch = {h: torch.tensor([a[h] for a in acts]) for h in HEADS}
        rep = {h: v.expand(len(acts), -1) for h, v in logits.items()}
        lp = log_prob(TINY, rep, batch)
    assert lp.exp().sum().item() == pytest.approx(1.0, abs=1e-5)
    exact = -(lp.exp() * lp).sum().item()
    assert entropy(TINY, logits).item() == pytest.approx(exact, abs=1e-4)


def test_type_is_impossible_without_instruction_tokens():
    model = PixelActorCritic(TINY)
    logits, _ = model(*tiny_inputs(model, text=""))
    assert torch.softmax(logits["kind"], -1)[0, TINY.kinds.index("type")].item() < 1e-6


def test_actions_round_trip_through_head_indices():
    c = PixelConfig()
    enc = encode_instruction(
        'Type "Hello, world" into the note', buckets=c.buckets, max_tokens=c.max_tokens
    )
    click = Action(kind="click", x=317.0, y=12.0)
    idx = from_action(c, click, enc, 1280, 800)
    back = to_action(c, idx, enc, 1280, 800)
    assert back.kind == "click"
    assert abs(back.x - 317) <= 1280 / c.grid_x / 2 and abs(back.y - 12) <= 800 / c.grid_y / 2
    typed = to_action(
        c, from_action(c, Action(kind="type", text="Hello, world"), enc, 1280, 800), enc, 1280, 800
    )
    assert typed.text == "Hello, world"  # copied from the instruction as written
    save = from_action(c, Action(kind="hotkey", keys=["cmd", "s"]), enc, 1280, 800)
    assert to_action(c, save, enc, 1280, 800).keys == ["cmd", "s"]
    done = to_action(
        c, from_action(c, Action(kind="finished", text="Done."), enc, 1280, 800), enc, 1280, 800
    )
    assert done.kind == "finished"
    assert from_action(c, Action(kind="drag", x=1, y=1, end_x=5, end_y=5), enc, 1280, 800) is None
    assert from_action(c, Action(kind="type", text="not in it"), enc, 1280, 800) is None
    assert from_action(c, Action(kind="hotkey", keys=["ctrl", "alt", "f4"]), enc, 1280, 800) is None


def test_instruction_encoding_is_deterministic_and_keeps_spans():
    a = encode_instruction("Rename it to report-final.txt", buckets=2048, max_tokens=48)
    b = encode_instruction("Rename it to report-final.txt", buckets=2048, max_tokens=48)
    assert a.ids == b.ids and all(0 < i < 2048 for i in a.ids)
    start = a.span_text(3, 5)
    assert start == "report-final.txt"
    assert encode_instruction("x " * 100, buckets=64, max_tokens=48).ids.__len__() == 48


def test_a_checkpoint_round_trips_and_a_bad_one_is_named(tmp_path):
    torch.manual_seed(1)
    model = PixelActorCritic(TINY)
    save_checkpoint(tmp_path / "ckpt", model, {"updates": 3}, {"step": torch.tensor([7])})
    loaded, meta, extra = load_checkpoint(tmp_path / "ckpt")
    assert meta == {"updates": 3} and extra["step"].tolist() == [7]
    assert loaded.config == TINY
    inputs = tiny_inputs(model)
    with torch.no_grad():
        (la, va), (lb, vb) = model(*inputs), loaded(*inputs)
    assert all(torch.equal(la[h], lb[h]) for h in la) and torch.equal(va, vb)
    with pytest.raises(CuaBenchError, match="already exists"):
        save_checkpoint(tmp_path / "ckpt", model)
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "config.json").write_text(json.dumps({"format": "other"}))
    with pytest.raises(CuaBenchError, match="not a pixel policy checkpoint"):
        load_checkpoint(tmp_path / "bad")
    doc = json.loads((tmp_path / "ckpt" / "config.json").read_text())
    doc["config"]["hidden"] = 32
    (tmp_path / "ckpt" / "config.json").write_text(json.dumps(doc))
    with pytest.raises(CuaBenchError, match="do not fit the config"):
        load_checkpoint(tmp_path / "ckpt")


def test_it_plays_a_sim_episode_the_same_way_for_the_same_seed():
    from cua_bench.envs.sim import SimDesktopEnv
    from cua_bench.resources import default_catalog_dir
    from cua_bench.tasks import generate_tasks, load_catalog

    task = next(
        t
        for t in generate_tasks(load_catalog(default_catalog_dir()), apps=["calculator"])
        if t.template_id == "switch_mode"
    )
    torch.manual_seed(0)
    policy = PixelPolicy(PixelActorCritic(PixelConfig()))

    def play(seed: int) -> list[tuple]:
        env = SimDesktopEnv(max_steps=5)
        obs, _ = env.reset(seed=seed, options={"task": task})
        policy.reset(task, env, seed)
        out = []
        for _ in range(5):
            step = policy.act(obs)
            assert math.isfinite(step.logprob) and step.logprob < 0 and step.value is not None
            out.append((step.action.kind, step.action.x, step.action.y, round(step.logprob, 5)))
            obs, _r, term, trunc, _ = env.step(step.action)
            if term or trunc:
                break
        return out

    assert play(3) == play(3)
    assert play(3) != play(4)


def test_rollout_runs_a_pixel_checkpoint_and_refuses_a_bad_spec(tmp_path, catalog):
    from cua_bench.logs import LogReader
    from cua_bench.splits import build_splits

    from conftest import run_cli

    build_splits(tmp_path / "tasks", catalog, apps=["calculator"])
    torch.manual_seed(0)
    save_checkpoint(tmp_path / "ckpt", PixelActorCritic(PixelConfig()))
    common = ["rollout", "--tasks", str(tmp_path / "tasks"), "--split", "rl_train", "--os", "linux"]
    common += ["--width", "640", "--height", "400", "--max-steps", "3", "--limit", "2"]
    res = run_cli(
        *common, "--policy", f"pixel:{tmp_path / 'ckpt'}", "--out", str(tmp_path / "logs")
    )
    assert res.returncode == 0, res.stderr
    steps = LogReader(tmp_path / "logs").steps_table(["logprob", "value", "raw_output"])
    assert steps.num_rows >= 2
    assert all(lp is not None and lp < 0 for lp in steps.column("logprob").to_pylist())
    assert all(v is not None for v in steps.column("value").to_pylist())
    manifest = json.loads((tmp_path / "logs" / "manifest.json").read_text())["manifest"]
    assert manifest["policy_config"]["checkpoint"] == str(tmp_path / "ckpt")
    bad = run_cli(
        *common, "--policy", f"pixel:{tmp_path / 'nothing'}", "--out", str(tmp_path / "x")
    )
    assert bad.returncode == 2 and "is not a pixel policy checkpoint" in bad.stderr
    bad = run_cli(*common, "--policy", "genius", "--out", str(tmp_path / "x"))
    assert bad.returncode == 2 and "pixel:CHECKPOINT" in bad.stderr
