"""Lists and tables: rows with stable keys, selection, scrolling, context menus, drag."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height
from cua_bench.envs.sim.widgets.base import Host, MenuItem, Widget


@dataclass
class Row:
    """One row of a ListView: a stable key and its cell texts."""

    key: str
    cells: Sequence[str]
    bold: bool = False
    muted: bool = False
    icon: str | None = None  # a one-character glyph drawn before the first cell


class ListView(Widget):
    """A scrolling list or table with selection, activation, context menus and drag."""

    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        rows: Sequence[Row],
        *,
        selected: str | None = None,
        on_select: Callable[[str], None] | None = None,
        on_activate: Callable[[str], None] | None = None,
        context: Callable[[str], list[MenuItem]] | None = None,
        columns: Sequence[tuple[str, int]] | None = None,
        row_height: int = 24,
        draggable: bool = False,
        on_drop: Callable[[Any, str | None], bool] | None = None,
        empty_text: str = "",
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.rows = list(rows)
        self.selected = selected
        self.on_select, self.on_activate, self.context = on_select, on_activate, context
        self.columns = list(columns) if columns else None
        self.row_height = row_height
        self.draggable, self.drop_handler = draggable, on_drop
        self.empty_text = empty_text

    def _body(self) -> Rect:
        header = self.row_height if self.columns else 0
        return Rect(self.rect.x, self.rect.y + header, self.rect.w, self.rect.h - header)

    def scroll(self, win: Host) -> int:
        return int(win.ui.get(self.id, {}).get("scroll", 0))

    def visible_rows(self) -> int:
        return max(1, self._body().h // self.row_height)

    def row_rect(self, key: str, win: Host) -> Rect | None:
        """Screen rectangle of a row if it is scrolled into view."""
        for i, row in enumerate(self.rows):
            if row.key == key:
                pos = i - self.scroll(win)
                if 0 <= pos < self.visible_rows():
                    body = self._body()
                    return Rect(body.x, body.y + pos * self.row_height, body.w, self.row_height)
                return None
        return None

    def row_index_of(self, key: str) -> int | None:
        for i, row in enumerate(self.rows):
            if row.key == key:
                return i
        return None

    def key_at(self, x: float, y: float, win: Host) -> str | None:
        body = self._body()
        if not body.contains(x, y):
            return None
        i = int((y - body.y) // self.row_height) + self.scroll(win)
        return self.rows[i].key if 0 <= i < len(self.rows) else None

    def draw_self(self, img: Image.Image, win: Host) -> None:
        if self.rect.w < 0 or self.rect.h < 0:
            return  # squeezed out by a window too small for its layout: nothing to draw
        t = win.theme
        d = ImageDraw.Draw(img)
        d.rectangle(self.rect.box(), fill=t.color("field"))
        size = t.font_size
        if self.columns:
            d.rectangle(
                (self.rect.x, self.rect.y, self.rect.right - 1, self.rect.y + self.row_height - 1),
                fill=t.color("sidebar"),
            )
            x = self.rect.x + 8
            for title, width in self.columns:
                draw_text(
                    img,
                    (x, self.rect.y + (self.row_height - line_height(size)) // 2),
                    title,
                    t.color("muted"),
                    size,
                )
                x += width
        body = self._body()
        start = self.scroll(win)
        for pos, row in enumerate(self.rows[start : start + self.visible_rows()]):
            r = Rect(body.x, body.y + pos * self.row_height, body.w, self.row_height)
            sel = row.key == self.selected
            if sel:
                d.rectangle(r.box(), fill=t.color("list_selected"))
            color = (
                t.color("list_selected_text") if sel else t.color("muted" if row.muted else "text")
            )
            x = r.x + 8
            if row.icon:
                draw_text(img, (x, r.y + (r.h - line_height(size)) // 2), row.icon, color, size)
                x += 18
            widths = [w for _, w in self.columns] if self.columns else [r.w - 16]
            for i, cell in enumerate(row.cells):
                w = widths[i] if i < len(widths) else 80
                draw_text(
                    img,
                    (x, r.y + (r.h - line_height(size)) // 2),
                    fit_text(
                        str(cell), w - 10 - (18 if i == 0 and row.icon else 0), size, row.bold
                    ),
                    color,
                    size,
                    row.bold,
                )
                x += w - (18 if i == 0 and row.icon else 0)
        if not self.rows and self.empty_text:
            draw_text(img, (body.x + 12, body.y + 10), self.empty_text, t.color("muted"), size)
        if len(self.rows) > self.visible_rows():
            frac = self.visible_rows() / len(self.rows)
            bar_h = max(16, int(body.h * frac))
            bar_y = body.y + int(
                (body.h - bar_h) * start / max(1, len(self.rows) - self.visible_rows())
            )
            rounded(
                d,
                (body.right - 6, bar_y, body.right - 2, bar_y + bar_h),
                radius=2,
                fill=t.color("toggle_off"),
            )

    def _select(self, key: str | None) -> None:
        if key is not None and self.on_select:
            self.on_select(key)

    def on_click(self, x: float, y: float, win: Host) -> bool:
        key = self.key_at(x, y, win)
        self._select(key)
        return key is not None

    def on_double_click(self, x: float, y: float, win: Host) -> bool:
        key = self.key_at(x, y, win)
        self._select(key)
        if key is not None and self.on_activate:
            self.on_activate(key)
        return key is not None

    def context_items(self, x: float, y: float, win: Host) -> list[MenuItem] | None:
        key = self.key_at(x, y, win)
        if key is None or not self.context:
            return None
        self._select(key)
        return self.context(key)

    def on_scroll(self, direction: str, amount: int, win: Host) -> bool:
        limit = max(0, len(self.rows) - self.visible_rows())
        delta = amount if direction == "down" else -amount if direction == "up" else 0
        win.ui.setdefault(self.id, {})["scroll"] = min(limit, max(0, self.scroll(win) + delta))
        return True

    def ensure_visible(self, key: str, win: Host) -> None:
        i = self.row_index_of(key)
        if i is None:
            return
        start = self.scroll(win)
        if i < start:
            win.ui.setdefault(self.id, {})["scroll"] = i
        elif i >= start + self.visible_rows():
            win.ui.setdefault(self.id, {})["scroll"] = i - self.visible_rows() + 1

    def on_key(self, key: str, mods: frozenset[str], win: Host) -> bool:
        if not self.rows:
            return False
        keys = [r.key for r in self.rows]
        i = keys.index(self.selected) if self.selected in keys else -1
        if key in ("down", "up"):
            j = min(len(keys) - 1, i + 1) if key == "down" else max(0, i - 1)
            self._select(keys[j])
            self.ensure_visible(keys[j], win)
            return True
        if key == "enter" and self.selected is not None and self.on_activate:
            self.on_activate(self.selected)
            return True
        return False

    def drag_payload(self, x: float, y: float, win: Host) -> Any:
        if not self.draggable:
            return None
        key = self.key_at(x, y, win)
        return ("row", self.id, key) if key is not None else None

    def on_drop(self, payload: Any, x: float, y: float, win: Host) -> bool:
        if not self.drop_handler:
            return False
        return self.drop_handler(payload, self.key_at(x, y, win))
