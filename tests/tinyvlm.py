"""Tiny Qwen2-VL / Qwen2.5-VL checkpoints built in the test from a config (nothing can
be downloaded here): a byte-level BPE tokenizer trained on a few strings, the real
image and video processors, the model's chat template, random weights; saved with
``save_pretrained`` so the judge loads them as it loads a real checkpoint.

:func:`make_scripted` turns a model into one whose next token depends only on the
current token (every layer's output projection zeroed, so the residual stream is the
token's embedding): a test then sets what it replies (a chain of whole-string added
tokens) and the exact logits of the flag tokens after ``{"completed": ``, so P(yes)
is known in advance.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

SPECIAL = [
    "<|endoftext|>",
    "<|im_start|>",
    "<|im_end|>",
    "<|vision_start|>",
    "<|vision_end|>",
    "<|image_pad|>",
    "<|video_pad|>",
]
CHAT_TEMPLATE = (
    "{% for message in messages %}<|im_start|>{{ message['role'] }}\n"
    "{% if message['content'] is string %}{{ message['content'] }}"
    "{% else %}{% for c in message['content'] %}"
    "{% if c['type'] == 'image' %}<|vision_start|><|image_pad|><|vision_end|>"
    "{% elif c['type'] == 'text' %}{{ c['text'] }}{% endif %}{% endfor %}{% endif %}"
    "<|im_end|>\n{% endfor %}{% if add_generation_prompt %}<|im_start|>assistant\n{% endif %}"
)
CORPUS = [
    '{"completed": 1, "reason": "the task is done"}',
    '{"completed": 0, "reason": "the task is not done"}',
    '{"completed": true}',
    '{"completed": false}',
    "You are checking whether a computer-use agent completed a task. The agent worked on "
    "a computer running macOS. Task given to the agent: Decide from this screenshot alone "
    "whether the task has been completed. Rules: Set completed to 1 only if the "
    "screenshot clearly shows that the task is done. Reply with strict JSON only.",
]
HIDDEN = 32


def tokenizer(added: list[str] = ()) -> Any:
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, trainers
    from transformers import PreTrainedTokenizerFast

    tok = Tokenizer(models.BPE())
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    tok.decoder = decoders.ByteLevel()
    trainer = trainers.BpeTrainer(
        vocab_size=700,
        special_tokens=SPECIAL,
        initial_alphabet=pre_tokenizers.ByteLevel.alphabet(),
        show_progress=False,
    )
    tok.train_from_iterator(CORPUS, trainer)
    fast = PreTrainedTokenizerFast(
        tokenizer_object=tok,
        eos_token="<|im_end|>",
        pad_token="<|endoftext|>",
        additional_special_tokens=SPECIAL[1:],
    )
    if added:
        fast.add_tokens(list(added))
    return fast


def build(
    root: Path, family: str = "qwen2_vl", added: list[str] = (), seed: int = 0
) -> tuple[Path, Any, Any]:
    """Save a tiny checkpoint of ``family`` under ``root``; (dir, tokenizer, model)."""
    import torch
    from transformers import (
        Qwen2_5_VLConfig,
        Qwen2_5_VLForConditionalGeneration,
        Qwen2_5_VLProcessor,
        Qwen2VLConfig,
        Qwen2VLForConditionalGeneration,
        Qwen2VLImageProcessor,
        Qwen2VLProcessor,
        Qwen2VLVideoProcessor,
    )

    tok = tokenizer(added)
    ids = {t: tok.convert_tokens_to_ids(t) for t in SPECIAL}
    text = dict(
        vocab_size=len(tok),
        hidden_size=HIDDEN,
        intermediate_size=64,
        num_hidden_layers=2,
        num_attention_heads=4,
        num_key_value_heads=2,
        max_position_embeddings=4096,
        rope_scaling={"type": "mrope", "mrope_section": [1, 1, 2]},
        tie_word_embeddings=False,  # make_scripted sets the two matrices apart
        bos_token_id=None,
        eos_token_id=ids["<|im_end|>"],
        pad_token_id=ids["<|endoftext|>"],
    )
    common = dict(
        image_token_id=ids["<|image_pad|>"],
        video_token_id=ids["<|video_pad|>"],
        vision_start_token_id=ids["<|vision_start|>"],
        vision_end_token_id=ids["<|vision_end|>"],
        eos_token_id=ids["<|im_end|>"],
        pad_token_id=ids["<|endoftext|>"],
    )
    if family == "qwen2_vl":
        vision = dict(depth=1, embed_dim=32, hidden_size=HIDDEN, num_heads=2, mlp_ratio=2)
        config = Qwen2VLConfig(
            text_config=text, vision_config=vision, tie_word_embeddings=False, **common
        )
        model_cls, proc_cls = Qwen2VLForConditionalGeneration, Qwen2VLProcessor
    elif family == "qwen2_5_vl":
        vision = dict(
            depth=2,
            hidden_size=32,
            intermediate_size=64,
            num_heads=2,
            out_hidden_size=HIDDEN,
            window_size=56,
            fullatt_block_indexes=[1],
        )
        config = Qwen2_5_VLConfig(
            text_config=text, vision_config=vision, tie_word_embeddings=False, **common
        )
        model_cls, proc_cls = Qwen2_5_VLForConditionalGeneration, Qwen2_5_VLProcessor
    else:
        raise ValueError(family)
    torch.manual_seed(seed)
    model = model_cls(config).eval()
    processor = proc_cls(
        image_processor=Qwen2VLImageProcessor(min_pixels=56 * 56, max_pixels=112 * 112),
        tokenizer=tok,
        video_processor=Qwen2VLVideoProcessor(),
        chat_template=CHAT_TEMPLATE,
    )
    out = root / f"tiny-{family}"
    model.save_pretrained(out)
    processor.save_pretrained(out)
    return out, tok, model


def flag_context(tok: Any, prefix: str = '{"completed": ') -> tuple[int, int, int]:
    """(last prefix token, yes token, no token) where '1' and '0' first differ after
    ``prefix``: the tokens the answer '{"completed": 1' / '... 0' part at."""
    one = tok(prefix + "1", add_special_tokens=False)["input_ids"]
    zero = tok(prefix + "0", add_special_tokens=False)["input_ids"]
    n = 0
    while one[n] == zero[n]:
        n += 1
    return one[n - 1], one[n], zero[n]


def make_scripted(model: Any, tok: Any, reply: list[str], p_yes: float, out: Path) -> Path:
    """Make ``model`` reply exactly ``reply`` (added tokens, then eos) after the
    assistant turn opens, and put P(yes) = ``p_yes`` after '{"completed": '; save."""
    import torch

    lm = model.model.language_model if hasattr(model.model, "language_model") else model.model
    with torch.no_grad():
        for layer in lm.layers:
            layer.self_attn.o_proj.weight.zero_()
            layer.mlp.down_proj.weight.zero_()
        embed = model.get_input_embeddings().weight
        head = model.get_output_embeddings().weight
        assert embed.data_ptr() != head.data_ptr(), "tied embeddings"
        lm.norm.weight.fill_(1.0)
        start = tok("<|im_start|>assistant\n", add_special_tokens=False)["input_ids"][-1]
        chain = [start, *(tok.convert_tokens_to_ids(t) for t in reply), tok.eos_token_id]
        last, yes, no = flag_context(tok)
        assert last not in chain, "the flag context must not be a reply token"
        scale = math.sqrt(HIDDEN)  # RMS norm of a one-hot row
        for dim, (cur, nxt) in enumerate(zip(chain, chain[1:], strict=False)):
            embed[cur].zero_()
            embed[cur, dim] = 1.0
            head[:, dim] = 0.0
            head[nxt, dim] = 20.0
        dim = len(chain)
        embed[last].zero_()
        embed[last, dim] = 1.0
        head[:, dim] = 0.0
        head[yes, dim] = math.log(p_yes / (1 - p_yes)) / scale
    model.save_pretrained(out)
    return out
