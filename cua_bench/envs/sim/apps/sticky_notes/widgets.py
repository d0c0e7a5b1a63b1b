"""Widgets only the sticky notes use: :class:`NoteText`, a note's tinted text area."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PIL import Image, ImageChops

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import MenuItem, TextField
from cua_bench.envs.sim.window import Window


class NoteText(TextField):
    """A note's text area: the note's colour behind the text, app shortcuts, a context menu."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        value: str,
        on_change: Callable[[str], None],
        *,
        tint: tuple[int, int, int],
        keys: dict[str, Callable[[], None]],
        context: Callable[[NoteText, Window], list[MenuItem]] | None = None,
        **kw: Any,
    ):
        super().__init__(id, rect, value, on_change, multiline=True, wrap=True, size=14, **kw)
        self.tint, self.keys, self.context = tint, keys, context

    def draw_self(self, img: Image.Image, win: Window) -> None:
        super().draw_self(img, win)
        # Multiply the white field by the note colour: dark text and its edges stay right.
        box = self.rect.box()
        region = img.crop(box)
        img.paste(ImageChops.multiply(region, Image.new("RGB", region.size, self.tint)), box[:2])

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if "mod" in mods and key in self.keys:
            self.keys[key]()
            return True
        return super().on_key(key, mods, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        return self.context(self, win) if self.context else None
