"""The ``hf`` judge: a vision-language model run in-process through ``transformers``.

The model is loaded with ``AutoProcessor`` and ``AutoModelForImageTextToText`` from a
local directory or a hub id (Qwen2-VL-7B-Instruct is the paper's judge; Qwen2.5-VL and
other image-text-to-text models load the same way). Each episode is one user turn
holding the judged frames (oldest first) and the rendered prompt, formatted by the
model's own chat template.

Two things are read per episode, both batched (``batch_size`` episodes, left-padded):

- the verdict: the reply generated greedily (``max_new_tokens``), read by
  :func:`~cua_bench.judges.parsing.parse_verdict` (JSON, then a tolerant fallback, else
  an abstention counted as ``abstain_as``, ``no`` by default as in the paper); with
  ``verdict_from=probability`` nothing is generated and the verdict is yes when
  P(yes) >= 0.5;
- P(yes): one teacher-forced pass on the prompt followed by ``{"completed": `` and the
  ratio of the two flag tokens' probabilities there (:mod:`.answer_probe`), not the
  probability of whichever token generation picked.

Arguments (``--judge-arg KEY=VALUE``; ``cua-bench judge --device/--dtype`` set the
two of the same name): ``model`` (required), ``prompt`` (``paper``), ``device``
(``auto``: cuda, then mps, then cpu), ``dtype`` (``auto``: bfloat16 on a GPU that has
it, else float16 on a GPU, float32 elsewhere), ``batch_size`` (4), ``max_new_tokens``
(128), ``min_pixels`` / ``max_pixels`` (image size limits given to the processor; 0
keeps the model's own), ``revision`` (hub revision), ``verdict_from`` (``text``),
``abstain_as`` (``no``), ``frames`` (1: the final frame only).

The identity records what changes a verdict: the model (a hub id, or a local
directory's name), the weights (the hub commit, or a hash of a local directory's config
and weight files, so a moved checkpoint keeps its id and a retrained one does not), the prompt, the decoding, the dtype, the effective image limits, the frames
and the probe. Device and batch size are not in it.
"""

from __future__ import annotations

import hashlib
import inspect
from pathlib import Path
from typing import Any

from cua_bench.errors import CuaBenchError, first_line
from cua_bench.judges.answer_probe import (
    ANSWER_PREFIX,
    AnswerProbe,
    answer_probe,
    append_prefix,
    p_yes,
)
from cua_bench.judges.base import BaseJudge, JudgeInput, JudgeOutput
from cua_bench.judges.openai_judge import FRAMES_NOTE
from cua_bench.judges.parsing import parse_verdict
from cua_bench.judges.prompts import PromptError, load_prompt
from cua_bench.judges.registry import JudgeArgError, Param, parse_args, register_judge
from cua_bench.schema import JudgeIdentity

INSTALL_HINT = (
    "judge hf needs torch and transformers: pip install torch==2.13.0 'cua-bench[models]' "
    "(Qwen2-VL's processor also needs torchvision, see the README)"
)
LAYOUT = "user[image x K (oldest first),text(frames note if K>1 + prompt)]-chat-template-v1"
DTYPES = ("auto", "float32", "bfloat16", "float16")
WEIGHT_SUFFIXES = (".safetensors", ".bin", ".pt", ".pth", ".gguf")


def _dtype_name(dtype: str, device: str) -> str:
    import torch

    if dtype != "auto":
        return dtype
    if device.startswith("cuda"):
        return "bfloat16" if torch.cuda.is_bf16_supported() else "float16"
    return "float32"


def _device_name(device: str) -> str:
    import torch

    if device != "auto":
        return device
    if torch.cuda.is_available():
        return "cuda"
    mps = getattr(torch.backends, "mps", None)
    return "mps" if mps is not None and mps.is_available() else "cpu"


def weights_id(model: str, config: Any) -> str:
    """What identifies the weights: for a local directory, the sha256 of its config.json
    and of every weight file's bytes (read once per judge start, about 10 s for a 7B
    model: names and sizes alone would not tell a fine-tune from its base); for a hub
    id, the resolved commit."""
    path = Path(model)
    if path.is_dir():
        digest = hashlib.sha256()
        for f in sorted(path.iterdir()):
            if f.is_file() and (f.name == "config.json" or f.name.endswith(WEIGHT_SUFFIXES)):
                with f.open("rb") as fh:
                    content = hashlib.file_digest(fh, "sha256").hexdigest()
                digest.update(f"{f.name}\x1f{content}\n".encode())
        return f"sha256:{digest.hexdigest()[:16]}"
    commit = getattr(config, "_commit_hash", None)
    return f"commit:{commit}" if commit else "commit:unknown"


def _size_get(size: Any, key: str) -> Any:
    """A key of an image processor's ``size``: a dict, or transformers' SizeDict."""
    return size.get(key) if isinstance(size, dict) else getattr(size, key, None)


def image_limits(image_processor: Any) -> tuple[int | None, int | None]:
    """(min, max) pixels the image processor resizes to, if it has such limits (Qwen-VL
    processors keep them as ``size`` shortest_edge / longest_edge, a dict or SizeDict)."""
    size = getattr(image_processor, "size", None)
    lo, hi = _size_get(size, "shortest_edge"), _size_get(size, "longest_edge")
    if (
        isinstance(lo, int)
        and isinstance(hi, int)
        and (_size_get(size, "height") is None and _size_get(size, "width") is None)
    ):
        return lo, hi
    lo, hi = (
        getattr(image_processor, "min_pixels", None),
        getattr(image_processor, "max_pixels", None),
    )
    return (lo, hi) if isinstance(lo, int) and isinstance(hi, int) else (None, None)


def set_image_limits(image_processor: Any, lo: int, hi: int, model: str) -> None:
    """Give the processor pixel limits (0 keeps its own); refused for a processor that
    has none (it resizes some other way)."""
    if not lo and not hi:
        return
    cur_lo, cur_hi = image_limits(image_processor)
    if cur_lo is None or cur_hi is None:
        raise JudgeArgError(
            f"judge hf: the image processor of {model} ({type(image_processor).__name__}) "
            "takes no min_pixels / max_pixels"
        )
    lo, hi = lo or cur_lo, hi or cur_hi
    if lo > hi:
        raise JudgeArgError(f"judge hf: min_pixels {lo} is above max_pixels {hi}")
    size = getattr(image_processor, "size", None)
    if isinstance(size, dict):
        image_processor.size = {**size, "shortest_edge": lo, "longest_edge": hi}
    elif _size_get(size, "shortest_edge") is not None:
        size.shortest_edge, size.longest_edge = lo, hi
    for attr, value in (("min_pixels", lo), ("max_pixels", hi)):
        if getattr(image_processor, attr, None) is not None:
            setattr(image_processor, attr, value)
    if image_limits(image_processor) != (lo, hi):
        raise JudgeArgError(f"judge hf: the image processor of {model} kept its own pixel limits")


@register_judge("hf")
class HFJudge(BaseJudge):
    """A vision-language model through transformers (module docstring)."""

    name = "hf"
    needs_frames = True
    params = (
        Param("model", str, help="local directory or hub id (required)"),
        Param("prompt", str, default="paper", help="prompt name or version (paper-v1)"),
        Param("device", str, default="auto", help="auto, cpu, cuda, cuda:N or mps"),
        Param("dtype", str, default="auto", help="auto, float32, bfloat16 or float16"),
        Param("batch_size", int, default=4, lo=1, hi=512, help="episodes per forward pass"),
        Param("max_new_tokens", int, default=128, lo=1, hi=8192, help="reply token limit"),
        Param("min_pixels", int, default=0, lo=0, hi=1 << 30, help="processor image minimum"),
        Param("max_pixels", int, default=0, lo=0, hi=1 << 30, help="processor image maximum"),
        Param("revision", str, default="", help="hub revision (branch, tag or commit)"),
        Param("verdict_from", str, default="text", help="text or probability"),
        Param("abstain_as", str, default="no", help="no, yes or drop"),
        Param("frames", int, default=1, lo=1, hi=16, help="last K frames shown (1: final only)"),
    )

    def __init__(self, args: dict[str, Any] | None = None) -> None:
        self.args = {**parse_args(self.params, {}), **(args or {})}
        a = self.args
        if not a.get("model"):
            raise JudgeArgError("judge hf: model is required (--judge-arg model=PATH_OR_HUB_ID)")
        for key, allowed in (
            ("dtype", DTYPES),
            ("verdict_from", ("text", "probability")),
            ("abstain_as", ("no", "yes", "drop")),
        ):
            if a[key] not in allowed:
                raise JudgeArgError(
                    f"judge argument {key}: {a[key]!r} is not one of {', '.join(allowed)}"
                )
        try:
            self.prompt = load_prompt(a["prompt"])
        except PromptError as err:
            raise JudgeArgError(f"judge argument prompt: {err}") from None
        self.model_id = a["model"]
        self.frames = a["frames"]
        self.device = _device_name(a["device"])
        self.dtype = _dtype_name(a["dtype"], self.device)
        self.processor, self.model = self._load()
        # recent transformers keep only the logits asked for (the forced pass needs one)
        self._last_logits_only = (
            "logits_to_keep" in inspect.signature(self.model.forward).parameters
        )
        self.probe: AnswerProbe = answer_probe(
            self.processor.tokenizer, self.prompt.flag_values, self.model_id
        )
        lo, hi = image_limits(self.processor.image_processor)
        local = Path(self.model_id).is_dir()
        self._identity = JudgeIdentity(
            model=Path(self.model_id).resolve().name if local else self.model_id,
            prompt_version=self.prompt.identity,
            decoding={"do_sample": False, "max_new_tokens": a["max_new_tokens"]}
            if a["verdict_from"] == "text"
            else {"generate": False, "threshold": 0.5},
            min_image_pixels=lo,
            max_image_pixels=hi,
            abstain_as=a["abstain_as"],
            extra={
                "backend": "transformers",
                "weights": weights_id(self.model_id, self.model.config),
                "dtype": self.dtype,
                "layout": LAYOUT,
                "frames": self.frames,
                "verdict_from": a["verdict_from"],
                "probe": f"p({self.prompt.flag_values[0]})/(p({self.prompt.flag_values[0]})"
                f"+p({self.prompt.flag_values[1]})) after {ANSWER_PREFIX!r}",
            },
        )

    def _load(self) -> tuple[Any, Any]:
        try:
            import torch
            from transformers import AutoModelForImageTextToText, AutoProcessor
        except ImportError:
            raise CuaBenchError(INSTALL_HINT) from None
        kwargs: dict[str, Any] = (
            {"revision": self.args["revision"]} if self.args["revision"] else {}
        )
        what = f"judge hf: cannot load {self.model_id}"
        try:
            processor = AutoProcessor.from_pretrained(self.model_id, **kwargs)
        except ImportError as err:  # e.g. a processor that needs torchvision
            raise CuaBenchError(f"{what}: {err}".replace("\n", " ").strip()) from None
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise CuaBenchError(f"{what}: {first_line(err)}") from None
        if not hasattr(processor, "tokenizer") or not hasattr(processor, "image_processor"):
            raise CuaBenchError(
                f"{what}: its processor ({type(processor).__name__}) takes no images"
            )
        set_image_limits(
            processor.image_processor,
            self.args["min_pixels"],
            self.args["max_pixels"],
            self.model_id,
        )
        processor.tokenizer.padding_side = "left"  # generation continues every row's end
        try:
            model = AutoModelForImageTextToText.from_pretrained(
                self.model_id, dtype=getattr(torch, self.dtype), **kwargs
            )
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise CuaBenchError(f"{what}: {first_line(err)}") from None
        try:
            model = model.to(self.device).eval()
        except (RuntimeError, AssertionError) as err:  # no such device, CUDA not built
            raise CuaBenchError(f"judge hf: device {self.device}: {first_line(err)}") from None
        return processor, model

    def __repr__(self) -> str:
        return f"HFJudge(model={self.model_id!r}, device={self.device!r}, dtype={self.dtype!r})"

    def identity(self) -> JudgeIdentity:
        return self._identity

    def judge_id(self) -> str:
        return self._identity.judge_id()

    def chat_text(self, item: JudgeInput, images: int) -> str:
        """The chat-templated prompt of one episode with ``images`` image slots,
        ending where the assistant's reply starts."""
        text = self.prompt.render(item.instruction, item.os)
        if images > 1:
            text = FRAMES_NOTE.format(k=images) + text
        content = [*({"type": "image"} for _ in range(images)), {"type": "text", "text": text}]
        return self.processor.apply_chat_template(
            [{"role": "user", "content": content}], add_generation_prompt=True, tokenize=False
        )

    def judge(self, batch: list[JudgeInput]) -> list[JudgeOutput]:
        outputs: list[JudgeOutput | None] = [None] * len(batch)
        ready: list[tuple[int, list[Any]]] = []
        for i, item in enumerate(batch):
            shown = item.frames[-self.frames :]
            if not shown:
                outputs[i] = JudgeOutput("abstain", None, None)
                continue
            try:
                ready.append((i, [_image(f) for f in shown]))
            except UnreadableFrame as err:
                outputs[i] = JudgeOutput("abstain", None, f"frame unreadable: {err}")
        size = self.args["batch_size"]
        for lo in range(0, len(ready), size):
            chunk = ready[lo : lo + size]
            for (i, _), out in zip(
                chunk, self._run([batch[i] for i, _ in chunk], [im for _, im in chunk]), strict=True
            ):
                outputs[i] = out
        return [o for o in outputs if o is not None]

    def _run(self, items: list[JudgeInput], images: list[list[Any]]) -> list[JudgeOutput]:
        """Verdicts of one forward batch (every item has at least one image)."""
        import torch

        texts = [self.chat_text(item, len(ims)) for item, ims in zip(items, images, strict=True)]
        flat = [im for ims in images for im in ims]
        enc = self.processor(text=texts, images=flat, padding=True, return_tensors="pt")
        enc = {k: (v.to(self.device) if hasattr(v, "to") else v) for k, v in enc.items()}
        if "pixel_values" in enc and enc["pixel_values"].is_floating_point():
            enc["pixel_values"] = enc["pixel_values"].to(self.model.dtype)
        with torch.inference_mode():
            forced_inputs = append_prefix(enc, self.probe.prefix_ids)
            if self._last_logits_only:  # a 7B's full logits: batch x 1,000+ x 152k
                forced_inputs["logits_to_keep"] = 1
            forced = self.model(**forced_inputs)
            probabilities = p_yes(forced.logits[:, -1, :], self.probe)
            if self.args["verdict_from"] == "probability":
                return [JudgeOutput("yes" if p >= 0.5 else "no", p, None) for p in probabilities]
            replies = self._generate(enc)
        return [
            JudgeOutput(parse_verdict(reply).verdict, p, reply)
            for reply, p in zip(replies, probabilities, strict=True)
        ]

    def _generate(self, enc: dict[str, Any]) -> list[str]:
        from transformers import GenerationConfig

        tokenizer = self.processor.tokenizer
        eos = self.model.generation_config.eos_token_id
        if eos is None:
            eos = tokenizer.eos_token_id
        pad = tokenizer.pad_token_id if tokenizer.pad_token_id is not None else eos
        pad = pad[0] if isinstance(pad, list) else pad
        config = GenerationConfig(
            do_sample=False,
            max_new_tokens=self.args["max_new_tokens"],
            eos_token_id=eos,
            pad_token_id=pad,
        )
        out = self.model.generate(**enc, generation_config=config)
        new = out[:, enc["input_ids"].shape[1] :]
        return self.processor.batch_decode(new, skip_special_tokens=True)


class UnreadableFrame(CuaBenchError):
    """A frame's bytes are not an image PIL can decode."""


def _image(frame: bytes) -> Any:
    from PIL import Image, UnidentifiedImageError

    from cua_bench.screenshots import decode_screenshot

    try:
        return decode_screenshot(frame)
    except (UnidentifiedImageError, OSError, ValueError, Image.DecompressionBombError) as err:
        raise UnreadableFrame(first_line(err)) from None
