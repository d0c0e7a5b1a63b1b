"""Small widgets the browser needs on top of the toolkit: links, tabs of the tab strip,
radio buttons, a list that opens on a single click and an inline rename field."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets import Checkbox, ListView, MenuItem, Panel, TextField, Widget
from cua_bench.envs.sim.window import Window

LINK_BLUE = (0, 102, 204)


class Link(Widget):
    """Underlined text that does something when clicked (a link on a page, a bar item)."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        text: str,
        on_click: Callable[[], None],
        *,
        size: int = 13,
        color: tuple[int, ...] = LINK_BLUE,
        underline: bool = True,
        bold: bool = False,
        context: Callable[[], list[MenuItem]] | None = None,
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.text, self.action, self.size, self.color = text, on_click, size, color
        self.underline, self.bold, self.context = underline, bold, context

    def draw_self(self, img: Image.Image, win: Window) -> None:
        text = fit_text(self.text, self.rect.w, self.size, self.bold)
        y = self.rect.y + (self.rect.h - line_height(self.size)) // 2
        w = draw_text(img, (self.rect.x, y), text, self.color, self.size, self.bold)
        if self.underline:
            base = y + line_height(self.size) - 3
            ImageDraw.Draw(img).line((self.rect.x, base, self.rect.x + w, base), fill=self.color)

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        return self.context() if self.context else None


class Radio(Checkbox):
    """A radio button: a round Checkbox that only turns on."""

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        cy = self.rect.y + self.rect.h // 2
        d.ellipse(
            (self.rect.x, cy - 8, self.rect.x + 16, cy + 8),
            fill=t.color("field"),
            outline=t.color("field_border"),
        )
        if self.checked:
            d.ellipse((self.rect.x + 4, cy - 4, self.rect.x + 12, cy + 4), fill=t.color("accent"))
        draw_text(
            img,
            (self.rect.x + 24, cy - line_height(t.font_size) // 2),
            self.label,
            t.color("text"),
            t.font_size,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled and not self.checked:
            self.on_toggle(True)
        return True


class TabButton(Widget):
    """One tab of the tab strip: its title (a pinned tab only its initial), a close box."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        title: str,
        *,
        active: bool,
        pinned: bool,
        on_select: Callable[[], None],
        context: Callable[[], list[MenuItem]],
        children: Sequence[Widget] = (),
        dark: bool = False,
    ):
        super().__init__(id, rect, children)
        self.title, self.active, self.pinned = title, active, pinned
        self.on_select, self.context, self.dark = on_select, context, dark

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        if self.dark:
            fill = (88, 80, 110) if self.active else (58, 52, 76)
            color: tuple[int, ...] = (245, 245, 250)
        else:
            fill = t.color("field") if self.active else t.color("sidebar")
            color = t.color("text" if self.active else "muted")
        r = self.rect.inset(2, 3)
        rounded(d, r.box(), radius=6, fill=fill, outline=t.color("button_border"))
        size = 12
        if self.pinned:
            glyph = (self.title[:1] or "•").upper()
            x = r.x + (r.w - text_width(glyph, size, True)) // 2
            draw_text(img, (x, r.y + (r.h - line_height(size)) // 2), glyph, color, size, True)
            return
        room = r.w - 34
        draw_text(
            img,
            (r.x + 10, r.y + (r.h - line_height(size)) // 2),
            fit_text(self.title, room, size),
            color,
            size,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.on_select()
        return True

    def on_double_click(self, x: float, y: float, win: Window) -> bool:
        return self.on_click(x, y, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        return self.context()


class GlyphButton(Widget):
    """A flat toolbar button showing a symbol (back, reload, the '⋯' menu)."""

    focusable = False

    def __init__(
        self,
        id: str,
        rect: Rect,
        glyph: str,
        on_click: Callable[[], None] | None,
        *,
        color: tuple[int, ...] | None = None,
        size: int = 15,
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.glyph, self.action, self.color, self.size = glyph, on_click, color, size

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        color = self.color or t.color("text")
        if not self.enabled:
            color = t.color("muted")
        w = text_width(self.glyph, self.size)
        draw_text(
            img,
            (
                self.rect.x + (self.rect.w - w) // 2,
                self.rect.y + (self.rect.h - line_height(self.size)) // 2,
            ),
            self.glyph,
            color,
            self.size,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled and self.action:
            self.action()
            return True
        return False


class ClickList(ListView):
    """A list whose rows open on a single click (Edge's history and downloads hubs)."""

    def on_click(self, x: float, y: float, win: Window) -> bool:
        key = self.key_at(x, y, win)
        self._select(key)
        if key is not None and self.on_activate:
            self.on_activate(key)
        return key is not None


class KeyList(ListView):
    """A list where Delete / Backspace removes the selected row."""

    def __init__(self, *args: Any, on_delete: Callable[[str], None] | None = None, **kw: Any):
        super().__init__(*args, **kw)
        self.on_delete = on_delete

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if key in ("delete", "backspace") and not mods and self.selected and self.on_delete:
            self.on_delete(self.selected)
            return True
        return super().on_key(key, mods, win)


class InlineField(TextField):
    """The text field that replaces a row while it is renamed; Escape gives up."""

    def __init__(self, *args: Any, on_cancel: Callable[[], None], **kw: Any):
        super().__init__(*args, **kw)
        self.on_cancel = on_cancel

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if key == "escape" and not mods:
            self.on_cancel()
            return True
        return super().on_key(key, mods, win)


class Backdrop(Panel):
    """The page area: a click on it that no link takes closes an open flyout."""

    def __init__(self, *args: Any, on_click: Callable[[], None], **kw: Any):
        super().__init__(*args, **kw)
        self.action = on_click

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return False
