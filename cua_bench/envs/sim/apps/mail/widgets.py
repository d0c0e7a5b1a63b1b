"""Widgets only mail draws: the reading pane's wrapped body text and the message list
that hands its keys (Delete, Thunderbird's M / S / J, Outlook's Insert) to the app."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PIL import Image

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets import ListView, Widget
from cua_bench.envs.sim.window import Window


class WrappedText(Widget):
    """Read-only text wrapped at word boundaries (the reading pane's body)."""

    def __init__(self, id: str, rect: Rect, text: str, *, size: int = 13, color: Any = None):
        super().__init__(id, rect)
        self.text, self.size, self.color = text, size, color

    def lines(self) -> list[str]:
        out = []
        for para in self.text.split("\n"):
            line = ""
            for word in para.split(" "):
                candidate = f"{line} {word}" if line else word
                if not line or text_width(candidate, self.size) <= self.rect.w:
                    line = candidate
                else:
                    out.append(line)
                    line = word
            out.append(line)
        return out

    def draw_self(self, img: Image.Image, win: Window) -> None:
        lh = line_height(self.size)
        y = self.rect.y
        for line in self.lines():
            if y + lh > self.rect.bottom:
                break
            draw_text(
                img,
                (self.rect.x, y),
                fit_text(line, self.rect.w, self.size),
                self.color or win.theme.color("text"),
                self.size,
            )
            y += lh


class KeyedList(ListView):
    """A ListView that hands unhandled keys (Delete, Thunderbird's M / S / J) to the app."""

    def __init__(self, *args: Any, on_keypress: Callable[[str, frozenset[str]], bool], **kw: Any):
        super().__init__(*args, **kw)
        self.on_keypress = on_keypress

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if self.selected is not None and self.on_keypress(key, mods):
            return True
        return super().on_key(key, mods, win)
