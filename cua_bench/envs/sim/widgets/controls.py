"""Controls: panels, labels, buttons, check boxes, toggles, sliders, dropdowns, tabs."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets.base import Callback, Host, MenuItem, Widget, rounded_rect


class Panel(Widget):
    """A container, optionally filled and bordered."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        children: Sequence[Widget] = (),
        *,
        color: Any = None,
        border: Any = None,
        radius: int = 0,
        **kw: Any,
    ):
        super().__init__(id, rect, children, **kw)
        self.color, self.border, self.radius = color, border, radius

    def draw_self(self, img: Image.Image, win: Host) -> None:
        if self.color is None and self.border is None:
            return
        d = ImageDraw.Draw(img)
        if self.radius:
            rounded_rect(d, self.rect, self.color, self.border, self.radius)
        else:
            d.rectangle(
                (self.rect.x, self.rect.y, self.rect.right - 1, self.rect.bottom - 1),
                fill=self.color,
                outline=self.border,
            )


class Label(Widget):
    def __init__(
        self,
        id: str,
        rect: Rect,
        text: str,
        *,
        color: Any = None,
        size: int | None = None,
        bold: bool = False,
        align: str = "left",
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.text, self.color, self.size, self.bold, self.align = text, color, size, bold, align

    def draw_self(self, img: Image.Image, win: Host) -> None:
        size = self.size or win.theme.font_size
        text = fit_text(self.text, self.rect.w, size, self.bold)
        w = text_width(text, size, self.bold)
        x = (
            self.rect.x
            if self.align == "left"
            else self.rect.x + (self.rect.w - w) // (2 if self.align == "center" else 1)
        )
        y = self.rect.y + (self.rect.h - line_height(size)) // 2
        draw_text(
            img,
            (x, y),
            text,
            self.color or win.theme.color("text" if self.enabled else "muted"),
            size,
            self.bold,
        )


class Button(Widget):
    """A push button; ``primary`` buttons use the accent colour (default actions)."""

    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        text: str,
        on_click: Callback | None = None,
        *,
        primary: bool = False,
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.text, self.action, self.primary = text, on_click, primary

    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        fill = t.color("accent") if self.primary and self.enabled else t.color("button")
        rounded_rect(d, self.rect, fill, t.color("button_border"), radius=5)
        color = (
            t.color("accent_text")
            if self.primary and self.enabled
            else t.color("text" if self.enabled else "muted")
        )
        size = t.font_size
        label = fit_text(self.text, self.rect.w - 8, size)
        x = self.rect.x + (self.rect.w - text_width(label, size)) // 2
        y = self.rect.y + (self.rect.h - line_height(size)) // 2
        draw_text(img, (x, y), label, color, size)
        if win.focus_id == self.id:
            rounded(d, self.rect.inset(-2).box(), radius=6, outline=t.color("accent"), width=1)

    def on_click(self, x: float, y: float, win: Host) -> bool:
        if self.enabled and self.action:
            self.action()
            return True
        return False

    def on_double_click(self, x: float, y: float, win: Host) -> bool:
        return self.on_click(x, y, win)

    def on_key(self, key: str, mods: frozenset[str], win: Host) -> bool:
        if key in ("enter", "space") and not mods:
            return self.on_click(0, 0, win)
        return False


class Checkbox(Widget):
    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        label: str,
        checked: bool,
        on_toggle: Callable[[bool], None],
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.label, self.checked, self.on_toggle = label, checked, on_toggle

    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        box = Rect(self.rect.x, self.rect.y + (self.rect.h - 16) // 2, 16, 16)
        rounded_rect(
            d,
            box,
            t.color("accent") if self.checked else t.color("field"),
            t.color("field_border"),
            radius=3,
        )
        if self.checked:
            d.line(
                (box.x + 3, box.y + 8, box.x + 7, box.y + 12, box.x + 13, box.y + 4),
                fill=t.color("accent_text"),
                width=2,
            )
        draw_text(
            img,
            (box.right + 8, self.rect.y + (self.rect.h - line_height(t.font_size)) // 2),
            self.label,
            t.color("text"),
            t.font_size,
        )

    def on_click(self, x: float, y: float, win: Host) -> bool:
        if self.enabled:
            self.on_toggle(not self.checked)
            return True
        return False

    def on_double_click(self, x: float, y: float, win: Host) -> bool:
        return self.on_click(x, y, win)

    def on_key(self, key: str, mods: frozenset[str], win: Host) -> bool:
        return key == "space" and self.on_click(0, 0, win)


class Toggle(Checkbox):
    """An on/off switch with its label on the left."""

    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        track = Rect(self.rect.right - 40, self.rect.y + (self.rect.h - 22) // 2, 40, 22)
        rounded_rect(
            d,
            track,
            t.color("toggle_on") if self.checked else t.color("toggle_off"),
            None,
            radius=11,
        )
        knob_x = track.right - 20 if self.checked else track.x + 2
        d.ellipse((knob_x, track.y + 2, knob_x + 17, track.y + 19), fill=(255, 255, 255))
        draw_text(
            img,
            (self.rect.x, self.rect.y + (self.rect.h - line_height(t.font_size)) // 2),
            self.label,
            t.color("text"),
            t.font_size,
        )


class Slider(Widget):
    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        value: float,
        on_change: Callable[[float], None],
        *,
        minimum: float = 0,
        maximum: float = 100,
        step: float = 1,
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.value, self.on_change, self.minimum, self.maximum, self.step = (
            value,
            on_change,
            minimum,
            maximum,
            step,
        )

    def _track(self) -> Rect:
        return Rect(self.rect.x + 8, self.rect.y + self.rect.h // 2 - 2, self.rect.w - 16, 4)

    def knob_x(self) -> int:
        tr = self._track()
        frac = (self.value - self.minimum) / ((self.maximum - self.minimum) or 1)
        return int(tr.x + frac * tr.w)

    def value_at(self, x: float) -> float:
        tr = self._track()
        frac = min(1.0, max(0.0, (x - tr.x) / (tr.w or 1)))
        raw = self.minimum + frac * (self.maximum - self.minimum)
        return round(round(raw / self.step) * self.step, 6)

    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        tr = self._track()
        rounded_rect(d, tr, t.color("toggle_off"), None, radius=2)
        kx = self.knob_x()
        rounded_rect(d, Rect(tr.x, tr.y, kx - tr.x, tr.h), t.color("accent"), None, radius=2)
        cy = self.rect.y + self.rect.h // 2
        d.ellipse(
            (kx - 8, cy - 8, kx + 8, cy + 8), fill=(255, 255, 255), outline=t.color("button_border")
        )

    def on_click(self, x: float, y: float, win: Host) -> bool:
        self.on_change(self.value_at(x))
        return True

    def drag_payload(self, x: float, y: float, win: Host) -> Any:
        return ("slider", self.id)

    def on_drag_select(self, x0: float, y0: float, x1: float, y1: float, win: Host) -> bool:
        self.on_change(self.value_at(x1))
        return True

    def on_key(self, key: str, mods: frozenset[str], win: Host) -> bool:
        if key in ("right", "up"):
            self.on_change(min(self.maximum, self.value + self.step))
            return True
        if key in ("left", "down"):
            self.on_change(max(self.minimum, self.value - self.step))
            return True
        return False


class Dropdown(Widget):
    """A pop-up button: clicking opens a menu of its options."""

    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        options: Sequence[str],
        value: str | None,
        on_select: Callable[[str], None],
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.options, self.value, self.on_select = list(options), value, on_select

    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        rounded_rect(d, self.rect, t.color("button"), t.color("button_border"), radius=5)
        size = t.font_size
        draw_text(
            img,
            (self.rect.x + 8, self.rect.y + (self.rect.h - line_height(size)) // 2),
            fit_text(self.value or "", self.rect.w - 28, size),
            t.color("text"),
            size,
        )
        cx, cy = self.rect.right - 14, self.rect.y + self.rect.h // 2
        d.polygon([(cx - 4, cy - 2), (cx + 4, cy - 2), (cx, cy + 3)], fill=t.color("muted"))

    def on_click(self, x: float, y: float, win: Host) -> bool:
        if not self.enabled:
            return False
        items = [
            MenuItem(
                o,
                action=(lambda o=o: self.on_select(o)),
                checked=(o == self.value),
                id=f"{self.id}:{o}",
            )
            for o in self.options
        ]
        win.desktop.open_popup(
            items,
            Rect(self.rect.x, self.rect.bottom, max(self.rect.w, 160), 0),
            owner=win,
            popup_id=f"dropdown:{self.id}",
        )
        return True


class Tabs(Widget):
    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        labels: Sequence[str],
        selected: str,
        on_select: Callable[[str], None],
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.labels, self.selected, self.on_select = list(labels), selected, on_select

    def tab_rects(self) -> list[tuple[str, Rect]]:
        widths = [text_width(lbl, 13) + 28 for lbl in self.labels]
        total = sum(widths)
        x = self.rect.x + max(0, (self.rect.w - total) // 2)
        out = []
        for lbl, w in zip(self.labels, widths, strict=True):
            out.append((lbl, Rect(x, self.rect.y, w, self.rect.h)))
            x += w
        return out

    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        for lbl, r in self.tab_rects():
            sel = lbl == self.selected
            rounded_rect(
                d,
                r.inset(1, 2),
                t.color("accent") if sel else t.color("button"),
                t.color("button_border"),
                radius=5,
            )
            draw_text(
                img,
                (r.x + 14, r.y + (r.h - line_height(t.font_size)) // 2),
                lbl,
                t.color("accent_text") if sel else t.color("text"),
                t.font_size,
            )

    def on_click(self, x: float, y: float, win: Host) -> bool:
        for lbl, r in self.tab_rects():
            if r.contains(x, y):
                self.on_select(lbl)
                return True
        return False
