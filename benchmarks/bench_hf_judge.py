"""Benchmark: the `hf` judge's throughput, batched against one episode at a time.

A tiny Qwen2-VL checkpoint is built from a config (tests/tinyvlm.py: 2 layers, hidden
32, scripted to reply with the same 8 tokens each time; nothing is downloaded) and judges the same sim-sized frames (1280x800 PNG, resized
by the processor to at most ``--max-pixels``) at batch size 1 and at ``--batch-size``,
both with generation (the verdict read from the reply) and with
``verdict_from=probability`` (one teacher-forced pass only). It prints episodes/s of
each and the batched / one-at-a-time ratio, in one run, and checks that both give the
same P(yes). On a real 7B judge the model dominates and the ratio is what batching buys
on a GPU; here it measures how much per-call overhead batching removes.

    python benchmarks/bench_hf_judge.py [--episodes 32] [--batch-size 8] [--max-pixels 200704]
"""

from __future__ import annotations

import argparse
import io
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))


REPLY = ['{"completed": 1, ', '"reason": ', '"the ', "file ", "is ", "shown ", 'saved"', "}"]


def frames(n: int) -> list[bytes]:
    from PIL import Image, ImageDraw

    out = []
    for i in range(n):
        img = Image.new("RGB", (1280, 800), (235, 235, 240))
        draw = ImageDraw.Draw(img)
        draw.rectangle((100 + 7 * i, 80, 900, 600), fill=(255, 255, 255), outline=(90, 90, 90))
        draw.text((140, 120), f"Document {i}: quarterly report", fill=(0, 0, 0))
        buf = io.BytesIO()
        img.save(buf, "PNG")
        out.append(buf.getvalue())
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--episodes", type=int, default=32)
    ap.add_argument("--batch-size", type=int, default=8)
    ap.add_argument("--max-pixels", type=int, default=448 * 448)
    ap.add_argument("--max-new-tokens", type=int, default=16)
    args = ap.parse_args()

    from cua_bench.judges import JudgeInput, make_judge

    import tinyvlm

    root = Path(tempfile.mkdtemp(prefix="bench-hf-"))
    # Scripted to write the same 8-token reply for every episode, so batched and single
    # generation run the same number of steps (a random model stops at random lengths,
    # and a batch runs until its longest row ends).
    ckpt, tok, model = tinyvlm.build(root, "qwen2_vl", added=REPLY, seed=0)
    tinyvlm.make_scripted(model, tok, REPLY, 0.7, ckpt)
    shots = frames(args.episodes)
    items = [
        JudgeInput(f"e{i}", f'Rename "report {i}.txt" to "final {i}.txt"', "macos", [shot])
        for i, shot in enumerate(shots)
    ]
    table = Table(title=f"hf judge, tiny Qwen2-VL, {args.episodes} episodes of 1280x800 frames")
    for col in ("mode", "batch 1 (ep/s)", f"batch {args.batch_size} (ep/s)", "ratio"):
        table.add_column(col)
    for mode in ("text", "probability"):
        rates, probs = [], []
        for size in (1, args.batch_size):
            judge = make_judge(
                "hf",
                [
                    f"model={ckpt}",
                    "device=cpu",
                    f"batch_size={size}",
                    f"max_pixels={args.max_pixels}",
                    f"max_new_tokens={args.max_new_tokens}",
                    f"verdict_from={mode}",
                ],
            )
            judge.judge(items[:2])  # warm-up
            start = time.perf_counter()
            out = judge.judge(items)
            rates.append(len(items) / (time.perf_counter() - start))
            probs.append([o.probability for o in out])
        worst = max(abs(a - b) for a, b in zip(*probs, strict=False))
        table.add_row(
            f"{mode} (max |dP| {worst:.1e})",
            f"{rates[0]:.1f}",
            f"{rates[1]:.1f}",
            f"{rates[1] / rates[0]:.2f}x",
        )
    Console(width=120).print(table)


if __name__ == "__main__":
    main()
