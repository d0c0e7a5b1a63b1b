"""The ``pixel`` policy: a small CNN actor-critic over screenshots and instruction words,
a CPU-sized stand-in for a vision-language policy (see model.py)."""

from cua_bench.policies.pixel.encode import (
    EncodedInstruction,
    downscale,
    encode_instruction,
    encode_screen,
    screen_tensor,
)
from cua_bench.policies.pixel.model import (
    COMBOS,
    HEADS,
    KINDS,
    PixelActorCritic,
    PixelConfig,
    entropy,
    from_action,
    log_prob,
    sample,
    to_action,
)
from cua_bench.policies.pixel.policy import (
    PixelPolicy,
    encode_batch,
    instruction_of,
    load_checkpoint,
    save_checkpoint,
    token_ids,
    write_safetensors,
)

__all__ = [
    "COMBOS",
    "HEADS",
    "KINDS",
    "EncodedInstruction",
    "PixelActorCritic",
    "PixelConfig",
    "PixelPolicy",
    "downscale",
    "encode_batch",
    "encode_instruction",
    "encode_screen",
    "entropy",
    "from_action",
    "instruction_of",
    "load_checkpoint",
    "log_prob",
    "sample",
    "save_checkpoint",
    "screen_tensor",
    "token_ids",
    "write_safetensors",
    "to_action",
]
