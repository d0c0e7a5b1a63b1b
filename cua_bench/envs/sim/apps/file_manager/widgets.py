"""Widgets of the file manager (Finder / File Explorer / Files) built on the core toolkit.

- :class:`FileTable`: the list / details view, a ListView whose column headers sort and
  whose rows carry file icons, tag dots and (GNOME) a clickable star.
- :class:`FileGrid`: the icon / grid / tiles / content views, a ListView laid out as a
  grid of cells; ``scroll`` counts items (always a multiple of the column count) so the
  Driver's row helpers (``row_rect``, ``show_row``) work unchanged.
- :class:`Sidebar`: places with section headers and coloured tag dots.
- :class:`MenuButton`, :class:`Link` and :class:`EditField`: a button that opens a menu,
  a clickable path segment, and a text field that Escape cancels.

Keys that the list does not use itself go to ``on_key_fallback`` (the app's shortcuts),
so File Explorer, which has no menu bar, still answers Ctrl+C, F2 or Delete.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets import Button, Label, ListView, MenuItem, Row, TextField
from cua_bench.envs.sim.window import Window

TAG_COLORS = {
    "Red": (255, 69, 58),
    "Orange": (255, 159, 10),
    "Yellow": (255, 204, 0),
    "Green": (48, 209, 88),
    "Blue": (10, 132, 255),
    "Purple": (191, 90, 242),
    "Gray": (152, 152, 157),
}
FOLDER_COLORS = {"macos": (92, 167, 233), "windows": (240, 196, 84), "linux": (98, 160, 234)}
KeyHandler = Callable[[str, frozenset[str]], bool]


@dataclass
class Entry:
    """One item a view shows: a file, a folder, or an item of the Trash."""

    key: str  # '~/Documents/a.pdf' or 'trash:a.pdf'
    name: str
    is_dir: bool
    kind: str
    size: str
    date: str
    where: str = ""  # the folder it is in (search results) or came from (Trash)
    hidden: bool = False
    cut: bool = False
    tags: tuple[str, ...] = ()
    ext: str = ""
    mtime: int = 0  # minutes, for sorting by date
    nbytes: int = 0  # for sorting by size


def draw_file_icon(img: Image.Image, r: Rect, entry: Entry, look: str) -> None:
    """A folder (tab and body) or a page with a folded corner and its extension."""
    d = ImageDraw.Draw(img)
    if r.w < 6 or r.h < 6:
        return
    if entry.is_dir:
        body = FOLDER_COLORS.get(look, (98, 160, 234))
        tab = tuple(max(0, c - 30) for c in body)
        tab_h = max(2, r.h // 6)
        d.rectangle((r.x, r.y + tab_h, r.x + r.w * 0.45, r.y + 2 * tab_h), fill=tab)
        rounded(
            d,
            (r.x, r.y + 2 * tab_h - 1, r.right - 1, r.bottom - 1),
            radius=max(1, r.w // 10),
            fill=body,
        )
        return
    fold = max(3, r.w // 4)
    x0, x1 = r.x + r.w // 8, r.right - r.w // 8
    d.polygon(
        [(x0, r.y), (x1 - fold, r.y), (x1, r.y + fold), (x1, r.bottom - 1), (x0, r.bottom - 1)],
        fill=(255, 255, 255),
        outline=(150, 150, 158),
    )
    d.polygon([(x1 - fold, r.y), (x1 - fold, r.y + fold), (x1, r.y + fold)], fill=(210, 210, 216))
    if r.h >= 30 and entry.ext:
        size = max(8, min(12, r.w // 4))
        label = fit_text(entry.ext.upper(), x1 - x0 - 2, size, True)
        draw_text(
            img,
            (x0 + (x1 - x0 - text_width(label, size, True)) // 2, r.bottom - line_height(size) - 4),
            label,
            (90, 90, 100),
            size,
            True,
        )


def draw_tag_dots(img: Image.Image, x: int, cy: int, tags: Sequence[str]) -> None:
    d = ImageDraw.Draw(img)
    for i, tag in enumerate(t for t in tags if t in TAG_COLORS):
        cx = x + i * 7
        d.ellipse((cx - 4, cy - 4, cx + 4, cy + 4), fill=TAG_COLORS[tag], outline=(255, 255, 255))


class ShortcutList(ListView):
    """A list that hands the keys it does not handle to the app's shortcuts."""

    on_key_fallback: KeyHandler | None = None

    def _fallback(self, key: str, mods: frozenset[str]) -> bool:
        return bool(self.on_key_fallback and self.on_key_fallback(key, mods))


class FileTable(ShortcutList):
    """A table of entries; clicking a column header sorts by that column."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        entries: Sequence[Entry],
        columns: Sequence[tuple[str, int, str | None]],
        cells: Callable[[Entry], list[str]],
        *,
        sort_by: str | None = None,
        on_sort: Callable[[str], None] | None = None,
        on_star: Callable[[str], None] | None = None,
        on_background: Callable[[], list[MenuItem]] | None = None,
        on_type_text: Callable[[str], bool] | None = None,
        on_key_fallback: KeyHandler | None = None,
        on_blank: Callable[[], None] | None = None,
        look: str = "macos",
        **kw: Any,
    ):
        rows = [
            Row(e.key, cells(e), muted=e.hidden or e.cut, icon=" ") for e in entries
        ]  # the icon slot is drawn by draw_self
        super().__init__(id, rect, rows, columns=[(t, w) for t, w, _ in columns] or None, **kw)
        self.entries = {e.key: e for e in entries}
        self.sort_keys = [k for _, _, k in columns]
        self.sort_by, self.on_sort, self.on_star = sort_by, on_sort, on_star
        self.on_background, self.on_type_text = on_background, on_type_text
        self.on_key_fallback, self.on_blank = on_key_fallback, on_blank
        self.look = look

    def column_at(self, x: float) -> int | None:
        left = self.rect.x + 8
        for i, (_, width) in enumerate(self.columns or []):
            if left <= x < left + width:
                return i
            left += width
        return None

    def draw_self(self, img: Image.Image, win: Window) -> None:
        super().draw_self(img, win)
        t = win.theme
        size = t.font_size
        if self.columns and self.sort_by in self.sort_keys:
            i = self.sort_keys.index(self.sort_by)
            x = self.rect.x + 8 + sum(w for _, w in self.columns[:i])
            x += text_width(self.columns[i][0], size) + 6
            draw_text(img, (x, self.rect.y + 4), "▾", t.color("muted"), size)
        body = self._body()
        start = self.scroll(win)
        name_w = self.columns[0][1] if self.columns else body.w
        for pos, row in enumerate(self.rows[start : start + self.visible_rows()]):
            entry = self.entries[row.key]
            r = Rect(body.x, body.y + pos * self.row_height, body.w, self.row_height)
            icon = Rect(r.x + 8, r.y + 4, 14, self.row_height - 8)
            draw_file_icon(img, icon, entry, self.look)
            if entry.tags:
                name = fit_text(row.cells[0], name_w - 28, size)
                draw_tag_dots(img, r.x + 34 + text_width(name, size), r.y + r.h // 2, entry.tags)

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.columns and self.rect.y <= y < self.rect.y + self.row_height:
            i = self.column_at(x)
            if i is not None and self.sort_keys[i] and self.on_sort:
                self.on_sort(self.sort_keys[i])
                return True
            return False
        key = self.key_at(x, y, win)
        if key is not None and self.on_star and "star" in self.sort_keys:
            i = self.column_at(x)
            if i is not None and self.sort_keys[i] == "star":
                self._select(key)
                self.on_star(key)
                return True
        if key is None and self.on_blank:  # a click on an empty spot clears the selection
            self.on_blank()
            return True
        return super().on_click(x, y, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        if self.key_at(x, y, win) is None:
            return self.on_background() if self.on_background else None
        return super().context_items(x, y, win)

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if not mods and key in ("up", "down") and super().on_key(key, mods, win):
            return True
        return self._fallback(key, mods)

    def on_type(self, text: str, win: Window) -> bool:
        return bool(self.on_type_text and self.on_type_text(text))


class FileGrid(ShortcutList):
    """Entries in a grid of cells: icon views, tiles and content.

    ``style`` is 'icon' (icon above its name), 'small' (small icon left of the name),
    'tile' (icon with name, kind and size) or 'content' (one wide row per item).
    """

    def __init__(
        self,
        id: str,
        rect: Rect,
        entries: Sequence[Entry],
        *,
        cell: tuple[int, int],
        style: str = "icon",
        on_background: Callable[[], list[MenuItem]] | None = None,
        on_type_text: Callable[[str], bool] | None = None,
        on_key_fallback: KeyHandler | None = None,
        on_blank: Callable[[], None] | None = None,
        look: str = "macos",
        **kw: Any,
    ):
        rows = [Row(e.key, [e.name], muted=e.hidden or e.cut) for e in entries]
        super().__init__(id, rect, rows, row_height=cell[1], **kw)
        self.entries = list(entries)
        self.cell, self.style, self.look = cell, style, look
        self.on_background, self.on_type_text = on_background, on_type_text
        self.on_key_fallback, self.on_blank = on_key_fallback, on_blank

    # -- geometry: 'scroll' is the index of the first visible item
    def _origin(self) -> tuple[int, int]:
        return self.rect.x + 8, self.rect.y + 8

    def cols(self) -> int:
        return max(1, (self.rect.w - 16) // self.cell[0])

    def lines(self) -> int:
        return max(1, (self.rect.h - 8) // self.cell[1])

    def visible_rows(self) -> int:
        return self.cols() * self.lines()

    def _cell_rect(self, pos: int) -> Rect:
        r, c = divmod(pos, self.cols())
        x0, y0 = self._origin()
        return Rect(x0 + c * self.cell[0], y0 + r * self.cell[1], self.cell[0], self.cell[1])

    def row_rect(self, key: str, win: Window) -> Rect | None:
        i = self.row_index_of(key)
        if i is None:
            return None
        pos = i - self.scroll(win)
        if 0 <= pos < self.visible_rows():
            return self._cell_rect(pos).inset(3, 3)
        return None

    def key_at(self, x: float, y: float, win: Window) -> str | None:
        x0, y0 = self._origin()
        if x < x0 or y < y0:
            return None
        c, r = int((x - x0) // self.cell[0]), int((y - y0) // self.cell[1])
        if c >= self.cols() or r >= self.lines():
            return None
        i = self.scroll(win) + r * self.cols() + c
        return self.rows[i].key if i < len(self.rows) else None

    def _set_scroll(self, win: Window, value: int) -> None:
        cols = self.cols()
        total_lines = -(-len(self.rows) // cols)
        limit = max(0, total_lines - self.lines()) * cols
        win.ui.setdefault(self.id, {})["scroll"] = min(limit, max(0, value - value % cols))

    def on_scroll(self, direction: str, amount: int, win: Window) -> bool:
        delta = amount if direction == "down" else -amount if direction == "up" else 0
        self._set_scroll(win, self.scroll(win) + delta * self.cols())
        return True

    def ensure_visible(self, key: str, win: Window) -> None:
        i = self.row_index_of(key)
        if i is None:
            return
        start, n = self.scroll(win), self.visible_rows()
        if i < start:
            self._set_scroll(win, i)
        elif i >= start + n:
            self._set_scroll(win, i - n + self.cols())

    # -- drawing
    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        d.rectangle(self.rect.box(), fill=t.color("field"))
        start = self.scroll(win)
        for pos, entry in enumerate(self.entries[start : start + self.visible_rows()]):
            self._draw_cell(img, win, self._cell_rect(pos).inset(3, 3), entry)
        if not self.entries and self.empty_text:
            draw_text(
                img,
                (self.rect.x + 12, self.rect.y + 12),
                self.empty_text,
                t.color("muted"),
                t.font_size,
            )

    def _draw_cell(self, img: Image.Image, win: Window, r: Rect, e: Entry) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        size = t.font_size
        selected = e.key == self.selected
        if selected:
            rounded(d, r.box(), radius=6, fill=t.color("selection"))
        color = t.color("muted" if (e.hidden or e.cut) else "text")
        if self.style == "icon":
            side = min(r.w - 16, r.h - 30)
            icon = Rect(r.x + (r.w - side) // 2, r.y + 4, side, side)
            draw_file_icon(img, icon, e, self.look)
            name = fit_text(e.name, r.w - 6, size)
            nx = r.x + (r.w - text_width(name, size)) // 2
            draw_text(img, (nx, icon.bottom + 4), name, color, size)
            if e.tags:
                draw_tag_dots(img, r.x + r.w // 2 - 3, icon.bottom + line_height(size) + 10, e.tags)
            return
        side = min(r.h - 8, 40 if self.style != "small" else 16)
        icon = Rect(r.x + 6, r.y + (r.h - side) // 2, side, side)
        draw_file_icon(img, icon, e, self.look)
        x = icon.right + 8
        lines = [e.name]
        if self.style == "tile":
            lines += [e.kind, e.size]
        elif self.style == "content":
            lines += [f"Type: {e.kind}"]
        lh = line_height(size)
        y = r.y + (r.h - lh * len(lines)) // 2
        width = r.w - (x - r.x) - (200 if self.style == "content" else 6)
        for i, text in enumerate(lines):
            draw_text(
                img,
                (x, y),
                fit_text(text, width, size),
                color if i == 0 else t.color("muted"),
                size,
            )
            y += lh
        if self.style == "content":
            y = r.y + (r.h - 2 * lh) // 2
            for text in (f"Date modified: {e.date}", f"Size: {e.size}" if e.size else ""):
                draw_text(
                    img, (r.right - 196, y), fit_text(text, 190, size), t.color("muted"), size
                )
                y += lh
        if e.tags:
            draw_tag_dots(
                img, x + text_width(fit_text(e.name, width, size), size) + 8, r.y + 12, e.tags
            )

    # -- events
    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.key_at(x, y, win) is None and self.on_blank:
            self.on_blank()
            return True
        return super().on_click(x, y, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        if self.key_at(x, y, win) is None:
            return self.on_background() if self.on_background else None
        return super().context_items(x, y, win)

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if not mods and key in ("up", "down", "left", "right") and self.rows:
            keys = [r.key for r in self.rows]
            i = keys.index(self.selected) if self.selected in keys else -1
            step = {"left": -1, "right": 1, "up": -self.cols(), "down": self.cols()}[key]
            j = min(len(keys) - 1, max(0, i + step))
            self._select(keys[j])
            self.ensure_visible(keys[j], win)
            return True
        return self._fallback(key, mods)

    def on_type(self, text: str, win: Window) -> bool:
        return bool(self.on_type_text and self.on_type_text(text))


class Sidebar(ShortcutList):
    """Places: section headers (keys 'hdr:...') are shown bold and cannot be chosen."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        rows: Sequence[Row],
        *,
        icons: dict[str, str],
        on_key_fallback: KeyHandler | None = None,
        look: str = "macos",
        **kw: Any,
    ):
        super().__init__(id, rect, rows, row_height=26, **kw)
        self.icons, self.look = icons, look
        self.on_key_fallback = on_key_fallback

    def _select(self, key: str | None) -> None:
        if key is not None and not key.startswith("hdr:"):
            super()._select(key)

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        d.rectangle(self.rect.box(), fill=t.color("sidebar"))
        size = t.font_size
        start = self.scroll(win)
        for pos, row in enumerate(self.rows[start : start + self.visible_rows()]):
            r = Rect(self.rect.x, self.rect.y + pos * self.row_height, self.rect.w, self.row_height)
            header = row.key.startswith("hdr:")
            if row.key == self.selected:
                rounded(d, r.inset(6, 1).box(), radius=5, fill=t.color("selection"))
            x = r.x + (10 if header else 14)
            kind = self.icons.get(row.key, "")
            cy = r.y + r.h // 2
            if kind.startswith("tag:"):
                color = TAG_COLORS.get(kind[4:], (150, 150, 150))
                d.ellipse((x, cy - 5, x + 10, cy + 5), fill=color)
            elif kind == "trash":
                d.rectangle((x + 1, cy - 6, x + 11, cy - 4), fill=(120, 124, 132))
                d.polygon(
                    [(x + 2, cy - 3), (x + 10, cy - 3), (x + 9, cy + 7), (x + 3, cy + 7)],
                    fill=(140, 144, 152),
                )
            elif kind == "star":
                draw_text(img, (x, cy - line_height(size) // 2), "★", t.color("muted"), size)
            elif kind == "home":
                draw_text(img, (x, cy - line_height(size) // 2), "⌂", t.color("muted"), size)
            elif kind == "recent":
                d.ellipse((x, cy - 6, x + 12, cy + 6), outline=t.color("muted"), width=2)
            elif kind == "folder":
                draw_file_icon(
                    img, Rect(x, cy - 6, 14, 12), Entry("", "", True, "", "", ""), self.look
                )
            if kind:
                x += 22
            label = fit_text(
                row.cells[0], r.right - x - 8, size if not header else size - 1, header
            )
            draw_text(
                img,
                (x, cy - line_height(size) // 2),
                label,
                t.color("muted" if header or row.muted else "text"),
                size if not header else size - 1,
                header,
            )

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        key = self.key_at(x, y, win)  # a right-click shows the menu without opening the place
        return self.context(key) if key is not None and self.context else None

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if not mods and key in ("up", "down"):
            return super().on_key(key, mods, win)
        return self._fallback(key, mods)


class ToolButton(Button):
    """A toolbar button: clicking it leaves the keyboard focus on the file list."""

    focusable = False


class MenuButton(ToolButton):
    """A toolbar button that opens a menu under itself (New ▾, Sort ▾, View ▾)."""

    def __init__(
        self, id: str, rect: Rect, text: str, items: Callable[[], list[MenuItem]], **kw: Any
    ):
        super().__init__(id, rect, text, **kw)
        self.items = items

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if not self.enabled:
            return False
        win.desktop.open_popup(
            self.items(),
            Rect(self.rect.x, self.rect.bottom + 2, max(self.rect.w, 180), 0),
            owner=win,
            popup_id=f"dropdown:{self.id}",
        )
        return True


class Link(Label):
    """A clickable label: a segment of the path bar or breadcrumb."""

    def __init__(self, id: str, rect: Rect, text: str, action: Callable[[], None], **kw: Any):
        super().__init__(id, rect, text, **kw)
        self.action = action

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


class EditField(TextField):
    """A text field that Escape cancels (inline rename, location entry, search)."""

    def __init__(self, *args: Any, on_cancel: Callable[[], None] | None = None, **kw: Any):
        super().__init__(*args, **kw)
        self.on_cancel = on_cancel

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if key == "escape" and not mods and self.on_cancel:
            self.on_cancel()
            return True
        return super().on_key(key, mods, win)


class IconView(Label):
    """A large icon of one entry (Get Info, Properties, the gallery preview)."""

    def __init__(self, id: str, rect: Rect, entry: Entry, look: str, **kw: Any):
        super().__init__(id, rect, "", **kw)
        self.entry, self.look = entry, look

    def draw_self(self, img: Image.Image, win: Window) -> None:
        draw_file_icon(img, self.rect, self.entry, self.look)
