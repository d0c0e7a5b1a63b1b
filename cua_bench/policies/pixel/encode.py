"""What the pixel policy sees, as tensors: the screenshot downscaled, the instruction
as hashed word tokens (their character spans kept, so ``type`` can copy text out of the
instruction), and the share of the step budget left.

Everything is deterministic: PIL's bilinear resize and a keyed blake2b hash, so the
same observation always gives the same tensors.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

import numpy as np
import torch
from PIL import Image

TOKEN = re.compile(r"\w+|[^\w\s]")
"""Words and single punctuation marks: the units ``type`` copies."""


@dataclass(frozen=True)
class EncodedInstruction:
    """Token ids (hashed into ``buckets``, 0 is padding) and each token's character span."""

    ids: list[int]
    spans: list[tuple[int, int]]
    text: str

    def span_text(self, start: int, length: int) -> str:
        """The instruction's text from token ``start`` through ``start + length - 1``,
        spaces and punctuation as written."""
        end = min(start + length, len(self.spans)) - 1
        if start >= len(self.spans) or end < start:
            return ""
        return self.text[self.spans[start][0] : self.spans[end][1]]


def encode_instruction(text: str, *, buckets: int, max_tokens: int) -> EncodedInstruction:
    ids, spans = [], []
    for match in TOKEN.finditer(text):
        if len(ids) == max_tokens:
            break
        word = match.group(0).lower().encode()
        h = int.from_bytes(hashlib.blake2b(word, digest_size=8, key=b"cua-pixel").digest(), "big")
        ids.append(1 + h % (buckets - 1))
        spans.append(match.span())
    return EncodedInstruction(ids, spans, text)


def downscale(screenshot: np.ndarray, width: int, height: int) -> np.ndarray:
    """(height, width, 3) uint8 of an (H, W, 3) uint8 screenshot (PIL bilinear): what
    the policy sees, small enough to ship from an environment worker every step."""
    img = Image.fromarray(np.asarray(screenshot, dtype=np.uint8))
    if img.size != (width, height):
        img = img.resize((width, height), Image.Resampling.BILINEAR)
    return np.asarray(img, dtype=np.uint8)


def screen_tensor(small: np.ndarray) -> torch.Tensor:
    """(3, h, w) float tensor in [0, 1] of a downscaled (h, w, 3) uint8 screen."""
    return torch.from_numpy(np.asarray(small, dtype=np.float32) / 255.0).permute(2, 0, 1)


def encode_screen(screenshot: np.ndarray, width: int, height: int) -> torch.Tensor:
    """(3, height, width) float tensor in [0, 1] of an (H, W, 3) uint8 screenshot."""
    return screen_tensor(downscale(screenshot, width, height))
