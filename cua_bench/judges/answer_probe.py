"""P(yes) of a vision-language judge from one teacher-forced pass.

The answer the prompt asks for begins ``{"completed": `` and then the flag (``1`` / ``0``,
or ``true`` / ``false``). :func:`answer_probe` finds, for a tokenizer, the token ids of
that prefix and the first token of each flag value; the judge appends the prefix ids to
the prompt (after the chat template's assistant turn opens), runs the model once, and
reads P(yes) = p(yes token) / (p(yes token) + p(no token)) at the last position
(:func:`p_yes`). This is the model's belief about the flag had it answered flag-first,
whatever it went on to write when it generated (a reason before the flag, a code fence).

Tokenizers disagree on where a space goes: byte-level BPE may keep ``' '`` as its own
token and ``'1'`` after it (Qwen2), or merge ``' 1'`` into one token (SentencePiece and
many BPEs). Both are handled: the prefix is tried as written, then with its trailing
space moved onto the flag. Each flag's first token must commit to it: a flag split into
several tokens is fine when its first one is not a start of the other flag (``'t'
'rue'`` vs ``'f' 'alse'``), but a lone space, or ``'1'`` for the pair ``'10'`` / ``'1'``,
is refused naming the model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from cua_bench.errors import CuaBenchError

ANSWER_PREFIX = '{"completed": '
"""What the teacher-forced pass appends after the assistant turn opens."""


class ProbeError(CuaBenchError):
    """The tokenizer cannot give one distinct first token to each flag value."""


@dataclass(frozen=True)
class AnswerProbe:
    """Token ids to append (``prefix_ids``) and the first token of each flag value."""

    prefix_ids: tuple[int, ...]
    yes_id: int
    no_id: int
    prefix_text: str
    """The prefix as appended (``ANSWER_PREFIX`` or it without its trailing space)."""


def _ids(tokenizer: Any, text: str) -> list[int]:
    return list(tokenizer(text, add_special_tokens=False)["input_ids"])


def _first_after(tokenizer: Any, prefix: str, value: str) -> int | None:
    """The first token of ``value`` after ``prefix`` when ``prefix`` + ``value``
    tokenizes as ``prefix``'s own tokens followed by ``value``'s; else None."""
    base = _ids(tokenizer, prefix)
    full = _ids(tokenizer, prefix + value)
    if full[: len(base)] != base or len(full) == len(base):
        return None
    return full[len(base)]


def _commits(tokenizer: Any, token: int, value: str, other: str) -> bool:
    """Whether ``token`` starts ``value`` and not ``other``: its text (spaces aside) is
    a non-empty start of ``value`` that ``other`` does not share (a lone space token,
    or 't' for 'true' vs 'two', would not tell the flags apart)."""
    piece = tokenizer.decode([token]).strip()
    return bool(piece) and value.startswith(piece) and not other.startswith(piece)


def answer_probe(tokenizer: Any, flags: tuple[str, str], model: str) -> AnswerProbe:
    """The probe of ``tokenizer`` for flags (yes, no); :class:`ProbeError` names ``model``
    when no split of the prefix gives each flag a first token that commits to it."""
    yes, no = flags
    for prefix, gap in ((ANSWER_PREFIX, ""), (ANSWER_PREFIX.rstrip(" "), " ")):
        yes_id = _first_after(tokenizer, prefix, gap + yes)
        no_id = _first_after(tokenizer, prefix, gap + no)
        if (
            yes_id is not None
            and no_id is not None
            and _commits(tokenizer, yes_id, yes, no)
            and _commits(tokenizer, no_id, no, yes)
        ):
            return AnswerProbe(tuple(_ids(tokenizer, prefix)), yes_id, no_id, prefix)
    raise ProbeError(
        f"judge hf: the tokenizer of {model} gives no distinct first tokens to the flags "
        f"{yes!r} and {no!r} after {ANSWER_PREFIX!r}, so P(yes) cannot be read"
    )


def append_prefix(encoding: dict[str, Any], prefix_ids: tuple[int, ...]) -> dict[str, Any]:
    """``encoding`` (left-padded, from a processor) with ``prefix_ids`` appended to every
    row: to ``input_ids``, ones to ``attention_mask``, zeros to any other per-token
    tensor (``mm_token_type_ids``, ``token_type_ids``)."""
    import torch

    ids = encoding["input_ids"]
    rows, length = ids.shape
    tail = torch.tensor(prefix_ids, dtype=ids.dtype, device=ids.device).expand(rows, -1)
    out = dict(encoding)
    for key, value in encoding.items():
        if not isinstance(value, torch.Tensor) or tuple(value.shape) != (rows, length):
            continue
        if key == "input_ids":
            extra = tail
        elif key == "attention_mask":
            extra = torch.ones_like(tail, dtype=value.dtype)
        else:
            extra = torch.zeros_like(tail, dtype=value.dtype)
        out[key] = torch.cat([value, extra], dim=1)
    return out


def p_yes(last_logits: Any, probe: AnswerProbe) -> list[float]:
    """P(yes) per row of the logits at the last position: softmax over the two flag
    tokens only, i.e. sigmoid(logit(yes) - logit(no))."""
    diff = (last_logits[:, probe.yes_id].float() - last_logits[:, probe.no_id].float()).tolist()
    return [
        1.0 / (1.0 + math.exp(-d)) if d >= 0 else math.exp(d) / (1.0 + math.exp(d)) for d in diff
    ]
