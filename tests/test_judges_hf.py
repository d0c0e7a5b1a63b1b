"""The ``hf`` judge on tiny Qwen2-VL / Qwen2.5-VL checkpoints built here from a config
(tests/tinyvlm.py): P(yes) from the teacher-forced flag, replies parsed whatever their
order, batching, image limits, last-K frames, the identity, bad arguments and the CLI."""

from __future__ import annotations

import io
import re
import shutil
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("transformers")
pytest.importorskip("torchvision")

from PIL import Image
from test_cli import run_cli

from cua_bench.errors import CuaBenchError
from cua_bench.judges import (
    JudgeArgError,
    JudgeInput,
    ProbeError,
    answer_probe,
    make_judge,
)
from cua_bench.judges.prompts import Prompt
from cua_bench.logs import LogReader, LogWriter

import tinyvlm
from logfixtures import TASK, episode

FLAG_FIRST = '{"completed": 0, "reason": "nothing on screen shows it"}'
REASON_FIRST = ['{"reason": "the file is saved", ', '"completed": 1}']


def png(size: tuple[int, int] = (320, 200), shade: int = 90) -> bytes:
    buf = io.BytesIO()
    Image.new("RGB", size, (shade, 255 - shade, 40)).save(buf, "PNG")
    return buf.getvalue()


@pytest.fixture(scope="module")
def ckpt(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("tinyvlm")
    random2, _, _ = tinyvlm.build(root / "random", "qwen2_vl", seed=1)
    random25, _, _ = tinyvlm.build(root / "random25", "qwen2_5_vl", seed=2)
    flag, tok, model = tinyvlm.build(root / "flag", "qwen2_vl", added=[FLAG_FIRST])
    tinyvlm.make_scripted(model, tok, [FLAG_FIRST], 0.8, flag)
    reason, tok, model = tinyvlm.build(root / "reason", "qwen2_vl", added=REASON_FIRST)
    tinyvlm.make_scripted(model, tok, REASON_FIRST, 0.25, reason)
    return {"random": random2, "random25": random25, "flag": flag, "reason": reason}


def hf(path: Path, *args: str) -> Any:
    return make_judge("hf", [f"model={path}", "device=cpu", *args])


def item(
    instruction: str = "Save the file", frames: list[bytes] | None = None, **kw: Any
) -> JudgeInput:
    return JudgeInput(
        episode_id=kw.pop("episode_id", "e0"),
        instruction=instruction,
        os=kw.pop("os", "macos"),
        frames=[png()] if frames is None else frames,
        **kw,
    )


# ---------------------------------------------------------------- P(yes) and replies


def test_p_yes_is_the_flag_the_model_was_set_to_not_the_token_it_wrote(ckpt):
    # The model writes "completed": 0 as one token, yet puts p = 0.8 on '1' after the
    # forced '{"completed": ': P(yes) must be that 0.8, the verdict the written 0.
    [out] = hf(ckpt["flag"]).judge([item()])
    assert out.verdict == "no"
    assert out.raw_output == FLAG_FIRST
    assert out.probability == pytest.approx(0.8, abs=1e-3)


def test_a_reply_that_gives_the_reason_before_the_flag_is_parsed(ckpt):
    [out] = hf(ckpt["reason"]).judge([item()])
    assert out.raw_output == "".join(REASON_FIRST)
    assert out.verdict == "yes"
    assert out.probability == pytest.approx(0.25, abs=1e-3)


def test_verdict_from_probability_generates_nothing_and_thresholds_p_yes(ckpt):
    judge = hf(ckpt["flag"], "verdict_from=probability")
    [out] = judge.judge([item()])
    assert (out.verdict, out.raw_output) == ("yes", None)
    assert out.probability == pytest.approx(0.8, abs=1e-3)
    assert judge.judge_id() != hf(ckpt["flag"]).judge_id()


def test_batched_verdicts_equal_one_at_a_time(ckpt):
    items = [
        item("Save", [png((320, 200), 10)], episode_id="a"),
        item(
            'Rename "report.txt" to "final report.txt" in the Documents folder',
            [png((200, 320), 200)],
            episode_id="b",
            os="linux",
        ),
        item("Turn on dark mode", [png((640, 400), 120)], episode_id="c", os="windows"),
    ]
    batched = hf(ckpt["random"], "batch_size=3", "max_new_tokens=6").judge(items)
    single = hf(ckpt["random"], "batch_size=1", "max_new_tokens=6").judge(items)
    assert [o.raw_output for o in batched] == [o.raw_output for o in single]
    for b, s in zip(batched, single, strict=False):
        assert b.probability == pytest.approx(s.probability, abs=1e-5)
    assert len({round(o.probability, 6) for o in batched}) == 3  # the inputs matter
    assert all(0.0 < o.probability < 1.0 for o in batched)


def test_qwen2_5_vl_loads_and_judges_the_same_way(ckpt):
    judge = hf(ckpt["random25"], "max_new_tokens=4")
    outs = judge.judge([item(episode_id="a"), item("Mute", episode_id="b")])
    assert len(outs) == 2 and all(0.0 < o.probability < 1.0 for o in outs)
    assert type(judge.model).__name__ == "Qwen2_5_VLForConditionalGeneration"
    assert judge.identity().model == "tiny-qwen2_5_vl"


# ---------------------------------------------------------------- frames


def test_frames_k_shows_the_last_k_frames_as_images(ckpt):
    judge = hf(ckpt["random"], "frames=2", "max_new_tokens=2")
    assert judge.judged_frame() == "last:2"
    text = judge.chat_text(item(), 2)
    assert text.count("<|image_pad|>") == 2 and "last 2 screenshots" in text
    one = hf(ckpt["random"], "max_new_tokens=2")
    frames = [png(shade=5), png(shade=100), png(shade=250)]
    [k2] = judge.judge([item(frames=frames)])
    [last_two] = judge.judge([item(frames=frames[1:])])
    [k1] = one.judge([item(frames=frames)])
    assert k2.probability == pytest.approx(last_two.probability, abs=1e-6)
    assert k2.probability != pytest.approx(k1.probability, abs=1e-6)
    assert judge.judge_id() != one.judge_id()


def test_no_frame_or_an_unreadable_frame_abstains_and_the_rest_are_judged(ckpt):
    outs = hf(ckpt["flag"]).judge(
        [
            item(frames=[], episode_id="a"),
            item(frames=[b"\x89PNG not really"], episode_id="b"),
            item(episode_id="c"),
        ]
    )
    assert [o.verdict for o in outs] == ["abstain", "abstain", "no"]
    assert outs[1].raw_output.startswith("frame unreadable")
    assert outs[2].probability == pytest.approx(0.8, abs=1e-3)


class _NoPeeking:
    def __init__(self, inner: JudgeInput) -> None:
        self._inner = inner

    def __getattr__(self, name: str) -> Any:
        if name in ("success", "checks_passed", "checks_total"):
            raise AssertionError(f"the hf judge read ground truth: {name}")
        return getattr(self._inner, name)


def test_the_ground_truth_fields_are_never_read(ckpt):
    [out] = hf(ckpt["flag"]).judge([_NoPeeking(item(success=True))])  # type: ignore[list-item]
    assert out.verdict == "no"


# ---------------------------------------------------------------- image limits, identity


def test_image_limits_are_applied_and_recorded(ckpt):
    small = hf(ckpt["random"], f"max_pixels={56 * 56}")
    default = hf(ckpt["random"])
    assert (default.identity().min_image_pixels, default.identity().max_image_pixels) == (
        56 * 56,
        112 * 112,
    )
    assert small.identity().max_image_pixels == 56 * 56
    assert small.judge_id() != default.judge_id()

    def image_tokens(judge: Any) -> int:
        enc = judge.processor(
            text=[judge.chat_text(item(), 1)],
            images=[Image.new("RGB", (640, 400))],
            return_tensors="pt",
        )
        return int(enc["image_grid_thw"].prod())

    assert image_tokens(small) < image_tokens(default)


def test_the_identity_is_stable_portable_and_follows_the_weights(ckpt, tmp_path):
    first = hf(ckpt["flag"])
    assert hf(ckpt["flag"]).judge_id() == first.judge_id()
    moved = tmp_path / "elsewhere" / ckpt["flag"].name
    shutil.copytree(ckpt["flag"], moved)
    assert hf(moved).judge_id() == first.judge_id()  # the path is not the identity
    weights = next(moved.glob("*.safetensors"))
    data = bytearray(weights.read_bytes())
    data[-1] ^= 0x01  # same names and sizes, other weights
    weights.write_bytes(bytes(data))
    assert hf(moved).judge_id() != first.judge_id()
    ident = first.identity()
    assert ident.model == "tiny-qwen2_vl" and ident.abstain_as == "no"
    assert ident.extra["dtype"] == "float32" and ident.extra["weights"].startswith("sha256:")
    assert first.judge_id() == hf(ckpt["flag"], "batch_size=7").judge_id()  # no verdict changes


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ([], "model is required"),
        (["model=x", "dtype=int8"], "dtype"),
        (["model=x", "verdict_from=vibes"], "verdict_from"),
        (["model=x", "abstain_as=maybe"], "abstain_as"),
        (["model=x", "prompt=nope"], "unknown prompt"),
        (["model=x", "frames=0"], "frames"),
    ],
)
def test_bad_arguments_are_refused_naming_the_key(args, message):
    with pytest.raises(JudgeArgError, match=message):
        make_judge("hf", args)


def test_a_model_that_cannot_be_loaded_is_one_line_naming_it(ckpt, tmp_path):
    missing = tmp_path / "no-such-model"
    with pytest.raises(CuaBenchError, match=re.escape(f"cannot load {missing}")) as err:
        hf(missing)
    assert "\n" not in str(err.value)
    with pytest.raises(JudgeArgError, match="min_pixels .* above max_pixels"):
        hf(ckpt["random"], "min_pixels=20000", "max_pixels=10000")


def test_cli_device_and_dtype_reach_only_judges_that_take_them(ckpt):
    assert (
        make_judge("hf", [f"model={ckpt['flag']}"], device="cpu", dtype="float32").dtype
        == "float32"
    )
    with pytest.raises(JudgeArgError, match="conflicts with --device"):
        make_judge("hf", [f"model={ckpt['flag']}", "device=cpu"], device="cuda")
    with pytest.raises(JudgeArgError, match="takes no device"):
        make_judge("ocr", [], device="cpu")


# ---------------------------------------------------------------- the answer probe


class WordTokenizer:
    """A tokenizer whose pieces a regex sets (to test both space conventions)."""

    def __init__(self, pattern: str) -> None:
        self.pattern = re.compile(pattern)
        self.vocab: dict[str, int] = {}

    def __call__(self, text: str, add_special_tokens: bool = False) -> dict[str, list[int]]:
        pieces = self.pattern.findall(text)
        return {"input_ids": [self.vocab.setdefault(p, len(self.vocab)) for p in pieces]}

    def decode(self, ids: list[int]) -> str:
        pieces = {i: p for p, i in self.vocab.items()}
        return "".join(pieces[i] for i in ids)


@pytest.mark.parametrize(
    ("pattern", "prefix"),
    [
        (r"[0-9]|[a-z]+|[^a-z0-9 ]+| ", '{"completed": '),  # ' ' then '1' (Qwen2 style)
        (r" ?[0-9]|[a-z]+|[^a-z0-9 ]+| ", '{"completed":'),  # ' 1' merged (SentencePiece style)
    ],
)
def test_the_probe_finds_the_flag_token_under_both_space_conventions(pattern, prefix):
    tok = WordTokenizer(pattern)
    probe = answer_probe(tok, ("1", "0"), "m")
    assert probe.prefix_text == prefix
    assert (
        probe.yes_id == tok(prefix + ("" if prefix.endswith(" ") else " ") + "1")["input_ids"][-1]
    )
    assert probe.yes_id != probe.no_id


def test_a_flag_pair_without_distinct_first_tokens_is_refused():
    with pytest.raises(ProbeError, match="no distinct first tokens"):
        answer_probe(WordTokenizer(r"[0-9]|[a-z]+|[^a-z0-9 ]+| "), ("10", "1"), "m")


def test_a_prompt_that_asks_for_true_or_false_is_probed_on_true_and_false(ckpt):
    boolean = Prompt("bool", "bool-v1", 'Reply {"completed": true or false}')
    assert boolean.flag_values == ("true", "false")
    assert Prompt("p", "p-v1", '{"completed": 0 or 1}').flag_values == ("1", "0")
    tok = tinyvlm.tokenizer()
    probe = answer_probe(tok, boolean.flag_values, "tiny")
    assert "true".startswith(tok.decode([probe.yes_id]).strip())
    assert "false".startswith(tok.decode([probe.no_id]).strip())
    with pytest.raises(ProbeError, match="no distinct first tokens"):
        answer_probe(WordTokenizer(r"\S| "), ("true", "two"), "m")


# ---------------------------------------------------------------- CLI


def test_cli_judges_a_log_with_the_hf_judge_and_a_rerun_appends_nothing(ckpt, tmp_path):
    logs = tmp_path / "logs"
    task = TASK.model_copy(update={"split": "calibration"})
    with LogWriter(logs) as w:
        for i in range(3):
            ep, _ = episode(i, n_steps=0)
            w.write_episode(
                ep.model_copy(update={"task": task, "final_screenshot": png(shade=40 * i)}), []
            )
    args = ["judge", "--logs", str(logs), "--judge", "hf", "--judge-arg", f"model={ckpt['flag']}"]
    res = run_cli(*args, "--device", "cpu", "--dtype", "float32", "--batch-size", "2")
    assert res.returncode == 0, res.stderr
    assert "3 judged" in res.stdout and "(0 yes, 0 abstain)" in res.stdout
    verdicts = LogReader(logs).verdicts()
    assert [v.verdict for v in verdicts] == ["no"] * 3
    assert all(v.probability == pytest.approx(0.8, abs=1e-3) for v in verdicts)
    assert {v.judge_id for v in verdicts} == {hf(ckpt["flag"], "dtype=float32").judge_id()}
    again = run_cli(*args, "--device", "cpu")
    assert again.returncode == 0 and "0 judged, 3 skipped" in again.stdout
    bad = run_cli("judge", "--logs", str(logs), "--judge", "ocr", "--device", "cpu")
    assert bad.returncode == 2 and "takes no device" in bad.stderr
