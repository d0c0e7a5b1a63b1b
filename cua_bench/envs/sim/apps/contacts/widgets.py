"""The contact list, the one widget only Contacts draws: Command / Ctrl / Shift-click
builds a multiple selection, Delete asks to delete the selected card."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.text import draw_text, fit_text, line_height
from cua_bench.envs.sim.widgets import ListView
from cua_bench.envs.sim.window import Window


class ContactList(ListView):
    """The contact list: a click selects, a Command / Ctrl / Shift-click adds the card to
    the selection (``on_pick``), Delete asks to delete the selected card."""

    def __init__(
        self,
        *args: Any,
        picked: Sequence[str] = (),
        on_pick: Callable[[str], None] | None = None,
        on_delete: Callable[[], None] | None = None,
        **kw: Any,
    ) -> None:
        super().__init__(*args, **kw)
        self.picked = list(picked)
        self.on_pick, self.on_delete = on_pick, on_delete

    def on_click(self, x: float, y: float, win: Window) -> bool:
        key = self.key_at(x, y, win)
        if key is not None and self.on_pick and win.desktop.held & {"cmd", "ctrl", "shift"}:
            self.on_pick(key)
            return True
        return super().on_click(x, y, win)

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if key in ("backspace", "delete") and not mods and self.on_delete and self.selected:
            self.on_delete()
            return True
        return super().on_key(key, mods, win)

    def draw_self(self, img: Image.Image, win: Window) -> None:
        super().draw_self(img, win)
        t = win.theme
        size = t.font_size
        for key in self.picked:  # the rest of a multiple selection
            r = self.row_rect(key, win)
            row = next((row for row in self.rows if row.key == key), None)
            if r is None or row is None or key == self.selected:
                continue
            ImageDraw.Draw(img).rectangle(r.box(), fill=t.color("list_selected"))
            draw_text(
                img,
                (r.x + 8, r.y + (r.h - line_height(size)) // 2),
                fit_text(str(row.cells[0]), r.w - 16, size, row.bold),
                t.color("list_selected_text"),
                size,
                row.bold,
            )
