"""The pixel actor-critic: a small CNN over the downscaled screenshot, a bag of hashed
instruction words, the step budget left; factorized action heads and a value head.

It is a stand-in for a vision-language policy, small enough to train on a CPU, so the
PPO loop can be checked end to end on the simulated desktop.

Actions are factorized: a kind (click, double_click, right_click, type, hotkey,
scroll, finished), then what that kind needs. A pointer action needs a position:
independent x and y cells of a ``grid_x`` by ``grid_y`` grid, clicked at the cell's
centre. ``type`` copies a span of the instruction's tokens (a start, scored against
each token's embedding, and a length). ``hotkey`` picks one of :data:`COMBOS`, and
``scroll`` a direction. The log-probability of an action is the sum over the heads it
uses. The entropy is exact for this hierarchy: H(kind) + sum over kinds of
p(kind) * H(its heads).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import torch
from torch import nn

from cua_bench.policies.pixel.encode import EncodedInstruction
from cua_bench.schema import Action

KINDS = ("click", "double_click", "right_click", "type", "hotkey", "scroll", "finished")
POINTER = ("click", "double_click", "right_click", "scroll")
COMBOS = (
    "enter", "escape", "tab", "backspace", "delete", "space",
    "ctrl+a", "ctrl+c", "ctrl+v", "ctrl+s", "ctrl+z",
    "cmd+a", "cmd+c", "cmd+v", "cmd+s", "cmd+z",
)  # fmt: skip
SCROLLS = ("up", "down")
HEADS = ("kind", "x", "y", "start", "length", "combo", "scroll")


@dataclass(frozen=True)
class PixelConfig:
    """Architecture and input sizes (saved with every checkpoint)."""

    width: int = 160
    height: int = 100
    grid_x: int = 64
    grid_y: int = 40
    buckets: int = 2048
    max_tokens: int = 48
    max_span: int = 12
    text_dim: int = 64
    hidden: int = 256
    kinds: tuple[str, ...] = KINDS
    combos: tuple[str, ...] = COMBOS
    scrolls: tuple[str, ...] = SCROLLS
    version: int = field(default=1)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> PixelConfig:
        known = {k: v for k, v in data.items() if k in cls.__dataclass_fields__}
        for key in ("kinds", "combos", "scrolls"):
            if key in known:
                known[key] = tuple(known[key])
        return cls(**known)


def _ortho(layer: nn.Module, gain: float) -> nn.Module:
    if isinstance(layer, nn.Linear | nn.Conv2d):
        nn.init.orthogonal_(layer.weight, gain)
        nn.init.zeros_(layer.bias)
    return layer


class PixelActorCritic(nn.Module):
    """Screens (B, 3, H, W), token ids (B, L), budget left (B,) -> head logits, values."""

    def __init__(self, config: PixelConfig) -> None:
        super().__init__()
        self.config = c = config
        relu = math.sqrt(2)
        self.cnn = nn.Sequential(
            _ortho(nn.Conv2d(3, 32, 8, stride=4), relu),
            nn.ReLU(),
            _ortho(nn.Conv2d(32, 64, 4, stride=2), relu),
            nn.ReLU(),
            _ortho(nn.Conv2d(64, 64, 3, stride=1), relu),
            nn.ReLU(),
            nn.Flatten(),
        )
        with torch.no_grad():
            flat = self.cnn(torch.zeros(1, 3, c.height, c.width)).shape[1]
        self.words = nn.Embedding(c.buckets, c.text_dim, padding_idx=0)
        self.trunk = nn.Sequential(
            _ortho(nn.Linear(flat + c.text_dim + 1, c.hidden), relu),
            nn.ReLU(),
            _ortho(nn.Linear(c.hidden, c.hidden), relu),
            nn.ReLU(),
        )
        self.heads = nn.ModuleDict(
            {
                "kind": _ortho(nn.Linear(c.hidden, len(c.kinds)), 0.01),
                "x": _ortho(nn.Linear(c.hidden, c.grid_x), 0.01),
                "y": _ortho(nn.Linear(c.hidden, c.grid_y), 0.01),
                "query": _ortho(nn.Linear(c.hidden, c.text_dim), 0.01),
                "length": _ortho(nn.Linear(c.hidden, c.max_span), 0.01),
                "combo": _ortho(nn.Linear(c.hidden, len(c.combos)), 0.01),
                "scroll": _ortho(nn.Linear(c.hidden, len(c.scrolls)), 0.01),
            }
        )
        self.value = _ortho(nn.Linear(c.hidden, 1), 1.0)

    def forward(
        self, screens: torch.Tensor, tokens: torch.Tensor, budget_left: torch.Tensor
    ) -> tuple[dict[str, torch.Tensor], torch.Tensor]:
        mask = tokens != 0
        emb = self.words(tokens)
        bag = (emb * mask.unsqueeze(-1)).sum(1) / mask.sum(1, keepdim=True).clamp(min=1)
        h = self.trunk(torch.cat([self.cnn(screens), bag, budget_left.unsqueeze(-1)], dim=1))
        logits = {k: self.heads[k](h) for k in ("kind", "x", "y", "length", "combo", "scroll")}
        start = torch.einsum("bd,bld->bl", self.heads["query"](h), emb)
        logits["start"] = start.masked_fill(~mask, -1e9)
        # no tokens: nothing to copy, so type is impossible
        kind = logits["kind"].clone()
        kind[~mask.any(1), self.config.kinds.index("type")] = -1e9
        logits["kind"] = kind
        return logits, self.value(h).squeeze(-1)


def _uses(config: PixelConfig, kinds: torch.Tensor) -> dict[str, torch.Tensor]:
    """Per head, a (B,) float mask of the steps whose kind uses it."""
    names = config.kinds

    def of(*wanted: str) -> torch.Tensor:
        idx = torch.tensor([names.index(w) for w in wanted], device=kinds.device)
        return torch.isin(kinds, idx).float()

    pointer = of(*POINTER)
    return {
        "kind": torch.ones_like(pointer),
        "x": pointer,
        "y": pointer,
        "start": of("type"),
        "length": of("type"),
        "combo": of("hotkey"),
        "scroll": of("scroll"),
    }


def log_prob(
    config: PixelConfig, logits: dict[str, torch.Tensor], actions: dict[str, torch.Tensor]
) -> torch.Tensor:
    """(B,) log-probability of the actions (one index per head; unused heads ignored)."""
    uses = _uses(config, actions["kind"])
    total = torch.zeros(actions["kind"].shape[0], device=actions["kind"].device)
    for head in HEADS:
        lp = torch.log_softmax(logits[head], dim=-1)
        picked = lp.gather(1, actions[head].clamp(min=0).unsqueeze(1)).squeeze(1)
        total = total + uses[head] * picked
    return total


def entropy(config: PixelConfig, logits: dict[str, torch.Tensor]) -> torch.Tensor:
    """(B,) exact entropy of the factorized action distribution."""

    def h(x: torch.Tensor) -> torch.Tensor:
        lp = torch.log_softmax(x, dim=-1)
        return -(lp.exp() * lp).sum(-1)

    p_kind = torch.softmax(logits["kind"], dim=-1)
    names = config.kinds
    out = h(logits["kind"])
    pointer = h(logits["x"]) + h(logits["y"])
    for i, name in enumerate(names):
        sub = torch.zeros_like(out)
        if name in POINTER:
            sub = sub + pointer
        if name == "type":
            sub = sub + h(logits["start"]) + h(logits["length"])
        if name == "hotkey":
            sub = sub + h(logits["combo"])
        if name == "scroll":
            sub = sub + h(logits["scroll"])
        out = out + p_kind[:, i] * sub
    return out


def sample(
    logits: dict[str, torch.Tensor], generator: torch.Generator | None, greedy: bool = False
) -> dict[str, torch.Tensor]:
    """One index per head per row (every head sampled; the kind says which count)."""
    out = {}
    for head in HEADS:
        if greedy:
            out[head] = logits[head].argmax(-1)
        else:
            probs = torch.softmax(logits[head].float(), dim=-1)
            out[head] = torch.multinomial(probs, 1, generator=generator).squeeze(1)
    return out


def to_action(
    config: PixelConfig,
    index: dict[str, int],
    instruction: EncodedInstruction,
    screen_w: int,
    screen_h: int,
) -> Action:
    """The schema Action of one row's head indices, in screenshot pixels."""
    kind = config.kinds[index["kind"]]
    if kind in POINTER:
        x = (index["x"] + 0.5) * screen_w / config.grid_x
        y = (index["y"] + 0.5) * screen_h / config.grid_y
        if kind == "scroll":
            return Action(
                kind="scroll", x=x, y=y, direction=config.scrolls[index["scroll"]], amount=3
            )
        return Action(kind=kind, x=x, y=y)
    if kind == "type":
        return Action(kind="type", text=instruction.span_text(index["start"], index["length"] + 1))
    if kind == "hotkey":
        return Action(kind="hotkey", keys=config.combos[index["combo"]].split("+"))
    return Action(kind="finished", text="Done.")


def from_action(
    config: PixelConfig,
    action: Action,
    instruction: EncodedInstruction,
    screen_w: int,
    screen_h: int,
) -> dict[str, int] | None:
    """Head indices of an action (for behaviour cloning), or None when the pixel
    policy cannot express it (a drag, a text that is no span of the instruction)."""
    out = dict.fromkeys(HEADS, 0)
    kind = action.kind
    if kind not in config.kinds:
        return None
    out["kind"] = config.kinds.index(kind)
    if kind in POINTER:
        if action.x is None or action.y is None:
            return None
        out["x"] = min(config.grid_x - 1, max(0, int(action.x * config.grid_x / screen_w)))
        out["y"] = min(config.grid_y - 1, max(0, int(action.y * config.grid_y / screen_h)))
        if kind == "scroll":
            if action.direction not in config.scrolls:
                return None
            out["scroll"] = config.scrolls.index(action.direction)
    elif kind == "type":
        found = _find_span(instruction, action.text or "", config.max_span)
        if found is None:
            return None
        out["start"], out["length"] = found[0], found[1] - 1
    elif kind == "hotkey":
        combo = "+".join(action.keys)
        if combo not in config.combos:
            return None
        out["combo"] = config.combos.index(combo)
    return out


def _find_span(instruction: EncodedInstruction, text: str, max_span: int) -> tuple[int, int] | None:
    want = text.strip()
    if not want:
        return None
    for start in range(len(instruction.spans)):
        for length in range(1, max_span + 1):
            if start + length > len(instruction.spans):
                break
            if instruction.span_text(start, length) == want:
                return start, length
    return None
