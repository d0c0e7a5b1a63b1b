"""The reminders' own widgets: item rows (circle, title, details, flag or star), smart-list
tiles, sidebar overlays and the new-item field that takes several pasted lines.

The item rows see the app through :class:`ItemCommands`, so this module imports nothing
of ``app.py``."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, text_width
from cua_bench.envs.sim.widgets import Button, ListView, MenuItem, Panel, TextField, Widget
from cua_bench.envs.sim.widgets.context import control_click_menu
from cua_bench.envs.sim.window import Window


class ItemCommands(Protocol):
    """What the item rows read and do (``RemindersApp`` is the one implementation)."""

    @property
    def theme_name(self) -> str: ...
    def empty_text(self) -> str: ...
    def detail_line(self, it: dict[str, Any], show_list: bool) -> str: ...
    def select_item(self, win: Window, item: dict[str, Any] | None) -> None: ...
    def toggle_complete(self, win: Window, item: dict[str, Any]) -> None: ...
    def toggle_flag(self, item: dict[str, Any]) -> None: ...
    def info_dialog(self, win: Window, item: dict[str, Any]) -> Window: ...
    def item_menu(self, win: Window, item: dict[str, Any]) -> list[MenuItem]: ...
    def delete_key(self, win: Window, item: dict[str, Any]) -> None: ...


class ListOverlay(Widget):
    """Dots and counts drawn over a sidebar list's rows (never hit: it has no area)."""

    def __init__(
        self, lv: ListView, colors: dict[str, tuple[int, ...]], counts: dict[str, int]
    ) -> None:
        super().__init__(lv.id + ".overlay", Rect(0, 0, 0, 0))
        self.lv, self.colors, self.counts = lv, colors, counts

    def draw_self(self, img: Image.Image, win: Window) -> None:
        d = ImageDraw.Draw(img)
        t = win.theme
        for row in self.lv.rows:
            r = self.lv.row_rect(row.key, win)
            if r is None:
                continue
            selected = row.key == self.lv.selected
            color = t.color("list_selected_text") if selected else t.color("muted")
            if row.key in self.colors:
                cx, cy = r.x + 14, r.y + r.h // 2
                d.ellipse((cx - 6, cy - 6, cx + 6, cy + 6), fill=self.colors[row.key][:3])
            n = self.counts.get(row.key)
            if n:
                text = str(n)
                draw_text(
                    img,
                    (r.right - 12 - text_width(text, 12), r.y + (r.h - 19) // 2 + 2),
                    text,
                    color,
                    12,
                )


class SmartTile(Button):
    """A macOS smart-list tile: name on the left, count on the right."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        text: str,
        count: int,
        on_click: Callable[[], None],
        *,
        selected: bool,
        color: tuple[int, ...],
    ) -> None:
        super().__init__(id, rect, text, on_click)
        self.count, self.selected, self.color = count, selected, color

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        fill = self.color[:3] if self.selected else (255, 255, 255)
        rounded(d, self.rect.box(), radius=8, fill=fill)
        fg = (255, 255, 255) if self.selected else t.color("text")
        d.ellipse(
            (self.rect.x + 8, self.rect.y + 6, self.rect.x + 22, self.rect.y + 20),
            fill=(255, 255, 255) if self.selected else self.color[:3],
        )
        draw_text(img, (self.rect.x + 8, self.rect.bottom - 20), self.text, fg, 12, True)
        count = str(self.count)
        draw_text(
            img,
            (self.rect.right - 10 - text_width(count, 16, True), self.rect.y + 4),
            count,
            fg,
            16,
            True,
        )


class EntryField(TextField):
    """A new-item field: several pasted lines become several items (``on_lines``)."""

    def __init__(self, *args: Any, on_lines: Callable[[list[str], str], None], **kw: Any) -> None:
        super().__init__(*args, **kw)
        self.on_lines = on_lines

    def on_type(self, text: str, win: Window) -> bool:
        if "\n" not in text:
            return super().on_type(text, win)
        st = self._st(win)
        sel = self.selection(win)
        a, b = sel if sel else (st["caret"], st["caret"])
        *lines, rest = (self.value[:a] + text + self.value[b:]).split("\n")
        self.on_lines(lines, rest)
        st["caret"], st["anchor"] = len(rest), None
        return True


class PaneBackground(Panel):
    """The detail pane: clicking its background takes the caret out of a field."""

    focusable = True


class ItemRows(Widget):
    """The items of a list: circle, title, details line, flag or star; section headers."""

    focusable = True
    ROW = 44

    def __init__(
        self,
        id: str,
        rect: Rect,
        app: ItemCommands,
        rows: list[tuple[str, Any]],
        *,
        selected: dict[str, Any] | None,
        show_list: bool,
    ) -> None:
        super().__init__(id, rect)
        self.app, self.rows, self.selected, self.show_list = app, rows, selected, show_list

    def scroll(self, win: Window) -> int:
        return int(win.ui.get(self.id, {}).get("scroll", 0))

    def visible_rows(self) -> int:
        return max(1, self.rect.h // self.ROW)

    def row_rects(self, win: Window) -> list[tuple[tuple[str, Any], Rect]]:
        start = self.scroll(win)
        out = []
        for pos, row in enumerate(self.rows[start : start + self.visible_rows()]):
            out.append(
                (row, Rect(self.rect.x, self.rect.y + pos * self.ROW, self.rect.w, self.ROW))
            )
        return out

    def item_rect(self, item: dict[str, Any], win: Window) -> Rect | None:
        return next(
            (r for (kind, it), r in self.row_rects(win) if kind == "item" and it is item), None
        )

    def index_of(self, item: dict[str, Any]) -> int | None:
        return next(
            (i for i, (kind, it) in enumerate(self.rows) if kind == "item" and it is item), None
        )

    @staticmethod
    def circle_rect(r: Rect) -> Rect:
        return Rect(r.x + 6, r.y + 10, 24, 24)

    @staticmethod
    def star_rect(r: Rect) -> Rect:
        return Rect(r.right - 36, r.y + 8, 28, 28)

    def _at(self, x: float, y: float, win: Window) -> tuple[dict[str, Any] | None, str]:
        for (kind, it), r in self.row_rects(win):
            if r.contains(x, y) and kind == "item":
                if self.circle_rect(r).contains(x, y):
                    return it, "circle"
                if self.app.theme_name != "macos" and self.star_rect(r).contains(x, y):
                    return it, "star"
                return it, "row"
        return None, ""

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        d.rectangle(self.rect.box(), fill=t.color("field"))
        for (kind, it), r in self.row_rects(win):
            if kind == "header":
                draw_text(img, (r.x + 12, r.y + 16), it, t.color("muted"), 13, True)
                continue
            self._draw_item(img, d, win, it, r)
        if not self.rows:
            draw_text(
                img,
                (self.rect.x + 16, self.rect.y + 14),
                self.app.empty_text(),
                t.color("muted"),
                13,
            )

    def _draw_item(
        self, img: Image.Image, d: ImageDraw.ImageDraw, win: Window, it: dict[str, Any], r: Rect
    ) -> None:
        t = win.theme
        selected = it is self.selected
        if selected:
            fill = t.color("list_selected") if t.name != "macos" else (220, 232, 250)
            d.rectangle(r.inset(2, 1).box(), fill=fill)
        fg = t.color("list_selected_text") if selected and t.name == "linux" else t.color("text")
        c = self.circle_rect(r)
        accent = t.color("accent")[:3]
        box = c.inset(3).box()
        square = t.name == "linux"  # Endeavour ticks checkboxes; the others fill circles
        if it.get("completed"):
            if square:
                rounded(d, box, radius=4, fill=accent)
            else:
                d.ellipse(box, fill=accent)
            d.line(
                (c.x + 8, c.y + 12, c.x + 11, c.y + 15, c.x + 17, c.y + 9),
                fill=(255, 255, 255),
                width=2,
            )
        elif square:
            rounded(d, box, radius=4, outline=t.color("muted")[:3], width=2)
        else:
            d.ellipse(box, outline=t.color("muted")[:3], width=2)
        title = str(it.get("title", ""))
        done = bool(it.get("completed"))
        draw_text(
            img,
            (r.x + 38, r.y + 5),
            fit_text(title, r.w - 90, 13),
            t.color("muted") if done else fg,
            13,
        )
        detail = self.app.detail_line(it, self.show_list)
        if detail:
            muted = fg if selected and t.name == "linux" else t.color("muted")
            draw_text(img, (r.x + 38, r.y + 24), fit_text(detail, r.w - 90, 11), muted, 11)
        if t.name == "macos":
            if it.get("flagged"):
                draw_text(img, (r.right - 28, r.y + 12), "⚑", (255, 149, 0), 15)
        else:
            s = self.star_rect(r)
            glyph = "★" if it.get("flagged") else "☆"
            color = accent if it.get("flagged") else t.color("muted")[:3]
            draw_text(img, (s.x + 6, s.y + 4), glyph, color, 16)
        d.line((r.x + 38, r.bottom - 1, r.right - 8, r.bottom - 1), fill=t.color("menu_border")[:3])

    # -- events (window-local coordinates)
    def on_click(self, x: float, y: float, win: Window) -> bool:
        if control_click_menu(self, x, y, win):  # macOS Control-click
            return True
        it, part = self._at(x, y, win)
        if it is None:
            self.app.select_item(win, None)
            return True
        if part == "circle":
            self.app.toggle_complete(win, it)
        elif part == "star":
            self.app.toggle_flag(it)
        else:
            self.app.select_item(win, it)
        return True

    def on_double_click(self, x: float, y: float, win: Window) -> bool:
        it, part = self._at(x, y, win)
        if it is not None and part == "row" and self.app.theme_name == "macos":
            self.app.select_item(win, it)
            self.app.info_dialog(win, it)
            return True
        return self.on_click(x, y, win)

    def on_triple_click(self, x: float, y: float, win: Window) -> bool:
        return self.on_click(x, y, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        it, _ = self._at(x, y, win)
        return self.app.item_menu(win, it) if it is not None else None

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if key in ("delete", "backspace") and not mods and self.selected is not None:
            self.app.delete_key(win, self.selected)
            return True
        return False

    def on_scroll(self, direction: str, amount: int, win: Window) -> bool:
        limit = max(0, len(self.rows) - self.visible_rows())
        delta = amount if direction == "down" else -amount if direction == "up" else 0
        win.ui.setdefault(self.id, {})["scroll"] = min(limit, max(0, self.scroll(win) + delta))
        return True

    def drag_payload(self, x: float, y: float, win: Window) -> Any:
        it, part = self._at(x, y, win)
        return ("reminder", it) if it is not None and part == "row" else None
